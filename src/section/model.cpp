// The meshed cross-section and its stiffness (docs/theory.md, Eq. S4).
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

void SectionModel::Assemble() {
  const auto t0 = std::chrono::steady_clock::now();
  const int npe = NodesPerElement(mesh_.type);
  const int nd = 2 * npe;
  std::vector<detail::Matrix4> D;
  for (const Material& mat : materials_) D.push_back(detail::ElasticityMatrix(mat.youngs_modulus_Pa, mat.poisson_ratio));
  std::vector<Eigen::Triplet<double>> t;
  t.reserve(mesh_.elements.size() * nd * nd);
  Eigen::Matrix<double, 16, 16> Ke;
  std::array<Node, 8> x;
  for (std::size_t e = 0; e < mesh_.elements.size(); ++e) {
    const auto& ids = mesh_.elements[e];
    for (int k = 0; k < npe; ++k) x[k] = mesh_.nodes[ids[k]];
    if (!detail::ElementStiffness(mesh_.type, x, D[mesh_.material[e]], &Ke))
      throw std::invalid_argument("section: element " + std::to_string(e) + " is inverted or degenerate");
    for (int a = 0; a < nd; ++a)
      for (int b = 0; b < nd; ++b)
        t.emplace_back(2 * ids[a / 2] + a % 2, 2 * ids[b / 2] + b % 2, Ke(a, b));
  }
  const int n = 2 * static_cast<int>(mesh_.nodes.size());
  K_.resize(n, n);
  K_.setFromTriplets(t.begin(), t.end());
  assemble_s_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace ringsim::section
