// Unilateral ring–bore contact by an active set on penalty springs
// (docs/theory.md, "Ring structure", conformability).
#include "ringsim/ring/bore.hpp"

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

double ConformityResult::contact_fraction() const {
  if (in_contact.empty()) return 0.0;
  int n = 0;
  for (bool c : in_contact) n += c;
  return static_cast<double>(n) / in_contact.size();
}

ConformityResult ConformToBore(const RingFeModel& model, const BoreShape& bore, double q0,
                               const ConformityOptions& options) {
  std::string why;
  if (!options.IsValid(&why)) throw std::invalid_argument("conformity options: " + why);
  if (!(q0 > 0.0 && std::isfinite(q0))) throw std::invalid_argument("conformity: the outward load must be > 0");
  const RingGeometry& g = model.geometry;
  const double R = model.section.radius_m;
  const double L = g.span_rad() / g.elements;
  const int nodes = g.nodes();
  const double kc = options.penalty_factor * model.section.youngs_modulus_Pa * model.section.in_plane_inertia_m4 /
                    std::pow(R, 4);
  const Eigen::VectorXd f0 = ConsistentLoad(g, R, [q0](double) { return q0; }, {});

  ConformityResult r;
  std::vector<double> spring(nodes), target(nodes);
  for (int i = 0; i < nodes; ++i) {
    const double phi = g.start_rad() + i * L;
    r.node_phi_rad.push_back(phi);
    const bool end = !g.closed && (i == 0 || i == nodes - 1);
    spring[i] = kc * R * L * (end ? 0.5 : 1.0);  // tributary arc of the node
    target[i] = bore.Deviation_m(phi);
  }
  // The radial springs leave the rigid rotation (v = const) free: pin v at
  // the node opposite the gap. Radial loads have no moment about the centre,
  // so the pin carries nothing.
  const int pin = kDofsPerNode * (nodes / 2) + 2;
  r.in_contact.assign(nodes, true);
  for (r.iterations = 1; r.iterations <= options.max_iterations; ++r.iterations) {
    Eigen::MatrixXd K = model.in_plane_stiffness;
    Eigen::VectorXd f = f0;
    K(pin, pin) += kc * R * L;
    for (int i = 0; i < nodes; ++i)
      if (r.in_contact[i]) {
        K(kDofsPerNode * i, kDofsPerNode * i) += spring[i];
        f(kDofsPerNode * i) += spring[i] * target[i];
      }
    r.in_plane = K.ldlt().solve(f);
    bool changed = false;
    for (int i = 0; i < nodes; ++i) {
      const bool touch = r.in_plane(kDofsPerNode * i) > target[i];
      changed |= touch != r.in_contact[i];
      r.in_contact[i] = touch;
    }
    if (!changed) {
      r.converged = true;
      break;
    }
  }
  r.iterations = std::min(r.iterations, options.max_iterations);
  r.contact_N_m.assign(nodes, 0.0);
  for (int i = 0; i < nodes; ++i)
    if (r.in_contact[i]) r.contact_N_m[i] = kc * (r.in_plane(kDofsPerNode * i) - target[i]);
  return r;
}

double BoreClearance_m(const RingGeometry& g, const BoreShape& bore, const Eigen::VectorXd& in_plane, double phi) {
  const double on_arc = ClampToArc(g, phi);
  return bore.Deviation_m(on_arc) - EvaluateField(g, in_plane, on_arc).first;
}

}  // namespace ringsim::ring
