// Conformability to a distorted bore (ConformToBore) against the closed-ring
// closed form q_n = a_n EI (n²−1)²/R⁴, and the round-bore limit.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "ring_test_util.hpp"
#include "ringsim/ring/bore.hpp"
#include "tolerance.hpp"

namespace ringsim::ring {
namespace {

using testing::kBore_m;
using testing::SeedSection;

double Required(const SectionProperties& s, int n, double a) {
  return a * s.youngs_modulus_Pa * s.in_plane_inertia_m4 * (n * n - 1.0) * (n * n - 1.0) / std::pow(s.radius_m, 4);
}

BoreShape Order(int n, double a) {
  BoreShape b;
  b.cos_m.assign(n - 1, 0.0);
  b.cos_m[n - 2] = a;
  return b;
}

TEST(Conformity, ClosedRingConformsFullyAboveTheClosedFormPressure) {
  const SectionProperties s = SeedSection();
  const RingFeModel model = AssembleRing(s, testing::Closed(72));
  for (int n = 2; n <= 5; ++n) {
    const double a = 2e-6;
    const double qn = Required(s, n, a);
    const ConformityResult r = ConformToBore(model, Order(n, a), 1.05 * qn);
    ASSERT_TRUE(r.converged);
    EXPECT_EQ(r.contact_fraction, 1.0) << "n = " << n;
    for (std::size_t i = 0; i < r.node_phi_rad.size(); i += 5) {
      const double phi = r.node_phi_rad[i];
      // Contact pressure q_0 − q_n cos nφ; the ring follows the bore.
      EXPECT_TOL_NEAR(r.contact_N_m[i], 1.05 * qn - qn * std::cos(n * phi), 0.0, 2e-3 * qn) << "n = " << n;
      EXPECT_NEAR(EvaluateField(model.geometry, r.in_plane, phi).first, a * std::cos(n * phi), 1e-3 * a);
    }
  }
}

TEST(Conformity, ClosedRingLiftsOffBelowTheClosedFormPressure) {
  const SectionProperties s = SeedSection();
  const RingFeModel model = AssembleRing(s, testing::Closed(72));
  const int n = 3;
  const double a = 2e-6, qn = Required(s, n, a);
  const ConformityResult r = ConformToBore(model, Order(n, a), 0.8 * qn);
  ASSERT_TRUE(r.converged);
  EXPECT_LT(r.contact_fraction, 1.0);
  EXPECT_GT(r.contact_fraction, 0.3);
  // It lifts off where the bore bulges outward (cos 3φ = 1): a clearance opens there.
  EXPECT_GT(BoreClearance_m(model.geometry, Order(n, a), r.in_plane, 0.0), 1e-3 * a);
  EXPECT_LT(std::abs(BoreClearance_m(model.geometry, Order(n, a), r.in_plane, M_PI / 3)), 1e-3 * a);
  for (double p : r.contact_N_m) EXPECT_GE(p, 0.0);
}

TEST(Conformity, SplitRingInARoundBoreStaysRound) {
  // Uniform load, round bore: the elastic ring is the rigid ring (clearance 0).
  const RingFeModel model = AssembleRing(SeedSection(), SplitRingGeometry(0.15e-3, kBore_m, 72));
  const double q0 = 270.0;  // ≈ 2F_t/D for F_t = 12 N
  const ConformityResult r = ConformToBore(model, BoreShape{}, q0);
  ASSERT_TRUE(r.converged);
  EXPECT_EQ(r.contact_fraction, 1.0);
  for (double phi = 0.0; phi < 2 * M_PI; phi += 0.1)
    EXPECT_NEAR(BoreClearance_m(model.geometry, BoreShape{}, r.in_plane, phi), 0.0, 1e-9);  // penetration q_0/k_c ≈ 1.4e-10 m
  for (double p : r.contact_N_m) EXPECT_REL_NEAR(p, q0, 1e-3);
}

TEST(Conformity, SplitRingConformsPartiallyToALargeOvality) {
  // An ovality far beyond what the tension can bend the ring to: the ring
  // touches only part of the bore, and a clearance of the order of a_2 opens.
  const SectionProperties s = SeedSection();
  const RingFeModel model = AssembleRing(s, SplitRingGeometry(0.15e-3, kBore_m, 72));
  const double a = 20e-6;
  const ConformityResult r = ConformToBore(model, Order(2, a), 0.2 * Required(s, 2, a));
  ASSERT_TRUE(r.converged);
  EXPECT_LT(r.contact_fraction, 0.9);
  double worst = 0.0;
  for (double phi = 0.0; phi < 2 * M_PI; phi += 0.05)
    worst = std::max(worst, BoreClearance_m(model.geometry, Order(2, a), r.in_plane, phi));
  EXPECT_GT(worst, 0.1 * a);
  EXPECT_LT(worst, 2.0 * a);
}

TEST(Conformity, RejectsBadInput) {
  const RingFeModel model = AssembleRing(SeedSection(), testing::Closed(24));
  EXPECT_THROW(ConformToBore(model, BoreShape{}, 0.0), std::invalid_argument);
  ConformityOptions o;
  o.penalty_factor = 1.0;
  EXPECT_THROW(ConformToBore(model, BoreShape{}, 1.0, o), std::invalid_argument);
}

}  // namespace
}  // namespace ringsim::ring
