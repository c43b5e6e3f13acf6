// Section properties of the rectangle and the structure spec's rules.
#include <gtest/gtest.h>

#include <cmath>

#include "ringsim/ring/elastic_ring.hpp"
#include "ringsim/ring/section_properties.hpp"
#include "ringsim/ring/structure_spec.hpp"
#include "tolerance.hpp"

namespace ringsim::ring {
namespace {

TEST(SectionProperties, TorsionConstantOfRectangles) {
  // Square: J = 0.1406 a⁴ (Timoshenko & Goodier, table of §109: k₁ = 0.141).
  EXPECT_REL_NEAR(RectangleTorsionConstant_m4(1.0, 1.0), 0.140577, 1e-5);
  // Ratio 2: k₁ = 0.229 → J = 0.229·2·1³.
  EXPECT_REL_NEAR(RectangleTorsionConstant_m4(2.0, 1.0), 0.2287 * 2.0, 1e-3);
  // Thin strip: s t³/3 (1 − 0.630 t/s).
  EXPECT_REL_NEAR(RectangleTorsionConstant_m4(1.0, 0.01), 0.01 * 0.01 * 0.01 / 3.0 * (1.0 - 0.630 * 0.01), 1e-4);
  EXPECT_EQ(RectangleTorsionConstant_m4(3.2e-3, 1.2e-3), RectangleTorsionConstant_m4(1.2e-3, 3.2e-3));
}

TEST(SectionProperties, SeedRing) {
  const SectionProperties s = RectangularRingSection(1.2e-3, 3.2e-3, 0.08904, 205e9, 0.27, 7850.0);
  EXPECT_REL_NEAR(s.radius_m, 0.04292, 1e-12);                // (D − a)/2
  EXPECT_REL_NEAR(s.in_plane_inertia_m4, 3.2768e-12, 1e-12);  // SPEC §10: 1.2·3.2³/12 mm⁴
  EXPECT_REL_NEAR(s.out_of_plane_inertia_m4, 4.608e-13, 1e-12);
  EXPECT_REL_NEAR(s.shear_modulus_Pa, 205e9 / 2.54, 1e-12);
  EXPECT_REL_NEAR(s.polar_inertia_m4, 3.2768e-12 + 4.608e-13, 1e-12);
}

TEST(RingStructureSpec, RulesNameTheField) {
  std::string why;
  RingStructureSpec s;
  EXPECT_TRUE(s.IsValid(&why)) << why;
  s.elements = 10;
  EXPECT_FALSE(s.IsValid(&why));
  EXPECT_NE(why.find("elements = 10"), std::string::npos) << why;
  s = RingStructureSpec{};
  s.damping_ratio = -0.1;
  EXPECT_FALSE(s.IsValid(&why));
  EXPECT_NE(why.find("damping_ratio"), std::string::npos) << why;
  BoreShape bore;
  bore.sin_m = {NAN};
  EXPECT_FALSE(bore.IsValid(&why));
  EXPECT_NE(why.find("bore_sin_m[0]"), std::string::npos) << why;
  const SectionProperties sec = RectangularRingSection(1.2e-3, 3.2e-3, 0.08904, 205e9, 0.27, 7850.0);
  s = RingStructureSpec{};
  s.in_plane_modes = 500;
  EXPECT_THROW(ElasticRing(sec, s, 0.15e-3, 0.08904, {}, {0.0, 1.0}, 1e-4), std::invalid_argument);
}

}  // namespace
}  // namespace ringsim::ring
