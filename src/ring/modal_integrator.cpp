// Newmark average acceleration per mode (docs/theory.md, "Ring structure").
#include "ringsim/ring/modal_integrator.hpp"

#include <cmath>
#include <stdexcept>

namespace ringsim::ring {
namespace {

// ω below this is a rigid-body mode for the quasi-static option [rad/s].
constexpr double kRigidOmega = 1e-3;

}  // namespace

void ModalState::Resize(int n) {
  q.setZero(n);
  qd.setZero(n);
  qdd.setZero(n);
}

ModalIntegrator::ModalIntegrator(Eigen::VectorXd omega, double damping_ratio, RingIntegrator kind,
                                 std::vector<char> quasi_static)
    : omega_(std::move(omega)), ratio_(damping_ratio), kind_(kind), static_(std::move(quasi_static)) {
  if (!(damping_ratio >= 0.0 && std::isfinite(damping_ratio)))
    throw std::invalid_argument("modal integrator: damping ratio must be finite and >= 0");
  if (!static_.empty() && static_.size() != static_cast<std::size_t>(omega_.size()))
    throw std::invalid_argument("modal integrator: one quasi-static flag per mode");
  static_.resize(omega_.size(), 0);
  for (char f : static_) any_static_ = any_static_ || f != 0;
  damping_ = 2.0 * ratio_ * omega_;
  stiffness_ = omega_.cwiseAbs2();
  inv_lead_.setZero(size());
  compliance_.setZero(size());
  if (kind_ == RingIntegrator::kQuasiStatic)
    for (int j = 0; j < size(); ++j) compliance_(j) = omega_(j) > kRigidOmega ? 1.0 / stiffness_(j) : 0.0;
}

void ModalIntegrator::SetTimeStep(double dt) {
  if (!(dt > 0.0 && std::isfinite(dt))) throw std::invalid_argument("modal integrator: time step must be > 0");
  dt_ = dt;
  if (kind_ == RingIntegrator::kQuasiStatic) return;
  for (int j = 0; j < size(); ++j) {
    // ζ̈_{n+1} (1 + cΔt/2 + kΔt²/4) = Q_{n+1} − c ζ̇* − k ζ*
    inv_lead_(j) = 1.0 / (1.0 + 0.5 * damping_(j) * dt + 0.25 * stiffness_(j) * dt * dt);
    compliance_(j) = static_[j] ? 1.0 / stiffness_(j) : 0.25 * dt * dt * inv_lead_(j);
  }
}

void ModalIntegrator::Start(const Eigen::VectorXd& Q, ModalState* s) const {
  if (kind_ == RingIntegrator::kQuasiStatic) {
    s->q = compliance_.cwiseProduct(Q);
    s->qd.setZero();
    s->qdd.setZero();
    return;
  }
  s->qdd = Q - damping_.cwiseProduct(s->qd) - stiffness_.cwiseProduct(s->q);
  if (!any_static_) return;
  for (int j = 0; j < size(); ++j)
    if (static_[j]) s->q(j) = compliance_(j) * Q(j), s->qd(j) = 0.0, s->qdd(j) = 0.0;
}

void ModalIntegrator::Step(const ModalState& from, const Eigen::VectorXd& Q, ModalState* to) const {
  if (kind_ == RingIntegrator::kQuasiStatic) {
    to->q = compliance_.cwiseProduct(Q);
    to->qd = (to->q - from.q) / dt_;
    to->qdd.setZero();
    return;
  }
  const double h = dt_;
  for (int j = 0; j < size(); ++j) {
    // Predictors (the parts of ζ, ζ̇ known at t_n), then the corrector.
    const double q_star = from.q(j) + h * from.qd(j) + 0.25 * h * h * from.qdd(j);
    const double v_star = from.qd(j) + 0.5 * h * from.qdd(j);
    const double a = (Q(j) - damping_(j) * v_star - stiffness_(j) * q_star) * inv_lead_(j);
    to->qdd(j) = a;
    to->qd(j) = v_star + 0.5 * h * a;
    to->q(j) = q_star + 0.25 * h * h * a;
  }
  if (!any_static_) return;
  for (int j = 0; j < size(); ++j)
    if (static_[j]) {
      to->q(j) = compliance_(j) * Q(j);
      to->qd(j) = (to->q(j) - from.q(j)) / h;
      to->qdd(j) = 0.0;
    }
}

double ModalIntegrator::Energy(const ModalState& s) const {
  return 0.5 * (s.qd.squaredNorm() + stiffness_.dot(s.q.cwiseAbs2()));
}

}  // namespace ringsim::ring
