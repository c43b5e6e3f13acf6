// `ringsim modes`: JSON keys and values, the CSV of mode shapes, the text
// table, and a bad [ring.structure] value reported as file:line: key: reason.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "cli_run.hpp"
#include "minimal_problem.hpp"

namespace ringsim::testing {
namespace {

namespace fs = std::filesystem;

const std::string kProblem = std::string(RINGSIM_PROBLEMS_DIR) + "/seed_engine_1500rpm.toml";

TEST(ModesCli, JsonHasTheFrequenciesPerFamilyAndTheRigidModes) {
  const fs::path dir = FreshTempDir("modes_cli");
  const auto r = RunCli("modes " + kProblem + " --json -o " + dir.string());
  ASSERT_EQ(r.code, 0) << r.out;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["rigid_body_modes"].get<int>(), 6);
  ASSERT_EQ(j["in_plane_hz"].size(), 10u);  // [ring.structure] defaults: 10 + 10 kept
  ASSERT_EQ(j["out_of_plane_hz"].size(), 10u);
  for (const char* key : {"in_plane_hz", "out_of_plane_hz"})
    for (std::size_t k = 1; k < j[key].size(); ++k) EXPECT_GT(j[key][k].get<double>(), j[key][k - 1].get<double>());
  // The seed ring (R = 42.92 mm, 3.2 × 1.2 mm, gap 0.15 mm): docs/validation.md.
  EXPECT_NEAR(j["in_plane_hz"][0].get<double>(), 178.66, 0.05);
  EXPECT_NEAR(j["out_of_plane_hz"][0].get<double>(), 92.36, 0.05);
  // The same document is in DIR/modes.json; the shapes in DIR/modes.csv.
  std::ifstream in(dir / "modes.json");
  EXPECT_EQ(nlohmann::json::parse(in), j);
  std::ifstream csv(dir / "modes.csv");
  std::string comment, header;
  std::getline(csv, comment);
  std::getline(csv, header);
  EXPECT_EQ(header, "family,mode,rigid,frequency_Hz,phi_deg,w,v,u,beta");
  int rows = 0;
  for (std::string line; std::getline(csv, line);) ++rows;
  EXPECT_EQ(rows, (6 + 20) * (4 * 72 + 1));  // every rigid and kept mode at 289 angles
  fs::remove_all(dir);
}

TEST(ModesCli, PrintsATablePerFamily) {
  const fs::path dir = FreshTempDir("modes_cli_text");
  const auto r = RunCli("modes " + kProblem + " -o " + dir.string());
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("rigid-body modes: 6"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("in-plane [Hz]"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("178.66"), std::string::npos) << r.out;
  fs::remove_all(dir);
}

TEST(ModesCli, BadStructureValueIsAnInputError) {
  const fs::path dir = FreshTempDir("modes_cli_bad");
  fs::create_directories(dir);
  const fs::path problem = dir / "bad.toml";
  std::ofstream(problem) << kMinimalProblem << "[ring.structure]\nelements = 5\n";
  const auto r = RunCli("modes " + problem.string() + " -o " + (dir / "out").string(), true);
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_NE(r.out.find("bad.toml:16: ring.structure.elements"), std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists(dir / "out" / "modes.json"));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace ringsim::testing
