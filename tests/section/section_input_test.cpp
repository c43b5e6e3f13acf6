// The [section] table and the module's input rules: bad input is an error
// that names the key, the value and the rule (DESIGN.md).
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "ringsim/common/input_error.hpp"
#include "ringsim/io/problem_document.hpp"
#include "ringsim/io/section_setup.hpp"
#include "../io/io_test_util.hpp"
#include "tolerance.hpp"

namespace ringsim::io {
namespace {

// The io tests' minimal problem (14 lines), then the table: its keys start on line 16.
const std::string kProblem = testing::kMinimal + "[section]\n";

SectionSetup Read(const std::string& section_lines) {
  const ProblemDocument doc = ProblemDocument::FromText(kProblem + section_lines, "p.toml", "");
  return ReadSectionSetup(doc, doc.Build());
}

std::string ErrorOf(const std::string& section_lines) {
  try {
    (void)Read(section_lines);
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(SectionInput, DefaultsTakeTheRingGeometry) {
  const SectionSetup s = Read("");
  EXPECT_REL_NEAR(s.spec.geometry.inner_radius_m, 44.52e-3 - 3.2e-3, 1e-12);
  EXPECT_REL_NEAR(s.spec.geometry.radial_width_m, 3.2e-3, 1e-12);
  EXPECT_REL_NEAR(s.spec.geometry.axial_width_m, 1.2e-3, 1e-12);
  EXPECT_EQ(s.spec.core.youngs_modulus_Pa, 205e9);  // seed Table 7
  EXPECT_EQ(s.spec.coating.poisson_ratio, 0.2);
  EXPECT_EQ(s.support, section::SupportType::kHinge);
  EXPECT_REL_NEAR(s.support_width_m, 3.2e-3, 1e-12);
}

TEST(SectionInput, ReadsEveryKey) {
  const SectionSetup s = Read(
      "coating_thickness_um = 80\ncore_youngs_modulus_GPa = 200\ncore_poisson_ratio = 0.28\n"
      "coating_youngs_modulus_GPa = 120\ncoating_poisson_ratio = 0.25\nelement = \"quad4\"\n"
      "radial_elements_core = 10\nradial_elements_coating = 3\naxial_elements = 7\ngrading = 2\n"
      "support = \"frictionless\"\nsupport_width_mm = 2.5\nlift_off = false\nload = \"pressures\"\n"
      "tension_preload = false\ntop_pressure_MPa = 1.5\nback_pressure_MPa = 1.25\nrunning_pressure_MPa = 0.5\n");
  EXPECT_REL_NEAR(s.spec.geometry.coating_thickness_m, 80e-6, 1e-12);
  EXPECT_EQ(s.spec.core.youngs_modulus_Pa, 200e9);
  EXPECT_EQ(s.spec.mesh.element, section::ElementType::kQuad4);
  EXPECT_EQ(s.spec.mesh.axial_elements, 7);
  EXPECT_EQ(s.support, section::SupportType::kFrictionless);
  EXPECT_FALSE(s.lift_off);
  EXPECT_EQ(s.load, SectionLoadSource::kPressures);
  EXPECT_EQ(s.top_Pa, 1.5e6);
  EXPECT_EQ(s.running_Pa, 0.5e6);
}

TEST(SectionInput, CoatingThickerThanTheSection) {
  EXPECT_EQ(ErrorOf("coating_thickness_um = 3200\n"),
            "p.toml:16: section.coating_thickness_um: 3200 must be less than the ring's radial width "
            "(ring.radial_width_mm = 3.2 mm = 3200 um): the coating would replace the whole section");
}

TEST(SectionInput, PoissonRatioOfHalfOrMore) {
  EXPECT_EQ(ErrorOf("\ncoating_poisson_ratio = 0.5\n"),
            "p.toml:17: section.coating_poisson_ratio: 0.5 must be in [0, 0.5)");
  EXPECT_EQ(ErrorOf("core_poisson_ratio = 0.62\n"), "p.toml:16: section.core_poisson_ratio: 0.62 must be in [0, 0.5)");
}

TEST(SectionInput, NoSupport) {
  EXPECT_EQ(ErrorOf("support = \"none\"\n"),
            "p.toml:16: section.support: \"none\" leaves the section free to move axially; the ring needs its "
            "groove-land support: \"frictionless\" or \"hinge\"");
  EXPECT_NE(ErrorOf("support = \"glued\"\n").find("unknown value \"glued\"; allowed values are \"frictionless\", \"hinge\""),
            std::string::npos);
}

TEST(SectionInput, OtherRules) {
  EXPECT_NE(ErrorOf("support_width_mm = 4\n").find("section.support_width_mm: 4 must not exceed"), std::string::npos);
  EXPECT_NE(ErrorOf("lift_off = true\n").find("only used when support = \"frictionless\""), std::string::npos);
  EXPECT_NE(ErrorOf("top_pressure_MPa = 1\n").find("only used when load = \"pressures\""), std::string::npos);
  EXPECT_NE(ErrorOf("mesh = 3\n").find("section.mesh"), std::string::npos);
  EXPECT_NE(ErrorOf("axial_elements = 0\n").find("section.axial_elements"), std::string::npos);
}

}  // namespace
}  // namespace ringsim::io

namespace ringsim::section {
namespace {

TEST(SectionModule, RejectsLoadsWithoutSupport) {
  SectionLoads loads;
  loads.top = PressureProfile::Uniform(1e6);
  std::string why;
  EXPECT_FALSE(loads.IsValid(&why));
  EXPECT_EQ(why, "supports: none given; the section's axial rigid-body motion is free (give a frictionless or "
                 "hinge support on the groove land)");
  SectionSpec spec;
  spec.mesh.radial_elements_core = 2;
  spec.mesh.radial_elements_coating = 1;
  spec.mesh.axial_elements = 2;
  const SectionModel model(spec);
  EXPECT_THROW((void)SolveSection(model, loads), std::invalid_argument);
}

TEST(SectionModule, RejectsBadSpecs) {
  SectionSpec spec;
  spec.geometry.coating_thickness_m = 3.2e-3;
  std::string why;
  EXPECT_FALSE(spec.IsValid(&why));
  EXPECT_EQ(why, "coating_thickness_m: 0.0032 must be in [0, radial width 0.0032)");
  spec = SectionSpec{};
  spec.coating.poisson_ratio = 0.5;
  EXPECT_FALSE(spec.IsValid(&why));
  EXPECT_EQ(why, "nikasil.poisson_ratio: 0.5 must be in [0, 0.5) (0.5 is incompressible: λ is infinite)");
  EXPECT_THROW(SectionModel{spec}, std::invalid_argument);
}

// Unilateral contact: a top-face load rising linearly toward the running
// face tilts the section; the support carries exactly the applied force,
// only in compression, and the released nodes open a gap.
TEST(SectionModule, FrictionlessLiftOffCarriesTheLoadInCompression) {
  SectionSpec spec;
  const SectionModel model(spec);
  const double r0 = spec.geometry.inner_radius_m, r1 = spec.geometry.outer_radius_m();
  const double p = 2e6;
  SectionLoads loads;
  loads.top.at_m = {r0, r1};
  loads.top.p_Pa = {0.0, p};
  loads.outer = PressureProfile::Uniform(0.5e6);
  loads.supports.push_back({Face::kBottom, SupportType::kFrictionless});
  loads.supports.back().lift_off = true;
  const SectionResult r = SolveSection(model, loads);
  EXPECT_EQ(r.summary.termination, SectionTermination::kConverged) << r.summary.message;
  // ∫ p (r − r0)/(r1 − r0) r dr per radian.
  auto F = [&](double r) { return r * r * r / 3.0 - r0 * r * r / 2.0; };
  const double applied = p * (F(r1) - F(r0)) / (r1 - r0);
  EXPECT_REL_NEAR(r.support_force_N_per_rad, applied, 1e-9);
  EXPECT_GT(r.summary.released_support_nodes, 0);
  for (int id : model.mesh().FaceNodes(Face::kBottom)) {
    EXPECT_GE(r.reaction_z_N[id], -1e-9 * applied);
    EXPECT_GE(r.u_z_m[id], -1e-15);
  }
  std::printf("[lift-off] %s\n", r.summary.message.c_str());
}

}  // namespace
}  // namespace ringsim::section
