// The x-line preconditioned BiCGSTAB of the 2D active-set solvers
// (line_krylov2d.hpp). For Swift–Stieber the operator is that of the direct
// step (FillStep in reynolds2d.cpp): free rows J δ with cavitated columns
// removed, cavitated rows δ = rhs.
#include "line_krylov2d.hpp"

#include <algorithm>
#include <cmath>

namespace ringsim::reynolds::detail {
namespace {

using Eigen::VectorXd;

/// The x-lines of op (rows [line_begin[l], line_begin[l + 1])) and the S/N
/// neighbour indices with an absent neighbour as the row itself (its
/// coefficient is 0 by the LineOperator2D contract), so that the product
/// has no branches. These depend on the pattern only, which is fixed for
/// the life of a scratch (both live in one workspace Impl), so they are
/// built once. False when the rows are not the documented layout (x-lines
/// contiguous in r), left to the direct solve.
bool BuildLines(const LineOperator2D& op, LineKrylovScratch& k) {
  const int nu = op.size;
  if (k.pattern_size == nu) return k.pattern_ok;
  k.pattern_size = nu;
  k.pattern_ok = false;
  k.nb_s.resize(nu);
  k.nb_n.resize(nu);
  k.line_begin.clear();
  for (int r = 0; r < nu; ++r) {
    const bool first = op.nb_w[r] < 0, last = op.nb_e[r] < 0;
    if (!first && op.nb_w[r] != r - 1) return false;
    if (!last && (op.nb_e[r] != r + 1 || r + 1 >= nu || op.nb_w[r + 1] != r)) return false;
    if (first) k.line_begin.push_back(r);
    k.nb_s[r] = op.nb_s[r] >= 0 ? op.nb_s[r] : r;
    k.nb_n[r] = op.nb_n[r] >= 0 ? op.nb_n[r] : r;
  }
  k.line_begin.push_back(nu);
  k.pattern_ok = true;
  return true;
}

/// Calls f(b0, L, K) for groups of K ≤ 4 consecutive x-lines of the same
/// length L starting at row b0 (rows b0 + q L + i, q < K, i < L). The
/// Thomas recurrences of one line are a chain of dependent operations;
/// interleaving the independent lines of a group lets the processor overlap
/// them (about 3× faster than line after line on this machine).
template <class F>
void ForLineGroups(const LineKrylovScratch& k, F&& f) {
  const int lines = static_cast<int>(k.line_begin.size()) - 1;
  for (int l = 0; l < lines;) {
    const int b0 = k.line_begin[l], L = k.line_begin[l + 1] - b0;
    int K = 1;
    while (K < 4 && l + K < lines && k.line_begin[l + K + 1] - k.line_begin[l + K] == L) ++K;
    f(b0, L, K);
    l += K;
  }
}

/// y = op x. Absent neighbours have coefficient 0 (the LineOperator2D
/// contract) on a valid index (BuildLines), so the interior rows need no
/// branches; x[r ∓ 1] across a line end is weighted 0.
void Apply(const LineOperator2D& op, const LineKrylovScratch& k, const VectorXd& x, VectorXd& y) {
  const int nu = op.size;
  const double *c = op.c, *w = op.w, *e = op.e, *s = op.s, *n = op.n;
  const int *S = k.nb_s.data(), *N = k.nb_n.data();
  const double* xv = x.data();
  double* yv = y.data();
  auto row = [&](int r) {
    double v = c[r] * xv[r] + s[r] * xv[S[r]] + n[r] * xv[N[r]];
    if (r > 0) v += w[r] * xv[r - 1];
    if (r + 1 < nu) v += e[r] * xv[r + 1];
    return v;
  };
  if (nu == 0) return;
  yv[0] = row(0);
  for (int r = 1; r + 1 < nu; ++r)
    yv[r] = c[r] * xv[r] + w[r] * xv[r - 1] + e[r] * xv[r + 1] + s[r] * xv[S[r]] + n[r] * xv[N[r]];
  if (nu > 1) yv[nu - 1] = row(nu - 1);
}

/// Thomas factors of the x-line blocks; false on a zero pivot (a singular
/// line, e.g. a θ unknown without coefficients), left to the direct solve
/// rather than divided by (issue 9: no 1/0 under the debug build's traps).
bool FactorLines(const LineOperator2D& op, LineKrylovScratch& k) {
  if (!BuildLines(op, k)) return false;
  const int nu = op.size;
  k.inv.resize(nu);
  k.cp.resize(nu);
  bool ok = true;
  ForLineGroups(k, [&](int b0, int L, int K) {
    for (int i = 0; i < L; ++i)
      for (int q = 0; q < K; ++q) {
        const int r = b0 + q * L + i;
        const double den = i > 0 ? op.c[r] - op.w[r] * k.cp[r - 1] : op.c[r];
        if (den == 0.0 || !std::isfinite(den)) {
          ok = false;
          k.inv[r] = 0.0;  // keeps the recurrence finite; the solve is abandoned
        } else {
          k.inv[r] = 1.0 / den;
        }
        k.cp[r] = op.e[r] * k.inv[r];
      }
  });
  return ok;
}

/// z = P⁻¹ b, P the x-line block-diagonal part (forward elimination with
/// the sub-diagonal op.w, then back substitution, each interleaved over the
/// lines of a group).
void Precondition(const LineOperator2D& op, const LineKrylovScratch& k, const VectorXd& b, VectorXd& z) {
  const double *lower = op.w, *inv = k.inv.data(), *cp = k.cp.data(), *bv = b.data();
  double* zv = z.data();
  ForLineGroups(k, [&](int b0, int L, int K) {
    for (int q = 0; q < K; ++q) zv[b0 + q * L] = bv[b0 + q * L] * inv[b0 + q * L];
    for (int i = 1; i < L; ++i)
      for (int q = 0; q < K; ++q) {
        const int r = b0 + q * L + i;
        zv[r] = (bv[r] - lower[r] * zv[r - 1]) * inv[r];
      }
    for (int i = L - 2; i >= 0; --i)
      for (int q = 0; q < K; ++q) {
        const int r = b0 + q * L + i;
        zv[r] -= cp[r] * zv[r + 1];
      }
  });
}

}  // namespace

bool SolveLineBicgstab(const LineOperator2D& op, const VectorXd& rhs, VectorXd& x, LineKrylovScratch& k,
                       double rel_tol, int max_iterations, int* iterations, OuterStop outer,
                       bool same_operator) {
  const int nu = op.size;
  if (!(same_operator && k.factored && static_cast<int>(k.inv.size()) == nu)) k.factored = FactorLines(op, k);
  if (!k.factored) {
    *iterations = 0;
    return false;  // the caller falls back to the direct solve
  }
  // x = 0 and p = v = 0 are implied by the first iteration's assignments
  // below (no fills of the three vectors per solve).
  x.resize(nu);
  k.r = rhs;
  k.rhat = rhs;
  k.p.resize(nu);
  k.v.resize(nu);
  k.y.resize(nu);
  k.z.resize(nu);
  k.t.resize(nu);
  k.sv.resize(nu);
  const double bnorm = rhs.norm();
  *iterations = 0;
  if (bnorm == 0.0) {
    x.setZero();
    return true;
  }
  // A NaN anywhere is never good enough, so a breakdown is not accepted
  // as converged (std::isnan: quiet, no FP trap).
  auto good_enough = [&](const VectorXd& r) {
    const double norm = r.norm();
    if (!std::isfinite(norm)) return false;
    if (norm <= rel_tol * bnorm) return true;
    if (outer.weight == nullptr) return false;
    double worst = 0.0;
    bool nan = false;
    for (int i = 0; i < nu; ++i) {
      const double v = outer.weight[i] * std::abs(r[i]);
      nan |= std::isnan(v);
      worst = v > worst ? v : worst;
    }
    return !nan && worst <= outer.abs_tol;
  };
  double rho = 1.0, alpha = 1.0, omega = 1.0;
  for (int it = 1; it <= max_iterations; ++it) {
    *iterations = it;
    const double rho_new = k.rhat.dot(k.r);
    if (rho_new == 0.0 || !std::isfinite(rho_new)) return false;  // breakdown
    if (it == 1) {
      k.p = k.r;
    } else {
      const double beta = (rho_new / rho) * (alpha / omega);
      k.p = k.r + beta * (k.p - omega * k.v);
    }
    Precondition(op, k, k.p, k.y);
    Apply(op, k, k.y, k.v);
    alpha = rho_new / k.rhat.dot(k.v);
    k.sv = k.r - alpha * k.v;
    if (good_enough(k.sv)) {
      if (it == 1) x = alpha * k.y; else x += alpha * k.y;
      return true;
    }
    Precondition(op, k, k.sv, k.z);
    Apply(op, k, k.z, k.t);
    const double tt = k.t.squaredNorm();
    if (tt == 0.0) return false;
    omega = k.t.dot(k.sv) / tt;
    if (it == 1) x = alpha * k.y + omega * k.z; else x += alpha * k.y + omega * k.z;
    k.r = k.sv - omega * k.t;
    rho = rho_new;
    if (good_enough(k.r)) return true;
    if (omega == 0.0) return false;
  }
  return false;
}

bool SolveStepLineBicgstab(const Reynolds2DWorkspace& ws, Reynolds2DWorkspace::Impl& s, double rel_tol,
                           int max_iterations, int* iterations, double outer_tol) {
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
  // The outer test (reynolds2d.cpp): F/A_ii on free rows, the gap on pinned
  // ones; after a step on this set F_new = −residual on the free rows.
  OuterStop outer;
  if (outer_tol > 0.0) {
    s.krylov_weight.resize(nu);
    for (int r = 0; r < nu; ++r) s.krylov_weight[r] = pinned(r) ? 1.0 : 1.0 / s.a_diag[r];
    outer = {s.krylov_weight.data(), outer_tol};
  }
  return SolveLineBicgstab(op, s.rhs, s.step, s.krylov, rel_tol, max_iterations, iterations, outer);
}

}  // namespace ringsim::reynolds::detail
