// The x-line preconditioned BiCGSTAB step of the 2D active-set solver
// (line_krylov2d.hpp); the same operator as the direct step (FillStep in
// reynolds2d.cpp): free rows J δ with cavitated columns removed, cavitated
// rows δ = rhs.
#include "line_krylov2d.hpp"

#include <cmath>

namespace ringsim::reynolds::detail {
namespace {

using Impl = Reynolds2DWorkspace::Impl;
using Eigen::VectorXd;

bool Pinned(const Reynolds2DWorkspace& ws, const Impl& s, int r) { return ws.cavitated[s.node_of[r]] != 0; }

/// y = M x for the step operator.
void Apply(const Reynolds2DWorkspace& ws, const Impl& s, const VectorXd& x, VectorXd& y) {
  const int nu = static_cast<int>(s.node_of.size());
  for (int r = 0; r < nu; ++r) {
    if (Pinned(ws, s, r)) {
      y[r] = x[r];
      continue;
    }
    double v = s.j_c[r] * x[r];
    const int nb[4] = {s.nb_w[r], s.nb_e[r], s.nb_s[r], s.nb_n[r]};
    const double jv[4] = {s.j_w[r], s.j_e[r], s.j_s[r], s.j_n[r]};
    for (int k = 0; k < 4; ++k)
      if (nb[k] >= 0 && !Pinned(ws, s, nb[k])) v += jv[k] * x[nb[k]];
    y[r] = v;
  }
}

/// Thomas factors of the x-line blocks (pinned rows: identity).
void FactorLines(const Reynolds2DWorkspace& ws, Impl& s) {
  const int nu = static_cast<int>(s.node_of.size());
  s.line_lower.resize(nu);
  s.line_inv.resize(nu);
  s.line_cp.resize(nu);
  for (int r = 0; r < nu; ++r) {
    const bool pin = Pinned(ws, s, r);
    const bool has_w = s.nb_w[r] >= 0 && !pin && !Pinned(ws, s, s.nb_w[r]);
    const bool has_e = s.nb_e[r] >= 0 && !pin && !Pinned(ws, s, s.nb_e[r]);
    const double lo = has_w ? s.j_w[r] : 0.0, up = has_e ? s.j_e[r] : 0.0;
    const double d = pin ? 1.0 : s.j_c[r];
    const double den = s.nb_w[r] >= 0 ? d - lo * s.line_cp[r - 1] : d;  // x-lines are contiguous in r
    s.line_lower[r] = lo;
    s.line_inv[r] = 1.0 / den;
    s.line_cp[r] = up * s.line_inv[r];
  }
}

/// z = P⁻¹ b, P the x-line block-diagonal part.
void Precondition(const Impl& s, const VectorXd& b, VectorXd& z) {
  const int nu = static_cast<int>(s.node_of.size());
  for (int r = 0; r < nu; ++r)
    z[r] = (b[r] - (s.nb_w[r] >= 0 ? s.line_lower[r] * z[r - 1] : 0.0)) * s.line_inv[r];
  for (int r = nu - 2; r >= 0; --r)
    if (s.nb_e[r] >= 0) z[r] -= s.line_cp[r] * z[r + 1];
}

}  // namespace

bool SolveStepLineBicgstab(const Reynolds2DWorkspace& ws, Impl& s, double rel_tol, int max_iterations,
                           int* iterations) {
  const int nu = static_cast<int>(s.node_of.size());
  FactorLines(ws, s);
  VectorXd& x = s.step;
  x.setZero(nu);
  VectorXd r = s.rhs, rhat = s.rhs, p = VectorXd::Zero(nu), v = VectorXd::Zero(nu);
  VectorXd y(nu), z(nu), t(nu), sv(nu);
  const double bnorm = s.rhs.norm();
  *iterations = 0;
  if (bnorm == 0.0) return true;
  double rho = 1.0, alpha = 1.0, omega = 1.0;
  for (int it = 1; it <= max_iterations; ++it) {
    *iterations = it;
    const double rho_new = rhat.dot(r);
    if (rho_new == 0.0 || !std::isfinite(rho_new)) return false;  // breakdown
    const double beta = (rho_new / rho) * (alpha / omega);
    p = r + beta * (p - omega * v);
    Precondition(s, p, y);
    Apply(ws, s, y, v);
    alpha = rho_new / rhat.dot(v);
    sv = r - alpha * v;
    if (sv.norm() <= rel_tol * bnorm) {
      x += alpha * y;
      return true;
    }
    Precondition(s, sv, z);
    Apply(ws, s, z, t);
    const double tt = t.squaredNorm();
    if (tt == 0.0) return false;
    omega = t.dot(sv) / tt;
    x += alpha * y + omega * z;
    r = sv - omega * t;
    rho = rho_new;
    if (r.norm() <= rel_tol * bnorm) return true;
    if (omega == 0.0) return false;
  }
  return false;
}

}  // namespace ringsim::reynolds::detail
