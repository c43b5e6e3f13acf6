// The x-line preconditioned BiCGSTAB of the 2D active-set solvers
// (line_krylov2d.hpp). For Swift–Stieber the operator is that of the direct
// step (FillStep in reynolds2d.cpp): free rows J δ with cavitated columns
// removed, cavitated rows δ = rhs.
#include "line_krylov2d.hpp"

#include <cmath>

namespace ringsim::reynolds::detail {
namespace {

using Eigen::VectorXd;

/// y = op x.
void Apply(const LineOperator2D& op, const VectorXd& x, VectorXd& y) {
  for (int r = 0; r < op.size; ++r) {
    double v = op.c[r] * x[r];
    const int nb[4] = {op.nb_w[r], op.nb_e[r], op.nb_s[r], op.nb_n[r]};
    const double cv[4] = {op.w[r], op.e[r], op.s[r], op.n[r]};
    for (int k = 0; k < 4; ++k)
      if (nb[k] >= 0 && cv[k] != 0.0) v += cv[k] * x[nb[k]];
    y[r] = v;
  }
}

/// Thomas factors of the x-line blocks; false on a zero pivot (a singular
/// line, e.g. a θ unknown without coefficients), left to the direct solve
/// rather than divided by (issue 9: no 1/0 under the debug build's traps).
bool FactorLines(const LineOperator2D& op, LineKrylovScratch& k) {
  const int nu = op.size;
  k.lower.resize(nu);
  k.inv.resize(nu);
  k.cp.resize(nu);
  for (int r = 0; r < nu; ++r) {
    const double lo = op.nb_w[r] >= 0 ? op.w[r] : 0.0, up = op.nb_e[r] >= 0 ? op.e[r] : 0.0;
    const double den = op.nb_w[r] >= 0 ? op.c[r] - lo * k.cp[r - 1] : op.c[r];  // x-lines are contiguous in r
    if (den == 0.0 || !std::isfinite(den)) return false;
    k.lower[r] = lo;
    k.inv[r] = 1.0 / den;
    k.cp[r] = up * k.inv[r];
  }
  return true;
}

/// z = P⁻¹ b, P the x-line block-diagonal part.
void Precondition(const LineOperator2D& op, const LineKrylovScratch& k, const VectorXd& b, VectorXd& z) {
  const int nu = op.size;
  for (int r = 0; r < nu; ++r) z[r] = (b[r] - (op.nb_w[r] >= 0 ? k.lower[r] * z[r - 1] : 0.0)) * k.inv[r];
  for (int r = nu - 2; r >= 0; --r)
    if (op.nb_e[r] >= 0) z[r] -= k.cp[r] * z[r + 1];
}

}  // namespace

bool SolveLineBicgstab(const LineOperator2D& op, const VectorXd& rhs, VectorXd& x, LineKrylovScratch& k,
                       double rel_tol, int max_iterations, int* iterations) {
  const int nu = op.size;
  if (!FactorLines(op, k)) {
    *iterations = 0;
    return false;  // the caller falls back to the direct solve
  }
  x.setZero(nu);
  k.r = rhs;
  k.rhat = rhs;
  k.p.setZero(nu);
  k.v.setZero(nu);
  k.y.resize(nu);
  k.z.resize(nu);
  k.t.resize(nu);
  k.sv.resize(nu);
  const double bnorm = rhs.norm();
  *iterations = 0;
  if (bnorm == 0.0) return true;
  double rho = 1.0, alpha = 1.0, omega = 1.0;
  for (int it = 1; it <= max_iterations; ++it) {
    *iterations = it;
    const double rho_new = k.rhat.dot(k.r);
    if (rho_new == 0.0 || !std::isfinite(rho_new)) return false;  // breakdown
    const double beta = (rho_new / rho) * (alpha / omega);
    k.p = k.r + beta * (k.p - omega * k.v);
    Precondition(op, k, k.p, k.y);
    Apply(op, k.y, k.v);
    alpha = rho_new / k.rhat.dot(k.v);
    k.sv = k.r - alpha * k.v;
    if (k.sv.norm() <= rel_tol * bnorm) {
      x += alpha * k.y;
      return true;
    }
    Precondition(op, k, k.sv, k.z);
    Apply(op, k.z, k.t);
    const double tt = k.t.squaredNorm();
    if (tt == 0.0) return false;
    omega = k.t.dot(k.sv) / tt;
    x += alpha * k.y + omega * k.z;
    k.r = k.sv - omega * k.t;
    rho = rho_new;
    if (k.r.norm() <= rel_tol * bnorm) return true;
    if (omega == 0.0) return false;
  }
  return false;
}

bool SolveStepLineBicgstab(const Reynolds2DWorkspace& ws, Reynolds2DWorkspace::Impl& s, double rel_tol,
                           int max_iterations, int* iterations) {
  // Pinned (cavitated) rows are identity rows, pinned columns are removed.
  const int nu = static_cast<int>(s.node_of.size());
  for (auto* v : {&s.op_c, &s.op_w, &s.op_e, &s.op_s, &s.op_n}) v->resize(nu);
  auto pinned = [&](int r) { return ws.cavitated[s.node_of[r]] != 0; };
  for (int r = 0; r < nu; ++r) {
    const bool pin = pinned(r);
    s.op_c[r] = pin ? 1.0 : s.j_c[r];
    auto coupled = [&](int nb, double v) { return nb >= 0 && !pin && !pinned(nb) ? v : 0.0; };
    s.op_w[r] = coupled(s.nb_w[r], s.j_w[r]);
    s.op_e[r] = coupled(s.nb_e[r], s.j_e[r]);
    s.op_s[r] = coupled(s.nb_s[r], s.j_s[r]);
    s.op_n[r] = coupled(s.nb_n[r], s.j_n[r]);
  }
  LineOperator2D op;
  op.size = nu;
  op.nb_w = s.nb_w.data();
  op.nb_e = s.nb_e.data();
  op.nb_s = s.nb_s.data();
  op.nb_n = s.nb_n.data();
  op.c = s.op_c.data();
  op.w = s.op_w.data();
  op.e = s.op_e.data();
  op.s = s.op_s.data();
  op.n = s.op_n.data();
  return SolveLineBicgstab(op, s.rhs, s.step, s.krylov, rel_tol, max_iterations, iterations);
}

}  // namespace ringsim::reynolds::detail
