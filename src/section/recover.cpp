// Stress recovery: each element evaluates ε = B u_e, σ = D ε at its own
// nodes; a node takes the average over its elements, per material where
// materials meet (σ_zz and σ_θθ jump across the coating interface, σ_rr and
// τ_rz do not).
#include "recover.hpp"

#include <cmath>

#include "element.hpp"

namespace ringsim::section::detail {
namespace {

Tensor4 ToTensor(const Vector4& v) { return {v[0], v[1], v[2], v[3]}; }

void Track(Extremum& e, double v, const Node& x) {
  if (std::abs(v) > std::abs(e.value)) e = {v, x.r, x.z};
}

}  // namespace

void Recover(const SectionModel& model, SectionResult& res) {
  const Mesh& mesh = model.mesh();
  const int nn = static_cast<int>(mesh.nodes.size());
  const int nm = static_cast<int>(model.materials().size());
  const int npe = NodesPerElement(mesh.type);
  std::vector<Matrix4> D;
  for (const Material& m : model.materials()) D.push_back(ElasticityMatrix(m.youngs_modulus_Pa, m.poisson_ratio));

  // Sums per (node, material) slot.
  std::vector<Vector4> eps_sum(static_cast<std::size_t>(nn) * nm, Vector4::Zero());
  std::vector<Vector4> sig_sum(eps_sum.size(), Vector4::Zero());
  std::vector<int> count(eps_sum.size(), 0);
  res.element_von_mises_Pa.resize(mesh.elements.size());
  std::array<Node, 8> x;
  Eigen::Matrix<double, 16, 1> ue;
  for (std::size_t e = 0; e < mesh.elements.size(); ++e) {
    const auto& ids = mesh.elements[e];
    const int mat = mesh.material[e];
    for (int k = 0; k < npe; ++k) {
      x[k] = mesh.nodes[ids[k]];
      ue[2 * k] = res.u_r_m[ids[k]];
      ue[2 * k + 1] = res.u_z_m[ids[k]];
    }
    for (int k = 0; k < npe; ++k) {
      const auto xi = NaturalNode(mesh.type, k);
      const BPoint p = EvaluateB(mesh.type, x, xi[0], xi[1]);
      const Vector4 eps = p.B.leftCols(2 * npe) * ue.head(2 * npe);
      const std::size_t slot = static_cast<std::size_t>(ids[k]) * nm + mat;
      eps_sum[slot] += eps;
      sig_sum[slot] += D[mat] * eps;
      ++count[slot];
    }
    const BPoint c = EvaluateB(mesh.type, x, 0.0, 0.0);
    res.element_von_mises_Pa[e] = VonMises(ToTensor(D[mat] * (c.B.leftCols(2 * npe) * ue.head(2 * npe))));
  }

  res.strain.assign(nn, {});
  res.stress.assign(nn, {});
  res.von_mises_Pa.assign(nn, 0.0);
  for (int i = 0; i < nn; ++i) {
    Vector4 es = Vector4::Zero(), ss = Vector4::Zero();
    int c = 0;
    for (int m = 0; m < nm; ++m) {
      const std::size_t slot = static_cast<std::size_t>(i) * nm + m;
      if (!count[slot]) continue;
      es += eps_sum[slot];
      ss += sig_sum[slot];
      c += count[slot];
      const Tensor4 s = ToTensor(sig_sum[slot] / count[slot]);
      Track(res.von_mises_max, VonMises(s), mesh.nodes[i]);
      Track(res.shear_max, MaxShear(s), mesh.nodes[i]);
      Track(res.rz_shear_max, s.rz, mesh.nodes[i]);
    }
    res.strain[i] = ToTensor(es / c);
    res.stress[i] = ToTensor(ss / c);
    res.von_mises_Pa[i] = VonMises(res.stress[i]);
    Track(res.displacement_max, std::hypot(res.u_r_m[i], res.u_z_m[i]), mesh.nodes[i]);
  }
  res.rz_shear_max.value = std::abs(res.rz_shear_max.value);

  res.interface.clear();
  const int ic = model.interface_column();
  if (ic <= 0 || ic >= mesh.elements_r()) return;
  const int mat_in = mesh.material[ic - 1], mat_out = mesh.material[ic];
  for (int id : mesh.ColumnNodes(ic)) {
    const Node& xn = mesh.nodes[id];
    Vector4 s = Vector4::Zero();
    int sides = 0;
    for (int m : {mat_in, mat_out}) {
      const std::size_t slot = static_cast<std::size_t>(id) * nm + m;
      if (count[slot]) s += sig_sum[slot] / count[slot], ++sides;
      if (mat_in == mat_out) break;
    }
    s /= std::max(sides, 1);
    InterfacePoint p{xn.z, res.u_r_m[id], res.u_z_m[id], s[0], s[3]};
    res.interface.push_back(p);
    Track(res.interface_displacement_max, std::hypot(p.u_r_m, p.u_z_m), xn);
    Track(res.interface_normal_max, p.normal_Pa, xn);
    Track(res.interface_shear_max, p.shear_Pa, xn);
  }
}

}  // namespace ringsim::section::detail
