#pragma once
// Conformability of the ring to a distorted bore (SPEC §6; docs/theory.md,
// "Ring structure"). The ring's stress-free shape is taken round at the
// fitted state, so a uniform outward load q_0 (elastic pressure p_e·b plus
// gas behind the ring) is balanced by a uniform bore reaction in a round bore.
// In a bore R_0 + Δ(φ) the ring bends (in-plane FE stiffness K) to follow it
// where q_0 suffices and lifts off elsewhere: a unilateral contact w_i ≤ Δ_i
// at the nodes, enforced by stiff penalty springs k_c ℓ_i (k_c =
// penalty_factor · EI/R⁴ per unit length, ℓ_i the node's arc; the load is
// lumped the same way, so a round bore gives a round ring), solved by
// semi-smooth Newton with a line search on the (convex) penalty energy.
// Closed-ring check: full contact iff q_0 ≥ q_n = a_n EI (n²−1)²/R⁴, the
// contact pressure being then q_0 − q_n cos nφ.
#include <Eigen/Dense>
#include <vector>

#include "ringsim/ring/ring_model.hpp"
#include "ringsim/ring/structure_spec.hpp"

namespace ringsim::ring {

struct ConformityOptions {
  double penalty_factor = 1e7;  ///< k_c / (EI/R⁴) [-]; penetration ≈ q_0/k_c
  int max_iterations = 100;     ///< Newton iterations [-]
  bool IsValid(std::string* why) const;
};

struct ConformityResult {
  Eigen::VectorXd in_plane;             ///< nodal (w, w', v, v') of the conformed ring
  std::vector<double> node_phi_rad;     ///< node angles [rad]
  std::vector<double> contact_N_m;      ///< bore reaction per unit length at each node (≥ 0) [N/m]
  double contact_fraction = 0.0;        ///< share of nodes touching the bore
  int iterations = 0;                   ///< Newton iterations
  bool converged = false;
};

/// The ring pressed outward by `load_N_m` into the bore `bore`.
ConformityResult ConformToBore(const RingFeModel& model, const BoreShape& bore, double load_N_m,
                               const ConformityOptions& options = {});

/// Ring–bore clearance Δ(φ) − w(φ) [m]: the film reference of SPEC §3 for a
/// ring that rests on the bore (≈ −q_0/k_c, i.e. 0, where in contact).
double BoreClearance_m(const RingGeometry& g, const BoreShape& bore, const Eigen::VectorXd& in_plane, double phi_rad);

}  // namespace ringsim::ring
