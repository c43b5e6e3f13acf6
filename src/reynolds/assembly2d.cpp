// SPEC §5: finite-volume assembly of the 2D Reynolds equation (seed Eq. 18
// with the ∂y term, y = Rφ). Each row is the negated mass balance of the
// control volume dx × dy divided by dy:
//   F = [k_{i−½}(p − p_W) + k_{i+½}(p − p_E)]/dx
//     + (dx/dy²)[k_{j−½}(p − p_S) + k_{j+½}(p − p_N)] + (C_{i+½} − C_{i−½}),
// k = ½(ρ/η|_a + ρ/η|_b) h³/12 at a face, C = u ½(ρ_a + ρ_b) h the Couette
// flux; with a uniform film the ∂y terms vanish and the rows are the 1D
// solver's (assembly.cpp).
#include "assembly2d.hpp"

#include <cmath>

namespace ringsim::reynolds::detail {

void Prepare2D(const Grid2D& g, Reynolds2DWorkspace& ws) {
  const int nx = g.nx(), nphi = g.nphi(), n = g.size();
  if (ws.impl && ws.impl->nx == nx && ws.impl->nphi == nphi && ws.impl->gap_column == g.gap_column)
    return;
  ws.impl = std::make_unique<Reynolds2DWorkspace::Impl>();  // new grid: new numbering and analysis
  auto& s = *ws.impl;
  s.nx = nx;
  s.nphi = nphi;
  s.gap_column = g.gap_column;
  ws.warm = false;
  ws.p_Pa.assign(n, 0.0);
  ws.rho_kg_m3.assign(n, 0.0);
  ws.eta_Pa_s.assign(n, 0.0);
  ws.cavitated.assign(n, 0);
  for (auto* v : {&s.thinning, &s.drho_dp, &s.m, &s.dm_dp, &s.h_y, &s.k_y, &s.p_properties}) v->assign(n, 0.0);
  for (auto* v : {&s.h_x, &s.k_x, &s.couette_x}) v->assign((nx - 1) * nphi, 0.0);
  s.unknown_of.assign(n, -1);
  for (int j = 0; j < nphi; ++j) {
    if (g.gap_column[j]) continue;
    for (int i = 1; i + 1 < nx; ++i) {
      s.unknown_of[g.Index(i, j)] = static_cast<int>(s.node_of.size());
      s.node_of.push_back(g.Index(i, j));
      s.col_of.push_back(j);
      s.node_s.push_back(g.Index(i, (j + nphi - 1) % nphi));
      s.node_n.push_back(g.Index(i, (j + 1) % nphi));
    }
  }
  const int m = static_cast<int>(s.node_of.size());
  for (auto* v : {&s.residual, &s.a_diag, &s.source, &s.j_c, &s.j_w, &s.j_e, &s.j_s, &s.j_n, &s.p_prev})
    v->assign(m, 0.0);
  // Pattern: the 5-point stencil among unknowns (periodic in φ).
  std::vector<Eigen::Triplet<double>> t;
  t.reserve(5 * m);
  auto neighbour = [&](int r, int di, int dj) {
    const int node = s.node_of[r];
    const int i = node % nx + di, j = ((node / nx + dj) % nphi + nphi) % nphi;
    return s.unknown_of[g.Index(i, j)];
  };
  for (int r = 0; r < m; ++r) {
    t.emplace_back(r, r, 1.0);
    for (auto [di, dj] : {std::pair{-1, 0}, {1, 0}, {0, -1}, {0, 1}}) {
      const int c = neighbour(r, di, dj);
      if (c >= 0) t.emplace_back(r, c, 0.0);
    }
  }
  s.matrix.resize(m, m);
  s.matrix.setFromTriplets(t.begin(), t.end());
  s.matrix.makeCompressed();
  const double* base = s.matrix.valuePtr();
  auto pos = [&](int r, int c) { return c < 0 ? -1 : static_cast<int>(&s.matrix.coeffRef(r, c) - base); };
  for (auto* v : {&s.pos_c, &s.pos_w, &s.pos_e, &s.pos_s, &s.pos_n}) v->assign(m, -1);
  for (auto* v : {&s.nb_w, &s.nb_e, &s.nb_s, &s.nb_n}) v->assign(m, -1);
  for (int r = 0; r < m; ++r) {
    s.nb_w[r] = neighbour(r, -1, 0);
    s.nb_e[r] = neighbour(r, 1, 0);
    s.nb_s[r] = neighbour(r, 0, -1);
    s.nb_n[r] = neighbour(r, 0, 1);
    s.pos_c[r] = pos(r, r);
    s.pos_w[r] = pos(r, neighbour(r, -1, 0));
    s.pos_e[r] = pos(r, neighbour(r, 1, 0));
    s.pos_s[r] = pos(r, neighbour(r, 0, -1));
    s.pos_n[r] = pos(r, neighbour(r, 0, 1));
  }
  s.rhs.setZero(m);
  s.step.setZero(m);
}

void UpdateProperties2D(const lubricant::Lubricant& oil, const lubricant::IsothermalOil& iso,
                        const Reynolds2DInput& in, bool first, Reynolds2DWorkspace& ws) {
  auto& s = *ws.impl;
  const int n = static_cast<int>(ws.p_Pa.size());
  const bool thin = oil.spec().shear_thinning;
  const double rate = std::abs(in.sliding_m_s);
  const bool constant = iso.PressureIndependent();
  double mu1_const = 0.0, dlneta_const = 0.0, rho_const = 0.0, drho_const = 0.0;
  if (constant) {
    iso.Viscosity(0.0, &mu1_const, &dlneta_const);
    iso.Density(0.0, &rho_const, &drho_const);
  }
  // Reuse: the same inputs give the same values. Within a solve, nodes
  // whose p did not change; on the first call only what the cold start's
  // 1D columns left for this solve (properties_preset, SliceGuess).
  const bool reuse = !first || s.properties_preset;
  s.properties_preset = false;
  for (int k = 0; k < n; ++k) {
    if (first) s.thinning[k] = thin ? oil.ShearThinned_Pa_s(1.0, rate / in.h_node_m[k]) : 1.0;
    if (reuse && ws.p_Pa[k] == s.p_properties[k]) continue;
    s.p_properties[k] = ws.p_Pa[k];
    double mu1 = mu1_const, dlneta = dlneta_const, rho = rho_const, drho = drho_const;
    if (!constant) {
      iso.Viscosity(ws.p_Pa[k], &mu1, &dlneta);
      iso.Density(ws.p_Pa[k], &rho, &drho);
    }
    const double eta = mu1 * s.thinning[k];
    ws.eta_Pa_s[k] = eta;
    ws.rho_kg_m3[k] = rho;
    s.drho_dp[k] = drho;
    s.m[k] = rho / eta;
    s.dm_dp[k] = (drho - rho * dlneta) / eta;  // d(ρ/η)/dp
  }
}

namespace {

/// The rows of column j's interior nodes (rows r0 …) after the face loop
/// of Assemble2D; the Jacobian terms and the squeeze as template
/// arguments, so that the loop over i has no branches.
template <bool kJacobian, bool kSqueeze>
void Rows2D(const Grid2D& g, const Reynolds2DInput& in, Reynolds2DWorkspace& ws, int j, int r0, double inv_dx,
            double cy, double squeeze_factor) {
  auto& s = *ws.impl;
  const int nx = g.nx();
  const ColumnIndex col(g, j);
  const double u = in.entrainment_m_s;
  const double *h = in.h_node_m.data(), *rho = ws.rho_kg_m3.data(), *p = ws.p_Pa.data();
  const double *dm = s.dm_dp.data(), *drho = s.drho_dp.data();
  const double *kx = s.k_x.data() + col.fx, *hx = s.h_x.data() + col.fx, *cx = s.couette_x.data() + col.fx;
  const double *ky = s.k_y.data(), *hy = s.h_y.data();
  const double* rho_h_old = kSqueeze ? in.rho_h_old_kg_m2.data() : nullptr;
  auto half_h3 = [](double hf) { return hf * hf * hf / 24.0; };
  for (int i = 1; i + 1 < nx; ++i) {
    const int r = r0 + i - 1, node = col.c + i, W = node - 1, E = node + 1, S = col.cs + i, N = col.cn + i;
    const RowConductances k(kx, ky, i, node, S, inv_dx, cy);
    const double kw = k.w, ke = k.e, ks = k.s, kn = k.n, diag = k.diag;
    s.a_diag[r] = diag;
    // Squeeze, implicit Euler as 1D: dx·dy ∂t(ρh) / dy = (dx/Δt)(ρh − (ρh)_old).
    double source = cx[i] - cx[i - 1];
    if (kSqueeze) source += squeeze_factor * (rho[node] * h[node] - rho_h_old[node]);
    s.source[r] = source;
    const double dpw = p[node] - p[W], dpe = p[node] - p[E], dps = p[node] - p[S], dpn = p[node] - p[N];
    s.residual[r] = kw * dpw + ke * dpe + ks * dps + kn * dpn + source;
    double jc = diag, jw = -kw, je = -ke, js_ = -ks, jn_ = -kn;
    if (kJacobian) {
      // ∂/∂p of k through ρ/η of both face nodes, ∂/∂p of C through ρ.
      const double hw = hx[i - 1], he = hx[i];
      const double gw = half_h3(hw) * dpw * inv_dx, ge = half_h3(he) * dpe * inv_dx;
      const double gs = half_h3(hy[S]) * dps * cy, gn = half_h3(hy[node]) * dpn * cy;
      jc += dm[node] * (gw + ge + gs + gn) + 0.5 * u * drho[node] * (he - hw);
      jw += dm[W] * gw - 0.5 * u * drho[W] * hw;
      je += dm[E] * ge + 0.5 * u * drho[E] * he;
      js_ += dm[S] * gs;
      jn_ += dm[N] * gn;
      if (kSqueeze) jc += squeeze_factor * drho[node] * h[node];
    }
    s.j_c[r] = jc;
    s.j_w[r] = jw;
    s.j_e[r] = je;
    s.j_s[r] = js_;
    s.j_n[r] = jn_;
  }
}

}  // namespace

void Assemble2D(const Grid2D& g, const Reynolds2DInput& in, Reynolds2DWorkspace& ws, bool jacobian) {
  auto& s = *ws.impl;
  const int nx = g.nx(), nphi = g.nphi();
  const double dx = g.x.dx_m, inv_dx = 1.0 / dx;
  const double cy = dx / (g.dy_m * g.dy_m);  // φ-face weight relative to x-faces
  const double u = in.entrainment_m_s;
  const double* h = in.h_node_m.data();
  const double* rho = ws.rho_kg_m3.data();
  const double* m = s.m.data();
  for (int j = 0; j < nphi; ++j) {
    const int jn = (j + 1) % nphi;
    for (int i = 0; i + 1 < nx; ++i) {
      const int f = j * (nx - 1) + i, a = g.Index(i, j), b = a + 1;
      const double hf = in.h_xface_m.empty() ? 0.5 * (h[a] + h[b]) : in.h_xface_m[f];
      s.h_x[f] = hf;
      s.k_x[f] = 0.5 * (m[a] + m[b]) * (hf * hf * hf / 12.0);
      s.couette_x[f] = u * 0.5 * (rho[a] + rho[b]) * hf;
    }
    for (int i = 0; i < nx; ++i) {
      const int a = g.Index(i, j), b = g.Index(i, jn);
      const double hf = 0.5 * (h[a] + h[b]);
      s.h_y[a] = hf;
      s.k_y[a] = 0.5 * (m[a] + m[b]) * (hf * hf * hf / 12.0);
    }
  }
  const bool squeeze = in.dt_s > 0.0;
  const auto kernel = jacobian ? (squeeze ? &Rows2D<true, true> : &Rows2D<true, false>)
                               : (squeeze ? &Rows2D<false, true> : &Rows2D<false, false>);
  const double sq = squeeze ? dx / in.dt_s : 0.0;
  ForUnknownColumns(g, [&](int j, int r0) { kernel(g, in, ws, j, r0, inv_dx, cy, sq); });
}

}  // namespace ringsim::reynolds::detail
