// Shared pieces of the study-section loaders (see header).
#include "study_section.hpp"

#include <cmath>

#include "ringsim/common/input_error.hpp"

namespace ringsim::io::detail {

toml::table ParseRoot(const ProblemDocument& document) {
  return ParseToml(document.text(), document.file_label());
}

std::vector<TableEntry> ArrayOfTables(const Document& doc, const Section& parent,
                                      const toml::table* parent_table, std::string_view key) {
  std::vector<TableEntry> out;
  const toml::node* node = parent_table ? parent_table->get(key) : nullptr;
  if (!node) return out;
  const toml::array* array = node->as_array();
  if (!array) parent.Fail(key, "expected an array of tables ([[" + parent.Path(key) + "]] blocks)");
  for (std::size_t i = 0; i < array->size(); ++i) {
    const toml::node& e = (*array)[i];
    const std::string name = parent.Path(key) + "[" + std::to_string(i + 1) + "]";
    if (!e.is_table())
      throw InputError(doc.file, static_cast<int>(e.source().begin.line), name,
                       "expected a table ([[" + parent.Path(key) + "]] block)");
    out.push_back(TableEntry{Section(doc, e.as_table(), name, static_cast<int>(e.source().begin.line)),
                             e.as_table()});
  }
  return out;
}

std::vector<std::pair<std::string, std::string>> ReadOverrides(const TableEntry& entry,
                                                               const ProblemDocument& document,
                                                               const std::set<std::string>& forbidden,
                                                               const std::string& forbidden_reason) {
  std::vector<std::pair<std::string, std::string>> out;
  const Section set = entry.section.Sub("set");
  if (!set.present()) return out;
  ProblemDocument edited = document;
  for (auto&& [k, node] : *entry.table->get("set")->as_table()) {
    const std::string path(k.str());
    if (!node.is_value())
      set.Fail(path, "expected a value; write the problem key as one quoted path, e.g. "
                     "set = { \"engine.speed_rpm\" = 2000 }");
    if (forbidden.count(path)) set.Fail(path, forbidden_reason);
    const std::string literal = set.Written(path);
    try {
      edited.SetLiteral(path, literal);
      (void)edited.Build();
    } catch (const InputError& e) {
      set.Fail(path, literal + ": " +
                         (e.key().empty() || e.key() == path ? e.reason() : e.key() + ": " + e.reason()));
    }
    out.emplace_back(path, literal);
  }
  return out;
}

std::string ReadParameterPath(const Section& s, const ProblemDocument& document, const char* what) {
  const std::string path = s.RequireString("path");
  bool integer = false;
  try {
    (void)document.Number(path);
    integer = document.IsInteger(path);
  } catch (const InputError& e) {
    s.Fail("path", "\"" + path + "\" " + e.reason());
  }
  if (integer)
    s.Fail("path", "\"" + path + "\" is an integer key; only real-valued keys can be " + what);
  return path;
}

void ReadBoundsAndStart(const Section& s, const ProblemDocument& document, bool bounds_required,
                        inverse::FreeParameter* p) {
  if (bounds_required) {
    p->lower = s.RequireNumber("lower");
    p->upper = s.RequireNumber("upper");
  } else {
    if (auto v = s.Number("lower")) p->lower = *v;
    if (auto v = s.Number("upper")) p->upper = *v;
  }
  if (!(p->lower < p->upper))
    s.Fail("lower", s.Written("lower") + " must be below upper = " + FormatNumber(p->upper));
  const double current = document.Number(p->path);
  if (auto v = s.Number("initial")) {
    if (!(*v >= p->lower && *v <= p->upper))
      s.Fail("initial", s.Written("initial") + " is outside the bounds [" + FormatNumber(p->lower) + ", " +
                            FormatNumber(p->upper) + "]");
    p->initial = *v;
  } else if (!(current >= p->lower && current <= p->upper)) {
    s.Fail("path", "the problem's value of " + p->path + ", " + FormatNumber(current) +
                       ", is outside the bounds [" + FormatNumber(p->lower) + ", " +
                       FormatNumber(p->upper) + "]; give initial = …");
  }
  s.ReadBool("log_scale", &p->log_scale);
  const double start = std::isnan(p->initial) ? current : p->initial;
  if (p->log_scale && (p->lower < 0.0 || !(start > 0.0)))
    s.Fail("log_scale", "needs positive values (lower ≥ 0 and a positive start), but the parameter starts at " +
                            FormatNumber(start) +
                            (p->lower < 0.0 ? " with lower = " + s.Written("lower") : std::string()));
}

}  // namespace ringsim::io::detail
