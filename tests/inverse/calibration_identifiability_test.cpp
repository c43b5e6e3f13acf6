// What the data can and cannot tell: a joint fit over operating points
// separates parameters one trace cannot, priors and bounds act, a robust
// loss ignores outliers, and the finite-difference Jacobian is smooth.
#include <gtest/gtest.h>

#include <cmath>

#include "calibration_test_util.hpp"
#include "inverse/friction_model.hpp"

namespace ringsim::inverse {
namespace {

using testing::Free;
using testing::TwinDocument;
using testing::TwinTrace;

constexpr double kTrueNu40 = 59.99;  // oil.kinematic_viscosity_40C_cSt of the problem
constexpr double kTrueNu100 = 9.598;

// An operating point of a floating-liner rig: speed and a liner held at one
// temperature (a heated liner: TDC and BDC alike).
CalibrationTrace RigTrace(double speed_rpm, double liner_C, std::uint64_t seed) {
  io::ProblemDocument doc = TwinDocument(speed_rpm);
  // Barus: its pressure–viscosity coefficient is a constant of the file,
  // whereas Houpert's follows the viscosity–temperature slope and would let
  // one temperature see both viscosities.
  doc.SetLiteral("oil.viscosity_model", "\"barus\"");
  doc.SetNumber("liner.temperature_tdc_C", liner_C);
  doc.SetNumber("liner.temperature_bdc_C", liner_C);
  CalibrationTrace t = TwinTrace(doc, 0.2, seed);
  t.name += '_';  // built by appending: GCC 12 warns (-Wrestrict) on "lit" + string&&
  t.name += std::to_string(static_cast<int>(liner_C));
  t.name += 'C';
  return t;
}

ParameterSet ViscosityPair(const io::ProblemDocument& doc) {
  return ParameterSet({Free("oil.kinematic_viscosity_40C_cSt", 45.0, 10.0, 200.0, true),
                       Free("oil.kinematic_viscosity_100C_cSt", 12.0, 2.0, 40.0, true)},
                      doc);
}

// At one liner temperature the friction sees only ν(T): the viscosities at
// 40 and 100 °C trade off exactly. Three speeds at their own temperatures
// separate them.
TEST(CalibrationIdentifiability, JointFitSeparatesWhatOneTraceCannot) {
  const std::vector<CalibrationTrace> one{RigTrace(1500, 90, 3)};
  const CalibrationResult single = Calibrate(ViscosityPair(one[0].problem), one, CalibrationOptions{});
  // 90 °C is near 100 °C: ν(90 °C) fixes ν100 roughly, ν40 not at all.
  EXPECT_FALSE(single.parameters[0].identifiable) << single.parameters[0].value;
  EXPECT_TRUE(std::isnan(single.parameters[0].std_error));
  ASSERT_FALSE(single.warnings.empty());
  EXPECT_NE(single.warnings[0].find("not identifiable"), std::string::npos) << single.warnings[0];
  EXPECT_NE(single.warnings[0].find("oil.kinematic_viscosity_40C_cSt"), std::string::npos);
  ASSERT_EQ(single.singular_values.size(), 2u);
  const double single_ratio = single.singular_values[1] / single.singular_values[0];

  const std::vector<CalibrationTrace> three{RigTrace(1000, 60, 4), RigTrace(1500, 90, 5),
                                            RigTrace(2000, 120, 6)};
  const CalibrationResult joint = Calibrate(ViscosityPair(three[0].problem), three, CalibrationOptions{});
  ASSERT_TRUE(joint.summary.usable);
  const double truths[] = {kTrueNu40, kTrueNu100};
  for (int k = 0; k < 2; ++k) {
    const ParameterEstimate& e = joint.parameters[k];
    EXPECT_TRUE(e.identifiable) << e.name;
    EXPECT_LT(std::abs(e.value - truths[k]), 2.0 * e.std_error) << e.name << " " << e.value << " ± " << e.std_error;
  }
  EXPECT_LT(std::abs(joint.correlation(0, 1)), 0.99) << joint.correlation;
  // The weak direction is several times better seen by the joint fit.
  EXPECT_GT(joint.singular_values[1] / joint.singular_values[0], 5.0 * single_ratio);
}

TEST(CalibrationIdentifiability, BoundsAreRespected) {
  const io::ProblemDocument truth = TwinDocument();
  // The truth (12 N) lies above the upper bound: the fit must stop there.
  ParameterSet set({Free("ring.tangential_tension_N", 8.0, 5.0, 10.0)}, truth);
  const CalibrationResult r = Calibrate(set, {TwinTrace(truth, 0.2, 8)}, CalibrationOptions{});
  EXPECT_LE(r.parameters[0].value, 10.0);
  EXPECT_NEAR(r.parameters[0].value, 10.0, 1e-6);
  EXPECT_TRUE(r.parameters[0].at_bound);
  bool warned = false;
  for (const auto& w : r.warnings) warned = warned || w.find("ended at a bound") != std::string::npos;
  EXPECT_TRUE(warned);
}

// τ0 and ς act through nearly proportional Greenwood–Tripp integrals; with
// a prior on τ0 the data fix ς and the prior fixes τ0.
TEST(CalibrationIdentifiability, APriorPullsAnUnidentifiableParameterToItsMean) {
  const io::ProblemDocument truth = TwinDocument();
  FreeParameter tau0 = Free("contact.eyring_stress_MPa", 3.0, 0.1, 20.0, true);
  tau0.prior = GaussianPrior{2.5, 0.1};
  ParameterSet set({Free("contact.boundary_shear_coefficient", 0.2, 0.01, 1.0), tau0}, truth);
  const CalibrationResult r = Calibrate(set, {TwinTrace(truth, 0.2, 9)}, CalibrationOptions{});
  ASSERT_TRUE(r.summary.usable);
  EXPECT_NEAR(r.parameters[1].value, 2.5, 0.1);
  EXPECT_TRUE(r.parameters[1].identifiable);  // through the prior
  // Without the prior the pair is flagged.
  ParameterSet free_pair({Free("contact.boundary_shear_coefficient", 0.2, 0.01, 1.0),
                          Free("contact.eyring_stress_MPa", 3.0, 0.1, 20.0, true)},
                         truth);
  CalibrationOptions few;  // LM wanders along the valley; its direction shows early
  few.max_iterations = 8;
  const CalibrationResult q = Calibrate(free_pair, {TwinTrace(truth, 0.2, 9)}, few);
  EXPECT_FALSE(q.parameters[1].identifiable && q.parameters[0].identifiable);
}

TEST(CalibrationIdentifiability, RobustLossIgnoresInjectedOutliers) {
  const io::ProblemDocument truth = TwinDocument();
  CalibrationTrace trace = TwinTrace(truth, 0.2, 10);
  for (std::size_t j = 7; j < trace.measured.friction_N.size(); j += 17) trace.measured.friction_N[j] += 8.0;  // 40σ
  ParameterSet set({Free("ring.tangential_tension_N", 9.0, 2.0, 40.0)}, truth);
  CalibrationOptions plain;
  CalibrationOptions robust;
  robust.loss = RobustLoss::kCauchy;
  robust.loss_scale = 3.0;
  const CalibrationResult a = Calibrate(set, {trace}, plain);
  const CalibrationResult b = Calibrate(set, {trace}, robust);
  EXPECT_LT(std::abs(b.parameters[0].value - 12.0), 2.0 * b.parameters[0].std_error)
      << b.parameters[0].value << " ± " << b.parameters[0].std_error;
  EXPECT_GT(std::abs(a.parameters[0].value - 12.0), std::abs(b.parameters[0].value - 12.0));
}

// The Jacobian comes from converged simulations: halving the difference
// step changes it by far less than its size. What remains (≲ 1 % on this
// grid, a few % on finer ones) is the Swift–Stieber reformation front moving
// from node to node, the one place the discretised friction still jumps
// (docs/theory.md, viscous friction).
TEST(CalibrationIdentifiability, FiniteDifferenceJacobianIsSmooth) {
  const io::ProblemDocument truth = TwinDocument();
  const std::vector<CalibrationTrace> traces{TwinTrace(truth, 0.2, 1)};
  ParameterSet set({Free("contact.boundary_shear_coefficient", 0.3038, 0.01, 1.0),
                    Free("ring.tangential_tension_N", 12.0, 2.0, 40.0),
                    Free("oil.cross_beta", 2e-6, 1e-8, 1e-4, true)},
                   truth);
  CalibrationOptions coarse, fine;
  fine.difference_step = 0.5 * coarse.difference_step;
  detail::FrictionModel a(set, traces, coarse), b(set, traces, fine);
  const std::vector<double> x = set.ToInternal(set.initial_values());
  ASSERT_TRUE(a.Ensure(x.data(), true));
  ASSERT_TRUE(b.Ensure(x.data(), true));
  for (std::size_t k = 0; k < set.size(); ++k) {
    const auto& da = a.derivative(0, k).values();
    const auto& db = b.derivative(0, k).values();
    double diff2 = 0.0, norm2 = 0.0;
    for (std::size_t i = 0; i < da.size(); ++i) {
      diff2 += (da[i] - db[i]) * (da[i] - db[i]);
      norm2 += da[i] * da[i];
    }
    EXPECT_LT(std::sqrt(diff2 / norm2), 0.02) << set[k].path;
  }
}

}  // namespace
}  // namespace ringsim::inverse
