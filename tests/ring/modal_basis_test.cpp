// Projection of column loads onto the kept modes and reconstruction at the
// columns (ModalBasis), against the nodal FE and the closed-ring closed form.
#include <gtest/gtest.h>

#include <cmath>

#include "ring_test_util.hpp"
#include "ringsim/ring/modal_basis.hpp"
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

TEST(ColumnLengths, CoverTheArcAndSkipTheGap) {
  const RingGeometry g = SplitRingGeometry(0.15e-3, kBore_m, 72);
  const double R = 0.04;
  for (int n : {7, 180}) {
    const Eigen::VectorXd l = ColumnLengths(g, R, UniformColumns(n));
    EXPECT_REL_NEAR(l.sum(), R * (2 * M_PI - g.gap_rad), 1e-12);
  }
  // A column centred on the gap: its cell loses the gap.
  const Eigen::VectorXd l = ColumnLengths(g, R, {0.0, M_PI});
  EXPECT_REL_NEAR(l(0), R * (M_PI - g.gap_rad), 1e-12);
  EXPECT_REL_NEAR(l(1), R * M_PI, 1e-12);
  EXPECT_THROW(ColumnLengths(g, R, {1.0, 0.5}), std::invalid_argument);
  EXPECT_THROW(ColumnLengths(g, R, {0.0, 7.0}), std::invalid_argument);
}

class Basis : public ::testing::Test {
 protected:
  void SetUp() override {
    model_ = AssembleRing(SeedSection(), SplitRingGeometry(0.15e-3, kBore_m, 72));
    modes_ = ComputeModes(model_);
  }
  RingFeModel model_;
  RingModes modes_;
};

TEST_F(Basis, ReconstructsTheNodalShapes) {
  const ModalBasis b(modes_, 10, 10, UniformColumns(180));
  ASSERT_EQ(b.size(), 20);
  ASSERT_EQ(b.in_plane_count(), 10);
  Eigen::VectorXd zeta = Eigen::VectorXd::Zero(20), w(180), v(180), u(180), beta(180);
  zeta(3) = 1.0;   // in-plane flexible mode 4
  zeta(14) = 1.0;  // out-of-plane flexible mode 5
  b.Reconstruct(zeta, &w, &v, &u, &beta);
  for (int k : {0, 17, 90, 179}) {
    const double phi = b.columns_rad()[k];
    const FieldValue in = EvaluateField(modes_.geometry, modes_.in_plane.shapes.col(3 + 3), phi);
    const FieldValue out = EvaluateField(modes_.geometry, modes_.out_of_plane.shapes.col(3 + 4), phi);
    EXPECT_DOUBLE_EQ(w(k), in.first);
    EXPECT_DOUBLE_EQ(v(k), in.second);
    EXPECT_DOUBLE_EQ(u(k), out.first);
    EXPECT_DOUBLE_EQ(beta(k), out.second);
  }
  EXPECT_REL_NEAR(b.omega_rad_s()(3), modes_.in_plane.OmegaRadS(6), 1e-15);
  EXPECT_THROW(ModalBasis(modes_, 290, 0, UniformColumns(10)), std::invalid_argument);
}

TEST_F(Basis, ProjectsInertiaLoadsToUnitModalForces) {
  // q = ρA·(w_j, v_j): Q_k = ∫ρA(w_j w_k + v_j v_k) ds = δ_jk (mass-normalised),
  // up to the column quadrature (midpoint rule, 720 columns).
  const int nc = 720;
  const ModalBasis b(modes_, 6, 6, UniformColumns(nc));
  const SectionProperties& s = modes_.section;
  const double rhoA = s.density_kg_m3 * s.area_m2, rhoIp = s.density_kg_m3 * s.polar_inertia_m4;
  Eigen::VectorXd Q(12);
  b.Project(rhoA * b.w().col(2), rhoA * b.v().col(2), {}, {}, &Q);
  for (int k = 0; k < 12; ++k) EXPECT_NEAR(Q(k), k == 2 ? 1.0 : 0.0, 2e-4) << k;
  b.Project({}, {}, rhoA * b.u().col(4), rhoIp * b.beta().col(4), &Q);
  for (int k = 0; k < 12; ++k) EXPECT_NEAR(Q(k), k == 6 + 4 ? 1.0 : 0.0, 2e-4) << k;
}

TEST(ClosedRingBasis, StaticCosineLoadThroughTheBasisMatchesTheClosedForm) {
  // The closed-ring pair n = 3 is flexible modes 2, 3: q_r = q cos 3φ at 180
  // columns, ζ = Q/ω², w back at the columns: w_3 = q R⁴/(EI·64).
  const SectionProperties s = SeedSection();
  const RingModes modes = ComputeModes(AssembleRing(s, testing::Closed(72)));
  const ModalBasis b(modes, 8, 0, UniformColumns(180));
  Eigen::VectorXd q(180), Q(8), w(180);
  for (int k = 0; k < 180; ++k) q(k) = 50.0 * std::cos(3 * b.columns_rad()[k]);
  b.Project(q, {}, {}, {}, &Q);
  const Eigen::VectorXd zeta = Q.cwiseQuotient(b.omega_rad_s().cwiseAbs2());
  b.Reconstruct(zeta, &w, nullptr, nullptr, nullptr);
  const double EI = s.youngs_modulus_Pa * s.in_plane_inertia_m4;
  const double w3 = 50.0 * std::pow(s.radius_m, 4) / (EI * 64.0);
  for (int k = 0; k < 180; k += 7) EXPECT_TOL_NEAR(w(k), w3 * std::cos(3 * b.columns_rad()[k]), 2e-3, 2e-3 * w3);
}

}  // namespace
}  // namespace ringsim::ring
