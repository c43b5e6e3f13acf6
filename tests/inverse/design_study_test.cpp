// Design studies on the reduced two-variable copy of the shipped problem
// (tests/data/optimisation/two_variable.toml, 4° crank step, 60 nodes):
// brute-force grid agreement, reproducibility, failed evaluations, KS.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "ringsim/inverse/design_problem.hpp"
#include "ringsim/inverse/design_run.hpp"
#include "ringsim/io/optimisation_section.hpp"
#include "ringsim/io/problem_document.hpp"

namespace ringsim::inverse {
namespace {

const std::string kTwoVariable = std::string(RINGSIM_TEST_DATA_DIR) + "/optimisation/two_variable.toml";

DesignProblem Load(const io::ProblemDocument& doc) {
  return DesignProblem(doc, io::ReadOptimisationSection(doc));
}

std::string WithSection(const std::string& replace, const std::string& by) {
  std::string text = io::ProblemDocument::Load(kTwoVariable).text();
  const auto at = text.find(replace);
  EXPECT_NE(at, std::string::npos) << replace;
  return text.replace(at, replace.size(), by);
}

io::ProblemDocument FromText(const std::string& text) {
  return io::ProblemDocument::FromText(text, "two_variable.toml", std::string(RINGSIM_TEST_DATA_DIR) + "/optimisation");
}

TEST(DesignStudy, TwoVariableOptimumIsWithinOnePercentOfTheBruteForceGrid) {
  const io::ProblemDocument doc = io::ProblemDocument::Load(kTwoVariable);
  const DesignProblem problem = Load(doc);
  const DesignResult r = RunDesignStudy(problem);
  ASSERT_TRUE(r.optimum.feasible) << r.summary.message;
  EXPECT_LT(r.optimum.objective, r.baseline.objective);

  // 13 × 13 grid over the same bounds: the best feasible point.
  const auto& p = problem.parameters();
  double grid_best = std::numeric_limits<double>::infinity();
  const int n = 13;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      const std::vector<double> x = {p[0].lower + (p[0].upper - p[0].lower) * i / (n - 1),
                                     p[1].lower + (p[1].upper - p[1].lower) * j / (n - 1)};
      const DesignEvaluation e = problem.Evaluate(x);
      if (e.feasible) grid_best = std::min(grid_best, e.objective);
    }
  ASSERT_TRUE(std::isfinite(grid_best));
  EXPECT_LE(r.optimum.objective, 1.01 * grid_best)
      << "optimum " << r.optimum.objective << " W, grid best " << grid_best << " W";
}

TEST(DesignStudy, SameFileSameResultWithSeededMultiStart) {
  const io::ProblemDocument doc = FromText(WithSection("max_evaluations = 80", "max_evaluations = 12\nstarts = 2"));
  const DesignResult a = RunDesignStudy(Load(doc));
  const DesignResult b = RunDesignStudy(Load(doc));
  ASSERT_EQ(a.history.size(), b.history.size());
  for (std::size_t i = 0; i < a.history.size(); ++i) {
    EXPECT_EQ(a.history[i].evaluation.design, b.history[i].evaluation.design) << i;
    EXPECT_EQ(a.history[i].evaluation.objective, b.history[i].evaluation.objective) << i;
  }
  EXPECT_EQ(a.optimum.design, b.optimum.design);
  EXPECT_EQ(a.summary.runs, 2);
  // The second start is a Latin-hypercube point, not the file's values.
  EXPECT_NE(a.history[12].evaluation.design, a.history[0].evaluation.design);
}

TEST(DesignStudy, ADesignTheModelRejectsIsAFailedEvaluationNotAnError) {
  // Offsets beyond ±b/2 = ±600 µm are not profiles: those evaluations fail.
  const io::ProblemDocument doc = FromText(WithSection(
      "[[optimisation.constraint]]",
      "[[optimisation.variable]]\npath = \"ring.profile.offset_um\"\nlower = -100.0\nupper = 900.0\n"
      "initial = 0.0\n\n[[optimisation.constraint]]"));
  const DesignProblem problem = Load(doc);
  const std::vector<double> outside = {10.0, 12.0, 800.0};
  const DesignEvaluation e = problem.Evaluate(outside);
  EXPECT_TRUE(e.failed);
  EXPECT_FALSE(e.feasible);
  EXPECT_NE(e.failure.find("offset_um"), std::string::npos) << e.failure;
  for (double g : e.g) EXPECT_GT(g, 0.0);
}

TEST(DesignStudy, KsAggregateBoundsTheWorstFilmMarginFromAbove) {
  const io::ProblemDocument doc = FromText(WithSection("seed = 3", "seed = 3\nfilm_aggregate = \"ks\""));
  const DesignProblem problem = Load(doc);
  ASSERT_TRUE(problem.uses_ks());
  ASSERT_EQ(problem.constraints().size(), 1u);
  const DesignEvaluation e = problem.Evaluate(problem.parameters().initial_values());
  const double exact = (0.07 - e.points[0].h_min_um) / 0.07;
  const double n = static_cast<double>(e.points[0].film_um.size());
  // max ≤ KS ≤ max + ln(N)/ρ (docs/theory.md).
  EXPECT_GE(e.g[0], exact);
  EXPECT_LE(e.g[0], exact + std::log(n) / 200.0);
  EXPECT_DOUBLE_EQ(e.constraint_values[0], e.points[0].h_min_um);
}

TEST(DesignStudy, GradientAlgorithmsReachTheCobylaOptimum) {
  // Central differences (the default) carry SLSQP and MMA across the ridges
  // of min h_m (docs/theory.md, "Gradients") to COBYLA's optimum.
  const DesignResult cobyla = RunDesignStudy(Load(io::ProblemDocument::Load(kTwoVariable)));
  ASSERT_TRUE(cobyla.optimum.feasible);
  for (const char* algorithm : {"LD_SLSQP", "LD_MMA"}) {
    const DesignProblem problem =
        Load(FromText(WithSection("algorithm = \"LN_COBYLA\"", std::string("algorithm = \"") + algorithm + "\"")));
    ASSERT_TRUE(problem.uses_ks());
    const DesignResult r = RunDesignStudy(problem);
    ASSERT_TRUE(r.optimum.feasible) << algorithm << ": " << r.summary.message;
    EXPECT_LE(r.optimum.objective, 1.01 * cobyla.optimum.objective)
        << algorithm << ": " << r.optimum.objective << " W after " << r.summary.evaluations
        << " evaluations, COBYLA " << cobyla.optimum.objective << " W";
  }
}

// The two-variable problem with its barrel written as Bernstein coefficients
// (δ, −δ, δ) and the edge heights c_0, c_2 as the design variables.
std::string BernsteinStudy() {
  std::string text = WithSection("type = \"parabolic\"\ncrown_height_um = 10.0\noffset_um = 0.0\n",
                                 "type = \"bernstein\"\nbernstein_um = [10.0, -10.0, 10.0]\n");
  const std::string variables =
      "[[optimisation.variable]]\npath = \"ring.profile.crown_height_um\"\nlower = 2.0\nupper = 30.0\n";
  text.replace(text.find(variables), variables.size(),
               "[[optimisation.variable]]\npath = \"ring.profile.bernstein_um[0]\"\nlower = 2.0\nupper = 30.0\n\n"
               "[[optimisation.variable]]\npath = \"ring.profile.bernstein_um[2]\"\nlower = 2.0\nupper = 30.0\n");
  const std::string tension =
      "[[optimisation.variable]]\npath = \"ring.tangential_tension_N\"\nlower = 6.0\nupper = 20.0\n";
  text.erase(text.find(tension), tension.size());
  return text.replace(text.find("max_evaluations = 80"), 20, "max_evaluations = 30");
}

TEST(DesignStudy, BernsteinCoefficientsAreDesignVariables) {
  const DesignProblem bernstein = Load(FromText(BernsteinStudy()));
  ASSERT_EQ(bernstein.parameters().size(), 2u);
  EXPECT_EQ(bernstein.parameters()[0].path, "ring.profile.bernstein_um[0]");
  // The degree-2 coefficients (δ, −δ, δ) are the parabolic barrel: same cycle.
  const DesignProblem parabolic = Load(io::ProblemDocument::Load(kTwoVariable));
  const DesignEvaluation a = parabolic.Evaluate(parabolic.parameters().initial_values());
  const DesignEvaluation b = bernstein.Evaluate(bernstein.parameters().initial_values());
  EXPECT_NEAR(b.objective, a.objective, 1e-9 * a.objective);
  EXPECT_NEAR(b.points[0].h_min_um, a.points[0].h_min_um, 1e-9);

  const DesignResult r = RunDesignStudy(bernstein);
  ASSERT_TRUE(r.optimum.feasible) << r.summary.message;
  EXPECT_LT(r.optimum.objective, r.baseline.objective);
  EXPECT_LE(r.summary.evaluations, 30);
  // optimum.toml holds the coefficients in the array, the inner one untouched.
  const io::ProblemDocument optimum = bernstein.DesignDocument(r.optimum.design);
  const auto& c = optimum.Build().ring.profile.bernstein_m;
  ASSERT_EQ(c.size(), 3u);
  EXPECT_DOUBLE_EQ(c[0], r.optimum.design[0] * 1e-6);
  EXPECT_EQ(c[1], -10e-6);
  EXPECT_DOUBLE_EQ(c[2], r.optimum.design[1] * 1e-6);
}

TEST(DesignStudy, GradientAlgorithmsUseTheKsAggregateByDefault) {
  const DesignProblem slsqp = Load(FromText(WithSection("\"LN_COBYLA\"", "\"LD_SLSQP\"")));
  EXPECT_TRUE(slsqp.uses_ks());
  EXPECT_NE(slsqp.constraints()[0].name.find("(KS)"), std::string::npos);
  const DesignProblem cobyla = Load(io::ProblemDocument::Load(kTwoVariable));
  EXPECT_FALSE(cobyla.uses_ks());
}

}  // namespace
}  // namespace ringsim::inverse
