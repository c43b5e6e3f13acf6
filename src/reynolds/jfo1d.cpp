// SPEC §5: mass-conserving JFO cavitation, p–θ complementarity (Giacopini
// et al. 2010) solved by a semismooth Newton / primal–dual active-set method
// with one tridiagonal solve per iteration (docs/theory.md).
#include "ringsim/reynolds/jfo1d.hpp"

#include <algorithm>
#include <cmath>

#include "assembly.hpp"
#include "ringsim/common/input_error.hpp"
#include "ringsim/reynolds/film_balance.hpp"
#include "tridiagonal.hpp"

namespace ringsim::reynolds {
namespace {

/// Node whose θ a face carries (first-order upwind in the direction of u).
inline int Upwind(int face, double u) { return u >= 0.0 ? face : face + 1; }

/// Pressure scale of the convergence test, as the Swift–Stieber solver's:
/// the film's gauge range, floored at 1 % of the absolute level.
double PressureScale(const Reynolds1DInput& in, double p_cav, const std::vector<double>& p) {
  double scale = std::max({std::abs(in.p_combustion_Pa - in.p_crankcase_Pa),
                           1e-2 * std::max({p_cav, in.p_combustion_Pa, in.p_crankcase_Pa}), 1.0});
  for (double v : p) scale = std::max(scale, std::abs(v - p_cav));
  return scale;
}

/// Edge values of θ: the upstream edge is the supply, the downstream edge
/// carries what leaves through the last face (it has no balance of its own).
void SetEdgeFilmFractions(int n, double u, double inlet, Jfo1DWorkspace& jws) {
  if (u >= 0.0) {
    jws.theta[0] = inlet;
    jws.theta[n - 1] = jws.theta[n - 2];
  } else {
    jws.theta[n - 1] = inlet;
    jws.theta[0] = jws.theta[1];
  }
}

/// Arrays of one JFO assembly (AssembleJfoRows), as restrict pointers.
struct JfoRowArrays {
  const double* __restrict p;
  const double* __restrict th;
  const double* __restrict rho;
  const double* __restrict dm;    // d(ρ/η)/dp
  const double* __restrict drho;  // dρ/dp
  const double* __restrict k;     // face conductances
  const double* __restrict couette;
  const double* __restrict a;     // u (ρh)_face
  const double* __restrict h_face;
  const double* __restrict h_node;
  const double* __restrict rho_h_old;
  double* __restrict residual;
  double* __restrict residual_copy;
  double* __restrict jp_l;
  double* __restrict jp_d;
  double* __restrict jp_u;
  double* __restrict a_diag;
  double* __restrict jt_l;
  double* __restrict jt_d;
  double* __restrict jt_u;
};

/// The rows of AssembleJfo with the flow direction and the squeeze term
/// fixed at compile time: the upwind θ of a face is then a shifted array
/// (no per-node branch) and the loop vectorises, with the same arithmetic
/// in the same order as one generic loop.
template <bool kForward, bool kSqueeze>
void AssembleJfoRows(int n, double inv_dx, double u, double sq, const JfoRowArrays& r) {
  for (int i = 1; i + 1 < n; ++i) {
    const double km = r.k[i - 1], kp = r.k[i];
    const double qm = r.couette[i - 1] - km * (r.p[i] - r.p[i - 1]) * inv_dx;
    const double qp = r.couette[i] - kp * (r.p[i + 1] - r.p[i]) * inv_dx;
    double R = qp - qm;
    if constexpr (kSqueeze) R += sq * (r.rho[i] * r.th[i] * r.h_node[i] - r.rho_h_old[i]);
    r.residual[i] = R;
    r.residual_copy[i] = R;
    // ∂R/∂p, with the pressure dependence of ρ/η (faces) and ρ (Couette,
    // squeeze) as in assembly.cpp.
    const double hm = r.h_face[i - 1], hp = r.h_face[i];
    const double cm = hm * hm * hm / 24.0, cp = hp * hp * hp / 24.0;
    const double gm = (r.p[i] - r.p[i - 1]) * inv_dx, gp = (r.p[i] - r.p[i + 1]) * inv_dx;
    const double tm = kForward ? r.th[i - 1] : r.th[i];  // upwind θ of faces i−½, i+½
    const double tp = kForward ? r.th[i] : r.th[i + 1];
    r.jp_l[i] = -km * inv_dx + r.dm[i - 1] * cm * gm - 0.5 * u * r.drho[i - 1] * hm * tm;
    r.jp_u[i] = -kp * inv_dx + r.dm[i + 1] * cp * gp + 0.5 * u * r.drho[i + 1] * hp * tp;
    double dpd = (km + kp) * inv_dx + r.dm[i] * (cm * gm + cp * gp) + 0.5 * u * r.drho[i] * (hp * tp - hm * tm);
    if constexpr (kSqueeze) dpd += sq * r.drho[i] * r.th[i] * r.h_node[i];
    r.jp_d[i] = dpd;
    r.a_diag[i] = (km + kp) * inv_dx;
    // ∂R/∂θ: Couette of the face downstream of the upwind node, squeeze.
    double tl = 0.0, td = 0.0, tu = 0.0;
    if constexpr (kForward) {
      td += r.a[i];
      tl -= r.a[i - 1];
    } else {
      tu += r.a[i];
      td -= r.a[i - 1];
    }
    if constexpr (kSqueeze) td += sq * r.rho[i] * r.h_node[i];
    r.jt_l[i] = tl;
    r.jt_d[i] = td;
    r.jt_u[i] = tu;
  }
}

/// Fluxes, residuals and both Jacobian blocks at the current (p, θ). The
/// rows are the Swift–Stieber rows of assembly.cpp with the Couette flux of
/// each face multiplied by the upwind θ and the squeeze content ρθh.
void AssembleJfo(const Grid1D& g, const Reynolds1DInput& in, Reynolds1DWorkspace& ws,
                 Jfo1DWorkspace& jws) {
  const int n = g.nodes();
  const double dx = g.dx_m, inv_dx = 1.0 / dx;
  const double u = in.entrainment_m_s;
  const double* rho = ws.rho_kg_m3.data();
  const double* m = ws.rho_over_eta.data();
  const double* th = jws.theta.data();
  for (int f = 0; f + 1 < n; ++f) {
    const double h = in.h_face_m[f];
    ws.k_face[f] = 0.5 * (m[f] + m[f + 1]) * (h * h * h / 12.0);
    jws.a_face[f] = u * 0.5 * (rho[f] + rho[f + 1]) * h;
    ws.couette_face[f] = jws.a_face[f] * th[Upwind(f, u)];
  }
  // A blown-through gap's exit (UpdatePinnedPressures): gas, not liquid,
  // flows out through it, so the liquid leaves by Couette transport only.
  if (jws.closed_face >= 0) ws.k_face[jws.closed_face] = 0.0;
  const bool squeeze = in.dt_s > 0.0;
  const double sq = squeeze ? dx / in.dt_s : 0.0;
  const JfoRowArrays r{ws.p_Pa.data(),
                       th,
                       rho,
                       ws.d_rho_over_eta_dp.data(),
                       ws.drho_dp.data(),
                       ws.k_face.data(),
                       ws.couette_face.data(),
                       jws.a_face.data(),
                       in.h_face_m.data(),
                       in.h_node_m.data(),
                       squeeze ? in.rho_h_old_kg_m2.data() : nullptr,
                       jws.residual.data(),
                       ws.residual.data(),
                       jws.jp_l.data(),
                       jws.jp_d.data(),
                       jws.jp_u.data(),
                       ws.a_diag.data(),
                       jws.jt_l.data(),
                       jws.jt_d.data(),
                       jws.jt_u.data()};
  if (u >= 0.0)
    squeeze ? AssembleJfoRows<true, true>(n, inv_dx, u, sq, r) : AssembleJfoRows<true, false>(n, inv_dx, u, sq, r);
  else
    squeeze ? AssembleJfoRows<false, true>(n, inv_dx, u, sq, r) : AssembleJfoRows<false, false>(n, inv_dx, u, sq, r);
}

/// Loads the mixed-unknown tridiagonal system of one Newton step: column j
/// is δp_j on full nodes, δθ_j on cavitated ones; the pinned variable's
/// change (θ → 1 or p → p_cav) moves to the right-hand side. A cavitated
/// node with no Couette and no squeeze (u = 0, steady) has no θ equation;
/// its diagonal is floored (θ is then arbitrary and stays put).
void LoadStep(int n, double p_cav, const Reynolds1DWorkspace& ws, Jfo1DWorkspace& jws,
              const std::vector<double>& rhs_source) {
  const auto& pin = jws.p_pin;
  const auto& p = ws.p_Pa;
  const auto& th = jws.theta;
  for (int i = 1; i + 1 < n; ++i) {
    const bool fl = i > 1 && jws.full[i - 1], fd = jws.full[i], fu = i + 2 < n && jws.full[i + 1];
    double rhs = -rhs_source[i];
    auto pinned = [&](int j, bool f, double jp, double jt) {
      if (j < 1 || j > n - 2) return 0.0;
      return f ? jt * (1.0 - th[j]) : jp * (pin[j] - p[j]);
    };
    rhs -= pinned(i - 1, fl, jws.jp_l[i], jws.jt_l[i]);
    rhs -= pinned(i, fd, jws.jp_d[i], jws.jt_d[i]);
    rhs -= pinned(i + 1, fu, jws.jp_u[i], jws.jt_u[i]);
    jws.t_lower[i] = i > 1 ? (jws.full[i - 1] ? jws.jp_l[i] : jws.jt_l[i]) : 0.0;
    jws.t_upper[i] = i + 2 < n ? (jws.full[i + 1] ? jws.jp_u[i] : jws.jt_u[i]) : 0.0;
    double d = fd ? jws.jp_d[i] : jws.jt_d[i];
    if (!fd) d = std::max(d, 1e-14 * ws.a_diag[i] * std::max(1.0, std::abs(p_cav)));
    jws.t_diag[i] = d;
    jws.t_rhs[i] = rhs;
  }
}

/// Pressure of each cavitated node: p_cav, except in a starved inlet. There
/// the gap between the leading edge and the meniscus is partly filled with
/// the gas of that edge, so the cavitated block that touches the upstream
/// edge sits at the edge pressure p_in (≥ p_cav) instead: the edge gas then
/// pushes no oil in, and the oil enters only with the supply film. A full
/// node touching that gas (the meniscus, which may move past it) is pinned
/// at p_in as well: liquid below the pressure of the gas beside it gives way.
///
/// The gas keeps p_in when a liquid bridge cuts a pocket of it off from the
/// edge (squeeze or a converging gap fills one node of the block first):
/// the trapped gas does not fall to the cavity pressure p_cav because a
/// node upstream filled. Re-pinning such a pocket at p_cav (the rule up to
/// issue 9) made the discrete problem set-dependent with no fixed point:
/// as gas at p_in the bridge node is over-filled (θ > 1), as liquid between
/// p_in and a pocket at p_cav it drains below p_in, and the active set
/// cycled (robustness sweep, docs/reliability.md). With both neighbours
/// at p_in the two states agree (θ > 1 as gas ⟺ p > p_in as liquid, the
/// same excess of oil), so the switching has a fixed point. jws.inlet_gas
/// carries the flags through the iterations (and warm starts); a node
/// leaves the gas when it fills.
void UpdatePinnedPressures(int n, double u, bool starved, double p_in, double p_cav, const double* p, bool fallback,
                           Jfo1DWorkspace& jws) {
  std::fill(jws.p_pin.begin(), jws.p_pin.end(), p_cav);
  jws.closed_face = -1;
  if (!starved) return;
  const int dir = u >= 0.0 ? 1 : -1;
  const int first = dir > 0 ? 1 : n - 2, end = dir > 0 ? n - 1 : 0;
  for (int i = first; i != end && !jws.full[i]; i += dir) jws.inlet_gas[i] = 1;
  for (int i = 1; i + 1 < n; ++i)
    if (jws.full[i]) jws.inlet_gas[i] = 0;
  // A cavity that touches the gas is part of it (the edge gas floods it): a
  // face between gas at p_in and a cavity at p_cav would carry a pressure-
  // driven flux k (p_in − p_cav)/Δx of liquid between two gas-filled cells.
  for (int i = 2; i + 1 < n; ++i)
    if (!jws.full[i] && jws.inlet_gas[i - 1]) jws.inlet_gas[i] = 1;
  for (int i = n - 3; i >= 1; --i)
    if (!jws.full[i] && jws.inlet_gas[i + 1]) jws.inlet_gas[i] = 1;
  // Gas that reaches the downstream edge is no inlet gas held by a meniscus:
  // the gap is open to that edge, and cavitated cells at p_in beside an
  // edge at a lower pressure would drain liquid into it (θ < 0). It is a
  // cavity at p_cav, as without a starved inlet.
  //
  // Blow-through (issue 9): when that gas is the inlet gas itself, every
  // node from the upstream edge to the downstream one, the film no longer
  // seals the edge gas: the gap is one open channel. Turning it into a
  // cavity at p_cav then let the upstream edge push liquid into its first
  // node by k (p_in − p_cav)/Δx, the node filled, drained below p_in as a
  // one-node bridge against p_cav, and the set had no fixed point. The
  // channel instead keeps the pressure of the edge its gas comes from, p_in,
  // and its exit face carries no pressure-driven liquid flux (gas, not
  // liquid, leaves there): the liquid runs through as striations by Couette
  // transport and squeeze only (θ ∈ [0, 1] by upwinding). The state holds
  // for the crank step (jws.blown_through, reset with the flags): a node
  // that fills inside the channel is a bridge between gas at p_in on both
  // sides, consistent as a trapped pocket's (θ > 1 as gas ⟺ p > p_in as
  // liquid), instead of a bridge that drains into a cavity at p_cav.
  const int last = dir > 0 ? n - 2 : 1;
  // An unsealed film (fallback, past kSingleSwitchAfter iterations): when
  // no full node between the edge gas and the downstream edge holds the gas
  // pressure p_in, no meniscus in that film is consistent (the one beside
  // the gas drains, the gas moves on), yet the gas never reaches the
  // downstream edge: the edge, at its own pressure, keeps the last nodes
  // full. Seen at firing TDC in the most starved columns of a 2D cold start
  // (seed 2, problems 134, 228: 62 bar of gas over a film venting to 10 bar).
  // The film is then blown through, the state the gas would reach by
  // draining it: every node is gas, the channel above.
  if (!jws.blown_through && fallback && p_in > p_cav && jws.inlet_gas[first]) {
    int m = first;
    while (m != end && jws.inlet_gas[m]) m += dir;
    double p_hold = -INFINITY;
    for (int i = m; i != end; i += dir)
      if (jws.full[i]) p_hold = std::max(p_hold, p[i]);
    if (p_hold < p_in) {
      for (int i = first; i != end; i += dir) jws.inlet_gas[i] = 1, jws.full[i] = 0;
      jws.blown_through = true;
    }
  }
  if (!jws.blown_through && jws.inlet_gas[last]) {
    bool through = true;
    for (int i = first; i != end; i += dir) through = through && jws.inlet_gas[i];
    jws.blown_through = through;
  }
  if (jws.blown_through) {
    if (jws.inlet_gas[last]) jws.closed_face = dir > 0 ? n - 2 : 0;
  } else {
    for (int i = last; i != first - dir && jws.inlet_gas[i]; i -= dir) jws.inlet_gas[i] = 0;
  }
  // Pins of the gas runs, in the flow direction: the edge gas (the run from
  // `first`), a pocket behind a one-node bridge and the channel of a blown-
  // through gap at p_in; in the fallback (past kSingleSwitchAfter
  // iterations) any other pocket at the lowest pressure of the liquid beside
  // it, clamped to [p_cav, p_in]: the 2D rule (GasPressures in jfo2d.cpp).
  // The flags live for one crank step, so the gas mass a pocket trapped is
  // not known and every pressure in that range is that of some mass; pinned
  // at p_in, a pocket in liquid below p_in walked downstream one node per
  // iteration (the liquid beside it drained and joined it, the node upstream
  // filled). The liquid beside a run is pinned at the run's pressure, the
  // first node of a starved film at p_in.
  auto interior = [&](int k) { return k >= 1 && k + 1 < n; };
  if (jws.full[first]) jws.p_pin[first] = p_in;
  int edge_end = -1;  // last node of the edge gas
  for (int i = first; i != end;) {
    if (!jws.inlet_gas[i]) {
      i += dir;
      continue;
    }
    const int a = i;
    while (i != end && jws.inlet_gas[i]) i += dir;
    const int up = a - dir, down = i;
    if (a == first) edge_end = i - dir;
    double pg = p_in;
    const bool bridged = edge_end >= 0 && up - dir == edge_end;
    if (fallback && a != first && !bridged && !jws.blown_through) {
      double lo = INFINITY;
      if (interior(up) && jws.full[up]) lo = std::min(lo, p[up]);
      if (interior(down) && jws.full[down]) lo = std::min(lo, p[down]);
      if (lo < INFINITY) pg = std::clamp(lo, p_cav, p_in);
    }
    for (int k = a; k != i; k += dir) jws.p_pin[k] = pg;
    if (interior(up) && jws.full[up]) jws.p_pin[up] = std::max(jws.p_pin[up], pg);
    if (interior(down) && jws.full[down]) jws.p_pin[down] = std::max(jws.p_pin[down], pg);
  }
}

/// Cold start: the Swift–Stieber solution fixes p and the cavitated set;
/// θ = 1 everywhere, so the first Newton step transports θ through it.
///
/// The Swift–Stieber solve can diverge where the JFO problem has a finite
/// solution (its squeeze term reads the JFO content ρθh^old as an old full
/// film): in the robustness sweep (seed 2, problem 133, 405°) it overflowed
/// to 1.5–4.5e10 Pa at h_m = 1.0–1.32 µm, where the JFO film carries about
/// 15 MPa. Taken as the start, such pressures failed the divergence test
/// at the first JFO iteration, and the radial balance read "film too thin"
/// at every h_m below the root, so it found none. A guess beyond the
/// divergence bound is therefore replaced by a full film at the highest
/// edge pressure; the first JFO step places the cavities from there.
void ColdStart(const Grid1D& g, const lubricant::Lubricant& oil, const ReynoldsOptions& opt,
               const Jfo1DInput& in, Reynolds1DWorkspace& ws, Jfo1DWorkspace& jws) {
  ReynoldsOptions ss = opt;
  ss.cavitation = Cavitation::kSwiftStieber;
  ws.warm = false;
  SolveReynolds1D(g, oil, ss, in.film, ws);
  const int n = g.nodes();
  std::fill(jws.theta.begin(), jws.theta.end(), 1.0);
  for (int i = 0; i < n; ++i) jws.full[i] = ws.cavitated[i] ? 0 : 1;
  jws.full[0] = jws.full[n - 1] = 1;
  ws.properties_valid = false;
  const bool diverged = std::any_of(ws.p_Pa.begin() + 1, ws.p_Pa.end() - 1,
                                    [](double v) { return !(std::abs(v) <= detail::kDivergedPressure_Pa); });
  if (!diverged) return;
  const double p_edge = std::max({opt.cavitation_pressure_Pa, in.film.p_combustion_Pa, in.film.p_crankcase_Pa});
  for (int i = 1; i + 1 < n; ++i) {
    ws.p_Pa[i] = p_edge;
    jws.full[i] = 1;
  }
}

}  // namespace

void Jfo1DWorkspace::Resize(int nodes) {
  if (static_cast<int>(theta.size()) == nodes) return;
  for (auto* v : {&theta, &p_pin, &residual, &jp_l, &jp_d, &jp_u, &jt_l, &jt_d, &jt_u, &t_lower, &t_diag,
                  &t_upper, &t_rhs, &dz, &dz_dh})
    v->assign(nodes, 0.0);
  a_face.assign(nodes - 1, 0.0);
  full.assign(nodes, 1);
  inlet_gas.assign(nodes, 0);
  blown_through = false;
  closed_face = -1;
  warm = false;
  dz_dh_valid = false;
}

Reynolds1DSummary SolveJfo1D(const Grid1D& g, const lubricant::Lubricant& oil,
                             const ReynoldsOptions& opt, const Jfo1DInput& input,
                             Reynolds1DWorkspace& ws, Jfo1DWorkspace& jws) {
  const Reynolds1DInput& in = input.film;
  const int n = g.nodes();
  if (static_cast<int>(in.h_node_m.size()) != n || static_cast<int>(in.h_face_m.size()) != n - 1 ||
      (in.dt_s > 0.0 && static_cast<int>(in.rho_h_old_kg_m2.size()) != n))
    throw SolverError("SolveJfo1D: film arrays do not match the grid");
  ws.Resize(n);
  jws.Resize(n);
  const double p_cav = opt.cavitation_pressure_Pa;
  const double u = in.entrainment_m_s;
  if (!jws.warm) ColdStart(g, oil, opt, input, ws, jws);
  // The inlet gas is carried by a warm start like θ: the pockets the last
  // solve left at p_in stay gas, so that the same film solved again (the
  // radial balance returning to an h_m) gives the same state. After a cold
  // start, a flooded solve or a flow reversal it starts as the block that
  // touches the edge.
  const bool starved = input.inlet_film_fraction < 1.0;
  const int dir = u >= 0.0 ? 1 : -1;
  if (!starved || !jws.warm || dir != jws.inlet_gas_dir) {  // flooded: the flags are not read
    if (starved) std::fill(jws.inlet_gas.begin(), jws.inlet_gas.end(), 0);
    jws.blown_through = false;
    jws.closed_face = -1;
  }
  jws.inlet_gas_dir = starved ? dir : 0;
  // An edge gas pressure below p_cav would drain a cavitated neighbour
  // below θ = 0 (the gas cannot pull the film below the cavity pressure):
  // the edge then acts at p_cav (docs/theory.md).
  const double p_first = std::max(in.p_combustion_Pa, p_cav), p_last = std::max(in.p_crankcase_Pa, p_cav);
  ws.p_Pa[0] = p_first;
  ws.p_Pa[n - 1] = p_last;
  jws.full[0] = jws.full[n - 1] = 1;
  const double p_in = u >= 0.0 ? p_first : p_last;
  SetEdgeFilmFractions(n, u, input.inlet_film_fraction, jws);

  const bool nonlinear = detail::PressureDependent(oil);
  const lubricant::IsothermalOil iso = oil.AtTemperature(in.temperature_K);
  detail::UpdateThinning(oil, in, ws);
  detail::BeginProperties(oil, iso, ws);
  Reynolds1DSummary s;
  jws.restarts = 0;
  const int limit = std::max(opt.max_iterations, n);
  // A warm start far from the solution (a flow reversal at a dead centre, a
  // bisection step of the radial balance) moves each edge of a cavitated
  // zone about one node per iteration; past this many iterations the solve
  // restarts once from the Swift–Stieber solution, whose direct
  // complementarity step places the rupture at once.
  constexpr int kRestartAfter = 12;
  constexpr int kSingleSwitchAfter = 40;
  // Fallback acceptance of a stalled meniscus: mass balance converged to
  // 1e-6 (SPEC §5's steady mass-balance requirement) and complementarity
  // violated by at most 1e-3 (θ ≤ 1.001, or p ≥ p_pin − 1e-3 × scale).
  constexpr double kStalledResidual = 1e-6, kStalledViolation = 1e-3;
  struct {
    double violation = kStalledViolation, residual = 0.0;
    std::vector<double> p, theta;
    std::vector<char> full;
  } stalled;
  const double tol = std::max(opt.tolerance, 1e-11);
  bool refresh = true;  // node properties must be (re)evaluated
  for (int it = 0; it < limit; ++it) {
    if (it == kRestartAfter && jws.restarts == 0) {
      ColdStart(g, oil, opt, input, ws, jws);
      std::fill(jws.inlet_gas.begin(), jws.inlet_gas.end(), 0);
      jws.blown_through = false;
      jws.closed_face = -1;
      ws.p_Pa[0] = p_first;
      ws.p_Pa[n - 1] = p_last;
      SetEdgeFilmFractions(n, u, input.inlet_film_fraction, jws);
      detail::UpdateThinning(oil, in, ws);
      detail::BeginProperties(oil, iso, ws);
      ++jws.restarts;
      refresh = true;
    }
    if (refresh || nonlinear) detail::UpdateProperties(iso, ws);
    refresh = false;
    AssembleJfo(g, in, ws, jws);
    UpdatePinnedPressures(n, u, starved, p_in, p_cav, ws.p_Pa.data(), it >= kSingleSwitchAfter, jws);
    const double scale = PressureScale(in, p_cav, ws.p_Pa);
    // Natural residuals: mass balance in pressure units on full nodes and in
    // θ on cavitated ones; complementarity violations switch nodes (all at
    // once, the primal–dual active-set rule): a full node below p_cav
    // cavitates, a cavitated node over-filled (θ > 1) becomes full.
    // Past kSingleSwitchAfter iterations the set is cycling (seen in a
    // starved inlet just after a dead centre): then only the node with the
    // largest violation switches per iteration, which cannot cycle.
    const bool one_at_a_time = it >= kSingleSwitchAfter;
    double r_max = 0.0, worst = 0.0;
    int switches = 0, active = 0, worst_node = -1;
    for (int i = 1; i + 1 < n; ++i) {
      double violation = 0.0;
      if (jws.full[i]) {
        r_max = std::max(r_max, std::abs(jws.residual[i]) / (jws.jp_d[i] * scale));
        if (ws.p_Pa[i] - jws.p_pin[i] < -tol * scale) violation = (jws.p_pin[i] - ws.p_Pa[i]) / scale;
      } else {
        const double d = jws.jt_d[i];
        if (d > 0.0) r_max = std::max(r_max, std::abs(jws.residual[i]) / d);
        if (jws.theta[i] > 1.0 + tol) violation = jws.theta[i] - 1.0;
      }
      if (violation > 0.0) {
        ++switches;
        if (!one_at_a_time) jws.full[i] = !jws.full[i];
        else if (violation > worst) worst = violation, worst_node = i;
      }
      active += jws.full[i] ? 0 : 1;
    }
    // A meniscus between two nodes can leave no discrete set consistent
    // (the node toggles with a violation of order 1e-4); keep the Newton-
    // converged iterate with the smallest violation as the fallback answer.
    if (one_at_a_time && r_max <= kStalledResidual && worst < stalled.violation) {
      stalled.violation = worst;
      stalled.residual = r_max;
      stalled.p = ws.p_Pa;
      stalled.theta = jws.theta;
      stalled.full = jws.full;
    }
    if (worst_node >= 0) {
      jws.full[worst_node] = !jws.full[worst_node];
      active += jws.full[worst_node] ? -1 : 1;
    }
    s.iterations = it;
    s.active_nodes = active;
    s.change = r_max;
    // Diverged (issue 9): a NaN, or pressures on their way to an overflow.
    const double p_max = std::abs(*std::max_element(ws.p_Pa.begin(), ws.p_Pa.end(),
                                                    [](double a, double b) { return std::abs(a) < std::abs(b); }));
    if (!std::isfinite(r_max) || !(p_max <= detail::kDivergedPressure_Pa)) {
      s.change = INFINITY;
      break;
    }
    if (it > 0 && switches == 0 && r_max <= tol) {
      s.converged = true;
      break;
    }
    // Newton step on the current set (with its pinned pressures).
    UpdatePinnedPressures(n, u, starved, p_in, p_cav, ws.p_Pa.data(), it >= kSingleSwitchAfter, jws);
    LoadStep(n, p_cav, ws, jws, jws.residual);
    detail::SolveTridiagonal(jws.t_lower, jws.t_diag, jws.t_upper, jws.t_rhs, 1, n - 2, jws.dz);
    for (int i = 1; i + 1 < n; ++i) {
      if (jws.full[i]) {
        ws.p_Pa[i] += jws.dz[i];
        jws.theta[i] = 1.0;
      } else {
        ws.p_Pa[i] = jws.p_pin[i];
        jws.theta[i] += jws.dz[i];
      }
    }
    SetEdgeFilmFractions(n, u, input.inlet_film_fraction, jws);
    s.iterations = it + 1;
  }
  if (!s.converged && !stalled.p.empty()) {
    ws.p_Pa = stalled.p;
    jws.theta = stalled.theta;
    jws.full = stalled.full;
    AssembleJfo(g, in, ws, jws);  // fluxes and Jacobian of the accepted iterate
    s.converged = true;
    s.change = stalled.residual;
    s.complementarity_violation = stalled.violation;
  }
  for (int i = 0; i < n; ++i) ws.cavitated[i] = (i > 0 && i + 1 < n && !jws.full[i]) ? 1 : 0;
  jws.warm = s.converged;
  ws.warm = s.converged;
  ws.dp_dh_valid = false;
  jws.dz_dh_valid = false;
  return s;
}

namespace {

/// ∂R_i/∂h_m for a uniform shift of the film at the current (p, θ) and set,
/// ρ and η held: ∂k/∂h = 3k/h, ∂(u ρh θ)/∂h = u ρ θ on each face and the
/// squeeze Δx ρ θ/Δt on each node (differentiating the rows of AssembleJfo).
void FilmShiftDerivative(const Grid1D& g, const Reynolds1DInput& in, const Reynolds1DWorkspace& ws,
                         const Jfo1DWorkspace& jws, std::vector<double>& out) {
  const int n = g.nodes();
  const double dx = g.dx_m, inv_dx = 1.0 / dx;
  const double u = in.entrainment_m_s;
  const double sq = in.dt_s > 0.0 ? dx / in.dt_s : 0.0;
  const auto& p = ws.p_Pa;
  const auto& th = jws.theta;
  auto dq = [&](int f) {
    const double rho_f = 0.5 * (ws.rho_kg_m3[f] + ws.rho_kg_m3[f + 1]);
    const double h = in.h_face_m[f];
    // 3k/h (zero on a blown-through gap's closed exit face)
    const double dk = f == jws.closed_face ? 0.0 : 0.125 * (ws.rho_over_eta[f] + ws.rho_over_eta[f + 1]) * h * h;
    return u * rho_f * th[Upwind(f, u)] - dk * (p[f + 1] - p[f]) * inv_dx;
  };
  double q_left = dq(0);
  for (int i = 1; i + 1 < n; ++i) {
    const double q_right = dq(i);
    out[i] = q_right - q_left + sq * ws.rho_kg_m3[i] * th[i];
    q_left = q_right;
  }
}

}  // namespace

double JfoLoadSensitivity(const Grid1D& g, const Jfo1DInput& input, Reynolds1DWorkspace& ws,
                          Jfo1DWorkspace& jws) {
  // Differentiating R(p, θ, h) = 0 for a uniform shift of h on the converged
  // set: J dz/dh = −∂R/∂h (FilmShiftDerivative).
  const int n = g.nodes();
  const double dx = g.dx_m;
  const auto& p = ws.p_Pa;
  std::vector<double>& src = jws.dz_dh;  // ∂R/∂h, then overwritten by the solution
  FilmShiftDerivative(g, input.film, ws, jws, src);
  // Same mixed system as a Newton step, with nothing pinned.
  for (int i = 1; i + 1 < n; ++i) {
    jws.t_lower[i] = i > 1 ? (jws.full[i - 1] ? jws.jp_l[i] : jws.jt_l[i]) : 0.0;
    jws.t_upper[i] = i + 2 < n ? (jws.full[i + 1] ? jws.jp_u[i] : jws.jt_u[i]) : 0.0;
    double d = jws.full[i] ? jws.jp_d[i] : jws.jt_d[i];
    if (!jws.full[i]) d = std::max(d, 1e-14 * ws.a_diag[i] * std::max(1.0, std::abs(p[i])));
    jws.t_diag[i] = d;
    jws.t_rhs[i] = -src[i];
  }
  detail::SolveTridiagonal(jws.t_lower, jws.t_diag, jws.t_upper, jws.t_rhs, 1, n - 2, jws.dz_dh);
  jws.dz_dh[0] = jws.dz_dh[n - 1] = 0.0;
  double dW = 0.0;
  for (int i = 1; i + 1 < n; ++i)
    if (jws.full[i]) dW += jws.dz_dh[i] * dx;  // edges: dp = 0 (trapezoid)
  jws.dz_dh_valid = true;
  return dW;
}

void JfoPredictUniformShift(double dh_m, double p_cav, Reynolds1DWorkspace& ws, Jfo1DWorkspace& jws) {
  if (!jws.warm || !jws.dz_dh_valid) return;
  const int n = static_cast<int>(jws.theta.size());
  for (int i = 1; i + 1 < n; ++i) {
    if (jws.full[i])
      ws.p_Pa[i] = std::max(p_cav, ws.p_Pa[i] + dh_m * jws.dz_dh[i]);
    else
      jws.theta[i] = std::min(1.0, jws.theta[i] + dh_m * jws.dz_dh[i]);
  }
  jws.dz_dh_valid = false;
}

JfoMassBalance ComputeJfoMassBalance(const Grid1D& g, const Jfo1DInput& input,
                                     const Reynolds1DWorkspace& ws, const Jfo1DWorkspace& jws) {
  const Reynolds1DInput& in = input.film;
  const int n = g.nodes();
  const bool forward = in.entrainment_m_s >= 0.0;
  const double q_first = FaceMassFlux(g, ws, 0), q_last = FaceMassFlux(g, ws, n - 2);
  JfoMassBalance b;
  b.inflow_kg_m_s = forward ? q_first : -q_last;
  b.outflow_kg_m_s = forward ? q_last : -q_first;
  double acc = 0.0, content = 0.0;
  for (int i = 1; i + 1 < n; ++i) {
    const double m = ws.rho_kg_m3[i] * jws.theta[i] * in.h_node_m[i];
    content += m * g.dx_m;
    if (in.dt_s > 0.0) acc += (m - in.rho_h_old_kg_m2[i]) * g.dx_m / in.dt_s;
  }
  b.accumulation_kg_m_s = acc;
  b.content_kg_per_m = content;
  const double ref = std::max({std::abs(b.inflow_kg_m_s), std::abs(b.outflow_kg_m_s), std::abs(acc), 1e-300});
  b.relative_error = std::abs(b.inflow_kg_m_s - b.outflow_kg_m_s - acc) / ref;
  return b;
}

namespace {

/// Trapezoid ∫ (p − p_ref) dx on the uniform node grid (as the conjunction's
/// load integral).
double FilmLoad(const Grid1D& g, const std::vector<double>& p, double p_ref) {
  const int n = g.nodes();
  double sum = 0.5 * ((p[0] - p_ref) + (p[n - 1] - p_ref));
  for (int i = 1; i + 1 < n; ++i) sum += p[i] - p_ref;
  return sum * g.dx_m;
}

/// The bordered step: with J the mixed p–θ Jacobian of the current set,
/// J δ0 = −R (pinned variables moved to their bounds, LoadStep) and
/// J y = −∂R/∂h_m (pinned variables held) in one Thomas pass; δ0 → jws.dz,
/// y → jws.dz_dh. Returns the load change of δ0 and of y per unit δh,
/// trapezoid weights (edge pressures fixed).
void BorderedStep(const Grid1D& g, const Reynolds1DInput& in, double p_cav, Reynolds1DWorkspace& ws,
                  Jfo1DWorkspace& jws, double* dW0, double* dW_dh) {
  const int n = g.nodes();
  LoadStep(n, p_cav, ws, jws, jws.residual);
  std::vector<double>& column = ws.b_rhs;
  FilmShiftDerivative(g, in, ws, jws, column);
  for (int i = 1; i + 1 < n; ++i) column[i] = -column[i];
  detail::SolveTridiagonal2(jws.t_lower, jws.t_diag, jws.t_upper, jws.t_rhs, column, 1, n - 2, jws.dz,
                            jws.dz_dh);
  jws.dz_dh[0] = jws.dz_dh[n - 1] = 0.0;
  double w0 = 0.0, wh = 0.0;
  for (int i = 1; i + 1 < n; ++i) {
    if (jws.full[i]) {
      w0 += jws.dz[i];
      wh += jws.dz_dh[i];
    } else {
      w0 += jws.p_pin[i] - ws.p_Pa[i];
    }
  }
  *dW0 = w0 * g.dx_m;
  *dW_dh = wh * g.dx_m;
}

}  // namespace

FilmLoadResult SolveJfo1DWithLoad(const Grid1D& g, const lubricant::Lubricant& oil,
                                  const ReynoldsOptions& opt, const Jfo1DInput& input,
                                  std::vector<double>& h_node, std::vector<double>& h_face,
                                  double h_guess_m, const FilmLoadBalance& bal,
                                  Reynolds1DWorkspace& ws, Jfo1DWorkspace& jws) {
  FilmLoadResult r;
  const Reynolds1DInput& in = input.film;
  const int n = g.nodes();
  if (opt.cavitation != Cavitation::kJfo || oil.spec().shear_thinning || bal.asperity == nullptr ||
      !(bal.applied_N_per_m > 0.0) || input.inlet_film_fraction < 1.0 || !jws.warm ||
      static_cast<int>(jws.theta.size()) != n || static_cast<int>(ws.p_Pa.size()) != n) {
    r.applicable = false;
    return r;
  }
  if (static_cast<int>(h_node.size()) != n || static_cast<int>(h_face.size()) != n - 1 ||
      in.h_node_m.data() != h_node.data() || in.h_face_m.data() != h_face.data() ||
      (in.dt_s > 0.0 && static_cast<int>(in.rho_h_old_kg_m2.size()) != n))
    throw SolverError("SolveJfo1DWithLoad: film arrays do not match the grid");
  jws.entry_p = ws.p_Pa;
  jws.entry_theta = jws.theta;
  jws.entry_full = jws.full;
  const double p_cav = opt.cavitation_pressure_Pa;
  const double u = in.entrainment_m_s;
  // Edges as SolveJfo1D: the gas pressures, floored at p_cav.
  const double p_first = std::max(in.p_combustion_Pa, p_cav), p_last = std::max(in.p_crankcase_Pa, p_cav);
  ws.p_Pa[0] = p_first;
  ws.p_Pa[n - 1] = p_last;
  jws.full[0] = jws.full[n - 1] = 1;
  SetEdgeFilmFractions(n, u, 1.0, jws);
  UpdatePinnedPressures(n, u, /*starved=*/false, p_first, p_cav, ws.p_Pa.data(), false, jws);  // flooded: all at p_cav
  const lubricant::IsothermalOil iso = oil.AtTemperature(in.temperature_K);
  detail::UpdateThinning(oil, in, ws);  // factor 1 (no shear thinning): independent of h
  detail::BeginProperties(oil, iso, ws);
  const double tol = std::max(opt.tolerance, 1e-11);
  double h = std::clamp(h_guess_m, bal.min_film_m, bal.max_film_m);
  double slope = NAN;
  for (int it = 0; it < bal.max_iterations; ++it) {
    for (int i = 0; i < n; ++i) h_node[i] = h + bal.s_node_m[i];
    for (int f = 0; f + 1 < n; ++f) h_face[f] = h + bal.s_face_m[f];
    detail::UpdateProperties(iso, ws);
    AssembleJfo(g, in, ws, jws);
    ++r.evaluations;
    // Natural residuals and the all-at-once switching rule of SolveJfo1D.
    const double scale = PressureScale(in, p_cav, ws.p_Pa);
    double r_max = 0.0;
    int switches = 0, active = 0;
    bool diverged = false;  // a NaN, or pressures on their way to an overflow (issue 9)
    for (int i = 1; i + 1 < n; ++i) {
      diverged |= !(std::abs(ws.p_Pa[i]) <= detail::kDivergedPressure_Pa);
      bool violated = false;
      if (jws.full[i]) {
        r_max = std::max(r_max, std::abs(jws.residual[i]) / (jws.jp_d[i] * scale));
        violated = ws.p_Pa[i] - jws.p_pin[i] < -tol * scale;
      } else {
        const double d = jws.jt_d[i];
        if (d > 0.0) r_max = std::max(r_max, std::abs(jws.residual[i]) / d);
        violated = jws.theta[i] > 1.0 + tol;
      }
      if (violated) {
        ++switches;
        jws.full[i] = !jws.full[i];
      }
      active += jws.full[i] ? 0 : 1;
    }
    const double film = FilmLoad(g, ws.p_Pa, 0.0);
    double dw_a;
    const double residual = RecordLoadBalance(bal, h, film, r, &dw_a);
    r.reynolds.iterations = it;
    r.reynolds.active_nodes = active;
    r.reynolds.change = r_max;
    if (diverged || !std::isfinite(r_max) || !std::isfinite(residual)) break;  // edges: finite inputs
    if (it > 0 && switches == 0 && r_max <= tol && r.relative_residual <= bal.load_tolerance) {
      for (int i = 0; i < n; ++i) ws.cavitated[i] = (i > 0 && i + 1 < n && !jws.full[i]) ? 1 : 0;
      r.film_gauge_N_per_m = FilmLoad(g, ws.p_Pa, p_cav);
      r.slope_N_per_m2 = slope;
      r.reynolds.converged = true;
      r.converged = true;
      jws.warm = ws.warm = true;
      ws.dp_dh_valid = false;
      jws.dz_dh_valid = true;  // y of the last step, on the converged set
      return r;
    }
    // Bordered Newton step (film_balance.hpp): δz = δ0 + y δh, and the load
    // row W + δW0 + (dW/dh) δh + W_a + W_a' δh = applied gives δh.
    double dW0, dW_dh;
    BorderedStep(g, in, p_cav, ws, jws, &dW0, &dW_dh);
    slope = dW_dh + dw_a;
    if (!std::isfinite(slope) || !(slope < 0.0)) break;  // not a decreasing load: fall back
    // δh limited to a factor of 4 in h_m (as the separate iteration) and to the bounds.
    double h_next = std::clamp(h - (residual + dW0) / slope, 0.25 * h, 4.0 * h);
    h_next = std::clamp(h_next, bal.min_film_m, bal.max_film_m);
    const double dh = h_next - h;
    for (int i = 1; i + 1 < n; ++i) {
      const double dz = jws.dz[i] + jws.dz_dh[i] * dh;
      if (jws.full[i]) {
        ws.p_Pa[i] += dz;
        jws.theta[i] = 1.0;
      } else {
        ws.p_Pa[i] = jws.p_pin[i];
        jws.theta[i] += dz;
      }
    }
    SetEdgeFilmFractions(n, u, 1.0, jws);
    if (h_next == h && (h == bal.min_film_m || h == bal.max_film_m) && it > 0) break;  // on a bound
    h = h_next;
  }
  // Given up: back to the entry state for the separate iteration.
  ws.p_Pa = jws.entry_p;
  jws.theta = jws.entry_theta;
  jws.full = jws.entry_full;
  jws.dz_dh_valid = false;
  return r;
}

}  // namespace ringsim::reynolds
