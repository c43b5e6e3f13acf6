// The tabulated face-integrated asperity load reproduces the node sums
// (SPEC §5, seed Eq. 22 integrated over a parabolic face).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "ringsim/contact/face_asperity_load.hpp"
#include "tolerance.hpp"

namespace ringsim::contact {
namespace {

/// A 10 µm barrel on a 1.2 mm face, `n` nodes, trapezoid weights.
FaceAsperityLoad Face(const AsperityModel& model, int n) {
  const double b = 1.2e-3, dx = b / (n - 1);
  std::vector<double> s(n), w(n, dx);
  for (int i = 0; i < n; ++i) {
    const double x = -0.5 * b + i * dx;
    s[i] = 10e-6 * (x / (0.5 * b)) * (x / (0.5 * b));
  }
  w.front() = w.back() = 0.5 * dx;
  return FaceAsperityLoad(model, s, w);
}

TEST(FaceAsperityLoad, TableReproducesTheNodeSums) {
  const AsperityModel model{ContactSpec{}};
  const double sigma = model.sigma_m();
  for (int n : {5, 50, 200, 801}) {
    const FaceAsperityLoad face = Face(model, n);
    ASSERT_TRUE(face.tabulated());
    for (double lambda = 0.013; lambda < 8.0; lambda += 0.0917) {
      double w, s, w_ref, s_ref;
      face.Evaluate(lambda * sigma, &w, &s);
      face.Sum(lambda * sigma, 12.0 * sigma, &w_ref, &s_ref);
      EXPECT_REL_NEAR(w, w_ref, 1e-12) << n << " " << lambda;
      EXPECT_REL_NEAR(s, s_ref, 1e-12) << n << " " << lambda;
      // The solver's own cutoff (8σ) drops only what is negligible.
      face.Sum(lambda * sigma, model.negligible_contact_film_m(), &w_ref, &s_ref);
      EXPECT_TOL_NEAR(w, w_ref, 1e-12, 1e-12 * model.Pressure_Pa(0.0) * 1e-3);
    }
    double w, s;
    face.Evaluate(8.5 * sigma, &w, &s);
    EXPECT_EQ(w, 0.0);
    EXPECT_EQ(s, 0.0);
  }
}

TEST(FaceAsperityLoad, AreaTableMatchesTheExactAreaFraction) {
  // The friction's A_e/A per node (π²(ζκσ)² F_2 with the exact F_2) to
  // 1e-12 relative over the tabulated λ ∈ [0, 8]; beyond, the model's own.
  const AsperityModel model{ContactSpec{}};
  const double sigma = model.sigma_m();
  const FaceAsperityLoad face = Face(model, 50);
  ASSERT_TRUE(face.area_tabulated());
  double worst = 0.0;
  for (double lambda = 0.0; lambda <= 8.0; lambda += 0.00731) {
    const double exact = model.AreaFraction(lambda * sigma);
    const double table = face.AreaFraction(lambda * sigma);
    worst = std::max(worst, std::abs(table / exact - 1.0));
    EXPECT_REL_NEAR(table, exact, 1e-12) << lambda;
  }
  std::printf("area table: worst relative error %.2e on [0, 8]\n", worst);
  EXPECT_EQ(face.AreaFraction(9.0 * sigma), model.AreaFraction(9.0 * sigma));
  EXPECT_EQ(face.AreaFraction(8.0 * sigma), face.AreaFraction(8.0 * sigma));
  // Seed polynomials (clamped at their root, a kink) are evaluated.
  ContactSpec spec;
  spec.functions = GtFunctions::kSeedPolynomial;
  const AsperityModel seed(spec);
  const FaceAsperityLoad seed_face = Face(seed, 50);
  EXPECT_FALSE(seed_face.area_tabulated());
  EXPECT_EQ(seed_face.AreaFraction(0.3 * sigma), seed.AreaFraction(0.3 * sigma));
}

TEST(FaceAsperityLoad, SeedPolynomialsAndNoContactAreSummed) {
  ContactSpec spec;
  spec.functions = GtFunctions::kSeedPolynomial;
  const AsperityModel seed(spec);
  const FaceAsperityLoad face = Face(seed, 50);
  EXPECT_FALSE(face.tabulated());
  double w, s, w_ref, s_ref;
  face.Evaluate(0.5e-6, &w, &s);
  face.Sum(0.5e-6, seed.negligible_contact_film_m(), &w_ref, &s_ref);
  EXPECT_EQ(w, w_ref);
  EXPECT_EQ(s, s_ref);
  spec = ContactSpec{};
  spec.enabled = false;
  const FaceAsperityLoad smooth = Face(AsperityModel(spec), 50);
  smooth.Evaluate(0.1e-6, &w, &s);
  EXPECT_EQ(w, 0.0);
  EXPECT_EQ(s, 0.0);
}

}  // namespace
}  // namespace ringsim::contact
