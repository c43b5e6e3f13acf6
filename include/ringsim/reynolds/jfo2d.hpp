#pragma once
// Mass-conserving (JFO) cavitation for the 2D Reynolds equation over
// (x, y = Rφ) (SPEC §5, docs/theory.md "JFO in 2D"): the p–θ
// complementarity of Giacopini et al. (2010) per node,
//   p − p_cav ≥ 0,  1 − θ ≥ 0,  (p − p_cav)(1 − θ) = 0,
// with the mass balance of ρθh per control volume dx × dy (divided by dy):
//   [q_{i+½} − q_{i−½}] + (dx/dy)[q_{j+½} − q_{j−½}] + dx ((ρθh) − (ρθh)^old)/Δt = 0,
//   q_x = u (ρh)_face θ_upwind − ρh³/(12η) ∂x p,   q_y = −ρh³/(12η) ∂y p.
// The ring is at rest and the liner slides along x, so the Couette flux
// (θ upwinded) is only along x; the circumferential flux is pressure-driven
// (between two cavitated nodes it vanishes, both being at p_cav). In a full
// film (θ = 1) the rows are exactly those of the Swift–Stieber solver
// (reynolds2d.hpp); for a uniform film each column is the 1D JFO problem
// (jfo1d.hpp). Edges, ring gap (seed Eq. 35) and properties as reynolds2d.hpp.
// Solved by the semismooth Newton (primal–dual active-set) method of the 1D
// solver on the mixed unknown (p on full nodes, θ on cavitated ones); each
// step is one non-symmetric 5-point sparse solve: SparseLU with the
// symbolic analysis done once per grid, or the x-line preconditioned
// BiCGSTAB of reynolds2d (options.linear_solver) with the LU as fallback.
#include <memory>
#include <span>
#include <vector>

#include "ringsim/lubricant/lubricant.hpp"
#include "ringsim/reynolds/grid2d.hpp"
#include "ringsim/reynolds/reynolds2d.hpp"

namespace ringsim::reynolds {

/// One 2D JFO solve: the film as for Swift–Stieber, plus the oil supply.
struct Jfo2DInput {
  /// Film, speeds, edge pressures, temperature. With film.dt_s > 0,
  /// film.rho_h_old_kg_m2 holds the previous step's ρθh per node [kg/m²]
  /// (the transported oil content, not ρh).
  Reynolds2DInput film;
  /// θ of the oil entering at the upstream edge (in the direction of u) of
  /// each φ column [-], size n_phi, each in (0, 1] (gap columns: unused);
  /// empty = flooded (θ = 1). Below 1 a starved supply: as in 1D the gap
  /// between the edge and the inlet meniscus is at the edge's gas pressure
  /// and the meniscus follows from the mass balance.
  std::span<const double> inlet_film_fraction;
};

/// Solver state beyond the Swift–Stieber workspace; reused across calls
/// (warm start of the next solve, no allocation in the crank loop).
struct Jfo2DWorkspace {
  Jfo2DWorkspace();
  ~Jfo2DWorkspace();
  Jfo2DWorkspace(Jfo2DWorkspace&&) noexcept;
  Jfo2DWorkspace& operator=(Jfo2DWorkspace&&) noexcept;

  bool warm = false;            ///< theta/full (and ws.p_Pa) hold a usable start (same grid)
  std::vector<double> theta;    ///< film fraction per node [-] (Grid2D::Index); edges: see SolveJfo2D
  std::vector<char> full;       ///< 1: full film (θ = 1, p free); 0: cavitated (p pinned)
  /// Pressure a cavitated node is pinned at [Pa]: p_cav, or in a starved
  /// column's inlet the upstream edge's gas pressure.
  std::vector<double> p_pin;
  /// 1: cavitated node that holds the starved inlet's edge gas during the
  /// current solve (jfo1d.hpp): the block touching a starved column's
  /// upstream edge, pockets of it cut off by a liquid bridge, and any
  /// cavity that touches it (in x or φ), all pinned at the edge pressure;
  /// carried to the next warm solve, as θ is, until ForgetInletGas.
  std::vector<char> inlet_gas;
  /// The next solve finds the inlet gas afresh (jfo1d.hpp).
  void ForgetInletGas() { forget_inlet_gas = true; }
  bool forget_inlet_gas = true;  ///< set by ForgetInletGas, cleared by the next solve
  int restarts = 0;             ///< cold restarts of the last solve (diagnostic)
  /// > 0: the last solve accepted a stalled meniscus with this violation (θ − 1,
  /// or (p_pin − p)/scale; at most 1e-3, as jfo1d.hpp's).
  double complementarity_violation = 0.0;
  int slice_iterations = 0;     ///< 1D JFO iterations of the last cold start, all columns
  /// Assembly, Jacobian blocks, factorisation and scratch (jfo2d.cpp).
  struct Impl;
  std::unique_ptr<Impl> impl;
};

/// Solves the 2D JFO problem. p, ρ, η go to `ws` (so LoadPerLength and
/// TotalLoad apply unchanged); ws.cavitated marks the cavitated interior
/// nodes; θ goes to jws.theta: each column's upstream edge node holds its
/// inlet film fraction, the downstream edge node the θ that leaves through
/// the last face; gap columns hold θ = 1. Edge pressures below p_cav act at
/// p_cav (as in 1D). A cold start (jws or ws not warm) begins from the 1D
/// JFO solution of each column. Throws InputError for bad sizes, a
/// non-positive film, an inlet fraction outside (0, 1] or invalid options;
/// SolverError when a sparse factorisation fails. Non-convergence is
/// reported in the summary (active_nodes: cavitated unknowns).
Reynolds2DSummary SolveJfo2D(const Grid2D& grid, const lubricant::Lubricant& oil,
                             const Reynolds2DOptions& options, const Jfo2DInput& input,
                             Reynolds2DWorkspace& ws, Jfo2DWorkspace& jws);

/// dW_total/dh_m [N/m] of the last converged solve for a uniform shift of
/// the whole film, for its converged set (ρ, η held): one extra linear
/// solve with the last Jacobian (as JfoLoadSensitivity in 1D); W_total is
/// TotalLoad(). `input` must be that of the solve. Throws SolverError
/// without a converged solve.
double Jfo2DLoadSensitivity(const Grid2D& grid, const Jfo2DInput& input, Reynolds2DWorkspace& ws,
                            Jfo2DWorkspace& jws);

/// First-order predictor of the warm start for a film shifted uniformly by
/// dh_m [m], from the last Jfo2DLoadSensitivity (p ≥ p_cav and θ ≤ 1
/// kept), as JfoPredictUniformShift in 1D. Does nothing without a valid
/// sensitivity; a solve invalidates it.
void Jfo2DPredictUniformShift(double dh_m, Reynolds2DWorkspace& ws, Jfo2DWorkspace& jws);

/// The oil content ρθh per node of the last solve [kg/m²] (size nx·n_phi,
/// Grid2D::Index): the film.rho_h_old_kg_m2 of the next crank step.
void Jfo2DOilContent(const Reynolds2DInput& film, const Reynolds2DWorkspace& ws, const Jfo2DWorkspace& jws,
                     std::vector<double>* rho_theta_h_kg_m2);

/// Mass balance of the last solve over the interior control volumes [kg/s]:
/// inflow through the upstream edge faces, outflow through the downstream
/// ones (both ≥ 0 for a film carried along u; signed), the pressure-driven
/// flow from the film into the ring-gap columns (> 0: out of the film), and
/// the accumulation Σ dx dy ((ρθh) − (ρθh)^old)/Δt (0 if steady).
/// Discretely inflow = outflow + gap_exchange + accumulation up to the
/// solver residual.
struct Jfo2DMassBalance {
  double inflow_kg_s = 0.0;
  double outflow_kg_s = 0.0;
  double gap_exchange_kg_s = 0.0;
  double accumulation_kg_s = 0.0;
  double content_kg = 0.0;  ///< Σ dx dy ρθh over the interior nodes [kg]
  /// |inflow − outflow − gap − accumulation| / max of their magnitudes [-]
  double relative_error = 0.0;
};
Jfo2DMassBalance ComputeJfo2DMassBalance(const Grid2D& grid, const Jfo2DInput& input,
                                         const Reynolds2DWorkspace& ws, const Jfo2DWorkspace& jws);

}  // namespace ringsim::reynolds
