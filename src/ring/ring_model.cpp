// Assembly of the curved-beam ring (docs/theory.md, "Ring structure"):
// closed ring periodic (node N ≡ node 0), split ring free–free at the gap
// (no boundary conditions at either end: natural free-end conditions).
#include "ringsim/ring/ring_model.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "curved_beam_element.hpp"
#include "ringsim/common/validation.hpp"

namespace ringsim::ring {
namespace {

constexpr double kTwoPi = 2.0 * M_PI;

void Scatter(const detail::ElementMatrix& e, int node_a, int node_b, Eigen::MatrixXd* global) {
  int map[8];
  for (int i = 0; i < kDofsPerNode; ++i) {
    map[i] = kDofsPerNode * node_a + i;
    map[kDofsPerNode + i] = kDofsPerNode * node_b + i;
  }
  for (int i = 0; i < 8; ++i)
    for (int j = 0; j < 8; ++j) (*global)(map[i], map[j]) += e(i, j);
}

// Element index and local angle of φ (already inside the arc).
void Locate(const RingGeometry& g, double phi, int* element, double* local) {
  const double L = g.span_rad() / g.elements;
  const double t = (phi - g.start_rad()) / L;
  *element = std::clamp(static_cast<int>(std::floor(t)), 0, g.elements - 1);
  *local = phi - g.start_rad() - *element * L;
}

}  // namespace

double RingGeometry::start_rad() const { return closed ? 0.0 : 0.5 * gap_rad; }
double RingGeometry::span_rad() const { return closed ? kTwoPi : kTwoPi - gap_rad; }
int RingGeometry::nodes() const { return closed ? elements : elements + 1; }

bool RingGeometry::IsValid(std::string* why) const {
  if (elements < (closed ? 3 : 1)) return validation::RejectField(why, "elements", elements, "too few");
  if (!closed && !(std::isfinite(gap_rad) && gap_rad >= 0.0 && gap_rad < M_PI))
    return validation::RejectField(why, "gap_rad", gap_rad, "must be in [0, π)");
  return true;
}

RingGeometry SplitRingGeometry(double gap_at_bore_m, double bore_m, int elements) {
  RingGeometry g;
  g.closed = false;
  g.gap_rad = gap_at_bore_m / (0.5 * bore_m);  // the cut is radial: same angle at every radius
  g.elements = elements;
  return g;
}

RingFeModel AssembleRing(const SectionProperties& section, const RingGeometry& geometry) {
  std::string why;
  if (!geometry.IsValid(&why)) throw std::invalid_argument("ring geometry: " + why);
  if (!(section.radius_m > 0.0 && section.area_m2 > 0.0 && section.youngs_modulus_Pa > 0.0 &&
        section.density_kg_m3 > 0.0))
    throw std::invalid_argument("ring section: radius, area, modulus and density must be > 0");
  RingFeModel m;
  m.geometry = geometry;
  m.section = section;
  const int n = m.dofs();
  m.in_plane_stiffness.setZero(n, n);
  m.in_plane_mass.setZero(n, n);
  m.out_of_plane_stiffness.setZero(n, n);
  m.out_of_plane_mass.setZero(n, n);
  // Uniform mesh: every element has the same matrices.
  const double L = geometry.span_rad() / geometry.elements;
  const detail::ElementMatrices in = detail::InPlaneElement(section, L);
  const detail::ElementMatrices out = detail::OutOfPlaneElement(section, L);
  for (int e = 0; e < geometry.elements; ++e) {
    const int a = e, b = (e + 1) % geometry.nodes();
    Scatter(in.stiffness, a, b, &m.in_plane_stiffness);
    Scatter(in.mass, a, b, &m.in_plane_mass);
    Scatter(out.stiffness, a, b, &m.out_of_plane_stiffness);
    Scatter(out.mass, a, b, &m.out_of_plane_mass);
  }
  return m;
}

double ClampToArc(const RingGeometry& g, double phi) {
  phi = std::fmod(phi, kTwoPi);
  if (phi < 0.0) phi += kTwoPi;
  if (g.closed) return phi;
  const double lo = g.start_rad(), hi = kTwoPi - g.start_rad();
  if (phi >= lo && phi <= hi) return phi;
  return phi < M_PI ? lo : hi;  // inside the gap: the nearer end
}

FieldValue EvaluateField(const RingGeometry& g, const Eigen::VectorXd& dofs, double phi) {
  int e = 0;
  double s = 0.0;
  Locate(g, ClampToArc(g, phi), &e, &s);
  const double L = g.span_rad() / g.elements;
  const detail::Hermite h = detail::HermiteAt(s, L);
  const int a = kDofsPerNode * e, b = kDofsPerNode * ((e + 1) % g.nodes());
  FieldValue v;
  v.first = h.n(0) * dofs(a) + h.n(1) * dofs(a + 1) + h.n(2) * dofs(b) + h.n(3) * dofs(b + 1);
  v.second = h.n(0) * dofs(a + 2) + h.n(1) * dofs(a + 3) + h.n(2) * dofs(b + 2) + h.n(3) * dofs(b + 3);
  return v;
}

Eigen::VectorXd ConsistentLoad(const RingGeometry& g, double radius_m, const LoadFunction& f1,
                               const LoadFunction& f2) {
  Eigen::VectorXd f = Eigen::VectorXd::Zero(kDofsPerNode * g.nodes());
  const double L = g.span_rad() / g.elements;
  const detail::GaussRule rule = detail::Gauss6();
  for (int e = 0; e < g.elements; ++e) {
    const int a = kDofsPerNode * e, b = kDofsPerNode * ((e + 1) % g.nodes());
    const int map[4] = {a, a + 1, b, b + 1};
    for (int q = 0; q < rule.size; ++q) {
      const double s = rule.x[q] * L;
      const double phi = g.start_rad() + e * L + s;
      const double ds = rule.w[q] * L * radius_m;
      const detail::Hermite h = detail::HermiteAt(s, L);
      const double v1 = f1 ? f1(phi) : 0.0, v2 = f2 ? f2(phi) : 0.0;
      for (int i = 0; i < 4; ++i) {
        f(map[i]) += ds * h.n(i) * v1;
        f(map[i] + 2) += ds * h.n(i) * v2;
      }
    }
  }
  return f;
}

}  // namespace ringsim::ring
