// SPEC §5: mass-conserving JFO cavitation in 2D over (x, φ), p–θ
// complementarity (Giacopini et al. 2010) by the semismooth Newton /
// primal–dual active-set method of the 1D solver (jfo1d.cpp) with one
// 5-point sparse solve per iteration (docs/theory.md "JFO in 2D").
#include "ringsim/reynolds/jfo2d.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "assembly.hpp"
#include "assembly2d.hpp"
#include "jfo2d_system.hpp"
#include "ringsim/common/input_error.hpp"
#include "ringsim/reynolds/film_balance.hpp"

namespace ringsim::reynolds {

Jfo2DWorkspace::Jfo2DWorkspace() = default;
Jfo2DWorkspace::~Jfo2DWorkspace() = default;
Jfo2DWorkspace::Jfo2DWorkspace(Jfo2DWorkspace&&) noexcept = default;
Jfo2DWorkspace& Jfo2DWorkspace::operator=(Jfo2DWorkspace&&) noexcept = default;

namespace {

using Impl2D = Reynolds2DWorkspace::Impl;
using ImplJfo = Jfo2DWorkspace::Impl;

void CheckJfoInput(const Grid2D& g, const Reynolds2DOptions& opt, const Jfo2DInput& in) {
  detail::CheckInput2D(g, opt, in.film);
  if (opt.method != Method2D::kActiveSet)
    throw InputError("", 0, "jfo2d", "JFO cavitation needs the active-set method (not SOR)");
  const auto& f = in.inlet_film_fraction;
  if (!f.empty() && static_cast<int>(f.size()) != g.nphi())
    throw InputError("", 0, "jfo2d.inlet_film_fraction",
                     "needs one value per φ column (n_phi = " + std::to_string(g.nphi()) + "), got " +
                         std::to_string(f.size()));
  for (size_t j = 0; j < f.size(); ++j)
    if (!(f[j] > 0.0 && f[j] <= 1.0))
      throw InputError("", 0, "jfo2d.inlet_film_fraction",
                       "inlet film fraction of column " + std::to_string(j) + " must lie in (0, 1], got " +
                           std::to_string(f[j]));
}

double InletFraction(const Jfo2DInput& in, int j) {
  return in.inlet_film_fraction.empty() ? 1.0 : in.inlet_film_fraction[j];
}

/// Edge and gap pressures. As in 1D, an edge (or gap) gas pressure below
/// p_cav would drain a cavitated neighbour below θ = 0, so it acts at p_cav.
struct EdgePressures {
  double first, last, gap;
};
EdgePressures Edges(const Grid2D& g, const Reynolds2DInput& in, double p_cav) {
  return {std::max(in.p_combustion_Pa, p_cav), std::max(in.p_crankcase_Pa, p_cav),
          std::max(detail::GapPressure2D(g, in), p_cav)};
}

void SetBoundaries(const Grid2D& g, const EdgePressures& e, Reynolds2DWorkspace& ws, Jfo2DWorkspace& jws) {
  const int nx = g.nx();
  for (int j = 0; j < g.nphi(); ++j) {
    if (g.gap_column[j]) {
      for (int i = 0; i < nx; ++i) {
        ws.p_Pa[g.Index(i, j)] = e.gap;
        jws.theta[g.Index(i, j)] = 1.0;
        jws.full[g.Index(i, j)] = 1;
      }
      continue;
    }
    ws.p_Pa[g.Index(0, j)] = e.first;
    ws.p_Pa[g.Index(nx - 1, j)] = e.last;
    jws.full[g.Index(0, j)] = jws.full[g.Index(nx - 1, j)] = 1;
  }
}

/// Edge values of θ per column (jfo1d.cpp): the upstream edge is the
/// supply, the downstream edge carries what leaves through the last face.
void SetEdgeFilmFractions(const Grid2D& g, const Jfo2DInput& in, Jfo2DWorkspace& jws) {
  const int nx = g.nx();
  const bool forward = in.film.entrainment_m_s >= 0.0;
  for (int j = 0; j < g.nphi(); ++j) {
    if (g.gap_column[j]) continue;
    double* th = jws.theta.data() + g.Index(0, j);
    if (forward) {
      th[0] = InletFraction(in, j);
      th[nx - 1] = th[nx - 2];
    } else {
      th[nx - 1] = InletFraction(in, j);
      th[0] = th[1];
    }
  }
}

/// Gas pressure of each gas node (jws.inlet_gas), by connected region (x and
/// φ faces). A region that holds a starved column's first node is the edge
/// gas, at p_in. A pocket cut off from it keeps p_in (UpdatePinnedPressures):
/// just trapped, its gas has the edge pressure. Its gas mass is not carried
/// (the flags live for one crank step), so every pressure in [p_cav, p_in]
/// is that of some trapped mass; where the liquid around the pocket cannot
/// hold p_in, the gas expands and its pressure falls to that liquid's. That
/// is the fallback once the set has not settled (J.expand_pockets, after
/// kSingleSwitchAfter iterations): a pocket then takes the lowest pressure
/// of the full nodes it touches, clamped to [p_cav, p_in], unless it lies
/// behind a one-node bridge (a full node that touches it and the edge gas:
/// the bridge of the 1D rule, consistent at p_in) or the film is blown
/// through (its channel keeps p_in). Pinned at p_in, a pocket in liquid below
/// that pressure walked downstream one node per iteration (the liquid beside
/// it drained and joined it, the node upstream of it filled) into the
/// diverging cavity (robustness sweep, seed 1, problem 25).
const std::vector<double>& GasPressures(const Grid2D& g, const Jfo2DInput& in, double p_in, double p_cav, int first,
                                        const std::vector<double>& p, Jfo2DWorkspace& jws) {
  ImplJfo& J = *jws.impl;
  J.gas_p.assign(g.size(), p_in);
  if (!J.expand_pockets || J.blown_through) return J.gas_p;
  const int nx = g.nx(), nphi = g.nphi();
  const auto& gas = jws.inlet_gas;
  J.gas_region.assign(g.size(), -1);
  auto interior = [&](int i, int j) { return i >= 1 && i + 1 < nx && !g.gap_column[j]; };
  auto neighbours = [&](int k, int out[4]) {
    const int i = k % nx, j = k / nx;
    const int nb[4][2] = {{i - 1, j}, {i + 1, j}, {i, (j + nphi - 1) % nphi}, {i, (j + 1) % nphi}};
    for (int q = 0; q < 4; ++q) out[q] = interior(nb[q][0], nb[q][1]) ? g.Index(nb[q][0], nb[q][1]) : -1;
  };
  // Connected regions of gas, and which of them hold a starved column's first node.
  std::vector<int>& stack = J.region_stack;
  std::vector<char>& edge = J.region_edge;
  edge.clear();
  for (int start = 0; start < g.size(); ++start) {
    if (!gas[start] || J.gas_region[start] >= 0) continue;
    const int id = static_cast<int>(edge.size());
    edge.push_back(0);
    stack.assign(1, start);
    J.gas_region[start] = id;
    while (!stack.empty()) {
      const int k = stack.back();
      stack.pop_back();
      if (k % nx == first && in.inlet_film_fraction[k / nx] < 1.0) edge[id] = 1;
      int nb[4];
      neighbours(k, nb);
      for (int m : nb)
        if (m >= 0 && gas[m] && J.gas_region[m] < 0) J.gas_region[m] = id, stack.push_back(m);
    }
  }
  // A pocket's pressure: p_in behind a bridge (a full node it touches that
  // touches the edge gas too), else the lowest pressure of the liquid around it.
  std::vector<double>& p_low = J.region_p;
  std::vector<char>& bridged = J.region_bridged;
  p_low.assign(edge.size(), INFINITY);
  bridged.assign(edge.size(), 0);
  for (int k = 0; k < g.size(); ++k) {
    if (!interior(k % nx, k / nx) || !jws.full[k]) continue;
    int nb[4];
    neighbours(k, nb);
    bool touches_edge_gas = false;
    for (int m : nb) touches_edge_gas |= m >= 0 && gas[m] && edge[J.gas_region[m]];
    for (int m : nb) {
      if (m < 0 || !gas[m] || edge[J.gas_region[m]]) continue;
      const int id = J.gas_region[m];
      p_low[id] = std::min(p_low[id], p[k]);
      bridged[id] |= touches_edge_gas;
    }
  }
  for (int k = 0; k < g.size(); ++k) {
    if (!gas[k]) continue;
    const int id = J.gas_region[k];
    if (!edge[id] && !bridged[id]) J.gas_p[k] = std::clamp(p_low[id], p_cav, p_in);
  }
  return J.gas_p;
}

/// Pinned pressures (jfo1d.cpp UpdatePinnedPressures): p_cav, except for
/// the starved inlet's edge gas, which sits at that edge's pressure p_in
/// (the gas pushes no oil in; only the supply film enters), and for the
/// full nodes that touch it. The gas is the cavitated block touching a
/// starved column's upstream edge, a pocket of it that a liquid bridge has
/// cut off since (it keeps p_in: re-pinning it at p_cav made the switching
/// cycle, docs/reliability.md), and every cavity that touches it in x or φ
/// (one gas region: a face between gas at p_in and a cavity at p_cav would
/// carry a pressure-driven flux of liquid between two gas-filled cells).
/// jws.inlet_gas carries the flags through the iterations and warm starts.
/// Gas nodes sit at their region's pressure (GasPressures), a full node that
/// touches gas at the highest pressure of the gas it touches.
void UpdatePinnedPressures(const Grid2D& g, const Jfo2DInput& in, const EdgePressures& e, double p_cav,
                           const std::vector<double>& p, Jfo2DWorkspace& jws) {
  std::fill(jws.p_pin.begin(), jws.p_pin.end(), p_cav);
  ImplJfo& J = *jws.impl;
  std::fill(J.closed_x.begin(), J.closed_x.end(), 0);
  if (in.inlet_film_fraction.empty()) return;
  const int nx = g.nx(), nphi = g.nphi();
  const bool forward = in.film.entrainment_m_s >= 0.0;
  const double p_in = forward ? e.first : e.last;
  const int dir = forward ? 1 : -1, first = forward ? 1 : nx - 2, end = forward ? nx - 1 : 0;
  auto& gas = jws.inlet_gas;
  for (int j = 0; j < nphi; ++j) {
    if (g.gap_column[j] || !(in.inlet_film_fraction[j] < 1.0)) continue;
    for (int i = first; i != end && !jws.full[g.Index(i, j)]; i += dir) gas[g.Index(i, j)] = 1;
  }
  auto interior = [&](int i, int j) { return i >= 1 && i + 1 < nx && !g.gap_column[j]; };
  for (int j = 0; j < nphi; ++j)
    for (int i = 1; i + 1 < nx; ++i)
      if (jws.full[g.Index(i, j)]) gas[g.Index(i, j)] = 0;
  // Flood the cavities that touch the gas: sweeps in ±x and ±φ until none
  // joins (a few sweeps: the gas is a band along the inlet edge).
  auto join = [&](int i, int j, int i2, int j2) {
    const int k = g.Index(i, j);
    if (gas[k] || jws.full[k] || !interior(i2, j2) || !gas[g.Index(i2, j2)]) return false;
    gas[k] = 1;
    return true;
  };
  for (bool grew = true; grew;) {
    grew = false;
    for (int j = 0; j < nphi; ++j) {
      if (g.gap_column[j]) continue;
      const int js = (j + nphi - 1) % nphi, jn = (j + 1) % nphi;
      for (int i = 1; i + 1 < nx; ++i) {
        // Every join runs (no short circuit): each can mark its own node.
        const bool west = join(i, j, i - 1, j), south = join(i, j, i, js), north = join(i, j, i, jn);
        grew = grew || west || south || north;
      }
      for (int i = nx - 2; i >= 1; --i) grew = join(i, j, i + 1, j) || grew;
    }
  }
  // Gas that reaches the downstream edge is no inlet gas held by a meniscus
  // (jfo1d.cpp): the gap is open to that edge, so the whole region is a
  // cavity at p_cav. Marked 2 from that edge through the region, then cleared.
  const int last = forward ? nx - 2 : 1;
  for (int j = 0; j < nphi; ++j)
    if (!g.gap_column[j] && gas[g.Index(last, j)]) gas[g.Index(last, j)] = 2;
  auto marked = [&](int i2, int j2) { return interior(i2, j2) && gas[g.Index(i2, j2)] == 2; };
  for (bool grew = true; grew;) {
    grew = false;
    for (int j = 0; j < nphi; ++j) {
      if (g.gap_column[j]) continue;
      const int js = (j + nphi - 1) % nphi, jn = (j + 1) % nphi;
      for (int i = 1; i + 1 < nx; ++i) {
        char& k = gas[g.Index(i, j)];
        if (k == 1 && (marked(i - 1, j) || marked(i + 1, j) || marked(i, js) || marked(i, jn))) k = 2, grew = true;
      }
      for (int i = nx - 2; i >= 1; --i) {
        char& k = gas[g.Index(i, j)];
        if (k == 1 && marked(i + 1, j)) k = 2, grew = true;
      }
    }
  }
  // Blow-through (jfo1d.cpp): a region marked from the downstream edge that
  // reaches a starved column's upstream edge is the inlet gas itself, open
  // end to end. It keeps p_in, and the exit faces of its gas nodes carry no
  // pressure-driven liquid flux; held for the crank step (J.blown_through).
  if (!J.blown_through)
    for (int j = 0; j < nphi && !J.blown_through; ++j)
      if (!g.gap_column[j] && in.inlet_film_fraction[j] < 1.0 && gas[g.Index(first, j)] == 2) J.blown_through = true;
  for (char& k : gas)
    if (k == 2) k = J.blown_through ? 1 : 0;
  if (J.blown_through)
    for (int j = 0; j < nphi; ++j)
      if (!g.gap_column[j] && gas[g.Index(last, j)]) J.closed_x[j * (nx - 1) + (forward ? nx - 2 : 0)] = 1;
  const std::vector<double>& gp = GasPressures(g, in, p_in, p_cav, first, p, jws);
  for (int j = 0; j < nphi; ++j) {
    if (g.gap_column[j]) continue;
    const int js = (j + nphi - 1) % nphi, jn = (j + 1) % nphi;
    const bool starved = in.inlet_film_fraction[j] < 1.0;
    for (int i = 1; i + 1 < nx; ++i) {
      const int k = g.Index(i, j);
      if (gas[k]) {
        jws.p_pin[k] = gp[k];
        continue;
      }
      if (!jws.full[k]) continue;
      // Liquid beside gas: at least the pressure of the gas it touches.
      double pin = starved && i == first ? p_in : p_cav;
      auto touch = [&](int i2, int j2) {
        if (interior(i2, j2) && gas[g.Index(i2, j2)]) pin = std::max(pin, gp[g.Index(i2, j2)]);
      };
      touch(i - 1, j), touch(i + 1, j), touch(i, js), touch(i, jn);
      jws.p_pin[k] = pin;
    }
  }
}

/// Cold start: each column outside the gap solved as an independent 1D JFO
/// film (jfo1d.hpp: same x-grid, rows, inlet and θ history), warm-started
/// from its neighbour. The circumferential flow and the gap then move the
/// cavitation and reformation fronts by a few nodes, which the 2D iteration
/// corrects in a few sparse solves.
void SliceGuess(const Grid2D& g, const lubricant::Lubricant& oil, const Reynolds2DOptions& opt,
                const Jfo2DInput& input, Reynolds2DWorkspace& ws, Jfo2DWorkspace& jws) {
  ImplJfo& J = *jws.impl;
  const Reynolds2DInput& in = input.film;
  const int nx = g.nx();
  ReynoldsOptions o;
  o.nodes = nx;
  o.cavitation = Cavitation::kJfo;
  o.cavitation_pressure_Pa = opt.cavitation_pressure_Pa;
  o.tolerance = opt.tolerance;
  o.max_iterations = opt.max_iterations;
  J.slice_node.resize(nx);
  J.slice_face.resize(nx - 1);
  J.slice_old.resize(nx);
  Jfo1DInput in1;
  in1.film.h_node_m = J.slice_node;
  in1.film.h_face_m = J.slice_face;
  in1.film.entrainment_m_s = in.entrainment_m_s;
  in1.film.sliding_m_s = in.sliding_m_s;
  in1.film.p_combustion_Pa = in.p_combustion_Pa;
  in1.film.p_crankcase_Pa = in.p_crankcase_Pa;
  in1.film.temperature_K = in.temperature_K;
  in1.film.dt_s = in.dt_s;
  if (in.dt_s > 0.0) in1.film.rho_h_old_kg_m2 = J.slice_old;
  J.slice_jfo.warm = false;
  jws.slice_iterations = 0;
  J.slice_gas.assign(g.size(), 0);
  J.slice_blown = false;
  for (int j = 0; j < g.nphi(); ++j) {
    if (g.gap_column[j]) continue;
    const int base = g.Index(0, j);
    for (int i = 0; i < nx; ++i) J.slice_node[i] = in.h_node_m[base + i];
    if (in.dt_s > 0.0)
      for (int i = 0; i < nx; ++i) J.slice_old[i] = in.rho_h_old_kg_m2[base + i];
    for (int i = 0; i + 1 < nx; ++i)
      J.slice_face[i] = in.h_xface_m.empty() ? 0.5 * (J.slice_node[i] + J.slice_node[i + 1])
                                             : in.h_xface_m[j * (nx - 1) + i];
    in1.inlet_film_fraction = InletFraction(input, j);
    J.slice_jfo.blown_through = false;  // each column's gas is blown through or not by itself
    J.slice_jfo.closed_face = -1;
    const auto r = SolveJfo1D(g.x, oil, o, in1, J.slice, J.slice_jfo);
    jws.slice_iterations += r.iterations;
    for (int i = 1; i + 1 < nx; ++i) {
      ws.p_Pa[base + i] = J.slice.p_Pa[i];
      jws.theta[base + i] = J.slice_jfo.theta[i];
      jws.full[base + i] = J.slice_jfo.full[i];
      J.slice_gas[base + i] = r.converged && J.slice_jfo.blown_through ? J.slice_jfo.inlet_gas[i] : 0;
    }
    J.slice_blown |= r.converged && J.slice_jfo.blown_through;  // GasOfTheColdStart
    if (!r.converged) J.slice_jfo.warm = false;  // do not carry a failed start to the next column
  }
}

/// The inlet gas a cold start begins with: that of the columns whose 1D
/// solution (SliceGuess) is blown through, with the blow-through itself.
/// The cold start's p, θ and set are those columns' solutions, which hold
/// only with their gas pins (the trailing cavity at p_in, its exit face
/// closed); regrown from the edge instead, the gas stopped at the first full
/// node, the cavity behind it fell to p_cav, and the short film between the
/// two drained while the cavity refilled: the set cycled near firing TDC in
/// the most starved columns (seed 1, problem 201; seed 2, 75, 97, 134, 228,
/// 288 got further). A column that is not blown through starts at the edge,
/// as before (UpdatePinnedPressures grows the gas from there).
void GasOfTheColdStart(Jfo2DWorkspace& jws) {
  ImplJfo& J = *jws.impl;
  if (J.slice_gas.size() != jws.inlet_gas.size()) return;
  jws.inlet_gas = J.slice_gas;
  J.blown_through = J.slice_blown;
}

double PressureScale(const Reynolds2DInput& in, const EdgePressures& e, double p_cav,
                     const std::vector<double>& p) {
  double scale = std::max({std::abs(in.p_combustion_Pa - in.p_crankcase_Pa),
                           1e-2 * std::max({p_cav, in.p_combustion_Pa, in.p_crankcase_Pa, e.gap}), 1.0});
  for (double v : p) scale = std::max(scale, std::abs(v - p_cav));
  return scale;
}

/// The natural residual of the last assembly (full rows relative to p's
/// scale, cavitated rows in θ) and the primal–dual switching rule of
/// jfo1d.cpp: a full node below its pinned pressure cavitates, an
/// over-filled cavitated node (θ > 1) becomes full, all at once.
void SwitchAndMeasure(const Reynolds2DWorkspace& ws, Jfo2DWorkspace& jws, double scale, double tol, double* r_max,
                      int* switches, int* active) {
  const Impl2D& s = *ws.impl;
  const ImplJfo& J = *jws.impl;
  const int nu = static_cast<int>(s.node_of.size());
  for (int q = 0; q < nu; ++q) {
    const int node = s.node_of[q];
    if (jws.full[node]) {
      *r_max = std::max(*r_max, std::abs(J.residual[q]) / (J.jp_c[q] * scale));
      if (ws.p_Pa[node] - jws.p_pin[node] < -tol * scale) jws.full[node] = 0, ++*switches;
    } else {
      if (J.jt_c[q] > 0.0) *r_max = std::max(*r_max, std::abs(J.residual[q]) / J.jt_c[q]);
      if (jws.theta[node] > 1.0 + tol) jws.full[node] = 1, ++*switches;
    }
    *active += jws.full[node] ? 0 : 1;
  }
}

/// The outer stop of a Newton step on the current set (line_krylov2d.hpp
/// OuterStop): SwitchAndMeasure's test in the residual's units, full rows
/// |R|/(∂R/∂p · scale), cavitated rows |R|/(∂R/∂θ) (none without a θ
/// equation), at kOuterStopFraction of the stopping level (inexact Newton).
detail::OuterStop StepWeights(const Reynolds2DWorkspace& ws, Jfo2DWorkspace& jws, double scale, double tol) {
  const Impl2D& s = *ws.impl;
  ImplJfo& J = *jws.impl;
  const int nu = static_cast<int>(s.node_of.size());
  J.krylov_weight.resize(nu);
  for (int q = 0; q < nu; ++q)
    J.krylov_weight[q] = jws.full[s.node_of[q]] ? 1.0 / (J.jp_c[q] * scale) : (J.jt_c[q] > 0.0 ? 1.0 / J.jt_c[q] : 0.0);
  return {J.krylov_weight.data(), detail::kOuterStopFraction * tol};
}

}  // namespace

Reynolds2DSummary SolveJfo2D(const Grid2D& g, const lubricant::Lubricant& oil, const Reynolds2DOptions& opt,
                             const Jfo2DInput& input, Reynolds2DWorkspace& ws, Jfo2DWorkspace& jws) {
  CheckJfoInput(g, opt, input);
  const Reynolds2DInput& in = input.film;
  detail::Prepare2D(g, ws);
  detail::PrepareJfo2D(g, ws, jws);
  Impl2D& s = *ws.impl;
  ImplJfo& J = *jws.impl;
  const double p_cav = opt.cavitation_pressure_Pa;
  const EdgePressures edges = Edges(g, in, p_cav);
  const int nu = static_cast<int>(s.node_of.size());
  const bool nonlinear = detail::PressureDependent(oil);
  const auto iso = oil.AtTemperature(in.temperature_K);
  auto cold_start = [&] {
    SetBoundaries(g, edges, ws, jws);
    SliceGuess(g, oil, opt, input, ws, jws);
  };
  J.p_cav = p_cav;
  J.dz_dh_valid = false;
  // A flow reversal (across u = 0 at a dead centre) swaps inlet and outlet:
  // the previous fronts are no start at all (each would move one node per
  // iteration), the 1D columns are.
  const bool reversed = J.u_m_s * in.entrainment_m_s < 0.0;
  if (in.entrainment_m_s != 0.0) J.u_m_s = in.entrainment_m_s;
  if (!jws.warm || !ws.warm || reversed) cold_start();
  // The inlet gas is carried by a warm start like θ (jfo1d.cpp); after a
  // cold start (a flow reversal is one) it is that of the columns' 1D
  // solutions (GasOfTheColdStart), after a flooded solve it starts at the
  // edge. Flooded, the flags are not read; the next starved solve starts afresh.
  if (input.inlet_film_fraction.empty()) jws.forget_inlet_gas = true;
  else if (!jws.warm || !ws.warm || reversed || jws.forget_inlet_gas) {
    std::fill(jws.inlet_gas.begin(), jws.inlet_gas.end(), 0);
    jws.forget_inlet_gas = false;
    J.blown_through = false;
    std::fill(J.closed_x.begin(), J.closed_x.end(), 0);
    if (!jws.warm || !ws.warm || reversed) GasOfTheColdStart(jws);
  }
  if (input.inlet_film_fraction.empty()) {
    J.blown_through = false;
    std::fill(J.closed_x.begin(), J.closed_x.end(), 0);
  }
  SetBoundaries(g, edges, ws, jws);
  SetEdgeFilmFractions(g, input, jws);

  Reynolds2DSummary r;
  r.unknowns = nu;
  jws.restarts = 0;
  jws.complementarity_violation = 0.0;
  J.expand_pockets = false;
  // As in 1D: a warm start far from the solution moves each front about one
  // node per iteration; past this many the solve restarts once from the
  // column-wise 1D solutions.
  constexpr int kRestartAfter = 12;
  constexpr int kSingleSwitchAfter = 40;
  constexpr double kStalledResidual = 1e-6, kStalledViolation = 1e-3;
  struct {
    double violation = kStalledViolation, residual = 0.0;
    std::vector<double> p, theta;
    std::vector<char> full, gas;
  } stalled;
  const int limit = std::max(opt.max_iterations, g.nx() + g.nphi());
  const double tol = std::max(opt.tolerance, 1e-11);
  bool refresh = true;
  for (int it = 0; it < limit; ++it) {
    if (it == kRestartAfter && jws.restarts == 0) {
      cold_start();
      std::fill(jws.inlet_gas.begin(), jws.inlet_gas.end(), 0);
      J.blown_through = false;
      std::fill(J.closed_x.begin(), J.closed_x.end(), 0);
      if (!input.inlet_film_fraction.empty()) GasOfTheColdStart(jws);
      SetEdgeFilmFractions(g, input, jws);
      ++jws.restarts;
      refresh = true;
    }
    if (refresh || nonlinear) detail::UpdateProperties2D(oil, iso, in, refresh, ws);
    refresh = false;
    J.expand_pockets = it >= kSingleSwitchAfter;
    detail::AssembleJfo2D(g, in, ws, jws);
    UpdatePinnedPressures(g, input, edges, p_cav, ws.p_Pa, jws);
    const double scale = PressureScale(in, edges, p_cav, ws.p_Pa);
    // Natural residuals and the primal–dual switching rule of jfo1d.cpp: a
    // full node below its pinned pressure cavitates, an over-filled
    // cavitated node (θ > 1) becomes full, all at once. Past
    // kSingleSwitchAfter iterations, as in 1D, only the node with the largest
    // violation switches, a violation below kStalledViolation not before the
    // Newton steps on the set have brought the residual below
    // kStalledResidual, and the iterate with the smallest such violation is
    // the fallback answer (a meniscus between two nodes with no consistent
    // discrete set; seed 1, problem 25 at 356°: a one-node pocket behind a
    // bridge at the inlet of one column, accepted with a violation of 5e-6).
    const bool one_at_a_time = it >= kSingleSwitchAfter;
    double r_max = 0.0, worst = 0.0;
    int switches = 0, active = 0, worst_node = -1;
    for (int q = 0; q < nu; ++q) {
      const int node = s.node_of[q];
      double violation = 0.0;
      if (jws.full[node]) {
        r_max = std::max(r_max, std::abs(J.residual[q]) / (J.jp_c[q] * scale));
        if (ws.p_Pa[node] - jws.p_pin[node] < -tol * scale) violation = (jws.p_pin[node] - ws.p_Pa[node]) / scale;
      } else {
        if (J.jt_c[q] > 0.0) r_max = std::max(r_max, std::abs(J.residual[q]) / J.jt_c[q]);
        if (jws.theta[node] > 1.0 + tol) violation = jws.theta[node] - 1.0;
      }
      if (violation > 0.0) {
        ++switches;
        if (!one_at_a_time) jws.full[node] = !jws.full[node];
        else if (violation > worst) worst = violation, worst_node = node;
      }
      active += jws.full[node] ? 0 : 1;
    }
    if (one_at_a_time && r_max <= kStalledResidual && worst < stalled.violation) {
      stalled.violation = worst;
      stalled.residual = r_max;
      stalled.p = ws.p_Pa;
      stalled.theta = jws.theta;
      stalled.full = jws.full;
      stalled.gas = jws.inlet_gas;
    }
    // A violation below the stalled bound with the residual not yet down:
    // hold the set for a Newton step, so that the iterate can qualify.
    const bool hold = one_at_a_time && worst < kStalledViolation && r_max > kStalledResidual;
    if (worst_node >= 0 && !hold) {
      jws.full[worst_node] = !jws.full[worst_node];
      active += jws.full[worst_node] ? -1 : 1;
    }
    r.iterations = it;
    r.active_nodes = active;
    r.residual = r_max;
    // Diverged (issue 9): a NaN, or pressures on their way to an overflow
    // (detail::kDivergedPressure_Pa, as 1D); reported as an infinite residual.
    if (!std::isfinite(r_max) || detail::MaxAbsPressure(ws.p_Pa) > detail::kDivergedPressure_Pa) {
      r.residual = INFINITY;
      break;
    }
    if (it > 0 && switches == 0 && r_max <= tol) {
      r.converged = true;
      break;
    }
    UpdatePinnedPressures(g, input, edges, p_cav, ws.p_Pa, jws);
    detail::LoadJfoStep(ws, jws, p_cav, /*load_rhs=*/true);
    detail::SolveJfoStep(ws, jws, opt, &r.krylov_iterations, StepWeights(ws, jws, scale, tol));
    for (int q = 0; q < nu; ++q) {
      const int node = s.node_of[q];
      if (jws.full[node]) {
        ws.p_Pa[node] += J.step[q];
        jws.theta[node] = 1.0;
      } else {
        ws.p_Pa[node] = jws.p_pin[node];
        jws.theta[node] += J.step[q];
      }
    }
    SetEdgeFilmFractions(g, input, jws);
    r.iterations = it + 1;
  }
  if (!r.converged && !stalled.p.empty()) {
    ws.p_Pa = stalled.p;
    jws.theta = stalled.theta;
    jws.full = stalled.full;
    jws.inlet_gas = stalled.gas;
    UpdatePinnedPressures(g, input, edges, p_cav, ws.p_Pa, jws);
    detail::AssembleJfo2D(g, in, ws, jws);  // fluxes and Jacobian of the accepted iterate
    r.converged = true;
    r.residual = stalled.residual;
    jws.complementarity_violation = stalled.violation;
  }
  std::fill(ws.cavitated.begin(), ws.cavitated.end(), 0);
  for (int q = 0; q < nu; ++q) ws.cavitated[s.node_of[q]] = jws.full[s.node_of[q]] ? 0 : 1;
  jws.warm = ws.warm = r.converged;
  return r;
}

namespace {

/// −∂R/∂h_m per unknown into J.rhs for a uniform shift of h, ρ and η held
/// (jfo1d.cpp FilmShiftDerivative): ∂k/∂h = 3k/h on every face, ∂(a θ)/∂h
/// = u ρ_face θ_up and the squeeze (dx/Δt) ρ θ. Reads the faces of the last
/// assembly.
void FilmShiftColumn(const Grid2D& g, const Reynolds2DInput& in, const Reynolds2DWorkspace& ws,
                     Jfo2DWorkspace& jws) {
  const Impl2D& s = *ws.impl;
  ImplJfo& J = *jws.impl;
  const int nx = g.nx();
  const double dx = g.x.dx_m, inv_dx = 1.0 / dx, cy = dx / (g.dy_m * g.dy_m);
  const double u = in.entrainment_m_s, sq = in.dt_s > 0.0 ? dx / in.dt_s : 0.0;
  const double* p = ws.p_Pa.data();
  const double* th = jws.theta.data();
  // ∂k/∂h = 3k/h and ∂a/∂h = a/h once per face (each face is in two rows):
  // the φ-faces into a node array first, the x-faces carried along a column.
  auto dk = [](double k, double h) { return 3.0 * k / h; };
  J.dk_y.resize(g.size());
  for (int a = 0; a < g.size(); ++a) J.dk_y[a] = dk(s.k_y[a], s.h_y[a]);
  const double* dky = J.dk_y.data();
  detail::ForUnknownColumns(g, [&](int j, int r0) {
    const detail::ColumnIndex col(g, j);
    const int c = col.c, cs = col.cs, cn = col.cn, fx = col.fx;
    double dk_w = dk(s.k_x[fx], s.h_x[fx]), a_w = J.a_x[fx] / s.h_x[fx];
    for (int i = 1; i + 1 < nx; ++i) {
      const int node = c + i, S = cs + i, f = fx + i;
      const double dk_e = dk(s.k_x[f], s.h_x[f]), a_e = J.a_x[f] / s.h_x[f];
      double d = dk_w * (p[node] - p[node - 1]) * inv_dx + dk_e * (p[node] - p[node + 1]) * inv_dx +
                 dky[S] * (p[node] - p[S]) * cy + dky[node] * (p[node] - p[cn + i]) * cy;
      d += a_e * th[detail::UpwindNode(node, node + 1, u)] - a_w * th[detail::UpwindNode(node - 1, node, u)];
      if (sq > 0.0) d += sq * ws.rho_kg_m3[node] * th[node];
      J.rhs[r0 + i - 1] = -d;
      dk_w = dk_e;
      a_w = a_e;
    }
  });
}

}  // namespace

double Jfo2DLoadSensitivity(const Grid2D& g, const Jfo2DInput& input, Reynolds2DWorkspace& ws,
                            Jfo2DWorkspace& jws) {
  if (!jws.warm || !ws.warm || !ws.impl || !jws.impl || jws.impl->built_for != ws.impl.get())
    throw SolverError("Jfo2DLoadSensitivity: needs a converged SolveJfo2D in the workspaces");
  // Differentiating R(p, θ, h) = 0 for a uniform shift of h on the converged
  // set (jfo1d.cpp JfoLoadSensitivity): J dz/dh = −∂R/∂h.
  Impl2D& s = *ws.impl;
  ImplJfo& J = *jws.impl;
  const int nu = static_cast<int>(s.node_of.size());
  const double dx = g.x.dx_m;
  // The Jacobian rows of the last assembly, nothing pinned (the rows hold
  // the converged state, so the right side of the step is replaced).
  detail::LoadJfoStep(ws, jws, J.p_cav, /*load_rhs=*/false);
  FilmShiftColumn(g, input.film, ws, jws);
  Reynolds2DOptions o;  // the step's solver: line BiCGSTAB, LU fallback
  o.linear_solver = LinearSolver2D::kLineBicgstab;
  o.krylov_tolerance = 1e-12;
  int its = 0;
  detail::SolveJfoStep(ws, jws, o, &its);
  double dw = 0.0;
  for (int r = 0; r < nu; ++r) {
    J.dz_dh[r] = J.step[r];
    if (jws.full[s.node_of[r]]) dw += J.step[r];  // interior nodes: trapezoid weight 1; edges dp = 0
  }
  J.dz_dh_valid = true;
  return dw * dx * g.dy_m;
}

void Jfo2DPredictUniformShift(double dh_m, Reynolds2DWorkspace& ws, Jfo2DWorkspace& jws) {
  if (!jws.warm || !ws.warm || !jws.impl || !jws.impl->dz_dh_valid || !ws.impl) return;
  ImplJfo& J = *jws.impl;
  const auto& s = *ws.impl;
  const int nu = static_cast<int>(s.node_of.size());
  for (int r = 0; r < nu; ++r) {
    const int node = s.node_of[r];
    if (jws.full[node])
      ws.p_Pa[node] = std::max(J.p_cav, ws.p_Pa[node] + dh_m * J.dz_dh[r]);
    else
      jws.theta[node] = std::min(1.0, jws.theta[node] + dh_m * J.dz_dh[r]);
  }
  J.dz_dh_valid = false;
}

void Jfo2DOilContent(const Reynolds2DInput& film, const Reynolds2DWorkspace& ws, const Jfo2DWorkspace& jws,
                     std::vector<double>* out) {
  const size_t n = film.h_node_m.size();
  if (ws.rho_kg_m3.size() != n || jws.theta.size() != n)
    throw SolverError("Jfo2DOilContent: the workspaces do not hold a solve of this film");
  out->resize(n);
  for (size_t k = 0; k < n; ++k) (*out)[k] = ws.rho_kg_m3[k] * jws.theta[k] * film.h_node_m[k];
}

Jfo2DMassBalance ComputeJfo2DMassBalance(const Grid2D& g, const Jfo2DInput& input, const Reynolds2DWorkspace& ws,
                                         const Jfo2DWorkspace& jws) {
  if (!ws.impl || !jws.impl || jws.impl->built_for != ws.impl.get())
    throw SolverError("ComputeJfo2DMassBalance: no SolveJfo2D result in the workspaces");
  const Reynolds2DInput& in = input.film;
  const Impl2D& s = *ws.impl;
  const ImplJfo& J = *jws.impl;
  const int nx = g.nx(), nphi = g.nphi();
  const double dx = g.x.dx_m, dy = g.dy_m, u = in.entrainment_m_s;
  const double* p = ws.p_Pa.data();
  const double* th = jws.theta.data();
  // Mass flux through x-face (i+½, j) per unit circumferential length.
  auto qx = [&](int i, int j) {
    const int f = j * (nx - 1) + i, a = g.Index(i, j);
    return J.a_x[f] * th[detail::UpwindNode(a, a + 1, u)] - s.k_x[f] * (p[a + 1] - p[a]) / dx;
  };
  Jfo2DMassBalance b;
  const bool forward = u >= 0.0;
  for (int j = 0; j < nphi; ++j) {
    if (g.gap_column[j]) continue;
    const double q0 = qx(0, j) * dy, q1 = qx(nx - 2, j) * dy;
    b.inflow_kg_s += forward ? q0 : -q1;
    b.outflow_kg_s += forward ? q1 : -q0;
    const int js = (j + nphi - 1) % nphi, jn = (j + 1) % nphi;
    for (int i = 1; i + 1 < nx; ++i) {
      const int node = g.Index(i, j);
      // φ-faces of length dx into a gap column: pressure-driven only.
      if (g.gap_column[jn]) b.gap_exchange_kg_s += s.k_y[node] * (p[node] - p[g.Index(i, jn)]) / dy * dx;
      if (g.gap_column[js]) b.gap_exchange_kg_s += s.k_y[g.Index(i, js)] * (p[node] - p[g.Index(i, js)]) / dy * dx;
      const double m = ws.rho_kg_m3[node] * th[node] * in.h_node_m[node];
      b.content_kg += m * dx * dy;
      if (in.dt_s > 0.0) b.accumulation_kg_s += (m - in.rho_h_old_kg_m2[node]) * dx * dy / in.dt_s;
    }
  }
  const double ref = std::max({std::abs(b.inflow_kg_s), std::abs(b.outflow_kg_s), std::abs(b.gap_exchange_kg_s),
                               std::abs(b.accumulation_kg_s), 1e-300});
  b.relative_error = std::abs(b.inflow_kg_s - b.outflow_kg_s - b.gap_exchange_kg_s - b.accumulation_kg_s) / ref;
  return b;
}

namespace {

/// Columns outside the ring gap: those whose film loads the ring.
int RingColumns(const Grid2D& g) {
  return static_cast<int>(std::count(g.gap_column.begin(), g.gap_column.end(), 0));
}

/// Mean over the columns outside the gap of ∫ p dx (LoadPerLength) [N/m].
double MeanColumnLoad(const Grid2D& g, const Reynolds2DWorkspace& ws) {
  const std::vector<double> w = LoadPerLength(g, ws, 0.0);
  double sum = 0.0;
  for (int j = 0; j < g.nphi(); ++j)
    if (!g.gap_column[j]) sum += w[j];
  const int columns = RingColumns(g);
  return columns > 0 ? sum / columns : 0.0;
}

/// The bordered step (film_balance.hpp): J δ0 = −R with the pinned
/// variables moved to their bounds (LoadJfoStep) and J y = −∂R/∂h_m, both
/// by SolveJfoStep on the same operator; δ0 → J.step0, y → J.dz_dh.
/// *dW0, *dW_dh: the mean column load's change along δ0 and along y per
/// unit δh [N/m, N/m per m]; cavitated nodes move to their pinned pressure.
void BorderedStep2D(const Grid2D& g, const Reynolds2DInput& in, const Reynolds2DOptions& opt, double scale,
                    double tol, Reynolds2DWorkspace& ws, Jfo2DWorkspace& jws, int* krylov, double* dW0,
                    double* dW_dh) {
  const Impl2D& s = *ws.impl;
  ImplJfo& J = *jws.impl;
  const int nu = static_cast<int>(s.node_of.size());
  detail::LoadJfoStep(ws, jws, J.p_cav, /*load_rhs=*/true);
  detail::SolveJfoStep(ws, jws, opt, krylov, StepWeights(ws, jws, scale, tol));
  J.step0 = J.step;
  FilmShiftColumn(g, in, ws, jws);
  // y only steers h_m (its error enters δz times δh, which vanishes at
  // the root): a looser stop saves a Krylov iteration of the three.
  Reynolds2DOptions loose = opt;
  loose.krylov_tolerance = std::max(opt.krylov_tolerance, 1e-6);
  detail::SolveJfoStep(ws, jws, loose, krylov, {}, /*same_operator=*/true);
  double w0 = 0.0, wh = 0.0;
  for (int r = 0; r < nu; ++r) {
    const int node = s.node_of[r];
    J.dz_dh[r] = J.step[r];
    if (jws.full[node]) {
      w0 += J.step0[r];
      wh += J.step[r];
    } else {
      w0 += jws.p_pin[node] - ws.p_Pa[node];
    }
  }
  const int columns = RingColumns(g);
  const double per_column = columns > 0 ? g.x.dx_m / columns : 0.0;  // interior nodes: trapezoid weight 1
  *dW0 = w0 * per_column;
  *dW_dh = wh * per_column;
}

}  // namespace

FilmLoadResult SolveJfo2DWithLoad(const Grid2D& g, const lubricant::Lubricant& oil, const Reynolds2DOptions& opt,
                                  const Reynolds2DInput& in, std::vector<double>& h_node,
                                  std::vector<double>& h_face, double h_guess_m, const FilmLoadBalance& bal,
                                  Reynolds2DWorkspace& ws, Jfo2DWorkspace& jws) {
  FilmLoadResult r;
  const int n = g.size(), nf = (g.nx() - 1) * g.nphi();
  const bool reversed = jws.impl && jws.impl->u_m_s * in.entrainment_m_s < 0.0;
  if (opt.method != Method2D::kActiveSet || oil.spec().shear_thinning || bal.asperity == nullptr ||
      !(bal.applied_N_per_m > 0.0) || !jws.warm || !ws.warm || reversed || !ws.impl || !jws.impl ||
      jws.impl->built_for != ws.impl.get() || static_cast<int>(ws.p_Pa.size()) != n) {
    r.applicable = false;
    return r;
  }
  if (static_cast<int>(h_node.size()) != n || static_cast<int>(h_face.size()) != nf ||
      static_cast<int>(bal.s_node_m.size()) != n || static_cast<int>(bal.s_face_m.size()) != nf ||
      in.h_node_m.data() != h_node.data() || in.h_xface_m.data() != h_face.data())
    throw SolverError("SolveJfo2DWithLoad: film arrays do not match the grid");
  // The film must stay positive at every node: h_m above −min(base).
  double lowest_base = INFINITY;
  for (double b : bal.s_node_m) lowest_base = std::min(lowest_base, b);
  for (double b : bal.s_face_m) lowest_base = std::min(lowest_base, b);
  const double h_lo = std::max(bal.min_film_m, -lowest_base * (1.0 + 1e-9) + 1e-12);
  if (!(h_lo < bal.max_film_m)) {
    r.applicable = false;
    return r;
  }
  double h = std::clamp(h_guess_m, h_lo, bal.max_film_m);
  for (int k = 0; k < n; ++k) h_node[k] = h + bal.s_node_m[k];
  for (int f = 0; f < nf; ++f) h_face[f] = h + bal.s_face_m[f];
  CheckJfoInput(g, opt, Jfo2DInput{in, {}});
  Impl2D& s = *ws.impl;
  ImplJfo& J = *jws.impl;
  const int nu = static_cast<int>(s.node_of.size());
  J.entry_p = ws.p_Pa;
  J.entry_theta = jws.theta;
  J.entry_full = jws.full;
  const double p_cav = opt.cavitation_pressure_Pa;
  J.p_cav = p_cav;
  if (in.entrainment_m_s != 0.0) J.u_m_s = in.entrainment_m_s;
  const Jfo2DInput input{in, {}};
  const EdgePressures edges = Edges(g, in, p_cav);
  // Flooded (SolveJfo2D): every cavity at p_cav, no closed faces, no inlet gas.
  jws.forget_inlet_gas = true;
  J.blown_through = false;
  SetBoundaries(g, edges, ws, jws);
  SetEdgeFilmFractions(g, input, jws);
  J.expand_pockets = false;
  jws.complementarity_violation = 0.0;
  UpdatePinnedPressures(g, input, edges, p_cav, ws.p_Pa, jws);
  const bool nonlinear = detail::PressureDependent(oil);
  const auto iso = oil.AtTemperature(in.temperature_K);
  const double tol = std::max(opt.tolerance, 1e-11);
  double slope = NAN;
  int krylov = 0;
  for (int it = 0; it < bal.max_iterations; ++it) {
    if (it > 0) {
      for (int k = 0; k < n; ++k) h_node[k] = h + bal.s_node_m[k];
      for (int f = 0; f < nf; ++f) h_face[f] = h + bal.s_face_m[f];
    }
    if (it == 0 || nonlinear) detail::UpdateProperties2D(oil, iso, in, it == 0, ws);
    detail::AssembleJfo2D(g, in, ws, jws);
    ++r.evaluations;
    // Natural residuals and the all-at-once switching rule of SolveJfo2D.
    const double scale = PressureScale(in, edges, p_cav, ws.p_Pa);
    double r_max = 0.0;
    int switches = 0, active = 0;
    SwitchAndMeasure(ws, jws, scale, tol, &r_max, &switches, &active);
    double dw_a;
    const double residual = RecordLoadBalance(bal, h, MeanColumnLoad(g, ws), r, &dw_a);
    r.reynolds.iterations = it;
    r.reynolds.active_nodes = active;
    r.reynolds.change = r_max;
    if (!std::isfinite(r_max) || !std::isfinite(residual) ||
        detail::MaxAbsPressure(ws.p_Pa) > detail::kDivergedPressure_Pa)
      break;  // diverged (issue 9): back to the separate iteration
    if (it > 0 && switches == 0 && r_max <= tol && r.relative_residual <= bal.load_tolerance) {
      std::fill(ws.cavitated.begin(), ws.cavitated.end(), 0);
      for (int q = 0; q < nu; ++q) ws.cavitated[s.node_of[q]] = jws.full[s.node_of[q]] ? 0 : 1;
      r.film_gauge_N_per_m = r.film_N_per_m - p_cav * g.x.dx_m * (g.nx() - 1);
      r.slope_N_per_m2 = slope;
      r.reynolds.converged = true;
      r.converged = true;
      jws.warm = ws.warm = true;
      J.dz_dh_valid = true;  // y of the last step, on the converged set
      return r;
    }
    // δz = δ0 + y δh; the load row W + δW0 + (dW/dh) δh + W_a + W_a' δh = applied gives δh.
    double dW0, dW_dh;
    BorderedStep2D(g, in, opt, scale, tol, ws, jws, &krylov, &dW0, &dW_dh);
    slope = dW_dh + dw_a;
    if (!std::isfinite(slope) || !(slope < 0.0)) break;  // not a decreasing load: fall back
    double h_next = std::clamp(h - (residual + dW0) / slope, 0.25 * h, 4.0 * h);
    h_next = std::clamp(h_next, h_lo, bal.max_film_m);
    const double dh = h_next - h;
    for (int q = 0; q < nu; ++q) {
      const int node = s.node_of[q];
      const double dz = J.step0[q] + J.dz_dh[q] * dh;
      if (jws.full[node]) {
        ws.p_Pa[node] += dz;
        jws.theta[node] = 1.0;
      } else {
        ws.p_Pa[node] = jws.p_pin[node];
        jws.theta[node] += dz;
      }
    }
    SetEdgeFilmFractions(g, input, jws);
    if (h_next == h && (h == h_lo || h == bal.max_film_m) && it > 0) break;  // on a bound
    h = h_next;
  }
  // Given up: back to the entry state for the separate iteration.
  ws.p_Pa = J.entry_p;
  jws.theta = J.entry_theta;
  jws.full = J.entry_full;
  J.dz_dh_valid = false;
  return r;
}

}  // namespace ringsim::reynolds
