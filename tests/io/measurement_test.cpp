// Friction trace files (measurements/README.md, "File format"): what the
// loader accepts, and that every rejection names file:line, column and value.
#include "ringsim/io/measurement.hpp"

#include <gtest/gtest.h>

#include <string>

#include "io_test_util.hpp"

namespace ringsim::io {
namespace {

using testing::ExpectInputError;
using testing::kDataDir;

void ExpectRejected(const std::string& text, int line, std::initializer_list<std::string> parts) {
  ExpectInputError([&] { ParseFrictionTrace(text, "rig.csv"); }, line, parts);
}

// ---- accepted files -------------------------------------------------------

TEST(FrictionTrace, ReadsAFileWithSigmaMetadataAndMidFileComments) {
  const std::string path = kDataDir + "/friction_sigma.csv";
  const FrictionTrace t = LoadFrictionTrace(path);
  EXPECT_EQ(t.source_file, path);
  EXPECT_EQ(t.crank_deg, (std::vector<double>{0, 90, 270, 450, 630}));
  EXPECT_EQ(t.friction_N, (std::vector<double>{0, -12.5, 12.5, -20, 18}));
  EXPECT_EQ(t.sigma_N, (std::vector<double>{0.5, 0.75, 1, 2, 1.5}));
  // Prose comments and the comment below the header are not metadata.
  EXPECT_EQ(t.metadata, (std::map<std::string, std::string>{
                            {"source", "synthetic"}, {"speed_rpm", "1500"}, {"rig", "floating liner, test fixture"}}));
}

TEST(FrictionTrace, SigmaIsOptionalAndColumnsAreFoundByName) {
  const FrictionTrace t = ParseFrictionTrace("friction_N,crank_deg\n5,0\n-5,360\n", "f.csv");
  EXPECT_EQ(t.source_file, "f.csv");
  EXPECT_EQ(t.crank_deg, (std::vector<double>{0, 360}));
  EXPECT_EQ(t.friction_N, (std::vector<double>{5, -5}));
  EXPECT_TRUE(t.sigma_N.empty());
  EXPECT_TRUE(t.metadata.empty());
}

TEST(FrictionTrace, CrlfLineEndingsAndByteOrderMark) {
  const FrictionTrace t = LoadFrictionTrace(kDataDir + "/friction_crlf.csv");
  EXPECT_EQ(t.crank_deg, (std::vector<double>{10, 370}));
  EXPECT_EQ(t.friction_N, (std::vector<double>{-3, 4}));
  EXPECT_EQ(t.metadata.at("source"), "synthetic");  // no '\r' left on the value
  const FrictionTrace bom = ParseFrictionTrace("\xEF\xBB\xBF" "crank_deg,friction_N\r\n0,1\r\n720,1\r\n", "b.csv");
  EXPECT_EQ(bom.crank_deg, (std::vector<double>{0, 720}));
}

TEST(FrictionTrace, MetadataKeysAreOneWordAndValuesAreTrimmed) {
  const FrictionTrace t = ParseFrictionTrace(
      "#speed_rpm=1500\n#   oil   =  SAE 5W-30  \n# Measured by A. N. Other = rig team\n"
      "# load.bar = 10\ncrank_deg,friction_N\n0,1\n1,2\n",
      "m.csv");
  EXPECT_EQ(t.metadata, (std::map<std::string, std::string>{
                            {"speed_rpm", "1500"}, {"oil", "SAE 5W-30"}, {"load.bar", "10"}}));
}

// ---- rejections: one per rule ---------------------------------------------

TEST(FrictionTrace, EmptyFileAndNoDataRows) {
  ExpectRejected("", 0, {"rig.csv: no header row (the file is empty)"});
  ExpectRejected("# source = synthetic\n\n", 0, {"rig.csv: no header row"});
  ExpectRejected("crank_deg,friction_N\n", 1, {"rig.csv:1: no data rows after the header"});
}

TEST(FrictionTrace, FewerThanTwoSamples) {
  ExpectRejected("# a = b\ncrank_deg,friction_N\n90,3\n", 3,
                 {"rig.csv:3: only 1 sample (crank_deg = 90); a friction trace needs at least 2"});
}

TEST(FrictionTrace, NonNumericNonFiniteAndEmptyCells) {
  ExpectRejected("crank_deg,friction_N\n0,1\n10,abc\n", 3, {"rig.csv:3: friction_N: 'abc' is not a number"});
  ExpectRejected("crank_deg,friction_N\n0,1\n10 deg,2\n", 3, {"rig.csv:3: crank_deg: '10 deg' is not a number"});
  ExpectRejected("crank_deg,friction_N\n0,nan\n10,2\n", 2, {"rig.csv:2: friction_N: 'nan' is not a finite number"});
  ExpectRejected("crank_deg,friction_N\n0,1\n10,-inf\n", 3, {"rig.csv:3: friction_N: '-inf' is not a finite number"});
  ExpectRejected("crank_deg,friction_N,sigma_N\n0,1,\n10,2,1\n", 2,
                 {"rig.csv:2: sigma_N: '' is not a number (empty cell)"});
}

TEST(FrictionTrace, WrongNumberOfCells) {
  ExpectRejected("crank_deg,friction_N\n0,1\n10,2,3\n", 3,
                 {"rig.csv:3: row has 3 cells, the header has 2 columns (crank_deg, friction_N)"});
  ExpectRejected("crank_deg,friction_N\n0\n10,2\n", 2, {"rig.csv:2: row has 1 cells, the header has 2"});
}

TEST(FrictionTrace, MissingUnknownAndDuplicateColumns) {
  ExpectRejected("# x = y\ncrank_deg,sigma_N\n0,1\n10,1\n", 2,
                 {"rig.csv:2: missing column 'friction_N'; the columns are crank_deg, sigma_N"});
  ExpectRejected("friction_N\n0\n1\n", 1, {"rig.csv:1: missing column 'crank_deg'; the columns are friction_N"});
  ExpectRejected("crank_deg,friction_kN\n0,1\n10,1\n", 1,
                 {"rig.csv:1: unknown column 'friction_kN'; the columns are crank_deg, friction_N and optionally sigma_N"});
  ExpectRejected("crank_deg,friction_N,temp_C,load_N\n0,1,2,3\n10,1,2,3\n", 1,
                 {"rig.csv:1: unknown columns 'temp_C', 'load_N'"});
  ExpectRejected("crank_deg,friction_N,crank_deg\n0,1,0\n10,1,10\n", 1,
                 {"rig.csv:1: crank_deg: column name appears twice in the header"});
}

TEST(FrictionTrace, AnglesMustBeStrictlyIncreasing) {
  ExpectRejected("crank_deg,friction_N\n0,1\n# note\n90,2\n90,3\n", 5,
                 {"rig.csv:5: crank_deg: 90 repeats the angle of line 4; crank angles must be strictly increasing"});
  ExpectRejected("crank_deg,friction_N\n0,1\n90,2\n45.5,3\n", 4,
                 {"rig.csv:4: crank_deg: 45.5 does not exceed the previous row's 90; crank angles must be strictly "
                  "increasing"});
}

TEST(FrictionTrace, AnglesMustBeWithinTheCycle) {
  ExpectRejected("crank_deg,friction_N\n-0.5,1\n90,2\n", 2,
                 {"rig.csv:2: crank_deg: -0.5 must be in [0, 720]"});
  ExpectRejected("crank_deg,friction_N\n0,1\n720,2\n720.25,3\n", 4,
                 {"rig.csv:4: crank_deg: 720.25 must be in [0, 720]"});
}

TEST(FrictionTrace, SigmaMustBePositive) {
  ExpectRejected("crank_deg,friction_N,sigma_N\n0,1,0.5\n10,2,0\n", 3,
                 {"rig.csv:3: sigma_N: 0 must be > 0 (standard deviation of friction_N"});
  ExpectRejected("crank_deg,friction_N,sigma_N\n0,1,-0.1\n10,2,1\n", 2, {"rig.csv:2: sigma_N: -0.1 must be > 0"});
}

TEST(FrictionTrace, MetadataProblems) {
  ExpectRejected("# speed_rpm = 1500\n# source = a\n# speed_rpm = 1600\ncrank_deg,friction_N\n0,1\n1,1\n", 3,
                 {"rig.csv:3: speed_rpm: metadata key appears twice (first on line 1)"});
  ExpectRejected("# source =  \ncrank_deg,friction_N\n0,1\n1,1\n", 1,
                 {"rig.csv:1: source: metadata key has no value after '='"});
}

TEST(FrictionTrace, MissingFileAndFolder) {
  ExpectInputError([] { LoadFrictionTrace(kDataDir + "/no_such_trace.csv"); }, 0,
                   {"no_such_trace.csv: cannot open file"});
  ExpectInputError([] { LoadFrictionTrace(kDataDir); }, 0, {"is a folder, not a CSV file"});
}

}  // namespace
}  // namespace ringsim::io
