#include "ringsim/io/csv_table.hpp"

#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "ringsim/common/input_error.hpp"

namespace ringsim::io {
namespace {

std::string_view Trim(std::string_view s) {
  const auto first = s.find_first_not_of(" \t\r");
  if (first == std::string_view::npos) return {};
  const auto last = s.find_last_not_of(" \t\r");
  return s.substr(first, last - first + 1);
}

std::vector<std::string_view> SplitCells(std::string_view line) {
  std::vector<std::string_view> cells;
  std::size_t start = 0;
  while (true) {
    const auto comma = line.find(',', start);
    cells.push_back(Trim(line.substr(start, comma == std::string_view::npos ? comma : comma - start)));
    if (comma == std::string_view::npos) break;
    start = comma + 1;
  }
  return cells;
}

std::string JoinNames(const std::vector<std::string>& names) {
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "" : ", ") + n;
  return out.empty() ? "(none)" : out;
}

}  // namespace

CsvTable CsvTable::Read(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw InputError(path, 0, "", "is a folder, not a CSV file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, 0, "", "cannot open file");
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw InputError(path, 0, "", "error while reading file");
  return Parse(text.str(), path);
}

CsvTable CsvTable::Parse(std::string_view text, const std::string& file_label) {
  CsvTable table;
  table.file_ = file_label;
  int line_no = 0;
  std::size_t pos = 0;
  // Spreadsheets often write a UTF-8 byte order mark; it would otherwise
  // become part of the first column's name.
  constexpr std::string_view kBom = "\xEF\xBB\xBF";
  if (text.substr(0, kBom.size()) == kBom) pos = kBom.size();
  while (pos < text.size()) {
    const auto eol = text.find('\n', pos);
    const std::string_view raw =
        text.substr(pos, eol == std::string_view::npos ? std::string_view::npos : eol - pos);
    pos = eol == std::string_view::npos ? text.size() : eol + 1;
    ++line_no;
    const std::string_view line = Trim(raw);
    if (line.empty()) continue;
    if (line.front() == '#') {
      if (table.names_.empty())
        table.leading_comments_.push_back({line_no, std::string(Trim(line.substr(1)))});
      continue;
    }
    const auto cells = SplitCells(line);

    if (table.names_.empty()) {  // the header row
      table.header_line_ = line_no;
      for (std::size_t i = 0; i < cells.size(); ++i) {
        const std::string name(cells[i]);
        if (name.empty())
          throw InputError(file_label, line_no, "",
                           "header column " + std::to_string(i + 1) + " has no name");
        if (table.IndexOf(name) != std::string_view::npos)
          throw InputError(file_label, line_no, name, "column name appears twice in the header");
        table.names_.push_back(name);
      }
      table.columns_.resize(table.names_.size());
      continue;
    }

    if (cells.size() != table.names_.size())
      throw InputError(file_label, line_no, "",
                       "row has " + std::to_string(cells.size()) + " cells, the header has " +
                           std::to_string(table.names_.size()) + " columns (" +
                           JoinNames(table.names_) + ")");
    for (std::size_t i = 0; i < cells.size(); ++i) {
      std::string_view cell = cells[i];
      std::string_view digits = cell;
      // from_chars rejects a leading '+'; accept one in front of a digit or '.'.
      if (digits.size() > 1 && digits[0] == '+' && digits[1] != '+' && digits[1] != '-')
        digits.remove_prefix(1);
      double value = 0.0;
      const auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
      if (digits.empty() || ec == std::errc::invalid_argument || end != digits.data() + digits.size())
        throw InputError(file_label, line_no, table.names_[i],
                         "'" + std::string(cell) + "' is not a number" +
                             (cell.empty() ? " (empty cell)" : ""));
      if (ec == std::errc::result_out_of_range || !std::isfinite(value))
        throw InputError(file_label, line_no, table.names_[i],
                         "'" + std::string(cell) + "' is not a finite number");
      table.columns_[i].push_back(value);
    }
    table.row_lines_.push_back(line_no);
  }
  if (table.names_.empty()) throw InputError(file_label, 0, "", "no header row (the file is empty)");
  if (table.row_lines_.empty())
    throw InputError(file_label, table.header_line_, "", "no data rows after the header");
  return table;
}

std::size_t CsvTable::IndexOf(std::string_view name) const {
  for (std::size_t i = 0; i < names_.size(); ++i)
    if (names_[i] == name) return i;
  return std::string_view::npos;
}

bool CsvTable::HasColumn(std::string_view name) const {
  return IndexOf(name) != std::string_view::npos;
}

const std::vector<double>& CsvTable::Column(std::string_view name) const {
  const auto i = IndexOf(name);
  if (i == std::string_view::npos)
    throw InputError(file_, header_line_, "",
                     "missing column '" + std::string(name) + "'; the columns are " + JoinNames(names_));
  return columns_[i];
}

CsvTable::SiColumn CsvTable::RequireSi(std::initializer_list<UnitColumn> accepted) const {
  const UnitColumn* found = nullptr;
  std::string accepted_list;
  for (const auto& unit : accepted) {
    accepted_list += (accepted_list.empty() ? "" : " | ") + std::string(unit.name);
    if (!HasColumn(unit.name)) continue;
    if (found)
      throw InputError(file_, header_line_, std::string(unit.name),
                       "more than one column gives the same quantity ('" + std::string(found->name) +
                           "' and '" + std::string(unit.name) + "'); keep one");
    found = &unit;
  }
  if (!found)
    throw InputError(file_, header_line_, "",
                     "needs a column named one of " + accepted_list + "; the columns are " +
                         JoinNames(names_));
  SiColumn out{std::string(found->name), Column(found->name)};
  for (double& v : out.values) v *= found->to_si;
  return out;
}

}  // namespace ringsim::io
