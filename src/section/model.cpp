// The meshed cross-section and its stiffness (docs/theory.md, Eq. S4).
#include <algorithm>
#include <chrono>
#include <stdexcept>

#include "element.hpp"
#include "ringsim/section/section.hpp"

namespace ringsim::section {

SectionModel::SectionModel(const SectionSpec& spec) {
  std::string why;
  if (!spec.IsValid(&why)) throw std::invalid_argument("section: " + why);
  const SectionGeometry& g = spec.geometry;
  const MeshOptions& m = spec.mesh;
  const bool coated = g.coating_thickness_m > 0.0;
  // Core elements shrink toward the interface (or the running face), where
  // the stress gradients of the coating and the film load are.
  std::vector<double> r = GradedLines(g.inner_radius_m, g.interface_radius_m(), m.radial_elements_core,
                                      m.grading, true);
  std::vector<int> column(m.radial_elements_core, 0);
  if (coated) {
    const std::vector<double> rc =
        GradedLines(g.interface_radius_m(), g.outer_radius_m(), m.radial_elements_coating, 1.0, true);
    r.insert(r.end(), rc.begin() + 1, rc.end());
    column.insert(column.end(), m.radial_elements_coating, 1);
  }
  const std::vector<double> z = GradedLines(0.0, g.axial_width_m, m.axial_elements, 1.0, true);
  mesh_ = BuildStructuredMesh(r, z, column, m.element);
  materials_ = {spec.core, spec.coating};
  interface_column_ = coated ? m.radial_elements_core : -1;
  Assemble();
}

SectionModel::SectionModel(Mesh mesh, std::vector<Material> materials, int interface_column)
    : mesh_(std::move(mesh)), materials_(std::move(materials)), interface_column_(interface_column) {
  for (const Material& mat : materials_) {
    std::string why;
    if (!mat.IsValid(&why)) throw std::invalid_argument("section: " + why);
  }
  Assemble();
}

// The lower triangle in compressed columns, the pattern from the node
// adjacency (no triplet sort: the 20 000-element benchmark assembles in a
// fraction of the solve time). Column 2B holds rows 2B, 2B+1, then 2A, 2A+1
// for each neighbour A > B; column 2B+1 rows 2B+1, then the same pairs.
void SectionModel::Assemble() {
  const auto t0 = std::chrono::steady_clock::now();
  const int npe = NodesPerElement(mesh_.type);
  const int nn = static_cast<int>(mesh_.nodes.size());
  std::vector<std::vector<int>> above(nn);  // neighbours A > B of node B, sorted
  for (const auto& ids : mesh_.elements)
    for (int a = 0; a < npe; ++a)
      for (int b = 0; b < npe; ++b)
        if (ids[a] > ids[b]) above[ids[b]].push_back(ids[a]);
  std::vector<int> outer(2 * nn + 1, 0);
  for (int B = 0; B < nn; ++B) {
    auto& v = above[B];
    std::sort(v.begin(), v.end());
    v.erase(std::unique(v.begin(), v.end()), v.end());
    const int m = static_cast<int>(v.size());
    outer[2 * B + 1] = outer[2 * B] + 2 + 2 * m;
    outer[2 * B + 2] = outer[2 * B + 1] + 1 + 2 * m;
  }
  const int nnz = outer[2 * nn];
  // Filled in place (no copy of ~40 MB: each fresh page costs a fault).
  const int n = 2 * nn;
  K_.resize(n, n);
  K_.resizeNonZeros(nnz);
  std::copy(outer.begin(), outer.end(), K_.outerIndexPtr());
  int* inner = K_.innerIndexPtr();
  double* values = K_.valuePtr();
  std::fill(values, values + nnz, 0.0);
  for (int B = 0; B < nn; ++B) {
    int k = outer[2 * B];
    inner[k++] = 2 * B;
    inner[k++] = 2 * B + 1;
    for (int A : above[B]) inner[k++] = 2 * A, inner[k++] = 2 * A + 1;
    k = outer[2 * B + 1];
    inner[k++] = 2 * B + 1;
    for (int A : above[B]) inner[k++] = 2 * A, inner[k++] = 2 * A + 1;
  }

  std::vector<detail::Matrix4> D;
  for (const Material& mat : materials_) D.push_back(detail::ElasticityMatrix(mat.youngs_modulus_Pa, mat.poisson_ratio));
  Eigen::Matrix<double, 16, 16> Ke;
  std::array<Node, 8> x;
  for (std::size_t e = 0; e < mesh_.elements.size(); ++e) {
    const auto& ids = mesh_.elements[e];
    for (int k = 0; k < npe; ++k) x[k] = mesh_.nodes[ids[k]];
    if (!detail::ElementStiffness(mesh_.type, x, D[mesh_.material[e]], &Ke))
      throw std::invalid_argument("section: element " + std::to_string(e) + " is inverted or degenerate");
    for (int b = 0; b < npe; ++b) {
      const int B = ids[b];
      const int c0 = outer[2 * B], c1 = outer[2 * B + 1];
      for (int a = 0; a < npe; ++a) {
        const int A = ids[a];
        if (A < B) continue;
        if (A == B) {
          values[c0] += Ke(2 * a, 2 * b);
          values[c0 + 1] += Ke(2 * a + 1, 2 * b);
          values[c1] += Ke(2 * a + 1, 2 * b + 1);
          continue;
        }
        const auto& v = above[B];
        const int rank = static_cast<int>(std::lower_bound(v.begin(), v.end(), A) - v.begin());
        values[c0 + 2 + 2 * rank] += Ke(2 * a, 2 * b);
        values[c0 + 3 + 2 * rank] += Ke(2 * a + 1, 2 * b);
        values[c1 + 1 + 2 * rank] += Ke(2 * a, 2 * b + 1);
        values[c1 + 2 + 2 * rank] += Ke(2 * a + 1, 2 * b + 1);
      }
    }
  }
  assemble_s_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace ringsim::section
