// `ringsim sweep`: threads do not change the results, --resume reproduces
// the uninterrupted CSV, a failed point is a row with its reason, and a bad
// section writes nothing.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "cli_run.hpp"

namespace ringsim::testing {
namespace {

namespace fs = std::filesystem;

std::string Slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// twin_fast (3° steps, 50 nodes) with a 2 × 2 grid whose tension -1 N
// breaks a rule of the problem: two points run, two fail with the reason.
fs::path WriteProblem(const fs::path& dir, const std::string& sweep) {
  fs::create_directories(dir);
  const fs::path p = dir / "sweep.toml";
  std::ofstream(p) << Slurp(std::string(RINGSIM_TEST_DATA_DIR) + "/inverse/twin_fast.toml") << sweep;
  return p;
}

const std::string kGrid =
    "\n[sweep]\n"
    "[[sweep.axis]]\npath = \"ring.tangential_tension_N\"\nvalues = [-1, 12]\n"
    "[[sweep.axis]]\npath = \"ring.profile.crown_height_um\"\nvalues = [8, 12]\n";

std::vector<std::string> Lines(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream in(text);
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}

TEST(SweepCli, ThreadsResumeAndFailedPoints) {
  const fs::path dir = FreshTempDir("sweep_cli");
  const fs::path problem = WriteProblem(dir, kGrid);

  const auto one = RunCli("sweep " + problem.string() + " -q --threads 1 -o " + (dir / "t1").string());
  ASSERT_EQ(one.code, 0) << one.out;
  const std::string csv = Slurp(dir / "t1" / "sweep.csv");
  EXPECT_FALSE(fs::exists(dir / "t1" / "sweep.partial.csv"));
  const auto lines = Lines(csv);
  ASSERT_EQ(lines.size(), 5u) << csv;
  EXPECT_EQ(lines[0],
            "index,ring.tangential_tension_N,ring.profile.crown_height_um,cycle_mean_power_W,fmep_Pa,"
            "h_min_intake_um,h_min_compression_um,h_min_power_um,h_min_exhaust_um,asperity_load_max_N,"
            "oil_flow_max_g_s,status,message");
  // The failed points keep their inputs and say why.
  EXPECT_EQ(lines[1].rfind("0,-1,8,,,,,,,,,failed,\"input error: ", 0), 0u) << lines[1];
  EXPECT_NE(lines[1].find("tangential_tension_N"), std::string::npos) << lines[1];
  EXPECT_EQ(lines[3].rfind("2,12,8,", 0), 0u) << lines[3];
  EXPECT_NE(lines[3].find(",ok,\"\""), std::string::npos) << lines[3];
  EXPECT_NE(lines[4].find(",ok,\"\""), std::string::npos) << lines[4];

  // Two threads: the same file, byte for byte.
  const auto two = RunCli("sweep " + problem.string() + " -q --threads 2 -o " + (dir / "t2").string());
  ASSERT_EQ(two.code, 0) << two.out;
  EXPECT_EQ(Slurp(dir / "t2" / "sweep.csv"), csv);

  // Interrupted run: rows 3 and 0 done (in completion order) and a row cut
  // short by the kill; --resume runs only points 1 and 2.
  const fs::path resumed = dir / "resumed";
  fs::create_directories(resumed);
  std::ofstream(resumed / "sweep.partial.csv")
      << lines[0] << "\n" << lines[4] << "\n" << lines[1] << "\n" << lines[3].substr(0, 12);
  const auto r = RunCli("sweep " + problem.string() + " --resume -o " + resumed.string(), true);
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("resuming: 2 of 4 points already done"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("point 2 done"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("point 3 done"), std::string::npos) << r.out;
  EXPECT_EQ(Slurp(resumed / "sweep.csv"), csv);
  fs::remove_all(dir);
}

TEST(SweepCli, SolverErrorIsARowWithItsReason) {
  // A load tolerance below round-off: the radial balance cannot converge.
  const fs::path dir = FreshTempDir("sweep_solver");
  const fs::path problem = WriteProblem(
      dir, "\n[sweep]\n[[sweep.axis]]\npath = \"solver.load_tolerance\"\nvalues = [1e-7, 1e-17]\n");
  const auto r = RunCli("sweep " + problem.string() + " -q --json -o " + (dir / "o").string());
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("\"failed\": 1"), std::string::npos) << r.out;
  const auto lines = Lines(Slurp(dir / "o" / "sweep.csv"));
  ASSERT_EQ(lines.size(), 3u);
  EXPECT_NE(lines[1].find(",ok,"), std::string::npos) << lines[1];
  EXPECT_EQ(lines[2].rfind("1,1e-17,,,,,,,,,failed,\"solver error: crank angle ", 0), 0u) << lines[2];
  EXPECT_NE(lines[2].find("radial balance not converged"), std::string::npos) << lines[2];
  fs::remove_all(dir);
}

TEST(SweepCli, CheckpointOfAnotherSweepIsRefused) {
  const fs::path dir = FreshTempDir("sweep_stale");
  const fs::path problem = WriteProblem(dir, kGrid);
  fs::create_directories(dir / "o");
  std::ofstream(dir / "o" / "sweep.partial.csv") << "index,other\n0,1\n";
  const auto r = RunCli("sweep " + problem.string() + " -q --resume -o " + (dir / "o").string(), true);
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_NE(r.out.find("another sweep"), std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists(dir / "o" / "sweep.csv"));

  // Same header, but a row run at other inputs (the grid was edited since).
  std::ofstream(dir / "o" / "sweep.partial.csv")
      << "index,ring.tangential_tension_N,ring.profile.crown_height_um,cycle_mean_power_W,fmep_Pa,"
         "h_min_intake_um,h_min_compression_um,h_min_power_um,h_min_exhaust_um,asperity_load_max_N,"
         "oil_flow_max_g_s,status,message\n"
         "1,-1,10,,,,,,,,,failed,\"x\"\n";
  const auto stale = RunCli("sweep " + problem.string() + " -q --resume -o " + (dir / "o").string(), true);
  EXPECT_EQ(stale.code, 2) << stale.out;
  EXPECT_NE(stale.out.find("sweep.partial.csv:2: index: the row's inputs differ from point 1"), std::string::npos)
      << stale.out;
  EXPECT_FALSE(fs::exists(dir / "o" / "sweep.csv"));
  fs::remove_all(dir);
}

TEST(SweepCli, BadSectionWritesNothing) {
  const fs::path dir = FreshTempDir("sweep_bad");
  const fs::path problem = WriteProblem(
      dir, "\n[sweep]\n[[sweep.axis]]\npath = \"ring.tangential_tension_N\"\nlower = 5\nupper = 9\ncount = 0\n");
  const auto r = RunCli("sweep " + problem.string() + " -o " + (dir / "o").string(), true);
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_NE(r.out.find("sweep.toml:"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find(": sweep.axis[1].count: 0 must be >= 1"), std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists(dir / "o"));
  const auto c = RunCli("check " + problem.string(), true);
  EXPECT_EQ(c.code, 2) << c.out;
  EXPECT_NE(c.out.find("sweep.axis[1].count"), std::string::npos) << c.out;
  fs::remove_all(dir);
}

TEST(SweepCli, CheckCountsTheShippedSweep) {
  const auto c = RunCli("check " + std::string(RINGSIM_PROBLEMS_DIR) + "/sweep_tension_crown.toml");
  EXPECT_EQ(c.code, 0) << c.out;
  EXPECT_NE(c.out.find("[sweep]: 2 inputs, 9 points"), std::string::npos) << c.out;
}

}  // namespace
}  // namespace ringsim::testing
