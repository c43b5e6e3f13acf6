#pragma once
// GMRES on a small dense unknown (the elastic coupling's Δ on the ring's
// columns, ElasticCoupling) with the operator given as a function: each
// product is a radial balance at a probed film, so the operator is never
// formed (Jacobian-free Newton–Krylov; Knoll & Keyes 2004, J. Comput. Phys.
// 193, 357). Saad & Schultz's GMRES without restart: the Arnoldi basis by
// modified Gram–Schmidt, the least-squares problem by Givens rotations.
#include <functional>

#include <Eigen/Dense>

namespace ringsim::cycle {

struct GmresResult {
  Eigen::VectorXd x;               ///< the approximate solution (0 when nothing was done)
  int iterations = 0;              ///< operator products spent
  double relative_residual = 1.0;  ///< ‖b − A x‖₂ / ‖b‖₂ of x (GMRES's own estimate)
  bool failed = false;             ///< the operator returned false (x is the last good iterate)
};

/// Solves A x = b from x = 0 until ‖b − A x‖₂ ≤ relative_tolerance ‖b‖₂ or
/// max_iterations products. `apply(v, Av)` writes A v and returns false when
/// it cannot (then the iteration stops with the best x so far). The result's
/// x minimises ‖b − A x‖₂ over the Krylov space built.
GmresResult SolveGmres(const std::function<bool(const Eigen::VectorXd& v, Eigen::VectorXd& av)>& apply,
                       const Eigen::VectorXd& b, double relative_tolerance, int max_iterations);

}  // namespace ringsim::cycle
