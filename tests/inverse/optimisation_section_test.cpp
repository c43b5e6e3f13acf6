// [optimisation] section: defaults, and bad sections → file:line: key: reason.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "minimal_problem.hpp"
#include "ringsim/common/input_error.hpp"
#include "ringsim/inverse/design_problem.hpp"
#include "ringsim/io/optimisation_section.hpp"
#include "ringsim/io/problem_document.hpp"

namespace ringsim::io {
namespace {

// Line numbers are part of the tests: keep these lines as numbered.
const std::string kBase =
    ringsim::testing::kMinimalProblem +  // lines 1–14
    "[optimisation]\n"                   // 15
    "[[optimisation.variable]]\n"        // 16
    "path = \"ring.tangential_tension_N\"\n"  // 17
    "lower = 6\n"                        // 18
    "upper = 20\n";                      // 19

inverse::DesignStudy Read(const std::string& text) {
  return ReadOptimisationSection(ProblemDocument::FromText(text, "opt.toml", ""));
}

void ExpectError(const std::string& text, const std::string& message) {
  try {
    Read(text);
    ADD_FAILURE() << "no error, expected: " << message;
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), message);
  }
}

std::string Replace(std::string s, const std::string& a, const std::string& b) {
  const auto at = s.find(a);
  EXPECT_NE(at, std::string::npos) << a;
  return s.replace(at, a.size(), b);
}

TEST(OptimisationSection, DefaultsOfAMinimalSection) {
  const inverse::DesignStudy s = Read(kBase);
  ASSERT_EQ(s.variables.size(), 1u);
  EXPECT_EQ(s.variables[0].path, "ring.tangential_tension_N");
  EXPECT_EQ(s.variables[0].lower, 6.0);
  EXPECT_TRUE(std::isnan(s.variables[0].initial));  // the problem's value, resolved by ParameterSet
  ASSERT_EQ(s.points.size(), 1u);
  EXPECT_EQ(s.points[0].name, "base");
  EXPECT_EQ(s.options.optimiser.algorithm, "LN_COBYLA");
  EXPECT_EQ(s.options.objective, inverse::DesignObjective::kMeanPower);
  EXPECT_EQ(s.options.optimiser.max_evaluations, 200);
  EXPECT_TRUE(s.constraints.empty());
}

TEST(OptimisationSection, ReadsPointsOverridesAndConstraints) {
  const inverse::DesignStudy s = Read(kBase +
                                      "[[optimisation.operating_point]]\nname = \"fast\"\nweight = 2\n"
                                      "set = { \"engine.speed_rpm\" = 2500, \"solver.mode\" = \"transient\" }\n"
                                      "[[optimisation.constraint]]\nquantity = \"oil_flow_max_g_s\"\nmax = 4.5\n"
                                      "operating_point = \"fast\"\n");
  ASSERT_EQ(s.points.size(), 1u);
  EXPECT_EQ(s.points[0].weight, 2.0);
  ASSERT_EQ(s.points[0].set.size(), 2u);
  EXPECT_EQ(s.points[0].set[0].first, "engine.speed_rpm");
  EXPECT_EQ(s.points[0].set[0].second, "2500");
  EXPECT_EQ(s.points[0].set[1].second, "\"transient\"");
  ASSERT_EQ(s.constraints.size(), 1u);
  EXPECT_EQ(s.constraints[0].quantity, inverse::DesignQuantity::kOilFlowMax);
  EXPECT_EQ(s.constraints[0].bound, inverse::BoundKind::kMax);
  EXPECT_EQ(s.constraints[0].limit, 4.5);
}

TEST(OptimisationSection, UnknownAlgorithm) {
  ExpectError(Replace(kBase, "[optimisation]\n", "[optimisation]\nalgorithm = \"LN_COBYLO\"\n"),
              "opt.toml:16: optimisation.algorithm: unknown NLopt algorithm \"LN_COBYLO\"; use an NLopt "
              "name such as \"LN_COBYLA\", \"LD_SLSQP\", \"LD_MMA\", \"GN_ISRES\", \"GN_DIRECT_L\" or \"AUGLAG\"");
}

TEST(OptimisationSection, CrossedBounds) {
  ExpectError(Replace(kBase, "upper = 20\n", "upper = 5\n"),
              "opt.toml:18: optimisation.variable[1].lower: 6 must be below upper = 5");
}

TEST(OptimisationSection, ConstraintOnAnUnknownQuantity) {
  ExpectError(kBase + "[[optimisation.constraint]]\nquantity = \"film_um\"\nmin = 0.1\n",
              "opt.toml:21: optimisation.constraint[1].quantity: unknown value \"film_um\"; allowed values "
              "are \"h_min_um\", \"asperity_load_max_N\", \"oil_flow_max_g_s\", \"oil_flow_mean_g_s\", "
              "\"tangential_tension_N\"");
}

TEST(OptimisationSection, UnknownVariablePath) {
  try {
    Read(Replace(kBase, "ring.tangential_tension_N\"", "ring.tension_N\""));
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), 17);
    EXPECT_EQ(e.key(), "optimisation.variable[1].path");
    EXPECT_NE(e.reason().find("\"ring.tension_N\" is not a key of this problem"), std::string::npos)
        << e.what();
  }
}

TEST(OptimisationSection, IntegerKeysCannotBeDesignVariables) {
  ExpectError(Replace(kBase, "ring.tangential_tension_N\"", "solver.nodes\""),
              "opt.toml:17: optimisation.variable[1].path: \"solver.nodes\" is an integer key; only "
              "real-valued keys can be design variables");
}

TEST(OptimisationSection, OtherRules) {
  ExpectError(Replace(kBase, "upper = 20\n", "upper = 20\ninitial = 30\n"),
              "opt.toml:20: optimisation.variable[1].initial: 30 is outside the bounds [6, 20]");
  ExpectError(Replace(kBase, "lower = 6\n", "lower = 13\n"),
              "opt.toml:17: optimisation.variable[1].path: the problem's value of ring.tangential_tension_N, "
              "12, is outside the bounds [13, 20]; give initial = …");
  ExpectError(kBase + "[[optimisation.constraint]]\nquantity = \"h_min_um\"\n",
              "opt.toml:21: optimisation.constraint[1].quantity: needs a bound: min = … (quantity ≥ min) or "
              "max = … (quantity ≤ max)");
  ExpectError(kBase + "[[optimisation.constraint]]\nquantity = \"h_min_um\"\nmin = 0.1\noperating_point = \"x\"\n",
              "opt.toml:23: optimisation.constraint[1].operating_point: \"x\" is not an operating point of the "
              "study (points: \"base\")");
  ExpectError(Replace(kBase, "[optimisation]\n", "[optimisation]\nmax_evals = 3\n"),
              "opt.toml:16: optimisation.max_evals: unknown key in [optimisation]; allowed keys are algorithm, "
              "local_algorithm, objective, max_evaluations, max_total_evaluations, max_time_s, xtol, "
              "ftol_rel, constraint_tolerance, starts, seed, fd_step, fd_scheme, fd_threads, "
              "film_aggregate, ks_rho, threads, variable, operating_point, constraint");
  ExpectError(Replace(kBase, "[optimisation]\n", "[optimisation]\nlocal_algorithm = \"GN_ISRES\"\n"),
              "opt.toml:16: optimisation.local_algorithm: \"GN_ISRES\" is global; the polish needs a local "
              "algorithm (LN_… or LD_…)");
}

TEST(OptimisationSection, OverrideOfAnUnknownKey) {
  try {
    Read(kBase + "[[optimisation.operating_point]]\nname = \"x\"\nset = { \"engine.speed\" = 2500 }\n");
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), 22);
    EXPECT_EQ(e.key(), "optimisation.operating_point[1].set.engine.speed");
    EXPECT_NE(e.reason().find("unknown key in [engine]"), std::string::npos) << e.what();
  }
  try {
    Read(kBase + "[[optimisation.operating_point]]\nname = \"x\"\nset = { \"engine.speed_rpm\" = -5 }\n");
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), 22);
    EXPECT_NE(e.reason().find("-5"), std::string::npos) << e.what();
  }
}

TEST(OptimisationSection, MissingSection) {
  ExpectError(kBase.substr(0, kBase.find("[optimisation]")),
              "opt.toml: optimisation: the problem has no [optimisation] section (docs/formats.md)");
}

TEST(OptimisationSection, TheProblemLoaderStillIgnoresTheSection) {
  EXPECT_NO_THROW(ProblemDocument::FromText(kBase, "opt.toml", "").Build());
}

}  // namespace
}  // namespace ringsim::io
