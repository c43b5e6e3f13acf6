// Static correction of the truncated in-plane modes (ModalBasis with
// static_correction; docs/theory.md, "Static correction of the truncated
// modes"): the residual shapes give the quasi-static answer of the modes not
// kept, against the closed ring's closed form and the split ring's full FE
// static deflection (StaticDeflection: every flexible mode).
#include <gtest/gtest.h>

#include <cmath>

#include "ring_test_util.hpp"
#include "ringsim/ring/modal_basis.hpp"
#include "ringsim/ring/modal_integrator.hpp"
#include "ringsim/ring/static_response.hpp"
#include "tolerance.hpp"

namespace ringsim::ring {
namespace {

using testing::kBore_m;
using testing::SeedSection;

std::vector<double> UniformColumns(int n) {
  std::vector<double> c(n);
  for (int k = 0; k < n; ++k) c[k] = (k + 0.5) * 2.0 * M_PI / n;
  return c;
}

/// w at the columns under column loads q_r, every entry static (ζ = Q/ω²).
Eigen::VectorXd StaticW(const ModalBasis& b, const Eigen::VectorXd& q) {
  Eigen::VectorXd Q(b.size()), w(b.columns());
  b.Project(q, {}, {}, {}, &Q);
  b.Reconstruct(Q.cwiseQuotient(b.omega_rad_s().cwiseAbs2()), &w, nullptr, nullptr, nullptr);
  return w;
}

TEST(StaticCorrection, ClosedRingAnswersALoadNoKeptModeSees) {
  // Kept: the pairs n = 2, 3 (4 flexible modes). A cos 6φ load is orthogonal
  // to them: the kept modes alone do not move; with the static correction
  // the ring deflects by the closed form w_6 = q R⁴/(EI (6² − 1)²).
  const SectionProperties s = SeedSection();
  const RingModes modes = ComputeModes(AssembleRing(s, testing::Closed(72)));
  const ModalBasis plain(modes, 4, 0, UniformColumns(180));
  const ModalBasis corrected(modes, 4, 0, UniformColumns(180), false, true);
  EXPECT_EQ(plain.residual_shapes(), 0);
  ASSERT_GT(corrected.residual_shapes(), 0);
  EXPECT_EQ(corrected.in_plane_count(), 4 + corrected.residual_shapes());
  for (int j = 0; j < corrected.size(); ++j) EXPECT_EQ(corrected.quasi_static()[j], j >= 4 ? 1 : 0) << j;
  Eigen::VectorXd q(180);
  for (int k = 0; k < 180; ++k) q(k) = 50.0 * std::cos(6 * plain.columns_rad()[k]);
  const double EI = s.youngs_modulus_Pa * s.in_plane_inertia_m4;
  const double w6 = 50.0 * std::pow(s.radius_m, 4) / (EI * 35.0 * 35.0);
  const Eigen::VectorXd w_plain = StaticW(plain, q), w = StaticW(corrected, q);
  EXPECT_LT(w_plain.cwiseAbs().maxCoeff(), 1e-6 * w6);
  for (int k = 0; k < 180; k += 5) EXPECT_TOL_NEAR(w(k), w6 * std::cos(6 * plain.columns_rad()[k]), 0.0, 3e-3 * w6);
}

TEST(StaticCorrection, SplitRingEndLoadMatchesEveryFlexibleMode) {
  // A load concentrated next to one free end (a Gaussian 0.06 rad wide,
  // 0.15 rad from the gap centre), sampled at 360 columns: 20 kept modes
  // miss micrometres of the end's deflection (films there are tens of nm);
  // the static correction gives the answer of every flexible mode of the FE
  // model (all 20 + residual shapes within kResidualShapeTolerance), and
  // that answer is the full FE static deflection (StaticDeflection, exact
  // load integration) up to the columns' quadrature of the load.
  const RingFeModel model = AssembleRing(SeedSection(), SplitRingGeometry(0.15e-3, kBore_m, 80));
  const RingModes modes = ComputeModes(model);
  const auto load = [](double phi) { return 2e4 * std::exp(-std::pow((phi - 0.15) / 0.06, 2)); };
  const std::vector<double> columns = UniformColumns(360);
  const ModalBasis plain(modes, 20, 0, columns);
  const ModalBasis corrected(modes, 20, 0, columns, false, true);
  const ModalBasis every(modes, modes.in_plane.flexible(), 0, columns);
  Eigen::VectorXd q(360);
  for (int k = 0; k < 360; ++k) q(k) = load(columns[k]);
  const Eigen::VectorXd w_plain = StaticW(plain, q), w = StaticW(corrected, q), w_every = StaticW(every, q);
  const double miss = (w_plain - w_every).cwiseAbs().maxCoeff(), err = (w - w_every).cwiseAbs().maxCoeff();
  EXPECT_GT(miss, 1e-6);  // m: what 20 modes leave out at the end
  EXPECT_LT(err, 2e-3 * miss);
  EXPECT_LT(corrected.residual_shapes(), every.in_plane_count() - 20);  // fewer shapes than modes left out
  DistributedLoad d;
  d.radial_N_m = load;
  const StaticResponse full = StaticDeflection(model, modes, d);
  double quadrature = 0.0, scale = 0.0;
  for (int k = 0; k < 360; ++k) {
    const double exact = EvaluateField(model.geometry, full.in_plane, columns[k]).first;
    scale = std::max(scale, std::abs(exact));
    quadrature = std::max(quadrature, std::abs(w_every(k) - exact));
  }
  EXPECT_LT(quadrature, 1e-4 * scale);
  std::printf("end load: 20 modes miss %.3g um, the static correction (%d shapes) %.3g um; the columns' "
              "quadrature %.3g um of max |w| %.4g um\n",
              miss * 1e6, corrected.residual_shapes(), err * 1e6, quadrature * 1e6, scale * 1e6);
}

TEST(StaticCorrection, ClosedRingRollsUnderAUniformMomentWithFewOutOfPlaneModes) {
  // The uniform roll β = m R²/(E I_r) is a stiff mode (about the 11th
  // flexible out-of-plane one): 4 kept modes miss it entirely, the static
  // correction gives it at every column (tests/cycle/twist_test.cpp has it
  // with 40 kept modes).
  const SectionProperties s = SeedSection();
  const RingModes modes = ComputeModes(AssembleRing(s, testing::Closed(48)));
  const ModalBasis plain(modes, 0, 4, UniformColumns(72));
  const ModalBasis corrected(modes, 0, 4, UniformColumns(72), false, true);
  ASSERT_GT(corrected.residual_shapes(), 0);
  EXPECT_EQ(corrected.in_plane_count(), 0);
  const Eigen::VectorXd m = Eigen::VectorXd::Constant(72, 1.0);  // N·m/m along +β
  const auto twist = [&](const ModalBasis& b) {
    Eigen::VectorXd Q(b.size()), beta(72);
    b.Project({}, {}, {}, m, &Q);
    b.Reconstruct(Q.cwiseQuotient(b.omega_rad_s().cwiseAbs2()), nullptr, nullptr, nullptr, &beta);
    return beta;
  };
  const double expected = s.radius_m * s.radius_m / (s.youngs_modulus_Pa * s.out_of_plane_inertia_m4);
  EXPECT_LT(twist(plain).cwiseAbs().maxCoeff(), 1e-6 * expected);
  const Eigen::VectorXd beta = twist(corrected);
  EXPECT_NEAR(beta.minCoeff(), expected, 1e-3 * expected);
  EXPECT_NEAR(beta.maxCoeff(), expected, 1e-3 * expected);
}

TEST(StaticCorrection, IntegratorStepsResidualShapesQuasiStatically) {
  // Newmark for a flagged entry: ζ_{n+1} = Q_{n+1}/ω², compliance 1/ω².
  Eigen::VectorXd omega(2);
  omega << 100.0, 5e4;
  const ModalIntegrator plain(omega, 0.02, RingIntegrator::kNewmark);
  ModalIntegrator flagged(omega, 0.02, RingIntegrator::kNewmark, {0, 1});
  flagged.SetTimeStep(1e-4);
  ModalState from, to;
  from.Resize(2);
  to.Resize(2);
  Eigen::VectorXd Q(2);
  Q << 3.0, 7.0;
  flagged.Start(Q, &from);
  EXPECT_DOUBLE_EQ(from.q(1), 7.0 / (5e4 * 5e4));
  Q << 4.0, 9.0;
  flagged.Step(from, Q, &to);
  EXPECT_DOUBLE_EQ(to.q(1), 9.0 / (5e4 * 5e4));
  EXPECT_DOUBLE_EQ(flagged.compliance()(1), 1.0 / (5e4 * 5e4));
  EXPECT_NE(to.q(0), 4.0 / 1e4);  // the other entry is dynamic
  EXPECT_THROW(ModalIntegrator(omega, 0.02, RingIntegrator::kNewmark, {1}), std::invalid_argument);
  (void)plain;
}

}  // namespace
}  // namespace ringsim::ring
