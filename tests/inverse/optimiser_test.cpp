// The NLopt wrapper on analytic constrained problems whose optimum lies on a
// constraint boundary, for each algorithm family; failures, limits, seeds.
#include "ringsim/inverse/optimiser.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <stdexcept>

namespace ringsim::inverse {
namespace {

// min (x − 2)² + (y − 1)²  s.t.  x + y ≤ 1, in [−3, 3]²: the projection of
// (2, 1) on the line, (1, 0), f = 2, with the constraint active.
BoxProblem LineProblem() {
  BoxProblem p;
  p.lower = {-3.0, -3.0};
  p.upper = {3.0, 3.0};
  p.start = {-1.0, -2.0};
  p.constraints = 1;
  p.model = [](const std::vector<double>& x) {
    ModelValues v;
    v.objective = (x[0] - 2.0) * (x[0] - 2.0) + (x[1] - 1.0) * (x[1] - 1.0);
    v.constraints = {x[0] + x[1] - 1.0};
    return v;
  };
  return p;
}

// min x + y  s.t.  x² + y² ≤ 2 (a disc): optimum (−1, −1), f = −2, on the circle.
BoxProblem DiscProblem() {
  BoxProblem p;
  p.lower = {-2.0, -2.0};
  p.upper = {2.0, 2.0};
  p.start = {0.5, 0.3};
  p.constraints = 1;
  p.model = [](const std::vector<double>& x) {
    ModelValues v;
    v.objective = x[0] + x[1];
    v.constraints = {x[0] * x[0] + x[1] * x[1] - 2.0};
    return v;
  };
  return p;
}

struct Case {
  const char* algorithm;
  const char* local;
  int max_evaluations;
};

class AlgorithmFamily : public ::testing::TestWithParam<Case> {};

TEST_P(AlgorithmFamily, FindsTheOptimumOnTheConstraintBoundary) {
  const Case c = GetParam();
  OptimiserOptions o;
  o.algorithm = c.algorithm;
  o.local_algorithm = c.local;
  o.max_evaluations = c.max_evaluations;
  o.xtol = 1e-7;
  o.ftol_rel = 1e-10;
  o.fd_step = 1e-7;
  for (const BoxProblem& p : {LineProblem(), DiscProblem()}) {
    const OptimiserSummary s = Minimise(p, o);
    const bool line = p.lower[0] == -3.0;
    const double xs = line ? 1.0 : -1.0, ys = line ? 0.0 : -1.0, fs = line ? 2.0 : -2.0;
    ASSERT_TRUE(s.best_feasible) << c.algorithm << ": " << s.message;
    EXPECT_NEAR(s.best_x[0], xs, 2e-3) << c.algorithm << ": " << s.message;
    EXPECT_NEAR(s.best_x[1], ys, 2e-3) << c.algorithm << ": " << s.message;
    EXPECT_NEAR(s.best.objective, fs, 1e-3) << c.algorithm;
    EXPECT_LE(s.best.constraints[0], 0.0);
    EXPECT_GT(s.best.constraints[0], -5e-3) << "the constraint is active at the optimum";
    EXPECT_EQ(s.failed_evaluations, 0);
    EXPECT_LE(s.model_time_s, s.wall_time_s);
  }
}

INSTANTIATE_TEST_SUITE_P(
    Nlopt, AlgorithmFamily,
    ::testing::Values(Case{"LN_COBYLA", "LN_COBYLA", 400}, Case{"LD_SLSQP", "LD_SLSQP", 400},
                      Case{"LD_MMA", "LD_MMA", 1500}, Case{"GN_ISRES", "LN_COBYLA", 3000},
                      Case{"GN_DIRECT_L", "LN_COBYLA", 2000}, Case{"AUGLAG", "LN_COBYLA", 3000},
                      Case{"LD_AUGLAG", "LD_SLSQP", 2000}),
    [](const ::testing::TestParamInfo<Case>& info) { return std::string(info.param.algorithm); });

TEST(Optimiser, AFailedEvaluationIsCountedAndInfeasibleNotACrash) {
  BoxProblem p = LineProblem();
  const ModelFunction inner = p.model;
  // The model diverges for x > 1.5, the way the cycle solver can for a bad design.
  p.model = [inner](const std::vector<double>& x) {
    if (x[0] > 1.5) {
      ModelValues v;
      v.failed = true;
      v.failure = "solver diverged";
      return v;
    }
    return inner(x);
  };
  p.start = {1.4, -0.9};
  OptimiserOptions o;
  o.starts = 4;
  const OptimiserSummary s = Minimise(p, o, [](const EvaluationRecord& r) {
    if (r.values.failed) {
      EXPECT_FALSE(r.feasible);
      EXPECT_EQ(r.values.failure, "solver diverged");
    }
  });
  EXPECT_TRUE(s.best_feasible);
  EXPECT_FALSE(s.best.failed);
  EXPECT_NEAR(s.best_x[0], 1.0, 1e-2) << s.message;
  EXPECT_GE(s.failed_evaluations, 1) << s.message;
}

TEST(Optimiser, StopsAtTheEvaluationLimitWithTheBestPointSoFar) {
  OptimiserOptions o;
  o.max_evaluations = 7;
  int calls = 0;
  const OptimiserSummary s = Minimise(LineProblem(), o, [&calls](const EvaluationRecord&) { ++calls; });
  EXPECT_EQ(s.evaluations, 7);
  EXPECT_EQ(calls, 7);
  EXPECT_EQ(s.termination, OptimiserTermination::kMaxEvaluations) << s.message;
  EXPECT_NE(s.message.find("MAXEVAL_REACHED"), std::string::npos) << s.message;
}

TEST(Optimiser, FiniteDifferenceEvaluationsCountTowardTheLimit) {
  OptimiserOptions o;
  o.algorithm = "LD_SLSQP";
  o.fd_scheme = FiniteDifference::kForward;
  o.max_evaluations = 8;
  int neighbours = 0;
  const OptimiserSummary s =
      Minimise(LineProblem(), o, [&neighbours](const EvaluationRecord& r) { neighbours += r.gradient; });
  // Point + 2 neighbours per iteration: 3, 6, then the third gradient's
  // batch would pass 8, so it does not run (a batch runs only when all fit).
  EXPECT_EQ(s.evaluations, 7) << s.message;
  EXPECT_EQ(s.termination, OptimiserTermination::kMaxEvaluations) << s.message;
  EXPECT_EQ(neighbours, 4);  // 2 per gradient
}

// The neighbours of the first gradient, as (variable offsets from the centre).
std::vector<std::vector<double>> FirstGradientSteps(const BoxProblem& p, OptimiserOptions o) {
  o.algorithm = "LD_SLSQP";
  o.max_evaluations = 5;
  std::vector<std::vector<double>> steps;
  std::vector<double> centre;
  Minimise(p, o, [&](const EvaluationRecord& r) {
    if (!r.gradient && centre.empty()) centre = r.x;
    if (!r.gradient || steps.size() >= 4 || centre.empty()) return;
    steps.push_back({r.x[0] - centre[0], r.x[1] - centre[1]});
  });
  return steps;
}

TEST(Optimiser, CentralDifferencesStepBothWaysExceptAtABound) {
  BoxProblem p = LineProblem();  // box [−3, 3]², range 6
  OptimiserOptions o;
  o.fd_step = 0.01;  // 0.06 in x
  ASSERT_EQ(o.fd_scheme, FiniteDifference::kCentral);  // the default
  auto steps = FirstGradientSteps(p, o);
  ASSERT_EQ(steps.size(), 4u);  // 2n: ±h per variable
  EXPECT_NEAR(steps[0][0], 0.06, 1e-12);
  EXPECT_NEAR(steps[1][0], -0.06, 1e-12);
  EXPECT_NEAR(steps[2][1], 0.06, 1e-12);
  EXPECT_NEAR(steps[3][1], -0.06, 1e-12);
  // At the upper bound of x: one-sided inward for x, central for y.
  p.start = {3.0, 0.0};
  steps = FirstGradientSteps(p, o);
  ASSERT_GE(steps.size(), 3u);
  EXPECT_NEAR(steps[0][0], -0.06, 1e-12);
  EXPECT_NEAR(steps[1][1], 0.06, 1e-12);
  EXPECT_NEAR(steps[2][1], -0.06, 1e-12);
  // Forward: n neighbours.
  o.fd_scheme = FiniteDifference::kForward;
  p.start = {-1.0, -2.0};
  o.max_evaluations = 3;
  int neighbours = 0;
  o.algorithm = "LD_SLSQP";
  Minimise(p, o, [&neighbours](const EvaluationRecord& r) { neighbours += r.gradient; });
  EXPECT_EQ(neighbours, 2);
}

TEST(Optimiser, ParallelNeighboursGiveTheSerialResultBitForBit) {
  OptimiserOptions o;
  o.algorithm = "LD_SLSQP";
  o.fd_step = 1e-6;
  std::vector<std::vector<double>> serial, parallel;
  const OptimiserSummary a =
      Minimise(DiscProblem(), o, [&serial](const EvaluationRecord& r) { serial.push_back(r.x); });
  o.fd_threads = 4;
  const OptimiserSummary b =
      Minimise(DiscProblem(), o, [&parallel](const EvaluationRecord& r) { parallel.push_back(r.x); });
  EXPECT_EQ(serial, parallel);  // recorded in call order, the same points
  EXPECT_EQ(a.best_x, b.best_x);
  EXPECT_EQ(a.evaluations, b.evaluations);
  EXPECT_LE(b.model_time_s, b.wall_time_s);  // a batch counts its wall time once
}

TEST(Optimiser, TheStudyWideCapEndsEveryStart) {
  OptimiserOptions o;
  o.starts = 5;
  o.max_evaluations = 40;
  o.max_total_evaluations = 50;
  const OptimiserSummary s = Minimise(DiscProblem(), o);
  EXPECT_LE(s.evaluations, 50);
  EXPECT_LT(s.runs, 5) << s.message;  // 5 × 40 would be needed
  o.max_total_evaluations = 0;  // no cap: every start runs
  EXPECT_EQ(Minimise(DiscProblem(), o).runs, 5);
}

TEST(Optimiser, SeededMultiStartIsReproducible) {
  OptimiserOptions o;
  o.starts = 3;
  o.seed = 42;
  std::vector<std::vector<double>> a, b;
  Minimise(DiscProblem(), o, [&a](const EvaluationRecord& r) { a.push_back(r.x); });
  Minimise(DiscProblem(), o, [&b](const EvaluationRecord& r) { b.push_back(r.x); });
  EXPECT_EQ(a, b);
  o.algorithm = "GN_ISRES";
  o.max_evaluations = 200;
  a.clear();
  b.clear();
  Minimise(DiscProblem(), o, [&a](const EvaluationRecord& r) { a.push_back(r.x); });
  Minimise(DiscProblem(), o, [&b](const EvaluationRecord& r) { b.push_back(r.x); });
  EXPECT_EQ(a, b) << "ISRES is seeded too";
}

TEST(Optimiser, LatinHypercubeHasOnePointPerStratum) {
  const auto pts = LatinHypercube(8, 3, 7);
  ASSERT_EQ(pts.size(), 8u);
  for (std::size_t d = 0; d < 3; ++d) {
    std::set<int> strata;
    for (const auto& p : pts) {
      ASSERT_GE(p[d], 0.0);
      ASSERT_LT(p[d], 1.0);
      strata.insert(static_cast<int>(p[d] * 8));
    }
    EXPECT_EQ(strata.size(), 8u);
  }
  EXPECT_EQ(LatinHypercube(8, 3, 7), pts);
  EXPECT_NE(LatinHypercube(8, 3, 8), pts);
}

TEST(Optimiser, OptionsNameTheBrokenRule) {
  OptimiserOptions o;
  std::string why;
  EXPECT_TRUE(o.IsValid(&why));
  o.algorithm = "LN_COBYLAX";
  EXPECT_FALSE(o.IsValid(&why));
  EXPECT_EQ(why, "algorithm = \"LN_COBYLAX\": not an NLopt algorithm name");
  o = OptimiserOptions{};
  o.local_algorithm = "GN_ISRES";
  EXPECT_FALSE(o.IsValid(&why));
  EXPECT_NE(why.find("must be a local algorithm"), std::string::npos);
  o = OptimiserOptions{};
  o.fd_step = 0.0;
  EXPECT_FALSE(o.IsValid(&why));
  EXPECT_EQ(why, "fd_step = 0: must be in (0, 0.5)");
  o = OptimiserOptions{};
  o.fd_threads = -1;
  EXPECT_FALSE(o.IsValid(&why));
  EXPECT_EQ(why, "fd_threads = -1: must be >= 0 (0 = hardware threads)");
  o = OptimiserOptions{};
  o.max_total_evaluations = -1;
  EXPECT_FALSE(o.IsValid(&why));
  EXPECT_EQ(why, "max_total_evaluations = -1: must be >= 0 (0 = no cap)");
  o.fd_step = 0.0;
  EXPECT_THROW(Minimise(LineProblem(), o), std::invalid_argument);
}

TEST(Optimiser, AModelExceptionThatIsNotAFailurePropagates) {
  BoxProblem p = LineProblem();
  p.model = [](const std::vector<double>&) -> ModelValues { throw std::logic_error("bug"); };
  EXPECT_THROW(Minimise(p, OptimiserOptions{}), std::logic_error);
}

}  // namespace
}  // namespace ringsim::inverse
