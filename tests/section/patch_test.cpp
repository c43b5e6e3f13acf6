// Patch test (docs/validation.md, "Cross-section FE"): on a distorted mesh
// with the linear field u_r = a r, u_z = c z prescribed on the boundary, the
// interior nodes and every stress must be exact (constant strain ε_rr = ε_θθ
// = a, ε_zz = c, a field in equilibrium without body force).
#include <gtest/gtest.h>

#include <cmath>

#include "ringsim/section/section.hpp"
#include "tolerance.hpp"

namespace ringsim::section {
namespace {

Mesh DistortedMesh(ElementType type) {
  Mesh m = BuildStructuredMesh({0.040, 0.041, 0.0425, 0.044}, {0.0, 0.0004, 0.0007, 0.0012}, {0, 0, 0}, type);
  // Move the interior corner nodes (straight edges kept: the mid-side nodes
  // are put back at the midpoints of their edges).
  const int step = type == ElementType::kQuad8 ? 2 : 1;
  for (int j = step; j < m.grid_nz - 1; j += step)
    for (int i = step; i < m.grid_nr - 1; i += step) {
      Node& x = m.nodes[m.GridId(i, j)];
      x.r += 0.23e-3 * std::sin(7.0 * i + 3.0 * j);
      x.z += 0.11e-3 * std::cos(5.0 * i - 2.0 * j);
    }
  if (type == ElementType::kQuad8)
    for (const auto& e : m.elements)
      for (int k = 0; k < 4; ++k) {
        const Node& a = m.nodes[e[k]];
        const Node& b = m.nodes[e[(k + 1) % 4]];
        m.nodes[e[4 + k]] = {0.5 * (a.r + b.r), 0.5 * (a.z + b.z)};
      }
  return m;
}

class PatchTest : public ::testing::TestWithParam<ElementType> {};

TEST_P(PatchTest, ConstantStrainIsExact) {
  const double a = 2e-4, c = -3e-4;
  // One material: a constant strain is in equilibrium only where the
  // material does not change (σ_rr would jump at an interface).
  const SectionModel model(DistortedMesh(GetParam()), {{"steel", 205e9, 0.3}}, -1);
  const Mesh& m = model.mesh();
  SectionLoads loads;
  std::vector<char> boundary(m.nodes.size(), 0);
  for (Face f : {Face::kBottom, Face::kTop, Face::kInner, Face::kOuter})
    for (int id : m.FaceNodes(f)) boundary[id] = 1;
  for (std::size_t id = 0; id < m.nodes.size(); ++id)
    if (boundary[id]) {
      loads.prescribed.push_back({static_cast<int>(id), 0, a * m.nodes[id].r});
      loads.prescribed.push_back({static_cast<int>(id), 1, c * m.nodes[id].z});
    }
  const SectionResult r = SolveSection(model, loads);
  int interior = 0;
  for (std::size_t id = 0; id < m.nodes.size(); ++id) {
    if (!boundary[id]) ++interior;
    EXPECT_NEAR(r.u_r_m[id], a * m.nodes[id].r, 1e-12 * a * m.nodes[id].r);
    EXPECT_NEAR(r.u_z_m[id], c * m.nodes[id].z, 1e-15);
    EXPECT_NEAR(r.strain[id].rr, a, 1e-10 * a);
    EXPECT_NEAR(r.strain[id].tt, a, 1e-10 * a);
    EXPECT_NEAR(r.strain[id].zz, c, 1e-10 * std::abs(c));
    EXPECT_NEAR(r.strain[id].rz, 0.0, 1e-12);
  }
  EXPECT_GT(interior, 0);
  // σ = D ε exactly at every element centre.
  for (std::size_t e = 0; e < m.elements.size(); ++e) {
    const Material& mat = model.materials()[m.material[e]];
    const double E = mat.youngs_modulus_Pa, nu = mat.poisson_ratio;
    const double lam = E * nu / ((1 + nu) * (1 - 2 * nu)), mu = E / (2 * (1 + nu));
    const double srr = 2 * (lam + mu) * a + lam * c, szz = 2 * lam * a + (lam + 2 * mu) * c;
    const Tensor4 s{srr, szz, srr, 0.0};
    EXPECT_REL_NEAR(r.element_von_mises_Pa[e], VonMises(s), 1e-9);
  }
}

INSTANTIATE_TEST_SUITE_P(Elements, PatchTest, ::testing::Values(ElementType::kQuad4, ElementType::kQuad8),
                         [](const auto& info) { return info.param == ElementType::kQuad8 ? "Quad8" : "Quad4"; });

}  // namespace
}  // namespace ringsim::section
