// Mesh convergence of the maximum interface stress (docs/validation.md).
// The coated seed section between frictionless end plates under a smooth
// running-face pressure p(z) = p0 (1 − cos 2πz/b)/2: the end plates are
// symmetry planes, so the interface meets no free corner and the interface
// stress is smooth. Meshes (core graded 10:1 toward the interface, where
// the load decays into the core) are refined by 2 in every direction; the
// observed order is log2(|q_h − q_h/2| / |q_h/2 − q_h/4|).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "ringsim/section/section.hpp"

namespace ringsim::section {
namespace {

double MaxInterfaceStress(ElementType type, int k, double* shear) {
  SectionSpec spec;  // seed geometry and Table 7 materials, 50 µm coating
  spec.mesh.element = type;
  spec.mesh.radial_elements_core = 4 * k;
  spec.mesh.radial_elements_coating = k;
  spec.mesh.axial_elements = 4 * k;
  spec.mesh.grading = 10.0;
  const SectionModel model(spec);
  SectionLoads loads;
  const double b = spec.geometry.axial_width_m, p0 = 1e6;
  for (int i = 0; i <= 800; ++i) {
    const double z = b * i / 800.0;
    loads.outer.at_m.push_back(z);
    loads.outer.p_Pa.push_back(p0 * 0.5 * (1.0 - std::cos(2.0 * std::numbers::pi * z / b)));
  }
  loads.supports.push_back({Face::kBottom, SupportType::kFrictionless});
  loads.supports.push_back({Face::kTop, SupportType::kFrictionless});
  const SectionResult r = SolveSection(model, loads);
  *shear = std::abs(r.interface_shear_max.value);
  return std::abs(r.interface_normal_max.value);
}

TEST(SectionConvergence, MaxInterfaceStressConvergesWithObservedOrder) {
  for (ElementType type : {ElementType::kQuad8, ElementType::kQuad4}) {
    const bool quad8 = type == ElementType::kQuad8;
    const char* name = quad8 ? "quad8" : "quad4";
    double q[4], t[4];
    for (int l = 0; l < 4; ++l) q[l] = MaxInterfaceStress(type, 1 << l, &t[l]);
    auto order = [](const double* v, int l) {
      return std::log2(std::abs(v[l] - v[l + 1]) / std::abs(v[l + 1] - v[l + 2]));
    };
    const double pn = order(q, 1), pt = order(t, 1);
    const double qx = q[3] + (q[3] - q[2]) / (std::pow(2.0, pn) - 1.0);
    const double tx = t[3] + (t[3] - t[2]) / (std::pow(2.0, pt) - 1.0);
    std::printf("[convergence %s] max |sigma_rr| on the interface: %.7g %.7g %.7g %.7g Pa, observed order %.2f, "
                "%.2f, Richardson %.7g Pa\n",
                name, q[0], q[1], q[2], q[3], order(q, 0), pn, qx);
    std::printf("[convergence %s] max |tau_rz| on the interface:   %.7g %.7g %.7g %.7g Pa, observed order %.2f, "
                "%.2f, Richardson %.7g Pa\n",
                name, t[0], t[1], t[2], t[3], order(t, 0), pt, tx);
    // Differences shrink from level to level; the finest quad8 mesh is
    // within 0.5 % (σ_rr) and 3 % (τ_rz, smaller and slower) of the
    // extrapolated value.
    for (int l = 0; l < 2; ++l) EXPECT_LT(std::abs(q[l + 2] - q[l + 1]), std::abs(q[l + 1] - q[l])) << name;
    if (quad8) {
      EXPECT_GT(pn, 1.2);
      EXPECT_GT(pt, 1.2);
      for (int l = 0; l < 2; ++l) EXPECT_LT(std::abs(t[l + 2] - t[l + 1]), std::abs(t[l + 1] - t[l]));
      EXPECT_LT(std::abs(q[3] - qx) / qx, 5e-3);
      EXPECT_LT(std::abs(t[3] - tx) / tx, 3e-2);
    }
  }
}

}  // namespace
}  // namespace ringsim::section
