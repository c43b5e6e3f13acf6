#pragma once
// Private to src/io: pieces shared by the loaders of the study sections
// ([calibration], [optimisation]): the document's TOML tree, arrays of
// tables numbered for messages, operating-point overrides (`set = {…}`),
// and freed parameters checked against the problem.
#include <toml++/toml.h>

#include <set>
#include <string>
#include <utility>
#include <vector>

#include "ringsim/inverse/parameter_set.hpp"
#include "ringsim/io/problem_document.hpp"
#include "toml_section.hpp"

namespace ringsim::io::detail {

/// The document's text parsed again (it is valid: ProblemDocument checks).
toml::table ParseRoot(const ProblemDocument& document);

struct TableEntry {
  Section section;            ///< named "<section>.<key>[i]", i from 1
  const toml::table* table;
};

/// The tables of `[[<parent>.<key>]]` blocks; a key that is not an array of
/// tables is an InputError.
std::vector<TableEntry> ArrayOfTables(const Document& doc, const Section& parent,
                                      const toml::table* parent_table, std::string_view key);

/// `set = { "engine.speed_rpm" = 2000, … }` of an entry: problem paths and
/// TOML literals, each checked by building `document` with it. Paths in
/// `forbidden` (the freed ones) are rejected.
std::vector<std::pair<std::string, std::string>> ReadOverrides(const TableEntry& entry,
                                                               const ProblemDocument& document,
                                                               const std::set<std::string>& forbidden,
                                                               const std::string& forbidden_reason);

/// The path of a freed parameter: a real-valued key of `document`.
std::string ReadParameterPath(const Section& s, const ProblemDocument& document, const char* what);

/// `lower`, `upper` (required or ±∞ when absent), `initial` (else the
/// problem's value, which must then be inside the bounds) and `log_scale`
/// (positive values only) of the parameter at p->path.
void ReadBoundsAndStart(const Section& s, const ProblemDocument& document, bool bounds_required,
                        inverse::FreeParameter* p);

}  // namespace ringsim::io::detail
