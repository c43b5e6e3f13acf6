// The complete (closed) ring against the closed forms of SPEC §6.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "ring_test_util.hpp"
#include "ringsim/ring/static_response.hpp"
#include "tolerance.hpp"

namespace ringsim::ring {
namespace {

using testing::Closed;
using testing::SeedSection;

class ClosedRing : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    model_ = new RingFeModel(AssembleRing(SeedSection(), Closed(72)));
    modes_ = new RingModes(ComputeModes(*model_));
  }
  static void TearDownTestSuite() {
    delete modes_;
    delete model_;
  }
  // Mode pair of order n: flexible modes 2(n−2), 2(n−2)+1 (n = 2, 3, … in order).
  static double Omega(const FamilyModes& f, int n, int member) { return f.OmegaRadS(f.rigid + 2 * (n - 2) + member); }
  static RingFeModel* model_;
  static RingModes* modes_;
};
RingFeModel* ClosedRing::model_ = nullptr;
RingModes* ClosedRing::modes_ = nullptr;

TEST_F(ClosedRing, HasThreeRigidBodyModesPerFamily) {
  EXPECT_EQ(modes_->in_plane.rigid, 3);
  EXPECT_EQ(modes_->out_of_plane.rigid, 3);
  EXPECT_EQ(modes_->in_plane.size(), 4 * 72);
  EXPECT_LT(modes_->in_plane.rigid_residual, 1e-6);
  EXPECT_LT(modes_->out_of_plane.rigid_residual, 1e-6);
  EXPECT_GT(modes_->in_plane.omega2(3), 1e3 * modes_->in_plane.rigid_residual * SeedSection().InPlaneScale());
}

// The rigid subspace holds the exact rigid motions: in-plane translation
// (w, v) = (cos φ, −sin φ), out-of-plane tilt (u, β) = (R sin φ, −sin φ).
TEST_F(ClosedRing, RigidSubspaceHoldsTheExactRigidMotions) {
  const RingGeometry& g = model_->geometry;
  const double R = model_->section.radius_m;
  auto residual = [](const FamilyModes& f, const Eigen::MatrixXd& M, const Eigen::VectorXd& x) {
    const auto rigid = f.shapes.leftCols(f.rigid);
    const Eigen::VectorXd r = x - rigid * (rigid.transpose() * (M * x));
    return std::sqrt(r.dot(M * r) / x.dot(M * x));
  };
  Eigen::VectorXd tx(model_->dofs()), tilt(model_->dofs());
  for (int i = 0; i < g.nodes(); ++i) {
    const double phi = g.start_rad() + i * g.span_rad() / g.elements;
    tx.segment<4>(4 * i) << std::cos(phi), -std::sin(phi), -std::sin(phi), -std::cos(phi);
    tilt.segment<4>(4 * i) << R * std::sin(phi), R * std::cos(phi), -std::sin(phi), -std::cos(phi);
  }
  EXPECT_LT(residual(modes_->in_plane, model_->in_plane_mass, tx), 1e-6);
  EXPECT_LT(residual(modes_->out_of_plane, model_->out_of_plane_mass, tilt), 1e-6);
  // A strained shape is not in it: uniform twist β = 1 (the ring turning inside out).
  Eigen::VectorXd twist = Eigen::VectorXd::Zero(model_->dofs());
  for (int i = 0; i < g.nodes(); ++i) twist(4 * i + 2) = 1.0;
  EXPECT_GT(residual(modes_->out_of_plane, model_->out_of_plane_mass, twist), 0.5);
}

TEST_F(ClosedRing, InPlaneFlexuralFrequenciesMatchTheClosedForm) {
  const SectionProperties s = SeedSection();
  for (int n = 2; n <= 6; ++n) {
    const double exact = testing::InPlaneExact(s, n), inext = testing::InPlaneInextensible(s, n);
    for (int m = 0; m < 2; ++m) {  // each order is a degenerate pair (cos, sin)
      const double fe = Omega(modes_->in_plane, n, m);
      std::printf("in-plane n=%d: FE %.6f Hz, inextensible %.6f Hz (%+.4f %%), extensible %+.2e\n", n,
                  fe / (2 * M_PI), inext / (2 * M_PI), 100 * (fe / inext - 1), fe / exact - 1);
      EXPECT_REL_NEAR(fe, inext, 5e-3) << "n = " << n;  // SPEC §6, the 0.5 %
      EXPECT_REL_NEAR(fe, exact, 1e-4) << "n = " << n;  // same energies: discretisation only, O(h⁴)
    }
  }
}

TEST_F(ClosedRing, OutOfPlaneFrequenciesMatchTheClosedForm) {
  const SectionProperties s = SeedSection();
  for (int n = 2; n <= 6; ++n) {
    const double exact = testing::OutOfPlaneExact(s, n), blevins = testing::OutOfPlaneBlevins(s, n);
    for (int m = 0; m < 2; ++m) {
      const double fe = Omega(modes_->out_of_plane, n, m);
      std::printf("out-of-plane n=%d: FE %.6f Hz, Blevins %.6f Hz (%+.4f %%), with twist inertia %+.2e\n", n,
                  fe / (2 * M_PI), blevins / (2 * M_PI), 100 * (fe / blevins - 1), fe / exact - 1);
      EXPECT_REL_NEAR(fe, blevins, 5e-3) << "n = " << n;
      EXPECT_REL_NEAR(fe, exact, 1e-4) << "n = " << n;
    }
  }
}

TEST_F(ClosedRing, StaticResponseToACosineRadialLoad) {
  const SectionProperties s = SeedSection();
  const double EI = s.youngs_modulus_Pa * s.in_plane_inertia_m4, R = s.radius_m;
  const double q = 100.0;  // N/m
  for (int n = 2; n <= 8; ++n) {
    DistributedLoad load;
    load.radial_N_m = [n, q](double phi) { return q * std::cos(n * phi); };
    const StaticResponse r = StaticDeflection(*model_, *modes_, load);
    const double expected = q * std::pow(R, 4) / (EI * (n * n - 1.0) * (n * n - 1.0));
    // The closed form is inextensible; the FE ring stretches: w_n(1 + EI/(EA R²)).
    const double stretch = 1.0 + s.in_plane_inertia_m4 / (s.area_m2 * R * R);
    for (double phi : {0.0, 0.3, 1.7, 4.0}) {
      const double w = EvaluateField(model_->geometry, r.in_plane, phi).first;
      EXPECT_TOL_NEAR(w, expected * stretch * std::cos(n * phi), 1e-3, 1e-3 * expected) << "n = " << n;
      EXPECT_TOL_NEAR(w, expected * std::cos(n * phi), 2e-3, 2e-3 * expected) << "n = " << n;
    }
    EXPECT_LT(r.out_of_plane.cwiseAbs().maxCoeff(), 1e-30);
  }
}

TEST_F(ClosedRing, StaticResponseToACosineAxialLoad) {
  // Out of plane, q_a = q cos nφ: u_n = q R⁴ (n² + EI/GJ)/(EI n²(n²−1)²) (static limit of the Blevins form).
  const SectionProperties s = SeedSection();
  const double EI = s.youngs_modulus_Pa * s.out_of_plane_inertia_m4, R = s.radius_m;
  const double ratio = EI / (s.shear_modulus_Pa * s.torsion_constant_m4);
  const double q = 10.0;
  for (int n = 2; n <= 6; ++n) {
    DistributedLoad load;
    load.axial_N_m = [n, q](double phi) { return q * std::cos(n * phi); };
    const StaticResponse r = StaticDeflection(*model_, *modes_, load);
    const double n2 = n * n;
    const double expected = q * std::pow(R, 4) * (n2 + ratio) / (EI * n2 * (n2 - 1) * (n2 - 1));
    EXPECT_TOL_NEAR(EvaluateField(model_->geometry, r.out_of_plane, 0.4).first, expected * std::cos(n * 0.4), 1e-4,
                    1e-4 * expected);
  }
}

}  // namespace
}  // namespace ringsim::ring
