// `ringsim optimise` end to end on the shipped problem: JSON keys, files,
// the optimum re-simulated from optimum.toml; bad sections write nothing.
#include <gtest/gtest.h>

#include "cli_run.hpp"

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "ringsim/inverse/design_problem.hpp"
#include "ringsim/io/optimisation_section.hpp"
#include "ringsim/io/problem_document.hpp"

namespace {

namespace fs = std::filesystem;

using CliRun = ringsim::testing::CliResult;

CliRun Ringsim(const std::string& args) { return ringsim::testing::RunCli(args, true); }

fs::path TempDir(const std::string& name) { return ringsim::testing::FreshTempDir("opt_" + name); }

TEST(CliOptimise, ShippedProblemOptimumSatisfiesEveryConstraintWhenResimulated) {
  const fs::path dir = TempDir("shipped");
  const CliRun r = Ringsim("optimise " + std::string(RINGSIM_PROBLEMS_DIR) + "/optimise_profile.toml -o " +
                        dir.string() + " --json --quiet");
  ASSERT_EQ(r.code, 0) << r.out;
  const auto j = nlohmann::json::parse(r.out);
  for (const char* key : {"design", "baseline_design", "objective_W", "baseline_objective_W", "constraints",
                          "algorithm", "termination", "evaluations", "wall_time_s"})
    EXPECT_TRUE(j.contains(key)) << key;
  for (const char* file : {"optimum.toml", "history.csv", "optimisation.json", "baseline_1500rpm.csv",
                           "optimum_2500rpm.csv"})
    EXPECT_TRUE(fs::exists(dir / file)) << file;
  EXPECT_LT(j["objective_W"].get<double>(), j["baseline_objective_W"].get<double>());
  for (const auto& [name, c] : j["constraints"].items()) {
    EXPECT_TRUE(c["satisfied"].get<bool>()) << name;
    for (const char* key : {"value", "limit", "satisfied"}) EXPECT_TRUE(c.contains(key)) << name << key;
  }

  // optimum.toml is the problem with the optimum values: simulate it again,
  // at every operating point, and check the constraints on the new cycles.
  const auto doc = ringsim::io::ProblemDocument::Load((dir / "optimum.toml").string());
  const ringsim::inverse::DesignProblem problem(doc, ringsim::io::ReadOptimisationSection(doc));
  const auto design = problem.parameters().initial_values();
  for (std::size_t i = 0; i < design.size(); ++i)
    EXPECT_EQ(design[i], j["design"][problem.parameters()[i].path].get<double>());
  const auto e = problem.Evaluate(design);
  EXPECT_TRUE(e.feasible);
  for (double g : e.g) EXPECT_LE(g, 0.0);
  EXPECT_DOUBLE_EQ(e.weighted_power_W, j["objective_W"].get<double>());
  EXPECT_LT(e.objective, j["baseline_objective_value"].get<double>());

  std::ifstream history(dir / "history.csv");
  std::string header;
  std::getline(history, header);
  EXPECT_EQ(header.rfind("evaluation,start,stage,gradient,ring.profile.crown_height_um,", 0), 0u) << header;
  int rows = 0;
  for (std::string line; std::getline(history, line);) ++rows;
  EXPECT_EQ(rows, j["evaluations"].get<int>());
  fs::remove_all(dir);
}

TEST(CliOptimise, BadSectionIsAnInputErrorAndWritesNothing) {
  const fs::path dir = TempDir("bad");
  fs::create_directories(dir);
  std::ifstream in(std::string(RINGSIM_PROBLEMS_DIR) + "/optimise_profile.toml");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string from = "algorithm = \"LN_COBYLA\"";
  text.replace(text.find(from), from.size(), "algorithm = \"LN_SIMPLEX\"");
  const fs::path file = dir / "bad.toml";
  std::ofstream(file) << text;
  const CliRun r = Ringsim("optimise " + file.string() + " -o " + (dir / "out").string() + " --quiet");
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_NE(r.out.find(file.string() + ":"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find(": optimisation.algorithm: unknown NLopt algorithm \"LN_SIMPLEX\""), std::string::npos)
      << r.out;
  EXPECT_FALSE(fs::exists(dir / "out"));
  const CliRun none = Ringsim("optimise " + std::string(RINGSIM_PROBLEMS_DIR) + "/seed_engine_1500rpm.toml -o " +
                           (dir / "out").string());
  EXPECT_EQ(none.code, 2);
  EXPECT_NE(none.out.find("optimisation: the problem has no [optimisation] section"), std::string::npos)
      << none.out;
  EXPECT_FALSE(fs::exists(dir / "out"));
  fs::remove_all(dir);
}

}  // namespace
