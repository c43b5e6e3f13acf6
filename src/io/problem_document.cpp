// ProblemDocument: key-by-key edits of a problem file's text (see header).
// The value's place in the text comes from toml++'s source regions, so an
// edit never rewrites the rest of the file.
#include "ringsim/io/problem_document.hpp"

#include <toml++/toml.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>

#include "ringsim/common/input_error.hpp"
#include "ringsim/io/problem_loader.hpp"
#include "toml_section.hpp"

namespace ringsim::io {
namespace {

namespace fs = std::filesystem;

toml::table ParseOrThrow(const std::string& text, const std::string& label) {
  return detail::ParseToml(text, label);
}

// Byte offset of (line, column), both 1-based, toml++ counting columns in
// code points (UTF-8 continuation bytes do not advance the column).
std::size_t Offset(const std::string& text, std::uint32_t line, std::uint32_t column) {
  std::size_t pos = 0;
  for (std::uint32_t l = 1; l < line; ++l) {
    pos = text.find('\n', pos);
    if (pos == std::string::npos) return text.size();
    ++pos;
  }
  for (std::uint32_t c = 1; c < column && pos < text.size(); ++c) {
    ++pos;  // past one code point: its lead byte and any continuation bytes
    while (pos < text.size() && (static_cast<unsigned char>(text[pos]) & 0xC0) == 0x80) ++pos;
  }
  return pos;
}

std::size_t LineEnd(const std::string& text, std::size_t pos) {
  const std::size_t eol = text.find('\n', pos);
  return eol == std::string::npos ? text.size() : eol + 1;
}

std::string Trimmed(std::string_view s) {
  const auto b = s.find_first_not_of(" \t\r\n");
  if (b == std::string_view::npos) return {};
  const auto e = s.find_last_not_of(" \t\r\n");
  return std::string(s.substr(b, e - b + 1));
}

// Whether the line at `offset` is the header `[name]` (a comment may follow).
bool IsHeaderOf(const std::string& text, std::size_t offset, std::string_view name) {
  std::string line = text.substr(offset, LineEnd(text, offset) - offset);
  if (const auto hash = line.find('#'); hash != std::string::npos) line.resize(hash);
  const std::string trimmed = Trimmed(line);  // compared in place: no temporaries
  return trimmed.size() == name.size() + 2 && trimmed.front() == '[' && trimmed.back() == ']' &&
         std::string_view(trimmed).substr(1, name.size()) == name;
}

std::pair<std::string, std::string> SplitPath(std::string_view path) {
  const auto dot = path.rfind('.');
  if (dot == std::string_view::npos) return {"", std::string(path)};
  return {std::string(path.substr(0, dot)), std::string(path.substr(dot + 1))};
}

// `path` addresses an array element ("ring.profile.bernstein_um[2]", 0-based,
// toml++'s path syntax) that `root` does not hold: an InputError naming the
// array's size. Other paths return.
void RejectMissingElement(const toml::table& root, std::string_view path, const std::string& file) {
  if (path.empty() || path.back() != ']') return;
  const auto open = path.rfind('[');
  if (open == std::string_view::npos) return;
  const toml::node* parent = root.at_path(path.substr(0, open)).node();
  if (parent == nullptr || !parent->is_array()) return;
  const std::size_t size = parent->as_array()->size();
  throw InputError(file, static_cast<int>(parent->source().begin.line), std::string(path),
                   "is not an element of " + std::string(path.substr(0, open)) + ", which has " +
                       std::to_string(size) + " values (indices 0 to " + std::to_string(size - 1) +
                       ")");
}

}  // namespace

ProblemDocument::ProblemDocument(std::string text, std::string file_label, std::string base_dir)
    : text_(std::move(text)), file_label_(std::move(file_label)), base_dir_(std::move(base_dir)) {}

ProblemDocument ProblemDocument::Load(const std::string& path) {
  std::error_code ec;
  if (fs::is_directory(path, ec)) throw InputError(path, 0, "", "is a folder, not a problem file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, 0, "", "cannot open problem file");
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw InputError(path, 0, "", "error while reading problem file");
  return FromText(text.str(), path, fs::path(path).parent_path().string());
}

ProblemDocument ProblemDocument::FromText(std::string text, std::string file_label,
                                          std::string base_dir) {
  ProblemDocument doc(std::move(text), std::move(file_label), std::move(base_dir));
  (void)doc.Build();  // a document is always a valid problem
  return doc;
}

cycle::Problem ProblemDocument::Build() const { return ParseProblem(text_, file_label_, base_dir_); }

std::string ProblemDocument::TextFor(const std::string& target_dir) const {
  // The loader resolved each data file against base_dir (absolute,
  // normalised in Problem::data_files); only the keys written as relative
  // paths move, as ToToml's relative_to writes them.
  const cycle::Problem problem = Build();
  const cycle::Problem::DataFiles& files = problem.data_files;
  const std::pair<std::string_view, const std::string*> keys[] = {
      {"cylinder_pressure.file", &files.cylinder_pressure_trace},
      {"below_ring.file", &files.below_ring_trace},
      {"ring.profile.file", &files.profile_table},
      {"bore.file", &files.bore_table}};
  const fs::path target = fs::absolute(target_dir.empty() ? "." : target_dir).lexically_normal();
  const toml::table root = ParseOrThrow(text_, file_label_);
  ProblemDocument out = *this;
  for (const auto& [key, absolute] : keys) {
    const toml::node* node = root.at_path(key).node();
    const std::optional<std::string> written = node ? node->value<std::string>() : std::nullopt;
    if (!written || absolute->empty() || fs::path(*written).is_absolute()) continue;
    const fs::path rel = fs::path(*absolute).lexically_relative(target);
    out.Splice(key, detail::TomlString(rel.empty() ? *absolute : rel.generic_string()));
  }
  // The files a [calibration] names (measured traces, operating-point
  // problems), relative to this document's folder like the data files.
  if (const toml::array* traces = root.at_path("calibration.trace").as_array()) {
    for (std::size_t i = 0; i < traces->size(); ++i)
      for (const char* key : {"file", "problem"}) {
        const std::string path = "calibration.trace[" + std::to_string(i) + "]." + key;
        const std::optional<std::string> written = root.at_path(path).value<std::string>();
        if (!written || fs::path(*written).is_absolute()) continue;
        const fs::path absolute = fs::absolute(fs::path(base_dir_) / *written).lexically_normal();
        out.Splice(path, detail::TomlString(absolute.lexically_relative(target).generic_string()));
      }
  }
  return out.text_;
}

double ProblemDocument::Number(std::string_view path) const {
  const toml::table root = ParseOrThrow(text_, file_label_);
  const toml::node* node = root.at_path(path).node();
  // Outlives the branch: `node` may point into it when the error below names its line.
  toml::table defaults;
  if (node == nullptr) {
    RejectMissingElement(root, path, file_label_);
    // Absent from the file: the loader's default, as ToToml writes it.
    const std::string full = ToToml(Build());
    defaults = ParseOrThrow(full, file_label_ + " (with defaults)");
    node = defaults.at_path(path).node();
    if (node == nullptr)
      throw InputError(file_label_, 0, std::string(path),
                       "is not a key of this problem (format 1 keys of the selected models: "
                       "docs/formats.md)");
    if (auto v = node->value<double>()) return *v;
  } else if (auto v = node->value<double>()) {
    return *v;
  }
  throw InputError(file_label_, static_cast<int>(node->source().begin.line), std::string(path),
                   "is not a number, so it cannot be set or freed as one");
}

bool ProblemDocument::Has(std::string_view path) const {
  return ParseOrThrow(text_, file_label_).at_path(path).node() != nullptr;
}

bool ProblemDocument::IsInteger(std::string_view path) const {
  (void)Number(path);  // the key exists and is numeric
  // The schema decides, not how the file writes the value (12 is a valid
  // tangential_tension_N): an integer key rejects a fractional value with
  // the loader's "expected an integer" before any range rule.
  ProblemDocument probe = *this;
  probe.Splice(path, "0.5");
  try {
    (void)probe.Build();
  } catch (const InputError& e) {
    return e.key() == path && e.reason().rfind("expected an integer", 0) == 0;
  }
  return false;
}

void ProblemDocument::SetNumber(std::string_view path, double file_value) {
  if (!std::isfinite(file_value))
    throw InputError(file_label_, 0, std::string(path),
                     detail::FormatNumber(file_value) + " is not a finite number");
  (void)Number(path);  // an existing numeric key (or a defaulted one)
  Splice(path, detail::FormatNumber(file_value));
}

void ProblemDocument::SetLiteral(std::string_view path, const std::string& toml_literal) {
  Splice(path, toml_literal);
}

void ProblemDocument::Splice(std::string_view path, const std::string& literal) {
  const toml::table root = ParseOrThrow(text_, file_label_);
  if (const toml::node* node = root.at_path(path).node()) {
    if (node->is_table() || node->is_array())
      throw InputError(file_label_, static_cast<int>(node->source().begin.line), std::string(path),
                       "is a table or an array, not a single value");
    const auto& r = node->source();
    const std::size_t b = Offset(text_, r.begin.line, r.begin.column);
    const std::size_t e = Offset(text_, r.end.line, r.end.column);
    text_.replace(b, e - b, literal);
    return;
  }
  RejectMissingElement(root, path, file_label_);  // an array does not grow
  // Absent: add `key = literal` to its section, after the section's header,
  // or append the section when the file has none written out.
  const auto [section, key] = SplitPath(path);
  const std::string line = key + " = " + literal + "\n";
  if (section.empty()) {
    // Top-level keys must precede the first header.
    const std::size_t first_header = text_.find("\n[");
    text_.insert(first_header == std::string::npos ? text_.size() : first_header + 1, line);
    return;
  }
  if (const toml::node* table = root.at_path(section).node()) {
    if (!table->is_table())
      throw InputError(file_label_, static_cast<int>(table->source().begin.line), section,
                       "is not a table, so it cannot hold " + key);
    if (table->as_table()->is_inline())
      throw InputError(file_label_, static_cast<int>(table->source().begin.line), std::string(path),
                       "cannot be added to the inline table " + section +
                           "; write the key into the file");
    const std::size_t header = Offset(text_, table->source().begin.line, 1);
    if (IsHeaderOf(text_, header, section)) {
      text_.insert(LineEnd(text_, header), line);
      return;
    }
  }
  if (!text_.empty() && text_.back() != '\n') text_ += '\n';
  text_ += "\n[" + section + "]\n" + line;
}

}  // namespace ringsim::io
