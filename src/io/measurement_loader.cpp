// Measured friction traces: the columns and rules of measurements/README.md,
// "File format", on top of the generic numeric reader io::CsvTable (which
// already rejects non-numbers, non-finite and empty cells, ragged rows,
// duplicate column names and empty files).
#include "ringsim/io/measurement.hpp"

#include <array>
#include <cstddef>
#include <string>
#include <utility>

#include "ringsim/common/input_error.hpp"
#include "ringsim/common/validation.hpp"
#include "ringsim/io/csv_table.hpp"

namespace ringsim::io {
namespace {

using validation::FormatNumber;

constexpr double kCycleDeg = 720.0;  // SPEC §1: four-stroke cycle
constexpr std::array<std::string_view, 3> kColumns = {"crank_deg", "friction_N", "sigma_N"};

bool IsKeyChar(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' ||
         c == '.' || c == '-';
}

std::string_view Trim(std::string_view s) {
  const auto first = s.find_first_not_of(" \t");
  if (first == std::string_view::npos) return {};
  return s.substr(first, s.find_last_not_of(" \t") - first + 1);
}

// A column we do not know is most likely a misspelt one or a quantity in
// another unit (friction_kN): refuse it rather than silently ignore data.
void RejectUnknownColumns(const CsvTable& csv) {
  std::string unknown;
  int count = 0;
  for (const auto& name : csv.column_names()) {
    bool known = false;
    for (const auto k : kColumns) known = known || name == k;
    if (known) continue;
    unknown += (unknown.empty() ? "'" : ", '") + name + "'";
    ++count;
  }
  if (count > 0)
    throw InputError(csv.file(), csv.header_line(), "",
                     std::string(count == 1 ? "unknown column " : "unknown columns ") + unknown +
                         "; the columns are crank_deg, friction_N and optionally sigma_N");
}

// `# key = value` above the header is metadata; any other comment there is
// free text (provenance prose), so a key is one word and the rest is kept.
std::map<std::string, std::string> ReadMetadata(const CsvTable& csv) {
  std::map<std::string, std::string> out;
  std::map<std::string, int> line_of;
  for (const auto& comment : csv.leading_comments()) {
    const std::string_view text = comment.text;
    const auto eq = text.find('=');
    if (eq == std::string_view::npos) continue;
    const std::string_view key = Trim(text.substr(0, eq));
    bool word = !key.empty();
    for (const char c : key) word = word && IsKeyChar(c);
    if (!word) continue;
    const std::string k(key);
    const std::string_view value = Trim(text.substr(eq + 1));
    if (value.empty())
      throw InputError(csv.file(), comment.line, k, "metadata key has no value after '='");
    if (const auto seen = line_of.find(k); seen != line_of.end())
      throw InputError(csv.file(), comment.line, k,
                       "metadata key appears twice (first on line " + std::to_string(seen->second) +
                           ")");
    line_of[k] = comment.line;
    out[k] = std::string(value);
  }
  return out;
}

FrictionTrace FromTable(const CsvTable& csv) {
  RejectUnknownColumns(csv);
  FrictionTrace trace;
  trace.source_file = csv.file();
  trace.metadata = ReadMetadata(csv);
  trace.crank_deg = csv.Column("crank_deg");
  trace.friction_N = csv.Column("friction_N");
  if (csv.HasColumn("sigma_N")) trace.sigma_N = csv.Column("sigma_N");

  const auto& deg = trace.crank_deg;
  for (std::size_t i = 0; i < csv.rows(); ++i) {
    const int line = csv.line_of_row(i);
    if (!(deg[i] >= 0.0 && deg[i] <= kCycleDeg))
      throw InputError(csv.file(), line, "crank_deg",
                       FormatNumber(deg[i]) + " must be in [0, 720] (crank angle of the four-stroke cycle)");
    if (i > 0 && deg[i] == deg[i - 1])
      throw InputError(csv.file(), line, "crank_deg",
                       FormatNumber(deg[i]) + " repeats the angle of line " +
                           std::to_string(csv.line_of_row(i - 1)) +
                           "; crank angles must be strictly increasing (one sample per angle)");
    if (i > 0 && !(deg[i] > deg[i - 1]))
      throw InputError(csv.file(), line, "crank_deg",
                       FormatNumber(deg[i]) + " does not exceed the previous row's " +
                           FormatNumber(deg[i - 1]) + "; crank angles must be strictly increasing");
    if (!trace.sigma_N.empty() && !(trace.sigma_N[i] > 0.0))
      throw InputError(csv.file(), line, "sigma_N",
                       FormatNumber(trace.sigma_N[i]) + " must be > 0 (standard deviation of friction_N; "
                                                        "leave the column out if unknown)");
  }
  // One sample cannot be interpolated, and says nothing about a cycle.
  if (csv.rows() < 2)
    throw InputError(csv.file(), csv.line_of_row(0), "",
                     "only 1 sample (crank_deg = " + FormatNumber(deg[0]) +
                         "); a friction trace needs at least 2");
  return trace;
}

}  // namespace

FrictionTrace LoadFrictionTrace(const std::string& path) { return FromTable(CsvTable::Read(path)); }

FrictionTrace ParseFrictionTrace(std::string_view text, const std::string& file_label) {
  return FromTable(CsvTable::Parse(text, file_label));
}

}  // namespace ringsim::io
