// Thick-walled cylinders against their closed forms (docs/validation.md):
// Lamé (one material, free ends: σ_zz = 0 is exact) and the compound
// cylinder (two materials, plane strain between frictionless end plates).
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <cstdio>

#include "ringsim/section/section.hpp"
#include "tolerance.hpp"

namespace ringsim::section {
namespace {

constexpr double kA = 0.040, kB = 0.060;  // radii [m]

SectionSpec Cylinder(double coating_m) {
  SectionSpec s;
  s.geometry.inner_radius_m = kA;
  s.geometry.radial_width_m = kB - kA;
  s.geometry.axial_width_m = 0.004;
  s.geometry.coating_thickness_m = coating_m;
  s.mesh.radial_elements_core = 16;
  s.mesh.radial_elements_coating = 4;
  s.mesh.axial_elements = 2;
  s.mesh.grading = 1.0;
  return s;
}

struct LameCase {
  const char* name;
  double p_in, p_out;
};

class Lame : public ::testing::TestWithParam<LameCase> {};

TEST_P(Lame, RadialAndHoopStressWithinHalfAPercent) {
  const LameCase c = GetParam();
  const SectionModel model(Cylinder(0.0));
  SectionLoads loads;
  loads.inner = PressureProfile::Uniform(c.p_in);
  loads.outer = PressureProfile::Uniform(c.p_out);
  loads.supports.push_back({Face::kBottom, SupportType::kFrictionless});
  const SectionResult r = SolveSection(model, loads);
  // Lamé: σ_rr = A − B/r², σ_θθ = A + B/r².
  const double a2 = kA * kA, b2 = kB * kB;
  const double A = (c.p_in * a2 - c.p_out * b2) / (b2 - a2);
  const double B = (c.p_in - c.p_out) * a2 * b2 / (b2 - a2);
  const double scale = std::max(std::abs(c.p_in), std::abs(c.p_out));
  double err_r = 0.0, err_t = 0.0;
  for (std::size_t i = 0; i < model.mesh().nodes.size(); ++i) {
    const double rr = model.mesh().nodes[i].r;
    const double sr = A - B / (rr * rr), st = A + B / (rr * rr);
    err_r = std::max(err_r, std::abs(r.stress[i].rr - sr) / scale);
    err_t = std::max(err_t, std::abs(r.stress[i].tt - st) / std::abs(st));
    EXPECT_LT(std::abs(r.stress[i].zz), 5e-3 * scale);
  }
  std::printf("[lame %s] max error: radial %.3e (of p), hoop %.3e (relative); %d elements\n", c.name,
              err_r, err_t, r.summary.elements);
  EXPECT_LT(err_r, 5e-3);
  EXPECT_LT(err_t, 5e-3);
  EXPECT_EQ(r.summary.termination, SectionTermination::kConverged);
  EXPECT_LT(r.summary.relative_residual, 1e-9);
}

INSTANTIATE_TEST_SUITE_P(Pressures, Lame,
                         ::testing::Values(LameCase{"internal", 10e6, 0.0}, LameCase{"external", 0.0, 10e6},
                                           LameCase{"both", 4e6, 1.5e6}),
                         [](const auto& info) { return std::string(info.param.name); });

TEST(CompoundCylinder, TwoMaterialsMatchTheClosedForm) {
  const double c_m = 0.052;  // interface radius [m]
  SectionSpec spec = Cylinder(kB - c_m);
  const double p_in = 8e6, p_out = 2e6;
  const SectionModel model(spec);
  SectionLoads loads;
  loads.inner = PressureProfile::Uniform(p_in);
  loads.outer = PressureProfile::Uniform(p_out);
  loads.supports.push_back({Face::kBottom, SupportType::kFrictionless});
  loads.supports.push_back({Face::kTop, SupportType::kFrictionless});
  const SectionResult r = SolveSection(model, loads);

  // Plane strain per layer: u = A r + B/r, σ_rr = 2(λ+μ)A − 2μB/r²,
  // σ_θθ = 2(λ+μ)A + 2μB/r², σ_zz = 2λA; σ_rr given at a and b, σ_rr and u
  // continuous at c.
  auto lame = [](const Material& m) {
    const double E = m.youngs_modulus_Pa, nu = m.poisson_ratio;
    return std::pair{E * nu / ((1 + nu) * (1 - 2 * nu)), E / (2 * (1 + nu))};
  };
  const auto [l1, m1] = lame(spec.core);
  const auto [l2, m2] = lame(spec.coating);
  Eigen::Matrix4d M;
  Eigen::Vector4d rhs;
  M << 2 * (l1 + m1), -2 * m1 / (kA * kA), 0, 0,  //
      0, 0, 2 * (l2 + m2), -2 * m2 / (kB * kB),    //
      2 * (l1 + m1), -2 * m1 / (c_m * c_m), -2 * (l2 + m2), 2 * m2 / (c_m * c_m),  //
      c_m, 1 / c_m, -c_m, -1 / c_m;
  rhs << -p_in, -p_out, 0, 0;
  const Eigen::Vector4d k = M.partialPivLu().solve(rhs);
  double err = 0.0;
  for (std::size_t e = 0; e < model.mesh().elements.size(); ++e) {
    const int mat = model.mesh().material[e];
    const double A = k[2 * mat], B = k[2 * mat + 1], l = mat ? l2 : l1, mu = mat ? m2 : m1;
    // Check at the element's corner nodes away from the interface column
    // (there the nodal stress mixes both materials).
    for (int q = 0; q < 4; ++q) {
      const int id = model.mesh().elements[e][q];
      const double rr = model.mesh().nodes[id].r;
      if (std::abs(rr - c_m) < 1e-9) continue;
      const double sr = 2 * (l + mu) * A - 2 * mu * B / (rr * rr);
      const double st = 2 * (l + mu) * A + 2 * mu * B / (rr * rr);
      const double sz = 2 * l * A;
      err = std::max({err, std::abs(r.stress[id].rr - sr) / p_in, std::abs(r.stress[id].tt - st) / p_in,
                      std::abs(r.stress[id].zz - sz) / p_in});
    }
  }
  // The interface: contact pressure and radial displacement.
  const double p_c = -(2 * (l1 + m1) * k[0] - 2 * m1 * k[1] / (c_m * c_m));
  const double u_c = k[0] * c_m + k[1] / c_m;
  ASSERT_FALSE(r.interface.empty());
  double err_if = 0.0, err_u = 0.0;
  for (const InterfacePoint& p : r.interface) {
    err_if = std::max(err_if, std::abs(-p.normal_Pa - p_c) / p_c);
    err_u = std::max(err_u, std::abs(p.u_r_m - u_c) / u_c);
  }
  std::printf("[compound] interface pressure %.6g Pa (closed form %.6g), max errors: stresses %.3e of p_in, "
              "interface pressure %.3e, interface u_r %.3e\n",
              -r.interface.front().normal_Pa, p_c, err, err_if, err_u);
  EXPECT_LT(err, 5e-3);
  EXPECT_LT(err_if, 5e-3);
  EXPECT_LT(err_u, 1e-4);
  EXPECT_REL_NEAR(r.interface_displacement_max.value, u_c, 1e-4);
}

}  // namespace
}  // namespace ringsim::section
