// The coupling facade: a uniform load leaves the ring round (elastic =
// rigid), and a cos 2φ load stepped with Newmark settles on the static
// deflection (quasi-static), which matches StaticDeflection on the modes kept.
#include <gtest/gtest.h>

#include <cmath>

#include "ring_test_util.hpp"
#include "ringsim/ring/elastic_ring.hpp"
#include "ringsim/ring/static_response.hpp"
#include "tolerance.hpp"

namespace ringsim::ring {
namespace {

using testing::kBore_m;
using testing::kGap_m;
using testing::SeedSection;

std::vector<double> Columns(int n) {
  std::vector<double> c(n);
  for (int k = 0; k < n; ++k) c[k] = (k + 0.5) * 2.0 * M_PI / n;
  return c;
}

RingStructureSpec Spec(RingIntegrator kind, double damping) {
  RingStructureSpec s;
  s.model = RingModel::kElastic;
  s.elements = 48;
  s.in_plane_modes = 12;
  s.out_of_plane_modes = 8;
  s.damping_ratio = damping;
  s.integrator = kind;
  return s;
}

TEST(ElasticRing, ZeroNetLoadLeavesTheRingRound) {
  // The net radial load after the h_m balance is zero: no deformation.
  const ElasticRing ring(SeedSection(), Spec(RingIntegrator::kNewmark, 0.02), kGap_m, kBore_m, {}, Columns(180), 1e-4);
  RingWorkspace ws = ring.MakeWorkspace();
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(180);
  ring.Start(zero, {}, {}, {}, &ws);
  for (int n = 0; n < 50; ++n) {
    ring.TrialStep(zero, {}, {}, {}, &ws);
    ws.Commit();
  }
  EXPECT_EQ(ws.w.cwiseAbs().maxCoeff(), 0.0);
  EXPECT_EQ(ws.beta.cwiseAbs().maxCoeff(), 0.0);
}

TEST(ElasticRing, DampedNewmarkSettlesOnTheQuasiStaticDeflection) {
  const int nc = 180;
  Eigen::VectorXd q(nc), a(nc);
  for (int k = 0; k < nc; ++k) {
    q(k) = 40.0 * std::cos(2.0 * Columns(nc)[k]);
    a(k) = 5.0 * std::sin(3.0 * Columns(nc)[k]);
  }
  const ElasticRing qs(SeedSection(), Spec(RingIntegrator::kQuasiStatic, 0.0), kGap_m, kBore_m, {}, Columns(nc), 1e-4);
  RingWorkspace s = qs.MakeWorkspace();
  qs.TrialStep(q, {}, a, {}, &s);
  // Quasi-static through the kept modes vs the full static FE solution.
  DistributedLoad load;
  load.radial_N_m = [](double phi) { return 40.0 * std::cos(2.0 * phi); };
  load.axial_N_m = [](double phi) { return 5.0 * std::sin(3.0 * phi); };
  const StaticResponse full = StaticDeflection(qs.model(), qs.modes(), load);
  const double w_scale = s.w.cwiseAbs().maxCoeff(), u_scale = s.u.cwiseAbs().maxCoeff();
  for (int k = 3; k < nc; k += 11) {
    EXPECT_NEAR(s.w(k), EvaluateField(qs.model().geometry, full.in_plane, Columns(nc)[k]).first, 1e-2 * w_scale);
    EXPECT_NEAR(s.u(k), EvaluateField(qs.model().geometry, full.out_of_plane, Columns(nc)[k]).first, 1e-2 * u_scale);
  }
  // Newmark with heavy damping, the load held: the same deflection at rest.
  const ElasticRing nm(SeedSection(), Spec(RingIntegrator::kNewmark, 0.5), kGap_m, kBore_m, {}, Columns(nc), 2e-4);
  RingWorkspace d = nm.MakeWorkspace();
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(nc);
  nm.Start(zero, {}, zero, {}, &d);
  for (int n = 0; n < 1000; ++n) {  // 0.2 s ≫ 1/(ξω) of the lowest mode (≈ 3.4 ms)
    nm.TrialStep(q, {}, a, {}, &d);
    d.Commit();
  }
  EXPECT_LT((d.w - s.w).cwiseAbs().maxCoeff(), 1e-6 * w_scale);
  EXPECT_LT((d.u - s.u).cwiseAbs().maxCoeff(), 1e-6 * u_scale);
}

}  // namespace
}  // namespace ringsim::ring
