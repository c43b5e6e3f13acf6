#pragma once
// Mass-conserving (JFO) cavitation for the 1D Reynolds equation (SPEC §5,
// docs/theory.md "JFO mass-conserving cavitation"). Unknowns per node: the
// pressure p and the film fraction θ (the share of the gap filled with
// liquid), with the p–θ complementarity of Giacopini et al. (2010)
//   p − p_cav ≥ 0,  1 − θ ≥ 0,  (p − p_cav)(1 − θ) = 0,
// and, per control volume, the mass balance of ρθh
//   q_{i+½} − q_{i−½} + Δx ((ρθh)_i − (ρθh)_i^old)/Δt = 0,
//   q = u (ρh)_face θ_upwind − ρh³/(12η) ∂x p.
// In a full film (θ = 1) the rows are exactly those of the Swift–Stieber
// solver (reynolds1d.hpp); in a cavitated zone (p = p_cav) they transport θ.
// Solved by a semismooth Newton (primal–dual active-set) method: each node
// is either full (θ = 1, p unknown) or cavitated (p = p_cav, θ unknown), and
// each iteration is one tridiagonal solve in that mixed unknown.
#include <span>
#include <vector>

#include "ringsim/lubricant/lubricant.hpp"
#include "ringsim/reynolds/grid.hpp"
#include "ringsim/reynolds/options.hpp"
#include "ringsim/reynolds/reynolds1d.hpp"

namespace ringsim::reynolds {

/// One JFO solve: the film as for Swift–Stieber, plus the state upstream.
struct Jfo1DInput {
  /// Film, speeds, edge pressures, temperature. With dt_s > 0,
  /// film.rho_h_old_kg_m2 holds the previous step's ρθh per node [kg/m²]
  /// (the transported oil content, not ρh).
  Reynolds1DInput film;
  /// θ of the oil entering at the upstream edge (in the direction of u) [-]:
  /// 1 = flooded inlet; below 1 a starved supply. Starved, the gap between
  /// the edge and the inlet meniscus is at the edge's gas pressure, and the
  /// meniscus position follows from the mass balance.
  double inlet_film_fraction = 1.0;
};

/// Solver state beyond the Swift–Stieber workspace; reused across calls
/// (warm start of the next solve, no allocation in the crank loop).
struct Jfo1DWorkspace {
  void Resize(int nodes);
  bool warm = false;              ///< theta/full hold a usable starting guess
  std::vector<double> theta;      ///< film fraction per node [-]; edges: see SolveJfo1D
  std::vector<char> full;         ///< 1: full film (θ = 1, p free); 0: cavitated (p pinned)
  /// Pressure a cavitated node is pinned at [Pa]: p_cav, or in a starved
  /// inlet (inlet_film_fraction < 1) the upstream edge's gas pressure.
  std::vector<double> p_pin;
  /// 1: cavitated node that holds the starved inlet's edge gas (the block
  /// touching the upstream edge, or a pocket of it a liquid bridge has cut
  /// off since), pinned at the edge pressure; carried to the next warm
  /// solve in the same flow direction, as θ is, until ForgetInletGas.
  std::vector<char> inlet_gas;
  int inlet_gas_dir = 0;          ///< direction of u (±1) inlet_gas was found for; 0: none
  /// The inlet gas has reached the downstream edge from the upstream one
  /// during the current crank step (the film is blown through): from then
  /// on gas at the downstream edge stays inlet gas at p_in, and the last
  /// face carries no pressure-driven liquid flux while its node is gas
  /// (docs/theory.md "Starved inlet", blow-through). Reset with the flags.
  bool blown_through = false;
  int closed_face = -1;           ///< face closed to pressure-driven flux (−1: none)
  /// The next solve finds the inlet gas afresh (the block touching the edge).
  void ForgetInletGas() { inlet_gas_dir = 0; }
  std::vector<double> residual;   ///< mass residual R_i of each control volume [kg/(m·s)]
  /// ∂R_i/∂p (jp_*) and ∂R_i/∂θ (jt_*) at the last iterate, on the
  /// tridiagonal pattern: *_l multiplies node i−1, *_d node i, *_u node i+1.
  std::vector<double> jp_l, jp_d, jp_u, jt_l, jt_d, jt_u;
  std::vector<double> a_face;     ///< Couette coefficient u (ρh)_face per unit θ [kg/(m·s)]
  std::vector<double> t_lower, t_diag, t_upper, t_rhs, dz;  ///< linear-solve scratch
  /// d(p or θ)/dh_m per node of the last JfoLoadSensitivity (p on full
  /// nodes [Pa/m], θ on cavitated ones [1/m]), valid while dz_dh_valid.
  std::vector<double> dz_dh;
  bool dz_dh_valid = false;
  int restarts = 0;               ///< cold restarts of the last solve (diagnostic)
  /// State on entry of SolveJfo1DWithLoad (film_balance.hpp), restored
  /// when that iteration gives up.
  std::vector<double> entry_p, entry_theta;
  std::vector<char> entry_full;
};

/// Solves the JFO problem. p, ρ, η, the conductances and the Couette fluxes
/// (ρh θ_upwind u per face) go to `ws` as for SolveReynolds1D, so
/// FaceMassFlux and FindCavitationBoundaries apply unchanged; ws.cavitated
/// marks the cavitated interior nodes. θ goes to jws.theta: the upstream
/// edge node holds inlet_film_fraction, the downstream edge node the θ
/// that leaves through the last face (its upwind value). A cold start
/// (jws not warm) begins from the Swift–Stieber solution. Throws
/// SolverError on sizes that do not match the grid; non-convergence is
/// reported in the summary.
Reynolds1DSummary SolveJfo1D(const Grid1D& grid, const lubricant::Lubricant& oil,
                             const ReynoldsOptions& options, const Jfo1DInput& input,
                             Reynolds1DWorkspace& ws, Jfo1DWorkspace& jws);

/// dW/dh_m [N/m per m] of the last solve for a uniform shift of the film,
/// for its converged set (ρ, η held): one extra tridiagonal solve with the
/// last Jacobian. Stores d(p, θ)/dh_m for JfoPredictUniformShift.
double JfoLoadSensitivity(const Grid1D& grid, const Jfo1DInput& input, Reynolds1DWorkspace& ws,
                          Jfo1DWorkspace& jws);

/// First-order predictor of the warm start for a film shifted by dh_m
/// (p ≥ p_cav and θ ≤ 1 kept). Does nothing without a valid sensitivity.
void JfoPredictUniformShift(double dh_m, double p_cav_Pa, Reynolds1DWorkspace& ws,
                            Jfo1DWorkspace& jws);

/// Mass balance of the last solve over the interior control volumes, per
/// unit circumferential length [kg/(m·s)]: inflow through the upstream edge
/// face, outflow through the downstream one (both ≥ 0 for a film carried
/// along u; signed), accumulation Σ Δx ((ρθh) − (ρθh)^old)/Δt (0 if steady).
/// Discretely inflow = outflow + accumulation up to the solver residual.
struct JfoMassBalance {
  double inflow_kg_m_s = 0.0;
  double outflow_kg_m_s = 0.0;
  double accumulation_kg_m_s = 0.0;
  double content_kg_per_m = 0.0;  ///< Σ Δx ρθh over the interior nodes [kg/m]
  /// |inflow − outflow − accumulation| / max(|inflow|, |outflow|, |accumulation|) [-]
  double relative_error = 0.0;
};
JfoMassBalance ComputeJfoMassBalance(const Grid1D& grid, const Jfo1DInput& input,
                                     const Reynolds1DWorkspace& ws, const Jfo1DWorkspace& jws);

}  // namespace ringsim::reynolds
