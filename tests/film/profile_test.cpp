// Face profiles s(x) and twist (SPEC §3).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "ringsim/film/profile.hpp"
#include "tolerance.hpp"

namespace ringsim::film {
namespace {

constexpr double kB = 1.2e-3;  // seed face width [m]

TEST(FaceProfile, ParabolicValues) {
  ProfileSpec s;
  s.crown_height_m = 8e-6;
  const FaceProfile p(s, kB);
  EXPECT_EQ(p.Height_m(0.0), 0.0);
  EXPECT_REL_NEAR(p.Height_m(0.6e-3), 8e-6, 1e-14);
  EXPECT_REL_NEAR(p.Height_m(-0.6e-3), 8e-6, 1e-14);
  EXPECT_REL_NEAR(p.Height_m(0.3e-3), 2e-6, 1e-14);
  EXPECT_EQ(p.face_width_m(), kB);
}

TEST(FaceProfile, ParabolicSymmetricAndOffset) {
  ProfileSpec s;
  s.crown_height_m = 10e-6;
  const FaceProfile sym(s, kB);
  for (double x = 0.0; x <= 0.6e-3; x += 0.05e-3) EXPECT_EQ(sym.Height_m(x), sym.Height_m(-x));
  s.offset_m = 0.1e-3;
  const FaceProfile off(s, kB);
  EXPECT_EQ(off.Height_m(0.1e-3), 0.0);
  for (double d = 0.0; d <= 0.4e-3; d += 0.05e-3) {
    EXPECT_REL_NEAR(off.Height_m(0.1e-3 + d), off.Height_m(0.1e-3 - d), 1e-14);
    EXPECT_REL_NEAR(off.Height_m(0.1e-3 + d), 10e-6 * std::pow(d / 0.6e-3, 2), 1e-12);
  }
}

TEST(FaceProfile, AsymmetricEdgesEqualTopAndBottom) {
  ProfileSpec s;
  s.kind = ProfileKind::kAsymmetric;
  s.crown_height_top_m = 12e-6;
  s.crown_height_bottom_m = 5e-6;
  for (double xo : {-0.2e-3, 0.0, 0.15e-3}) {
    s.offset_m = xo;
    const FaceProfile p(s, kB);
    EXPECT_REL_NEAR(p.Height_m(-0.6e-3), 12e-6, 1e-12) << xo;  // combustion-side edge
    EXPECT_REL_NEAR(p.Height_m(0.6e-3), 5e-6, 1e-12) << xo;    // crankcase-side edge
    EXPECT_EQ(p.Height_m(xo), 0.0);
    // Halfway to each edge: a quarter of that side's height.
    EXPECT_REL_NEAR(p.Height_m(0.5 * (xo - 0.6e-3)), 3e-6, 1e-12);
    EXPECT_REL_NEAR(p.Height_m(0.5 * (xo + 0.6e-3)), 1.25e-6, 1e-12);
    // Zero slope at x_o from both sides (smooth minimum).
    const double e = 1e-9;
    EXPECT_LT(p.Height_m(xo + e), 1e-16);
    EXPECT_LT(p.Height_m(xo - e), 1e-16);
  }
}

TEST(FaceProfile, AsymmetricWithEqualHeightsAndNoOffsetIsParabolic) {
  ProfileSpec a;
  a.kind = ProfileKind::kAsymmetric;
  a.crown_height_top_m = a.crown_height_bottom_m = 7e-6;
  ProfileSpec q;
  q.crown_height_m = 7e-6;
  const FaceProfile pa(a, kB), pq(q, kB);
  for (double x = -0.6e-3; x <= 0.6e-3; x += 0.07e-3) {
    EXPECT_TOL_NEAR(pa.Height_m(x), pq.Height_m(x), 1e-14, 1e-20) << x;
  }
}

TEST(FaceProfile, TableInterpolatesLinearlyAndClamps) {
  ProfileSpec s;
  s.kind = ProfileKind::kTable;
  s.table_x_m = {-0.6e-3, -0.2e-3, 0.1e-3, 0.6e-3};
  s.table_s_m = {9e-6, 1e-6, 0.0, 4e-6};
  const FaceProfile p(s, kB);
  EXPECT_REL_NEAR(p.Height_m(-0.6e-3), 9e-6, 1e-14);
  EXPECT_REL_NEAR(p.Height_m(-0.2e-3), 1e-6, 1e-14);
  EXPECT_EQ(p.Height_m(0.1e-3), 0.0);
  EXPECT_REL_NEAR(p.Height_m(-0.4e-3), 5e-6, 1e-12);
  EXPECT_REL_NEAR(p.Height_m(0.35e-3), 2e-6, 1e-12);
  EXPECT_REL_NEAR(p.Height_m(-0.05e-3), 0.5e-6, 1e-12);
  // Outside the table: the end values.
  EXPECT_REL_NEAR(p.Height_m(-1e-3), 9e-6, 1e-14);
  EXPECT_REL_NEAR(p.Height_m(1e-3), 4e-6, 1e-14);
}

TEST(FaceProfile, TableMeasuredFromItsMinimum) {
  ProfileSpec s;
  s.kind = ProfileKind::kTable;
  s.table_x_m = {-0.6e-3, 0.0, 0.6e-3};
  s.table_s_m = {12e-6, 2e-6, 7e-6};
  const FaceProfile p(s, kB);
  EXPECT_EQ(p.Height_m(0.0), 0.0);
  EXPECT_REL_NEAR(p.Height_m(-0.6e-3), 10e-6, 1e-12);
  EXPECT_REL_NEAR(p.Height_m(0.6e-3), 5e-6, 1e-12);
}

// δ((x − x_o)/(b/2))² in ξ = (x + b/2)/b is δ(2ξ − 1 − e)², e = 2x_o/b, whose
// Bernstein coefficients of degree 2 are δ((1 + e)², e² − 1, (1 − e)²).
ProfileSpec BernsteinParabola(double delta, double offset) {
  const double e = 2.0 * offset / kB;
  ProfileSpec s;
  s.kind = ProfileKind::kBernstein;
  s.bernstein_m = {delta * (1 + e) * (1 + e), delta * (e * e - 1), delta * (1 - e) * (1 - e)};
  return s;
}

TEST(FaceProfile, BernsteinOfDegreeTwoIsTheParabolicProfile) {
  for (double offset : {0.0, 0.15e-3, -0.4e-3}) {
    ProfileSpec parabolic;
    parabolic.crown_height_m = 10e-6;
    parabolic.offset_m = offset;
    const FaceProfile a(parabolic, kB);
    const FaceProfile b(BernsteinParabola(10e-6, offset), kB);
    for (double x = -0.6e-3; x <= 0.6e-3 + 1e-12; x += 0.025e-3)
      EXPECT_NEAR(b.Height_m(x), a.Height_m(x), 1e-18) << "x = " << x << ", x_o = " << offset;
  }
  // Offset 0: (δ, −δ, δ), the example of docs/formats.md.
  ProfileSpec s;
  s.kind = ProfileKind::kBernstein;
  s.bernstein_m = {10e-6, -10e-6, 10e-6};
  const FaceProfile p(s, kB);
  EXPECT_EQ(p.Height_m(0.0), 0.0);
  EXPECT_REL_NEAR(p.Height_m(0.6e-3), 10e-6, 1e-14);
  EXPECT_REL_NEAR(p.Height_m(-0.3e-3), 2.5e-6, 1e-12);
}

TEST(FaceProfile, BernsteinMeasuredFromItsMinimum) {
  // Adding a constant to every coefficient changes nothing (Σ B_k = 1);
  // an interior minimum of a cubic is found, not just the smallest coefficient.
  ProfileSpec raised = BernsteinParabola(8e-6, 0.1e-3);
  for (double& c : raised.bernstein_m) c += 3e-6;
  const FaceProfile a(BernsteinParabola(8e-6, 0.1e-3), kB), b(raised, kB);
  for (double x = -0.6e-3; x <= 0.6e-3 + 1e-12; x += 0.05e-3) EXPECT_NEAR(b.Height_m(x), a.Height_m(x), 1e-18);
  ProfileSpec cubic;
  cubic.kind = ProfileKind::kBernstein;
  cubic.bernstein_m = {12e-6, -4e-6, 1e-6, 6e-6};
  const FaceProfile c(cubic, kB);
  double lowest = 1.0;
  for (int i = 0; i <= 12000; ++i) lowest = std::min(lowest, c.Height_m(-0.6e-3 + kB * i / 12000.0));
  EXPECT_GE(lowest, -1e-18);
  EXPECT_LT(lowest, 1e-12);  // the minimum is 0 up to the grid's resolution (sub-pm)
  EXPECT_NEAR(c.Height_m(-0.6e-3) - c.Height_m(0.6e-3), 6e-6, 1e-17);  // edges keep their difference
}

TEST(FaceProfile, TwistTiltsTheFace) {
  ProfileSpec s;
  s.crown_height_m = 10e-6;
  const FaceProfile p(s, kB);
  EXPECT_EQ(p.TwistedHeight_m(0.3e-3, 0.0), p.Height_m(0.3e-3));
  for (double beta : {-2e-3, 1e-3, 5e-3}) {
    for (double x : {-0.6e-3, -0.1e-3, 0.0, 0.4e-3}) {
      EXPECT_REL_NEAR(p.TwistedHeight_m(x, beta),
                      p.Height_m(x) * std::cos(beta) + x * std::sin(beta), 1e-15);
    }
    // A tilt raises one edge and lowers the other by ≈ (b/2)β.
    const double diff = p.TwistedHeight_m(0.6e-3, beta) - p.TwistedHeight_m(-0.6e-3, beta);
    EXPECT_REL_NEAR(diff, 1.2e-3 * std::sin(beta), 1e-12);
  }
}

TEST(FaceProfile, InvalidSpecThrows) {
  ProfileSpec s;
  s.offset_m = 0.7e-3;
  EXPECT_THROW(FaceProfile(s, kB), std::invalid_argument);
}

void ExpectInvalid(const ProfileSpec& s, const std::string& field_value, const std::string& rule,
                   double b = kB) {
  std::string why;
  EXPECT_FALSE(s.IsValid(b, &why));
  EXPECT_NE(why.find(field_value), std::string::npos) << why;
  EXPECT_NE(why.find(rule), std::string::npos) << why;
  EXPECT_FALSE(s.IsValid(b, nullptr));
}

TEST(ProfileSpec, DefaultsValid) {
  std::string why;
  EXPECT_TRUE(ProfileSpec{}.IsValid(kB, &why)) << why;
}

TEST(ProfileSpec, BernsteinNeedsTwoFiniteCoefficients) {
  ProfileSpec s;
  s.kind = ProfileKind::kBernstein;
  s.bernstein_m = {1e-6};
  std::string why;
  EXPECT_FALSE(s.IsValid(kB, &why));
  EXPECT_NE(why.find("bernstein_m.size() = 1"), std::string::npos) << why;
  EXPECT_NE(why.find("at least 2 coefficients"), std::string::npos) << why;
  s.bernstein_m = {1e-6, std::nan(""), 2e-6};
  EXPECT_FALSE(s.IsValid(kB, &why));
  EXPECT_NE(why.find("bernstein_m[1]"), std::string::npos) << why;
  s.bernstein_m = {1e-6, -5e-6, 2e-6};  // negative coefficients are fine
  EXPECT_TRUE(s.IsValid(kB, &why)) << why;
}

TEST(ProfileSpec, MessagesNameFieldValueAndRule) {
  ProfileSpec s;
  s.crown_height_m = -1e-6;
  ExpectInvalid(s, "crown_height_m = -1e-06", ">= 0");
  s = ProfileSpec{};
  s.offset_m = 0.6e-3;
  ExpectInvalid(s, "offset_m = 0.0006", "< b/2");
  ExpectInvalid(ProfileSpec{}, "face_width_m = 0", "> 0", 0.0);

  s = ProfileSpec{};
  s.kind = ProfileKind::kAsymmetric;
  s.crown_height_bottom_m = -2e-6;
  ExpectInvalid(s, "crown_height_bottom_m = -2e-06", ">= 0");
  s.crown_height_bottom_m = 1e-6;
  s.offset_m = -0.65e-3;
  ExpectInvalid(s, "offset_m = -0.00065", "< b/2");

  s = ProfileSpec{};
  s.kind = ProfileKind::kTable;
  s.table_x_m = {-0.6e-3, 0.6e-3};
  s.table_s_m = {1e-6};
  ExpectInvalid(s, "table_s_m.size() = 1", "must equal");
  s.table_x_m = {-0.6e-3, 0.0, 0.0, 0.6e-3};
  s.table_s_m = {1e-6, 0.0, 0.0, 1e-6};
  ExpectInvalid(s, "table_x_m[2] = 0", "strictly increasing");
  s.table_x_m = {-0.6e-3, 0.0, 0.6e-3};
  s.table_s_m = {1e-6, -1e-7, 1e-6};
  ExpectInvalid(s, "table_s_m[1] = -1e-07", ">= 0");
  s.table_s_m = {1e-6, 0.0, NAN};
  ExpectInvalid(s, "table_s_m[2] = nan", "finite");
  s.table_x_m = {-0.5e-3, 0.0, 0.6e-3};
  s.table_s_m = {1e-6, 0.0, 1e-6};
  ExpectInvalid(s, "table_x_m[0] = -0.0005", "cover the face");
  s.table_x_m = {-0.6e-3, 0.0, 0.5e-3};
  ExpectInvalid(s, "table_x_m[2] = 0.0005", "cover the face");
  s.table_x_m = {-0.6e-3};
  s.table_s_m = {0.0};
  ExpectInvalid(s, "table_x_m.size() = 1", "at least 2");
  // Round-off at the edges (µm → m) is accepted.
  s.table_x_m = {-600 * 1e-6 * (1 + 1e-12), 0.0, 600 * 1e-6 * (1 - 1e-12)};
  s.table_s_m = {1e-6, 0.0, 1e-6};
  std::string why;
  EXPECT_TRUE(s.IsValid(kB, &why)) << why;
}

}  // namespace
}  // namespace ringsim::film
