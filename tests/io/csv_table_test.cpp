#include "ringsim/io/csv_table.hpp"

#include <gtest/gtest.h>

#include "io_test_util.hpp"
#include "tolerance.hpp"

namespace ringsim::io {
namespace {

using testing::ExpectInputError;
using testing::kDataDir;

TEST(CsvTable, ReadsColumnsSkippingCommentsAndBlankLines) {
  const CsvTable t = CsvTable::Parse(
      "# provenance\n\n  a , b_bar\r\n1, 2.5\n# mid comment\n  \n-3e2,+4\n", "t.csv");
  ASSERT_EQ(t.column_names().size(), 2u);
  EXPECT_EQ(t.column_names()[0], "a");
  EXPECT_EQ(t.column_names()[1], "b_bar");
  EXPECT_EQ(t.header_line(), 3);
  ASSERT_EQ(t.rows(), 2u);
  EXPECT_EQ(t.line_of_row(0), 4);
  EXPECT_EQ(t.line_of_row(1), 7);
  EXPECT_EQ(t.Column("a")[1], -300.0);
  EXPECT_EQ(t.Column("b_bar")[0], 2.5);
  EXPECT_EQ(t.Column("b_bar")[1], 4.0);
}

TEST(CsvTable, KeepsTheCommentsAboveTheHeaderOnly) {
  const CsvTable t = CsvTable::Parse("#  first  \r\n\n# k = v\na\n# below\n1\n", "c.csv");
  ASSERT_EQ(t.leading_comments().size(), 2u);
  EXPECT_EQ(t.leading_comments()[0].line, 1);
  EXPECT_EQ(t.leading_comments()[0].text, "first");
  EXPECT_EQ(t.leading_comments()[1].line, 3);
  EXPECT_EQ(t.leading_comments()[1].text, "k = v");
}

TEST(CsvTable, SkipsAByteOrderMark) {
  const CsvTable t = CsvTable::Parse("\xEF\xBB\xBF" "crank_deg,p\n0,1\n", "bom.csv");
  EXPECT_TRUE(t.HasColumn("crank_deg"));
  EXPECT_EQ(t.header_line(), 1);
}

TEST(CsvTable, RequireSiPicksTheUnitAndConverts) {
  const CsvTable t = CsvTable::Read(kDataDir + "/trace_kpa.csv");
  const auto p = t.RequireSi({{"pressure_Pa", 1.0}, {"pressure_kPa", 1e3}, {"pressure_bar", 1e5}});
  EXPECT_EQ(p.name, "pressure_kPa");
  ASSERT_EQ(p.values.size(), 5u);
  EXPECT_REL_NEAR(p.values[0], 101325.0, 1e-15);
  EXPECT_REL_NEAR(p.values[2], 250e3, 1e-15);
}

TEST(CsvTable, NonNumericCellNamesFileLineColumnAndText) {
  ExpectInputError([] { CsvTable::Read(kDataDir + "/trace_bad_cell.csv"); }, 5,
                   {"trace_bad_cell.csv:5: pressure_bar: 'abc' is not a number"});
}

TEST(CsvTable, PartialNumbersAndEmptyCellsAreNotNumbers) {
  ExpectInputError([] { CsvTable::Parse("x\n1.5abc\n", "p.csv"); }, 2,
                   {"p.csv:2: x: '1.5abc' is not a number"});
  ExpectInputError([] { CsvTable::Parse("x,y\n1,\n", "p.csv"); }, 2, {"p.csv:2: y: '' is not a number"});
  ExpectInputError([] { CsvTable::Parse("x\n+-1\n", "p.csv"); }, 2, {"'+-1' is not a number"});
}

TEST(CsvTable, NonFiniteCellsAreRejected) {
  ExpectInputError([] { CsvTable::Parse("x\ninf\n", "p.csv"); }, 2, {"x: 'inf' is not a finite number"});
  ExpectInputError([] { CsvTable::Parse("x\nnan\n", "p.csv"); }, 2, {"'nan' is not a finite number"});
  ExpectInputError([] { CsvTable::Parse("x\n1e999\n", "p.csv"); }, 2, {"'1e999' is not a finite number"});
}

TEST(CsvTable, RowWidthMustMatchHeader) {
  ExpectInputError([] { CsvTable::Parse("a,b\n1,2\n1,2,3\n", "w.csv"); }, 3,
                   {"w.csv:3: row has 3 cells, the header has 2 columns (a, b)"});
}

TEST(CsvTable, HeaderProblems) {
  ExpectInputError([] { CsvTable::Parse("# only a comment\n\n", "e.csv"); }, 0, {"e.csv: no header row"});
  ExpectInputError([] { CsvTable::Parse("a,b\n", "e.csv"); }, 1, {"e.csv:1: no data rows"});
  ExpectInputError([] { CsvTable::Parse("a,a\n1,2\n", "e.csv"); }, 1, {"e.csv:1: a: column name appears twice"});
  ExpectInputError([] { CsvTable::Parse("a,,c\n1,2,3\n", "e.csv"); }, 1, {"header column 2 has no name"});
}

TEST(CsvTable, MissingAndAmbiguousColumns) {
  const CsvTable t = CsvTable::Parse("crank_deg,p\n0,1\n", "m.csv");
  ExpectInputError([&] { t.Column("pressure_bar"); }, 1,
                   {"m.csv:1: missing column 'pressure_bar'; the columns are crank_deg, p"});
  ExpectInputError([&] { t.RequireSi({{"pressure_Pa", 1.0}, {"pressure_bar", 1e5}}); }, 1,
                   {"needs a column named one of pressure_Pa | pressure_bar; the columns are crank_deg, p"});
  ExpectInputError(
      [] {
        CsvTable::Read(kDataDir + "/trace_two_units.csv").RequireSi({{"pressure_Pa", 1.0}, {"pressure_bar", 1e5}});
      },
      1, {"more than one column gives the same quantity"});
}

TEST(CsvTable, MissingFile) {
  ExpectInputError([] { CsvTable::Read(kDataDir + "/no_such_file.csv"); }, 0,
                   {"no_such_file.csv: cannot open file"});
}

}  // namespace
}  // namespace ringsim::io
