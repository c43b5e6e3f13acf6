#pragma once
// Time integration of the uncoupled modal equations (seed Eq. 8 with modal
// damping): ζ̈_j + 2 ξ ω_j ζ̇_j + ω_j² ζ_j = Q_j(t), mass-normalised modes.
//   kNewmark:     average acceleration (γ = ½, β = ¼; Newmark 1959): second
//                 order, unconditionally stable, and for ξ = 0, Q = 0 it
//                 conserves E = ½(ζ̇² + ω²ζ²) exactly (trapezoidal rule).
//   kQuasiStatic: stiffness only, ζ_j = Q_j/ω_j²; rigid-body modes (ω = 0)
//                 stay at ζ = 0 — the ring's rigid motion is the cycle's
//                 business (radial balance h_m, the groove), not the modes'.
// Entries marked in `quasi_static` (the residual shapes of a static
// correction, modal_basis.hpp) take ζ = Q/ω² under either kind.
// The integrator is immutable after SetTimeStep; states are the caller's,
// so a coupling loop can try several Q_{n+1} from the same committed state.
#include <Eigen/Dense>
#include <vector>

#include "ringsim/ring/structure_spec.hpp"

namespace ringsim::ring {

struct ModalState {
  Eigen::VectorXd q, qd, qdd;  ///< ζ, ζ̇, ζ̈ per kept mode
  void Resize(int n);          ///< zero state of n modes
};

class ModalIntegrator {
 public:
  /// `quasi_static`: empty, or one flag per mode (1: ζ = Q/ω² always).
  ModalIntegrator(Eigen::VectorXd omega_rad_s, double damping_ratio, RingIntegrator kind,
                  std::vector<char> quasi_static = {});

  int size() const { return static_cast<int>(omega_.size()); }
  RingIntegrator kind() const { return kind_; }
  /// Sets Δt [s] (> 0) and precomputes the per-mode coefficients.
  void SetTimeStep(double dt_s);
  double time_step_s() const { return dt_; }

  /// Makes the state consistent with the loads Q at its time: ζ̈ from the
  /// equation of motion (Newmark), or the static ζ (quasi-static).
  void Start(const Eigen::VectorXd& Q, ModalState* s) const;
  /// One step from `from` (time t) to `to` (t + Δt) under Q(t + Δt). `to`
  /// must be sized; it may not alias `from`. No allocation.
  void Step(const ModalState& from, const Eigen::VectorXd& Q_next, ModalState* to) const;
  /// ∂ζ_{n+1}/∂Q_{n+1} per mode (diagonal): Δt²/4 / (1 + ξωΔt + ω²Δt²/4)
  /// for Newmark, 1/ω² (0 for rigid modes) quasi-static. For Newton coupling.
  const Eigen::VectorXd& compliance() const { return compliance_; }
  /// Modal energy Σ ½(ζ̇² + ω²ζ²) [J].
  double Energy(const ModalState& s) const;

 private:
  Eigen::VectorXd omega_, damping_, stiffness_, inv_lead_, compliance_;
  double ratio_ = 0.0;
  double dt_ = 0.0;
  RingIntegrator kind_;
  std::vector<char> static_;  ///< per mode: quasi-static whatever kind_
  bool any_static_ = false;
};

}  // namespace ringsim::ring
