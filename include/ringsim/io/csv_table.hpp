#pragma once
// A small reader for numeric CSV tables (gas pressure traces, measured face
// profiles): one header row of column names, then rows of numbers. Lines that
// start with '#' (after optional blanks) and blank lines are skipped anywhere;
// cells are comma separated and trimmed; every cell must parse fully as a
// finite double. Errors are InputError(file, line, column, reason), e.g.
// "pressure.csv:17: pressure_bar: 'abc' is not a number". The comments above
// the header are kept (provenance, metadata of measured traces); a UTF-8 byte
// order mark at the start (spreadsheet exports) is skipped.
#include <cstddef>
#include <initializer_list>
#include <string>
#include <string_view>
#include <vector>

namespace ringsim::io {

/// One accepted spelling of a column and the factor that converts its values
/// to SI, e.g. {"pressure_bar", 1e5}.
struct UnitColumn {
  std::string_view name;
  double to_si = 1.0;
};

class CsvTable {
 public:
  /// Reads and parses a file; the file name in errors is `path` as given.
  static CsvTable Read(const std::string& path);
  /// Parses CSV text; `file_label` names it in errors.
  static CsvTable Parse(std::string_view text, const std::string& file_label);

  const std::string& file() const { return file_; }
  const std::vector<std::string>& column_names() const { return names_; }
  std::size_t rows() const { return row_lines_.size(); }
  /// 1-based line of the header row in the file.
  int header_line() const { return header_line_; }
  /// 1-based line in the file of data row `row` (0-based).
  int line_of_row(std::size_t row) const { return row_lines_.at(row); }

  /// A comment line above the header: its 1-based line and its text after
  /// the '#', trimmed. Comments below the header are skipped, not kept.
  struct Comment {
    int line = 0;
    std::string text;
  };
  const std::vector<Comment>& leading_comments() const { return leading_comments_; }

  bool HasColumn(std::string_view name) const;
  /// The values of a column as written; InputError naming the columns present
  /// if it is missing.
  const std::vector<double>& Column(std::string_view name) const;

  /// The one column that carries a quantity in one of several units: exactly
  /// one of `accepted` must be present (none or two → InputError). Returns
  /// the values multiplied by that unit's factor (SI), and the chosen name.
  struct SiColumn {
    std::string name;
    std::vector<double> values;
  };
  SiColumn RequireSi(std::initializer_list<UnitColumn> accepted) const;

 private:
  std::size_t IndexOf(std::string_view name) const;  // npos when absent

  std::string file_;
  int header_line_ = 0;
  std::vector<std::string> names_;
  std::vector<std::vector<double>> columns_;
  std::vector<int> row_lines_;
  std::vector<Comment> leading_comments_;
};

}  // namespace ringsim::io
