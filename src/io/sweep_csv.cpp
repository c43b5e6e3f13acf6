// sweep.csv rows and the checkpoint reader (see header).
#include "ringsim/io/sweep_csv.hpp"

#include <fstream>

#include "ringsim/common/input_error.hpp"
#include "toml_section.hpp"

namespace ringsim::io {
namespace {

// A message as one CSV field: quoted, quotes doubled, line breaks flattened
// (one physical line per row keeps the checkpoint line-oriented).
std::string Quoted(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"') out += "\"\"";
    else if (c == '\n' || c == '\r') out += ' ';
    else out += c;
  }
  return out + "\"";
}

}  // namespace

std::string SweepCsvHeader(const inverse::SweepStudy& study) {
  std::string h = "index";
  for (const auto& p : study.paths) h += "," + p;
  for (const auto& name : inverse::SweepOutputNames()) h += "," + name;
  return h + ",status,message\n";
}

std::string SweepCsvRow(const inverse::SweepStudy& study, int index, const inverse::SweepOutcome& o) {
  // Built by appending (GCC 12 warns -Wrestrict on "lit" + string&&).
  std::string r = std::to_string(index);
  auto add = [&](double v, bool known) {
    r += ',';
    if (known) r += detail::FormatNumber(v);
  };
  for (double v : study.points.at(static_cast<std::size_t>(index))) add(v, true);
  for (double v : inverse::SweepOutputValues(o)) add(v, o.ok);
  r += o.ok ? ",ok," : ",failed,";
  return r + Quoted(o.message) + "\n";
}

bool SweepRowFailed(const std::string& line) { return line.find(",failed,\"") != std::string::npos; }

std::map<int, std::string> ReadSweepPartial(const std::string& path, const inverse::SweepStudy& study) {
  std::map<int, std::string> rows;
  std::ifstream in(path, std::ios::binary);
  if (!in) return rows;
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string header = SweepCsvHeader(study);
  if (text.empty()) return rows;
  if (text.compare(0, header.size(), header) != 0)
    throw InputError(path, 1, "", "this checkpoint is of another sweep (its header differs); remove it or "
                                  "run without --resume");
  std::size_t at = header.size();
  int line_no = 1;
  while (at < text.size()) {
    const std::size_t end = text.find('\n', at);
    ++line_no;
    if (end == std::string::npos) break;  // cut short by a kill: run that point again
    const std::string line = text.substr(at, end + 1 - at);
    at = end + 1;
    std::size_t used = 0;
    int index = -1;
    try {
      index = std::stoi(line, &used);
    } catch (const std::exception&) {
    }
    if (index < 0 || static_cast<std::size_t>(index) >= study.points.size() || line[used] != ',')
      throw InputError(path, line_no, "index", "not a point of this sweep");
    // A row must carry the inputs it was run with: a changed grid makes a
    // stale checkpoint, which must not slip into the results.
    std::string inputs_prefix = std::to_string(index);
    for (double v : study.points[static_cast<std::size_t>(index)]) {
      inputs_prefix += ',';
      inputs_prefix += detail::FormatNumber(v);
    }
    if (line.compare(0, inputs_prefix.size(), inputs_prefix) != 0 || line[inputs_prefix.size()] != ',')
      throw InputError(path, line_no, "index", "the row's inputs differ from point " + std::to_string(index) +
                                                   " of this sweep; remove the checkpoint");
    rows[index] = line;
  }
  return rows;
}

}  // namespace ringsim::io
