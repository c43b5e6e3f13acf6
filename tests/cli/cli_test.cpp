// The ringsim program end to end: exit codes, JSON keys, files written,
// and the file:line: key: reason form of input errors.
#include <gtest/gtest.h>

#include "cli_run.hpp"

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

namespace {

namespace fs = std::filesystem;

using RunResult = ringsim::testing::CliResult;

RunResult Ringsim(const std::string& args, bool merge_stderr = false) {
  return ringsim::testing::RunCli(args, merge_stderr);
}

std::string Problem(const std::string& name) {
  return std::string(RINGSIM_PROBLEMS_DIR) + "/" + name;
}

fs::path TempDir(const std::string& name) { return ringsim::testing::FreshTempDir("cli_" + name); }

TEST(Cli, SimulateJsonHasTheDocumentedKeysAndWritesBothFiles) {
  const fs::path dir = TempDir("simulate");
  const RunResult r = Ringsim("simulate " + Problem("seed_engine_1500rpm.toml") + " -o " + dir.string() +
                        " --json --quiet");
  ASSERT_EQ(r.code, 0) << r.out;
  const auto j = nlohmann::json::parse(r.out);
  for (const char* key : {"cycle_mean_power_W", "fmep_Pa", "cycles_to_periodic", "wall_time_s"})
    EXPECT_TRUE(j.contains(key)) << key;
  for (const char* stroke : {"intake", "compression", "power", "exhaust"})
    for (const char* key : {"h_min_um", "h_max_um", "power_max_W", "oil_flow_max_g_s"})
      EXPECT_TRUE(j["strokes"][stroke].contains(key)) << stroke << "." << key;
  EXPECT_TRUE(fs::exists(dir / "cycle.csv"));
  EXPECT_TRUE(fs::exists(dir / "summary.json"));
  std::ifstream csv(dir / "cycle.csv");
  std::string header;
  std::getline(csv, header);
  EXPECT_EQ(header.rfind("crank_deg,piston_position_mm,", 0), 0u) << header;
  fs::remove_all(dir);
}

TEST(Cli, SimulatePrintsThePerStrokeTable) {
  const fs::path dir = TempDir("table");
  const RunResult r = Ringsim("simulate " + Problem("seed_engine_1500rpm.toml") + " -o " + dir.string() +
                        " --quiet");
  ASSERT_EQ(r.code, 0) << r.out;
  for (const char* word : {"intake", "compression", "power", "exhaust", "FMEP", "h_min_um"})
    EXPECT_NE(r.out.find(word), std::string::npos) << word;
  fs::remove_all(dir);
}

TEST(Cli, ConjunctionJsonKeys) {
  const RunResult r = Ringsim("conjunction " + Problem("analytic_parabolic_ring.toml") +
                        " --h-min-um 1 --speed-m-s 10 --json");
  ASSERT_EQ(r.code, 0) << r.out;
  const auto j = nlohmann::json::parse(r.out);
  for (const char* key : {"load_per_length_N_per_m", "load_N", "p_max_Pa", "x_rupture_m",
                          "friction_viscous_N", "friction_boundary_N", "asperity_load_N"})
    EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_GT(j["load_per_length_N_per_m"].get<double>(), 0.0);
  EXPECT_GT(j["x_rupture_m"].get<double>(), 0.0);  // liner moves +x: rupture downstream
  EXPECT_DOUBLE_EQ(j["asperity_load_N"].get<double>(), 0.0);  // smooth ring
}

TEST(Cli, CheckAcceptsShippedProblems) {
  for (const char* p : {"seed_engine_1000rpm.toml", "seed_engine_1500rpm.toml",
                        "seed_engine_2000rpm.toml", "seed_engine_1500rpm_trace.toml",
                        "seed_engine_1500rpm_jfo.toml", "starved_ring.toml",
                        "analytic_parabolic_ring.toml"}) {
    const RunResult r = Ringsim("check " + Problem(p), true);
    EXPECT_EQ(r.code, 0) << p << ": " << r.out;
  }
}

TEST(Cli, BadInputGivesFileLineKeyReasonAndExitCode2WithoutOutput) {
  const fs::path dir = TempDir("bad");
  fs::create_directories(dir);
  std::ifstream in(Problem("seed_engine_1500rpm.toml"));
  std::string text((std::istreambuf_iterator<char>(in)), {});
  const std::string from = "poisson_ratio = 0.27";
  text.replace(text.find(from), from.size(), "poisson_ratio = 0.55");
  const fs::path bad = dir / "bad.toml";
  std::ofstream(bad) << text;
  const RunResult r = Ringsim("simulate " + bad.string() + " -o " + (dir / "out").string(), true);
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.out.find("bad.toml:"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("ring.poisson_ratio"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("0.55"), std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists(dir / "out")) << "no partial output on bad input";
  fs::remove_all(dir);
}

TEST(Cli, MissingFileIsAnInputError) {
  const RunResult r = Ringsim("check /nonexistent/problem.toml", true);
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.out.find("/nonexistent/problem.toml"), std::string::npos) << r.out;
}

}  // namespace
