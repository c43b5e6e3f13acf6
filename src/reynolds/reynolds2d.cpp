// SPEC §5: 2D Reynolds over (x, φ) with Swift–Stieber cavitation as an LCP,
// the ring gap of seed Eq. 35, the active-set solver with sparse direct
// steps, and the seed's projected SOR (Eqs. 19–20) in 2D as the baseline.
#include "ringsim/reynolds/reynolds2d.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "assembly.hpp"
#include "assembly2d.hpp"
#include "line_krylov2d.hpp"
#include "ringsim/common/input_error.hpp"

namespace ringsim::reynolds {

bool Reynolds2DOptions::IsValid(std::string* why) const {
  auto fail = [&](const char* m) {
    if (why) *why = m;
    return false;
  };
  if (!std::isfinite(cavitation_pressure_Pa)) return fail("cavitation_pressure_Pa must be finite");
  if (!(tolerance > 0.0)) return fail("tolerance must be positive");
  if (max_iterations < 1) return fail("max_iterations must be at least 1");
  if (!(sor_relaxation > 0.0 && sor_relaxation < 2.0)) return fail("sor_relaxation must lie in (0, 2)");
  if (!(sor_tolerance > 0.0)) return fail("sor_tolerance must be positive");
  if (!(krylov_tolerance > 0.0 && krylov_tolerance < 1.0)) return fail("krylov_tolerance must lie in (0, 1)");
  if (krylov_max_iterations < 1) return fail("krylov_max_iterations must be at least 1");
  if (sor_max_sweeps < 1) return fail("sor_max_sweeps must be at least 1");
  return true;
}

Reynolds2DWorkspace::Reynolds2DWorkspace() = default;
Reynolds2DWorkspace::~Reynolds2DWorkspace() = default;
Reynolds2DWorkspace::Reynolds2DWorkspace(Reynolds2DWorkspace&&) noexcept = default;
Reynolds2DWorkspace& Reynolds2DWorkspace::operator=(Reynolds2DWorkspace&&) noexcept = default;

namespace detail {

double GapPressure2D(const Grid2D& g, const Reynolds2DInput& in) {
  // Seed Eq. 35: the gas in the gap is at the mean of the two edge pressures.
  return std::isnan(g.gap.pressure_Pa) ? 0.5 * (in.p_combustion_Pa + in.p_crankcase_Pa)
                                       : g.gap.pressure_Pa;
}

void CheckInput2D(const Grid2D& g, const Reynolds2DOptions& opt, const Reynolds2DInput& in) {
  std::string why;
  if (!opt.IsValid(&why)) throw InputError("", 0, "reynolds2d", why);
  if (g.nx() < 3 || g.nphi() < 4 || static_cast<int>(g.gap_column.size()) != g.nphi())
    throw InputError("", 0, "reynolds2d.grid", "grid is not initialised");
  if (static_cast<int>(in.h_node_m.size()) != g.size())
    throw InputError("", 0, "reynolds2d.film",
                     "needs nx·n_phi = " + std::to_string(g.size()) + " node values, got " +
                         std::to_string(in.h_node_m.size()));
  if (!in.h_xface_m.empty() && static_cast<int>(in.h_xface_m.size()) != (g.nx() - 1) * g.nphi())
    throw InputError("", 0, "reynolds2d.film",
                     "x-face film needs (nx−1)·n_phi = " + std::to_string((g.nx() - 1) * g.nphi()) +
                         " values, got " + std::to_string(in.h_xface_m.size()));
  for (double h : in.h_node_m)
    if (!std::isfinite(h) || !(h > 0.0))
      throw InputError("", 0, "reynolds2d.film", "film thickness must be positive and finite");
  if (!std::isfinite(in.dt_s) || !(in.dt_s >= 0.0))
    throw InputError("", 0, "reynolds2d.input", "time step must be finite and ≥ 0");
  if (in.dt_s > 0.0 && static_cast<int>(in.rho_h_old_kg_m2.size()) != g.size())
    throw InputError("", 0, "reynolds2d.input",
                     "squeeze needs nx·n_phi = " + std::to_string(g.size()) + " previous ρh values, got " +
                         std::to_string(in.rho_h_old_kg_m2.size()));
  for (double h : in.h_xface_m)
    if (!std::isfinite(h) || !(h > 0.0))
      throw InputError("", 0, "reynolds2d.film", "x-face film thickness must be positive and finite");
  for (double v : {in.entrainment_m_s, in.sliding_m_s, in.p_combustion_Pa, in.p_crankcase_Pa})
    if (!std::isfinite(v)) throw InputError("", 0, "reynolds2d.input", "speeds and pressures must be finite");
  if (!(in.temperature_K > 0.0)) throw InputError("", 0, "reynolds2d.input", "temperature must be positive");
}

}  // namespace detail

namespace {

using Impl = Reynolds2DWorkspace::Impl;

bool PressureDependent(const lubricant::Lubricant& oil) {
  const auto& s = oil.spec();
  return s.viscosity_model != lubricant::ViscosityModel::kIsoviscous ||
         s.density_model != lubricant::DensityModel::kConstant;
}

using detail::CheckInput2D;
using detail::GapPressure2D;

/// Dirichlet values (edges, gap columns) and, when cold, the linear guess
/// across the face kept ≥ p_cav, as the 1D solver.
void Boundaries(const Grid2D& g, const Reynolds2DInput& in, double p_cav, Reynolds2DWorkspace& ws) {
  const int nx = g.nx();
  const double p_gap = GapPressure2D(g, in);
  for (int j = 0; j < g.nphi(); ++j) {
    for (int i = 0; i < nx; ++i) {
      double& p = ws.p_Pa[g.Index(i, j)];
      if (g.gap_column[j]) {
        p = p_gap;
      } else if (i == 0) {
        p = in.p_combustion_Pa;
      } else if (i == nx - 1) {
        p = in.p_crankcase_Pa;
      } else if (!ws.warm) {
        const double s = static_cast<double>(i) / (nx - 1);
        p = std::max(p_cav, (1.0 - s) * in.p_combustion_Pa + s * in.p_crankcase_Pa);
      }
    }
  }
  std::fill(ws.cavitated.begin(), ws.cavitated.end(), 0);
}

double PressureScale(const Grid2D& g, const Reynolds2DInput& in, double p_cav) {
  const double p_gap = GapPressure2D(g, in);
  return std::max({std::abs(in.p_combustion_Pa - in.p_crankcase_Pa),
                   1e-2 * std::max({p_cav, in.p_combustion_Pa, in.p_crankcase_Pa, p_gap}), 1.0});
}

/// Cold start of the active set: each column outside the gap solved as an
/// independent 1D film (reynolds1d.hpp, same x-grid, rows and cavitation
/// rule), warm-started from its neighbour. Circumferential flow and the gap
/// then only move the cavitation boundaries by a few nodes, which the 2D
/// active-set iteration corrects in a few sparse solves instead of moving
/// them one node per iteration from the linear guess. A column whose 1D
/// solve does not converge keeps the linear guess.
void SliceGuess(const Grid2D& g, const lubricant::Lubricant& oil, const Reynolds2DOptions& opt,
                const Reynolds2DInput& in, Reynolds2DWorkspace& ws) {
  Impl& s = *ws.impl;
  const int nx = g.nx();
  ReynoldsOptions o;
  o.nodes = nx;
  o.cavitation_pressure_Pa = opt.cavitation_pressure_Pa;
  o.tolerance = opt.tolerance;
  o.max_iterations = opt.max_iterations;
  s.slice_node.resize(nx);
  s.slice_face.resize(nx - 1);
  s.slice_rho_h_old.resize(nx);
  Reynolds1DInput in1;
  in1.h_node_m = s.slice_node;
  in1.h_face_m = s.slice_face;
  in1.entrainment_m_s = in.entrainment_m_s;
  in1.sliding_m_s = in.sliding_m_s;
  in1.p_combustion_Pa = in.p_combustion_Pa;
  in1.p_crankcase_Pa = in.p_crankcase_Pa;
  in1.temperature_K = in.temperature_K;
  in1.dt_s = in.dt_s;
  if (in.dt_s > 0.0) in1.rho_h_old_kg_m2 = s.slice_rho_h_old;
  s.slice.warm = false;
  // The columns' converged 1D states hold ρ, η and their slopes at exactly
  // the pressures copied below; the first property update of the 2D
  // iteration takes them instead of evaluating the oil again
  // (UpdateProperties2D, properties_preset). Only without shear thinning,
  // whose factor the 2D film recomputes; every other node is marked stale.
  const bool preset = !oil.spec().shear_thinning;
  if (preset) std::fill(s.p_properties.begin(), s.p_properties.end(), std::numeric_limits<double>::quiet_NaN());
  s.properties_preset = preset;
  for (int j = 0; j < g.nphi(); ++j) {
    if (g.gap_column[j]) continue;
    for (int i = 0; i < nx; ++i) s.slice_node[i] = in.h_node_m[g.Index(i, j)];
    if (in.dt_s > 0.0)
      for (int i = 0; i < nx; ++i) s.slice_rho_h_old[i] = in.rho_h_old_kg_m2[g.Index(i, j)];
    for (int i = 0; i + 1 < nx; ++i)
      s.slice_face[i] = in.h_xface_m.empty() ? 0.5 * (s.slice_node[i] + s.slice_node[i + 1])
                                             : in.h_xface_m[j * (nx - 1) + i];
    const auto r = SolveReynolds1D(g.x, oil, o, in1, s.slice);
    if (!r.converged) continue;
    for (int i = 1; i + 1 < nx; ++i) ws.p_Pa[g.Index(i, j)] = s.slice.p_Pa[i];
    if (!preset) continue;
    const Reynolds1DWorkspace& c = s.slice;
    for (int i = 0; i < nx; ++i) {
      const int k = g.Index(i, j);
      if (ws.p_Pa[k] != c.p_Pa[i]) continue;  // an edge the 1D film did not share
      const double eta = c.eta_Pa_s[i], rho = c.rho_kg_m3[i];
      ws.eta_Pa_s[k] = eta;
      ws.rho_kg_m3[k] = rho;
      s.drho_dp[k] = c.drho_dp[i];
      s.m[k] = rho / eta;  // as UpdateProperties2D, to the bit
      s.dm_dp[k] = (c.drho_dp[i] - rho * c.dlneta_dp[i]) / eta;
      s.p_properties[k] = ws.p_Pa[k];
    }
  }
}

/// Writes the active-set Newton system (cavitated rows pinned to p_cav,
/// their columns moved to the right side so that a symmetric J stays
/// symmetric): the right side s.rhs and, with `values`, the matrix into the
/// fixed pattern (the line BiCGSTAB builds its operator from the row values
/// instead, SolveStepLineBicgstab, and needs the matrix only to fall back).
void FillStep(const Reynolds2DWorkspace& ws, double p_cav, Impl& s, bool values = true) {
  double* v = s.matrix.valuePtr();
  const int nu = static_cast<int>(s.node_of.size());
  const auto& cav = ws.cavitated;
  for (int r = 0; r < nu; ++r) {
    const int node = s.node_of[r];
    const int pos[4] = {s.pos_w[r], s.pos_e[r], s.pos_s[r], s.pos_n[r]};
    if (cav[node]) {
      if (values) {
        v[s.pos_c[r]] = 1.0;
        for (int q : pos)
          if (q >= 0) v[q] = 0.0;
      }
      s.rhs[r] = p_cav - ws.p_Pa[node];
      continue;
    }
    if (values) v[s.pos_c[r]] = s.j_c[r];
    double b = -s.residual[r];
    const int nb[4] = {node - 1, node + 1, s.node_s[r], s.node_n[r]};
    const double jv[4] = {s.j_w[r], s.j_e[r], s.j_s[r], s.j_n[r]};
    for (int k = 0; k < 4; ++k) {
      if (pos[k] < 0) continue;  // Dirichlet neighbour: its δ is 0
      const bool pinned = cav[nb[k]] != 0;
      if (pinned) b -= jv[k] * (p_cav - ws.p_Pa[nb[k]]);
      if (values) v[pos[k]] = pinned ? 0.0 : jv[k];
    }
    s.rhs[r] = b;
  }
}

void Factorise(bool symmetric, Impl& s) {
  if (symmetric) {
    if (!s.ldlt_analyzed) s.ldlt.analyzePattern(s.matrix), s.ldlt_analyzed = true;
    s.ldlt.factorize(s.matrix);
    if (s.ldlt.info() != Eigen::Success) throw SolverError("SolveReynolds2D: LDLT factorisation failed");
    s.step = s.ldlt.solve(s.rhs);
  } else {
    if (!s.lu_analyzed) s.lu.analyzePattern(s.matrix), s.lu_analyzed = true;
    s.lu.factorize(s.matrix);
    if (s.lu.info() != Eigen::Success)
      throw SolverError("SolveReynolds2D: sparse LU factorisation failed: " + s.lu.lastErrorMessage());
    s.step = s.lu.solve(s.rhs);
  }
}

/// The active-set step (FillStep's system → s.step): the line BiCGSTAB when
/// chosen (outer_tol as SolveStepLineBicgstab), else or when it does not
/// converge the sparse direct solve. Returns the Krylov iterations.
int SolveStep(const Reynolds2DOptions& opt, bool symmetric, double outer_tol, Reynolds2DWorkspace& ws, Impl& s) {
  int krylov_iterations = 0;
  const bool iterative = opt.linear_solver == LinearSolver2D::kLineBicgstab;
  FillStep(ws, opt.cavitation_pressure_Pa, s, /*values=*/!iterative);
  if (iterative && detail::SolveStepLineBicgstab(ws, s, opt.krylov_tolerance, opt.krylov_max_iterations,
                                                 &krylov_iterations, outer_tol))
    return krylov_iterations;
  if (iterative) FillStep(ws, opt.cavitation_pressure_Pa, s);  // the matrix for the fallback
  Factorise(symmetric, s);
  return krylov_iterations;
}

/// Primal–dual active set / semismooth Newton on min(p − p_cav, F/A_ii)
/// (as reynolds1d.cpp): node cavitated when F > A_ii (p − p_cav); for a
/// fixed set one sparse solve is exact (constant ρ, η) or a Newton step on
/// the nonlinear residual.
Reynolds2DSummary SolveActiveSet(const Grid2D& g, const lubricant::Lubricant& oil,
                                 const Reynolds2DOptions& opt, const Reynolds2DInput& in,
                                 Reynolds2DWorkspace& ws) {
  Impl& s = *ws.impl;
  const double p_cav = opt.cavitation_pressure_Pa;
  const bool nonlinear = PressureDependent(oil);
  const auto iso = oil.AtTemperature(in.temperature_K);
  const int nu = static_cast<int>(s.node_of.size());
  const double scale0 = PressureScale(g, in, p_cav);
  const int limit = std::max(opt.max_iterations, g.nx() + g.nphi());
  Reynolds2DSummary r;
  r.unknowns = nu;
  s.symmetric_jacobian = !nonlinear;
  for (int it = 0; it <= limit; ++it) {
    if (it == 0 || nonlinear) {
      detail::UpdateProperties2D(oil, iso, in, it == 0, ws);
      detail::Assemble2D(g, in, ws, nonlinear);
    } else {
      // Constant A: F = A p − b updated from the row values.
      const double* p = ws.p_Pa.data();
      for (int q = 0; q < nu; ++q) {
        const int node = s.node_of[q];
        s.residual[q] = s.j_c[q] * p[node] + s.j_w[q] * p[node - 1] + s.j_e[q] * p[node + 1] +
                        s.j_s[q] * p[s.node_s[q]] + s.j_n[q] * p[s.node_n[q]] + s.source[q];
      }
    }
    double r_max = 0.0, scale = scale0;
    int active = 0;
    for (int q = 0; q < nu; ++q) {
      const int node = s.node_of[q];
      const double gap = ws.p_Pa[node] - p_cav, F = s.residual[q];
      r_max = std::max(r_max, std::abs(std::min(gap, F / s.a_diag[q])));
      scale = std::max(scale, std::abs(gap));
      ws.cavitated[node] = F > s.a_diag[q] * gap ? 1 : 0;
      active += ws.cavitated[node];
    }
    r.iterations = it;
    r.active_nodes = active;
    r.residual = r_max / scale;
    // Diverged (issue 9): a NaN, or pressures on their way to an overflow
    // (detail::kDivergedPressure_Pa, as 1D); reported as an infinite residual.
    if (!std::isfinite(r_max) || detail::MaxAbsPressure(ws.p_Pa) > detail::kDivergedPressure_Pa) {
      r.residual = INFINITY;
      break;
    }
    if (it > 0 && r_max <= std::max(opt.tolerance, 1e-11) * scale) {
      r.active_nodes = 0;
      for (int q = 0; q < nu; ++q) {
        const int node = s.node_of[q];
        ws.cavitated[node] = ws.p_Pa[node] - p_cav <= 1e-9 * scale ? 1 : 0;
        r.active_nodes += ws.cavitated[node];
      }
      r.converged = true;
      return r;
    }
    if (it == limit) break;
    // Inexact Newton: the step need only leave a residual well below the
    // stopping level (the next test is on the natural residual).
    const double outer_tol = detail::kOuterStopFraction * std::max(opt.tolerance, 1e-11) * scale;
    r.krylov_iterations += SolveStep(opt, !nonlinear, outer_tol, ws, s);
    for (int q = 0; q < nu; ++q) ws.p_Pa[s.node_of[q]] += s.step[q];
  }
  return r;
}

/// Seed Eq. 20 on pressures relative to p_cav, floored at 1 Pa per node.
double RelativeChange(const Reynolds2DWorkspace& ws, const Impl& s, double p_cav) {
  double num = 0.0, den = 0.0;
  const int nu = static_cast<int>(s.node_of.size());
  for (int q = 0; q < nu; ++q) {
    const double p = ws.p_Pa[s.node_of[q]];
    num += std::abs(p - s.p_prev[q]);
    den += std::abs(p - p_cav);
  }
  return num / std::max(den, 1.0 * nu);
}

/// The seed's projected SOR (Eq. 19) in 2D: Gauss–Seidel node by node in
/// the unknown order (x fastest, then φ), over-relaxed by γ, projected onto
/// p ≥ p_cav, ρ and η refreshed every sweep, stopped by Eq. 20.
Reynolds2DSummary SolveSor(const Grid2D& g, const lubricant::Lubricant& oil,
                           const Reynolds2DOptions& opt, const Reynolds2DInput& in,
                           Reynolds2DWorkspace& ws) {
  Impl& s = *ws.impl;
  const double p_cav = opt.cavitation_pressure_Pa, w = opt.sor_relaxation;
  const bool nonlinear = PressureDependent(oil);
  const auto iso = oil.AtTemperature(in.temperature_K);
  const int nu = static_cast<int>(s.node_of.size());
  Reynolds2DSummary r;
  r.unknowns = nu;
  double* p = ws.p_Pa.data();
  for (int sweep = 0; sweep < opt.sor_max_sweeps; ++sweep) {
    if (sweep == 0 || nonlinear) {
      detail::UpdateProperties2D(oil, iso, in, sweep == 0, ws);
      detail::Assemble2D(g, in, ws, /*jacobian=*/false);
    }
    for (int q = 0; q < nu; ++q) s.p_prev[q] = p[s.node_of[q]];
    for (int q = 0; q < nu; ++q) {
      const int node = s.node_of[q];
      const double off = s.j_w[q] * p[node - 1] + s.j_e[q] * p[node + 1] + s.j_s[q] * p[s.node_s[q]] +
                         s.j_n[q] * p[s.node_n[q]];
      const double gs = (-s.source[q] - off) / s.j_c[q];
      p[node] = std::max(p_cav, (1.0 - w) * p[node] + w * gs);
    }
    r.change = RelativeChange(ws, s, p_cav);
    r.iterations = sweep + 1;
    if (r.change <= opt.sor_tolerance) {
      r.converged = true;
      break;
    }
  }
  r.active_nodes = 0;
  for (int q = 0; q < nu; ++q) {
    const int node = s.node_of[q];
    ws.cavitated[node] = p[node] <= p_cav ? 1 : 0;
    r.active_nodes += ws.cavitated[node];
  }
  return r;
}

}  // namespace

Reynolds2DSummary SolveReynolds2D(const Grid2D& grid, const lubricant::Lubricant& oil,
                                  const Reynolds2DOptions& options, const Reynolds2DInput& input,
                                  Reynolds2DWorkspace& ws) {
  CheckInput2D(grid, options, input);
  detail::Prepare2D(grid, ws);
  const bool cold = !ws.warm;
  Boundaries(grid, input, options.cavitation_pressure_Pa, ws);
  if (cold && options.method == Method2D::kActiveSet) SliceGuess(grid, oil, options, input, ws);
  const Reynolds2DSummary s = options.method == Method2D::kSor
                                  ? SolveSor(grid, oil, options, input, ws)
                                  : SolveActiveSet(grid, oil, options, input, ws);
  ws.warm = s.converged;
  return s;
}

std::vector<double> LoadPerLength(const Grid2D& g, const Reynolds2DWorkspace& ws, double p_ref) {
  const int nx = g.nx();
  std::vector<double> w(g.nphi(), 0.0);
  if (static_cast<int>(ws.p_Pa.size()) != g.size())
    throw InputError("", 0, "reynolds2d", "workspace does not hold a solution on this grid");
  for (int j = 0; j < g.nphi(); ++j) {
    double sum = 0.0;
    for (int i = 0; i < nx; ++i)
      sum += (i == 0 || i == nx - 1 ? 0.5 : 1.0) * (ws.p_Pa[g.Index(i, j)] - p_ref);
    w[j] = sum * g.x.dx_m;
  }
  return w;
}

double LoadSensitivity2D(const Grid2D& g, const Reynolds2DOptions& opt, const Reynolds2DInput& in,
                         Reynolds2DWorkspace& ws) {
  if (!ws.warm || !ws.impl || opt.method != Method2D::kActiveSet)
    throw SolverError("LoadSensitivity2D: needs a converged active-set solve in the workspace");
  Impl& s = *ws.impl;
  // Differentiating F(p, h) = 0 for a uniform shift of h on the converged
  // active set (cavitated nodes stay at p_cav): J dp/dh = −∂F/∂h with
  // ∂k/∂h = 3k/h on every face, ∂C/∂h = C/h and the squeeze (dx/Δt) ρ.
  const int nu = static_cast<int>(s.node_of.size());
  const double inv_dx = 1.0 / g.x.dx_m, cy = g.x.dx_m / (g.dy_m * g.dy_m);
  const double sq = in.dt_s > 0.0 ? g.x.dx_m / in.dt_s : 0.0;
  const double* p = ws.p_Pa.data();
  for (int r = 0; r < nu; ++r) {
    const int node = s.node_of[r];
    if (ws.cavitated[node]) {
      s.rhs[r] = 0.0;
      continue;
    }
    const int S = s.node_s[r], N = s.node_n[r];
    const int fw = node - s.col_of[r] - 1, fe = fw + 1;
    auto dk = [](double k, double h) { return 3.0 * k / h; };
    double d = dk(s.k_x[fw], s.h_x[fw]) * (p[node] - p[node - 1]) * inv_dx +
               dk(s.k_x[fe], s.h_x[fe]) * (p[node] - p[node + 1]) * inv_dx +
               dk(s.k_y[S], s.h_y[S]) * (p[node] - p[S]) * cy + dk(s.k_y[node], s.h_y[node]) * (p[node] - p[N]) * cy +
               s.couette_x[fe] / s.h_x[fe] - s.couette_x[fw] / s.h_x[fw];
    if (sq > 0.0) d += sq * ws.rho_kg_m3[node];
    s.rhs[r] = -d;
  }
  int krylov_iterations = 0;
  const bool iterative = opt.linear_solver == LinearSolver2D::kLineBicgstab &&
                         detail::SolveStepLineBicgstab(ws, s, opt.krylov_tolerance, opt.krylov_max_iterations,
                                                       &krylov_iterations);
  if (!iterative) {
    // The matrix of the final set for the direct solve (FillStep writes
    // its own right side: keep this one).
    const Eigen::VectorXd rhs = s.rhs;
    FillStep(ws, opt.cavitation_pressure_Pa, s);
    s.rhs = rhs;
    Factorise(s.symmetric_jacobian, s);
  }
  double dw = 0.0;
  for (int r = 0; r < nu; ++r)
    if (!ws.cavitated[s.node_of[r]]) dw += s.step[r];  // interior nodes: trapezoid weight 1
  return dw * g.x.dx_m * g.dy_m;
}

double TotalLoad(const Grid2D& g, const Reynolds2DWorkspace& ws, double p_ref) {
  double total = 0.0;
  for (double w : LoadPerLength(g, ws, p_ref)) total += w;
  return total * g.dy_m;
}

void ExtractColumn(const Grid2D& g, const Reynolds2DWorkspace& ws, int j, Reynolds1DWorkspace& col) {
  const int nx = g.nx();
  if (!ws.impl || ws.impl->nx != nx || ws.impl->nphi != g.nphi() || j < 0 || j >= g.nphi())
    throw SolverError("ExtractColumn: no 2D solution on this grid, or column out of range");
  const Impl& s = *ws.impl;
  auto take = [&](const std::vector<double>& from, std::vector<double>& to) {
    to.resize(nx);
    std::copy_n(from.begin() + g.Index(0, j), nx, to.begin());
  };
  take(ws.p_Pa, col.p_Pa);
  take(ws.rho_kg_m3, col.rho_kg_m3);
  take(ws.eta_Pa_s, col.eta_Pa_s);
  col.cavitated.resize(nx);
  std::copy_n(ws.cavitated.begin() + g.Index(0, j), nx, col.cavitated.begin());
  col.k_face.resize(nx - 1);
  col.couette_face.resize(nx - 1);
  std::copy_n(s.k_x.begin() + j * (nx - 1), nx - 1, col.k_face.begin());
  std::copy_n(s.couette_x.begin() + j * (nx - 1), nx - 1, col.couette_face.begin());
}

bool ColumnLoadSensitivity2D(const Grid2D& g, const Reynolds2DWorkspace& ws, std::vector<double>& dw_dh) {
  if (!ws.warm || !ws.impl || ws.impl->nx != g.nx() || ws.impl->nphi != g.nphi()) return false;
  const Impl& s = *ws.impl;
  const int nu = static_cast<int>(s.node_of.size());
  if (s.step.size() != nu) return false;
  // s.step holds dp/dh_m of LoadSensitivity2D; interior x-nodes have
  // trapezoid weight 1 (the x-boundary pressures are fixed).
  dw_dh.assign(g.nphi(), 0.0);
  const int nx = g.nx();
  for (int r = 0; r < nu; ++r) {
    const int node = s.node_of[r];
    if (!ws.cavitated[node]) dw_dh[node / nx] += s.step[r];
  }
  for (double& d : dw_dh) d *= g.x.dx_m;
  return true;
}

}  // namespace ringsim::reynolds
