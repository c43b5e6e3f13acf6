// Twin experiments: traces simulated at known parameters plus seeded noise;
// the calibration must recover the parameters and report honest errors.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "calibration_test_util.hpp"

namespace ringsim::inverse {
namespace {

using testing::Free;
using testing::TwinDocument;
using testing::TwinTrace;

constexpr double kTrueShear = 0.3038;   // contact.boundary_shear_coefficient (the problem's value)
constexpr double kTrueTension = 12.0;   // ring.tangential_tension_N
constexpr double kTrueBeta = 2e-6;      // oil.cross_beta

TEST(CalibrationTwin, RecoversParametersFromFortyPercentAway) {
  const io::ProblemDocument truth = TwinDocument();
  std::vector<CalibrationTrace> traces{TwinTrace(truth, 0.2, 11)};
  ParameterSet set({Free("contact.boundary_shear_coefficient", 0.6 * kTrueShear, 0.01, 1.0),
                    Free("ring.tangential_tension_N", 1.4 * kTrueTension, 2.0, 40.0),
                    Free("oil.cross_beta", 0.6 * kTrueBeta, 1e-8, 1e-4, true)},
                   truth);
  const CalibrationResult r = Calibrate(set, traces, CalibrationOptions{});
  ASSERT_TRUE(r.summary.usable) << r.summary.message;
  const double truths[] = {kTrueShear, kTrueTension, kTrueBeta};
  for (int k = 0; k < 3; ++k) {
    const ParameterEstimate& e = r.parameters[k];
    ASSERT_TRUE(e.identifiable) << e.name;
    ASSERT_TRUE(std::isfinite(e.std_error)) << e.name;
    EXPECT_LT(std::abs(e.value - truths[k]), 2.0 * e.std_error)
        << e.name << " = " << e.value << " ± " << e.std_error << ", truth " << truths[k];
  }
  EXPECT_LT(r.summary.cost_final, r.summary.cost_initial);
  // χ²/dof ≈ 1 when σ is right.
  EXPECT_NEAR(r.residual_variance, 1.0, 0.35);
  EXPECT_FALSE(r.covariance_scaled);
  EXPECT_GT(r.summary.model_evaluations, 0);
}

}  // namespace
}  // namespace ringsim::inverse

namespace ringsim::inverse {
namespace {

// The reported standard errors are honest: over repeated noise seeds the
// estimates scatter as much as the fit says (issue 5: within a factor 1.5).
TEST(CalibrationTwin, StandardErrorsMatchTheScatterOverNoiseSeeds) {
  // Sixteen fits: on a coarser grid still, so the test stays quick.
  io::ProblemDocument truth = TwinDocument();
  truth.SetNumber("solver.crank_step_deg", 6.0);
  truth.SetLiteral("solver.nodes", "30");
  ParameterSet set({Free("contact.boundary_shear_coefficient", kTrueShear, 0.01, 1.0),
                    Free("ring.tangential_tension_N", kTrueTension, 2.0, 40.0)},
                   truth);
  constexpr int kSeeds = 16;
  std::vector<std::vector<double>> values(2);
  std::vector<double> mean_se(2, 0.0);
  for (int seed = 1; seed <= kSeeds; ++seed) {
    std::vector<CalibrationTrace> traces{TwinTrace(truth, 0.5, 1000 + seed, 8.0)};
    const CalibrationResult r = Calibrate(set, traces, CalibrationOptions{});
    ASSERT_TRUE(r.summary.usable) << r.summary.message;
    for (int k = 0; k < 2; ++k) {
      values[k].push_back(r.parameters[k].value);
      mean_se[k] += r.parameters[k].std_error / kSeeds;
    }
  }
  for (int k = 0; k < 2; ++k) {
    double mean = 0.0, var = 0.0;
    for (double v : values[k]) mean += v / kSeeds;
    for (double v : values[k]) var += (v - mean) * (v - mean) / (kSeeds - 1);
    const double scatter = std::sqrt(var);
    std::printf("%s: scatter %.4g, mean reported SE %.4g, ratio %.3f\n", set[k].path.c_str(), scatter,
                mean_se[k], scatter / mean_se[k]);
    EXPECT_LT(scatter / mean_se[k], 1.5) << set[k].path << ": scatter " << scatter << ", mean SE " << mean_se[k];
    EXPECT_GT(scatter / mean_se[k], 1.0 / 1.5) << set[k].path << ": scatter " << scatter << ", mean SE " << mean_se[k];
  }
}

// Without σ the residuals are in N and the covariance is scaled by the
// residual variance: the standard errors then match the σ-weighted fit.
TEST(CalibrationTwin, CovarianceIsScaledByTheResidualVarianceWithoutSigma) {
  const io::ProblemDocument truth = TwinDocument();
  ParameterSet set({Free("ring.tangential_tension_N", 10.0, 2.0, 40.0)}, truth);
  CalibrationTrace weighted = TwinTrace(truth, 0.5, 5, 8.0);
  CalibrationTrace unweighted = weighted;
  unweighted.measured.sigma_N.clear();
  const CalibrationResult a = Calibrate(set, {weighted}, CalibrationOptions{});
  const CalibrationResult b = Calibrate(set, {unweighted}, CalibrationOptions{});
  EXPECT_FALSE(a.covariance_scaled);
  EXPECT_TRUE(b.covariance_scaled);
  EXPECT_NEAR(a.parameters[0].value, b.parameters[0].value, 1e-6 * a.parameters[0].value);
  // s² ≈ σ² = 0.25 N², so the scaled error ≈ the weighted one.
  EXPECT_NEAR(b.residual_variance, 0.25, 0.1);
  EXPECT_NEAR(b.parameters[0].std_error / a.parameters[0].std_error, 1.0, 0.2);
}

}  // namespace
}  // namespace ringsim::inverse

namespace ringsim::inverse {
namespace {

// The trust-region strategy is a choice, not a different answer.
TEST(CalibrationTwin, DoglegReachesTheLevenbergMarquardtFit) {
  const io::ProblemDocument truth = TwinDocument();
  ParameterSet set({Free("ring.tangential_tension_N", 8.0, 2.0, 40.0),
                    Free("contact.boundary_shear_coefficient", 0.2, 0.01, 1.0)},
                   truth);
  const std::vector<CalibrationTrace> traces{TwinTrace(truth, 0.3, 21, 8.0)};
  CalibrationOptions lm, dogleg;
  dogleg.trust_region = TrustRegion::kDogleg;
  const CalibrationResult a = Calibrate(set, traces, lm);
  const CalibrationResult b = Calibrate(set, traces, dogleg);
  ASSERT_TRUE(b.summary.usable) << b.summary.message;
  for (int k = 0; k < 2; ++k)
    EXPECT_NEAR(a.parameters[k].value, b.parameters[k].value, 0.05 * a.parameters[k].std_error) << set[k].path;
}

}  // namespace
}  // namespace ringsim::inverse
