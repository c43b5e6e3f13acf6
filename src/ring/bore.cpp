// Unilateral ring–bore contact by an active set on penalty springs
// (docs/theory.md, "Ring structure", conformability).
#include "ringsim/ring/bore.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "ringsim/common/validation.hpp"

namespace ringsim::ring {

bool ConformityOptions::IsValid(std::string* why) const {
  if (!(penalty_factor >= 1e2 && std::isfinite(penalty_factor)))
    return validation::RejectField(why, "penalty_factor", penalty_factor, "must be >= 100");
  if (max_iterations < 1) return validation::RejectField(why, "max_iterations", max_iterations, "must be >= 1");
  return true;
}

namespace {

// One contact point: a Gauss point of an element, its w-dof indices and
// Hermite weights (w = Σ n_i x_{dof_i}), its arc weight and the bore there.
struct ContactPoint {
  int dof[4];
  double n[4];
  double spring;  // k_c · ds [N/m]
  double bore;    // Δ(φ) [m]
  double W(const Eigen::VectorXd& x) const {
    return n[0] * x(dof[0]) + n[1] * x(dof[1]) + n[2] * x(dof[2]) + n[3] * x(dof[3]);
  }
};

// Contact at the nodes, on the w dof, with the node's tributary arc ℓ_i:
// one constraint per w unknown. (Constraints at several points per element
// over-constrain the cubic, whose error against Δ then shows up, times the
// stiff penalty, as pressure noise.)
std::vector<ContactPoint> ContactPoints(const RingGeometry& g, double R, double kc, const BoreShape& bore) {
  const double L = g.span_rad() / g.elements;
  std::vector<ContactPoint> points;
  for (int i = 0; i < g.nodes(); ++i) {
    const bool end = !g.closed && (i == 0 || i == g.nodes() - 1);
    const int d = kDofsPerNode * i;
    ContactPoint c{{d, d, d, d}, {1.0, 0.0, 0.0, 0.0}, kc * R * L * (end ? 0.5 : 1.0),
                   bore.Deviation_m(g.start_rad() + i * L)};
    points.push_back(c);
  }
  return points;
}

}  // namespace

ConformityResult ConformToBore(const RingFeModel& model, const BoreShape& bore, double q0,
                               const ConformityOptions& options) {
  std::string why;
  if (!options.IsValid(&why)) throw std::invalid_argument("conformity options: " + why);
  if (!(q0 > 0.0 && std::isfinite(q0))) throw std::invalid_argument("conformity: the outward load must be > 0");
  const RingGeometry& g = model.geometry;
  const double R = model.section.radius_m;
  const double L = g.span_rad() / g.elements;
  const double kc = options.penalty_factor * model.section.youngs_modulus_Pa * model.section.in_plane_inertia_m4 /
                    std::pow(R, 4);
  const std::vector<ContactPoint> points = ContactPoints(g, R, kc, bore);
  // The load lumped like the contact (q_0 ℓ_i on w_i): with a round bore the
  // two cancel node by node and the ring stays round.
  Eigen::VectorXd f = Eigen::VectorXd::Zero(model.dofs());
  for (const ContactPoint& c : points) f(c.dof[0]) += q0 * c.spring / kc;
  // The radial contact leaves the rigid rotation (v = const) free: pin v at
  // the node opposite the gap. Radial loads have no moment about the centre,
  // so the pin carries nothing.
  Eigen::MatrixXd K = model.in_plane_stiffness;
  const int pin = kDofsPerNode * (g.nodes() / 2) + 2;
  K(pin, pin) += kc * R * L;

  // Penalty energy Π(x) = ½xᵀKx − fᵀx + Σ ½k_c ds (w − Δ)₊² is convex and
  // piecewise quadratic: semi-smooth Newton with a backtracking line search
  // (no cycling of the active set). The first step takes every point active.
  auto energy = [&](const Eigen::VectorXd& x) {
    double e = 0.5 * x.dot(K * x) - f.dot(x);
    for (const ContactPoint& c : points) {
      const double pen = c.W(x) - c.bore;
      if (pen > 0.0) e += 0.5 * c.spring * pen * pen;
    }
    return e;
  };
  ConformityResult r;
  r.in_plane = Eigen::VectorXd::Zero(model.dofs());
  std::vector<char> active(points.size(), 1);
  for (r.iterations = 1; r.iterations <= options.max_iterations; ++r.iterations) {
    Eigen::MatrixXd H = K;
    Eigen::VectorXd grad = K * r.in_plane - f;
    for (std::size_t p = 0; p < points.size(); ++p) {
      const ContactPoint& c = points[p];
      if (!active[p]) continue;
      const double pen = c.W(r.in_plane) - c.bore;
      for (int i = 0; i < 4; ++i) {
        grad(c.dof[i]) += c.spring * std::max(pen, 0.0) * c.n[i];
        for (int j = 0; j < 4; ++j) H(c.dof[i], c.dof[j]) += c.spring * c.n[i] * c.n[j];
      }
    }
    const Eigen::VectorXd step = -H.ldlt().solve(grad);
    const double e0 = energy(r.in_plane), slope = grad.dot(step);
    double t = 1.0;
    while (t > 1e-12 && energy(r.in_plane + t * step) > e0 + 1e-4 * t * slope) t *= 0.5;
    r.in_plane += t * step;
    // A full step on an unchanged active set solved that quadratic piece exactly.
    bool same = true;
    for (std::size_t p = 0; p < points.size(); ++p) {
      const char now = points[p].W(r.in_plane) - points[p].bore > 0.0;
      same &= now == active[p];
      active[p] = now;
    }
    if ((same && t == 1.0) || t * step.norm() <= 1e-13 * r.in_plane.norm()) {
      r.converged = true;
      break;
    }
  }
  r.iterations = std::min(r.iterations, options.max_iterations);
  int touching = 0;
  for (const ContactPoint& c : points) {
    const double pen = c.W(r.in_plane) - c.bore;
    touching += pen > 0.0;
    r.contact_N_m.push_back(kc * std::max(pen, 0.0));
  }
  for (int i = 0; i < g.nodes(); ++i) r.node_phi_rad.push_back(g.start_rad() + i * L);
  r.contact_fraction = static_cast<double>(touching) / points.size();
  return r;
}

double BoreClearance_m(const RingGeometry& g, const BoreShape& bore, const Eigen::VectorXd& in_plane, double phi) {
  const double on_arc = ClampToArc(g, phi);
  return bore.Deviation_m(on_arc) - EvaluateField(g, in_plane, on_arc).first;
}

}  // namespace ringsim::ring
