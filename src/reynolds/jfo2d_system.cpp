// SPEC §5: the 2D JFO rows (jfo2d_system.hpp). Each row is the mass
// balance of ρθh over the control volume dx × dy divided by dy, as the
// Swift–Stieber rows of assembly2d.cpp:
//   R = [k_{i−½}(p − p_W) + k_{i+½}(p − p_E)]/dx + (dx/dy²)[k_{j−½}(p − p_S) + k_{j+½}(p − p_N)]
//     + a_{i+½} θ_up − a_{i−½} θ_up + (dx/Δt)(ρθh − (ρθh)^old),
// a = u (ρh)_face; θ = 1 gives the Swift–Stieber rows, a uniform film the
// 1D JFO rows of jfo1d.cpp.
#include "jfo2d_system.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "line_krylov2d.hpp"
#include "ringsim/common/input_error.hpp"

namespace ringsim::reynolds::detail {

void PrepareJfo2D(const Grid2D& g, const Reynolds2DWorkspace& ws, Jfo2DWorkspace& jws) {
  const auto& s = *ws.impl;
  if (jws.impl && jws.impl->built_for == &s && jws.impl->nx == g.nx() && jws.impl->nphi == g.nphi() &&
      jws.impl->gap_column == g.gap_column && static_cast<int>(jws.theta.size()) == g.size())
    return;
  jws.impl = std::make_unique<Jfo2DWorkspace::Impl>();
  auto& J = *jws.impl;
  J.built_for = &s;
  J.nx = g.nx();
  J.nphi = g.nphi();
  J.gap_column = g.gap_column;
  jws.warm = false;
  jws.theta.assign(g.size(), 1.0);
  jws.full.assign(g.size(), 1);
  jws.p_pin.assign(g.size(), 0.0);
  jws.inlet_gas.assign(g.size(), 0);
  J.a_x.assign((g.nx() - 1) * g.nphi(), 0.0);
  J.closed_x.assign((g.nx() - 1) * g.nphi(), 0);
  const int nu = static_cast<int>(s.node_of.size());
  for (auto* v : {&J.residual, &J.jp_c, &J.jp_w, &J.jp_e, &J.jp_s, &J.jp_n, &J.jt_c, &J.jt_w, &J.jt_e, &J.a_diag,
                  &J.op_c, &J.op_w, &J.op_e, &J.op_s, &J.op_n, &J.dz_dh})
    v->assign(nu, 0.0);
  J.rhs.setZero(nu);
  J.step.setZero(nu);
  J.matrix = s.matrix;  // the 5-point pattern: the mixed unknown only drops entries
}

namespace {

/// The node fields one assembly reads (AssembleJfo2D).
struct RowArrays {
  const double *h, *rho, *dm, *drho, *p, *th, *rho_h_old;
};

/// The JFO rows of column j's interior nodes (rows r0 …), after the face
/// loop: squeeze and the upwind direction as template arguments, so that
/// the loop over i has no branches.
template <bool kSqueeze, bool kForward>
void JfoRows(const RowArrays& a, Reynolds2DWorkspace::Impl& s, Jfo2DWorkspace::Impl& J, const Grid2D& g, int j,
             int r0, double u, double inv_dx, double cy, double sq) {
  const int nx = g.nx();
  const ColumnIndex col(g, j);
  const int fx = col.fx;
  const double *h = a.h, *rho = a.rho, *dm = a.dm, *drho = a.drho, *p = a.p, *th = a.th;
  const double *kx = s.k_x.data() + fx, *hx = s.h_x.data() + fx, *ax = J.a_x.data() + fx;
  const double* cx = s.couette_x.data() + fx;
  const double *ky = s.k_y.data(), *hy = s.h_y.data();
  auto half_h3 = [](double hf) { return hf * hf * hf / 24.0; };
  for (int i = 1; i + 1 < nx; ++i) {
    const int r = r0 + i - 1, node = col.c + i, W = node - 1, E = node + 1, S = col.cs + i, N = col.cn + i;
    const RowConductances k(kx, ky, i, node, S, inv_dx, cy);
    const double kw = k.w, ke = k.e, ks = k.s, kn = k.n, diag = k.diag;
    J.a_diag[r] = diag;
    const double tw = kForward ? th[W] : th[node], te = kForward ? th[node] : th[E];
    const double dpw = p[node] - p[W], dpe = p[node] - p[E], dps = p[node] - p[S], dpn = p[node] - p[N];
    double R = kw * dpw + ke * dpe + ks * dps + kn * dpn + cx[i] - cx[i - 1];
    if (kSqueeze) R += sq * (rho[node] * th[node] * h[node] - a.rho_h_old[node]);
    J.residual[r] = R;
    // ∂R/∂p: conductances through ρ/η of both face nodes, Couette and
    // squeeze through ρ (all zero for a constant-property oil).
    const double hw = hx[i - 1], he = hx[i];
    const double gw = half_h3(hw) * dpw * inv_dx, ge = half_h3(he) * dpe * inv_dx;
    const double gs = half_h3(hy[S]) * dps * cy, gn = half_h3(hy[node]) * dpn * cy;
    double jc = diag + dm[node] * (gw + ge + gs + gn) + 0.5 * u * drho[node] * (he * te - hw * tw);
    if (kSqueeze) jc += sq * drho[node] * th[node] * h[node];
    J.jp_c[r] = jc;
    J.jp_w[r] = -kw + dm[W] * gw - 0.5 * u * drho[W] * hw * tw;
    J.jp_e[r] = -ke + dm[E] * ge + 0.5 * u * drho[E] * he * te;
    J.jp_s[r] = -ks + dm[S] * gs;
    J.jp_n[r] = -kn + dm[N] * gn;
    // ∂R/∂θ: the Couette flux of the face downstream of each upwind node.
    const double own = kSqueeze ? sq * rho[node] * h[node] : 0.0;
    J.jt_c[r] = (kForward ? ax[i] : -ax[i - 1]) + own;
    J.jt_w[r] = kForward ? -ax[i - 1] : 0.0;
    J.jt_e[r] = kForward ? 0.0 : ax[i];
  }
}

}  // namespace

void AssembleJfo2D(const Grid2D& g, const Reynolds2DInput& in, Reynolds2DWorkspace& ws, Jfo2DWorkspace& jws) {
  auto& s = *ws.impl;
  auto& J = *jws.impl;
  const int nx = g.nx(), nphi = g.nphi();
  const double dx = g.x.dx_m, inv_dx = 1.0 / dx;
  const double cy = dx / (g.dy_m * g.dy_m);  // φ-face weight relative to x-faces
  const double u = in.entrainment_m_s;
  const double* h = in.h_node_m.data();
  const double* rho = ws.rho_kg_m3.data();
  const double* m = s.m.data();
  const double* dm = s.dm_dp.data();
  const double* drho = s.drho_dp.data();
  const double* p = ws.p_Pa.data();
  const double* th = jws.theta.data();
  for (int j = 0; j < nphi; ++j) {
    const int jn = (j + 1) % nphi;
    for (int i = 0; i + 1 < nx; ++i) {
      const int f = j * (nx - 1) + i, a = g.Index(i, j), b = a + 1;
      const double hf = in.h_xface_m.empty() ? 0.5 * (h[a] + h[b]) : in.h_xface_m[f];
      s.h_x[f] = hf;
      s.k_x[f] = J.closed_x[f] ? 0.0 : 0.5 * (m[a] + m[b]) * (hf * hf * hf / 12.0);
      J.a_x[f] = u * 0.5 * (rho[a] + rho[b]) * hf;
      s.couette_x[f] = J.a_x[f] * th[UpwindNode(a, b, u)];
    }
    for (int i = 0; i < nx; ++i) {
      const int a = g.Index(i, j), b = g.Index(i, jn);
      const double hf = 0.5 * (h[a] + h[b]);
      s.h_y[a] = hf;
      s.k_y[a] = 0.5 * (m[a] + m[b]) * (hf * hf * hf / 12.0);
    }
  }
  RowArrays rows{h, rho, dm, drho, p, th, in.dt_s > 0.0 ? in.rho_h_old_kg_m2.data() : nullptr};
  const bool squeeze = in.dt_s > 0.0, forward = u >= 0.0;
  const auto kernel = squeeze ? (forward ? &JfoRows<true, true> : &JfoRows<true, false>)
                              : (forward ? &JfoRows<false, true> : &JfoRows<false, false>);
  const double sq = squeeze ? dx / in.dt_s : 0.0;
  ForUnknownColumns(g, [&](int j, int r0) { kernel(rows, s, J, g, j, r0, u, inv_dx, cy, sq); });
}

void LoadJfoStep(const Reynolds2DWorkspace& ws, Jfo2DWorkspace& jws, double p_cav, bool load_rhs) {
  const auto& s = *ws.impl;
  auto& J = *jws.impl;
  const int nu = static_cast<int>(s.node_of.size());
  const double* p = ws.p_Pa.data();
  const double* th = jws.theta.data();
  const double* pin = jws.p_pin.data();
  const char* full = jws.full.data();
  for (int r = 0; r < nu; ++r) {
    const int node = s.node_of[r];
    const int nb[4] = {s.nb_w[r], s.nb_e[r], s.nb_s[r], s.nb_n[r]};
    const double jp[4] = {J.jp_w[r], J.jp_e[r], J.jp_s[r], J.jp_n[r]};
    const double jt[4] = {J.jt_w[r], J.jt_e[r], 0.0, 0.0};
    double* op[4] = {&J.op_w[r], &J.op_e[r], &J.op_s[r], &J.op_n[r]};
    double rhs = -J.residual[r];
    const bool fd = full[node];
    if (fd) {
      J.op_c[r] = J.jp_c[r];
      rhs -= J.jt_c[r] * (1.0 - th[node]);
    } else {
      J.op_c[r] = std::max(J.jt_c[r], 1e-14 * J.a_diag[r] * std::max(1.0, std::abs(p_cav)));
      rhs -= J.jp_c[r] * (pin[node] - p[node]);
    }
    for (int k = 0; k < 4; ++k) {
      if (nb[k] < 0) {  // Dirichlet neighbour: its change is 0
        *op[k] = 0.0;
        continue;
      }
      const int q = s.node_of[nb[k]];
      if (full[q]) {
        *op[k] = jp[k];
        rhs -= jt[k] * (1.0 - th[q]);
      } else {
        *op[k] = jt[k];
        rhs -= jp[k] * (pin[q] - p[q]);
      }
    }
    if (load_rhs) J.rhs[r] = rhs;
  }
}

void SolveJfoStep(const Reynolds2DWorkspace& ws, Jfo2DWorkspace& jws, const Reynolds2DOptions& opt,
                  int* krylov_iterations, OuterStop outer, bool same_operator) {
  const auto& s = *ws.impl;
  auto& J = *jws.impl;
  const int nu = static_cast<int>(s.node_of.size());
  if (opt.linear_solver == LinearSolver2D::kLineBicgstab) {
    LineOperator2D op;
    op.size = nu;
    op.nb_w = s.nb_w.data();
    op.nb_e = s.nb_e.data();
    op.nb_s = s.nb_s.data();
    op.nb_n = s.nb_n.data();
    op.c = J.op_c.data();
    op.w = J.op_w.data();
    op.e = J.op_e.data();
    op.s = J.op_s.data();
    op.n = J.op_n.data();
    int its = 0;
    const bool ok =
        SolveLineBicgstab(op, J.rhs, J.step, J.krylov, opt.krylov_tolerance, opt.krylov_max_iterations, &its, outer,
                          same_operator);
    *krylov_iterations += its;
    if (ok) return;
  }
  double* v = J.matrix.valuePtr();
  for (int r = 0; r < nu; ++r) {
    v[s.pos_c[r]] = J.op_c[r];
    const int pos[4] = {s.pos_w[r], s.pos_e[r], s.pos_s[r], s.pos_n[r]};
    const double c[4] = {J.op_w[r], J.op_e[r], J.op_s[r], J.op_n[r]};
    for (int k = 0; k < 4; ++k)
      if (pos[k] >= 0) v[pos[k]] = c[k];
  }
  // A column of zeros (a θ unknown no flux reaches) is singular: say so
  // before SparseLU divides by its zero pivot (issue 9: a 1/0 under the
  // debug build's traps, and the same SolverError the LU would give).
  for (int col = 0; col < J.matrix.outerSize(); ++col) {
    bool any = false;
    for (Eigen::SparseMatrix<double>::InnerIterator it(J.matrix, col); it && !any; ++it) any = it.value() != 0.0;
    if (!any)
      throw SolverError("SolveJfo2D: sparse LU factorisation failed: the matrix is singular (column " +
                        std::to_string(col) + " is zero)");
  }
  if (!J.lu_analyzed) J.lu.analyzePattern(J.matrix), J.lu_analyzed = true;
  J.lu.factorize(J.matrix);
  if (J.lu.info() != Eigen::Success)
    throw SolverError("SolveJfo2D: sparse LU factorisation failed: " + J.lu.lastErrorMessage());
  J.step = J.lu.solve(J.rhs);
}

}  // namespace ringsim::reynolds::detail
