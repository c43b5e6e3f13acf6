// `ringsim calibrate` and `ringsim synthesize` end to end: JSON keys, files
// written, calibrated.toml ready for simulate; bad input writes nothing.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "cli_run.hpp"
#include "ringsim/io/measurement.hpp"
#include "ringsim/io/problem_document.hpp"

namespace {

namespace fs = std::filesystem;
using ringsim::testing::FreshTempDir;
using ringsim::testing::RunCli;

const std::string kData = std::string(RINGSIM_TEST_DATA_DIR) + "/inverse";

std::string Slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(CliCalibrate, JsonHasTheDocumentedKeysAndEveryFileIsWritten) {
  const fs::path dir = FreshTempDir("calibrate");
  const auto r = RunCli("calibrate " + kData + "/twin_calibration.toml -o " + dir.string() + " --json --quiet");
  ASSERT_EQ(r.code, 0) << r.out;
  const auto j = nlohmann::json::parse(r.out);
  for (const char* key : {"parameters", "parameter_order", "correlation", "rms_residual_N", "cost_initial",
                          "cost_final", "termination", "iterations", "model_evaluations", "wall_time_s"})
    EXPECT_TRUE(j.contains(key)) << key;
  const auto& p = j["parameters"]["ring.tangential_tension_N"];
  for (const char* key : {"initial", "value", "std_error", "lower", "upper"}) EXPECT_TRUE(p.contains(key)) << key;
  // The trace was made at 11 N with 0.2 N noise.
  EXPECT_LT(std::abs(p["value"].get<double>() - 11.0), 2.0 * p["std_error"].get<double>()) << p.dump();
  EXPECT_EQ(j["parameter_order"][0], "ring.tangential_tension_N");
  EXPECT_TRUE(fs::exists(dir / "calibration.json"));
  EXPECT_TRUE(fs::exists(dir / "fit_1500rpm.csv"));
  EXPECT_EQ(Slurp(dir / "fit_1500rpm.csv").substr(0, 46), "crank_deg,measured_N,model_N,residual_N,sigma_");

  // calibrated.toml: the user's file with the fitted value, and it simulates.
  ASSERT_TRUE(fs::exists(dir / "calibrated.toml"));
  const auto doc = ringsim::io::ProblemDocument::FromText(Slurp(dir / "calibrated.toml"), "calibrated.toml", kData);
  EXPECT_DOUBLE_EQ(doc.Number("ring.tangential_tension_N"), p["value"].get<double>());
  const auto sim = RunCli("simulate " + (dir / "calibrated.toml").string() + " -o " + (dir / "sim").string() +
                          " --quiet");
  EXPECT_EQ(sim.code, 0) << sim.out;
  // Its [calibration] still finds the measurement from the new folder.
  const auto check = RunCli("check " + (dir / "calibrated.toml").string(), true);
  EXPECT_EQ(check.code, 0) << check.out;
  EXPECT_NE(check.out.find("[calibration]: 1 parameters, 1 traces"), std::string::npos) << check.out;
}

TEST(CliCalibrate, TheIterationLogGoesToStderrUnlessQuiet) {
  const fs::path dir = FreshTempDir("calibrate_log");
  const auto r = RunCli("calibrate " + kData + "/twin_calibration.toml -o " + dir.string(), true);
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("iter           cost"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("ring.tangential_tension_N"), std::string::npos);
  EXPECT_NE(r.out.find("correlation"), std::string::npos);
}

// A bad measurement file or section: exit 2, file:line: key: reason, no output.
TEST(CliCalibrate, BadInputIsAnInputErrorAndWritesNothing) {
  const fs::path dir = FreshTempDir("calibrate_bad");
  fs::create_directories(dir);
  const std::string base = Slurp(kData + "/twin_calibration.toml");
  const std::vector<std::pair<std::string, std::string>> cases = {
      // a measurement with a repeated angle
      {"file = \"twin_1500rpm.csv\"", "file = \"bad_trace.csv\""},
      // an unknown path
      {"path = \"ring.tangential_tension_N\"", "path = \"ring.tension\""},
      // crossed bounds
      {"lower = 2.0", "lower = 50.0"},
      // an unknown key
      {"max_iterations = 20", "max_iterationz = 20"},
  };
  std::ofstream(dir / "bad_trace.csv") << "crank_deg,friction_N\n0,1\n10,2\n10,3\n";
  fs::copy_file(kData + "/twin_1500rpm.csv", dir / "twin_1500rpm.csv");
  const std::vector<std::string> expected = {"bad_trace.csv:4: crank_deg", "calibration.parameter[1].path",
                                             "calibration.parameter[1].lower", "max_iterationz"};
  for (std::size_t i = 0; i < cases.size(); ++i) {
    std::string text = base;
    text.replace(text.find(cases[i].first), cases[i].first.size(), cases[i].second);
    const fs::path problem = dir / ("case" + std::to_string(i) + ".toml");
    std::ofstream(problem) << text;
    const fs::path out = dir / ("out" + std::to_string(i));
    const auto r = RunCli("calibrate " + problem.string() + " -o " + out.string() + " --quiet", true);
    EXPECT_EQ(r.code, 2) << r.out;
    EXPECT_NE(r.out.find(expected[i]), std::string::npos) << r.out;
    EXPECT_FALSE(fs::exists(out)) << "case " << i << " wrote " << out;
  }
}

TEST(CliSynthesize, WritesALoadableLabelledTrace) {
  const fs::path dir = FreshTempDir("synthesize");
  const fs::path csv = dir / "trace.csv";
  const auto r = RunCli("synthesize " + kData + "/twin_fast.toml -o " + csv.string() +
                        " --every-deg 10 --noise-N 0.1 --seed 3 --set engine.speed_rpm=1200.0");
  ASSERT_EQ(r.code, 0) << r.out;
  const auto trace = ringsim::io::LoadFrictionTrace(csv.string());
  EXPECT_EQ(trace.crank_deg.size(), 72u);
  EXPECT_EQ(trace.metadata.at("source"), "synthetic");
  EXPECT_EQ(trace.metadata.at("speed_rpm"), "1200");
  EXPECT_NE(Slurp(csv).find("# Made by: ringsim synthesize"), std::string::npos);
  // Seeded: the same command gives the same file.
  const fs::path again = dir / "again.csv";
  (void)RunCli("synthesize " + kData + "/twin_fast.toml -o " + again.string() +
               " --every-deg 10 --noise-N 0.1 --seed 3 --set engine.speed_rpm=1200.0");
  EXPECT_EQ(trace.friction_N, ringsim::io::LoadFrictionTrace(again.string()).friction_N);
  EXPECT_EQ(RunCli("synthesize " + kData + "/twin_fast.toml -o " + csv.string() + " --set nonsense").code, 1);
}

}  // namespace
