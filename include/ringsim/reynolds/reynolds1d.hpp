#pragma once
// 1D Reynolds equation across the ring face (SPEC §5, seed Eq. 18 without
// side leakage):  ∂x(ρh³/(12η) ∂x p) = u ∂x(ρh) + ∂t(ρh),
// finite volumes on a uniform grid, Dirichlet pressures on both edges, and
// Swift–Stieber cavitation as a linear complementarity problem:
//   p − p_cav ≥ 0,  F(p) = A p − b ≥ 0,  (p − p_cav)·F(p) = 0,
// with F the negated mass residual of each control volume (A an M-matrix).
// Solved either by a primal–dual active-set method (exact for a fixed
// active set, each iteration one tridiagonal solve) or by the seed's
// projected SOR (Eqs. 19–20) kept as the baseline.
#include <span>
#include <vector>

#include "ringsim/lubricant/lubricant.hpp"
#include "ringsim/reynolds/grid.hpp"
#include "ringsim/reynolds/options.hpp"

namespace ringsim::reynolds {

/// What the conjunction looks like at one instant.
struct Reynolds1DInput {
  std::span<const double> h_node_m;  ///< film at the nodes, size N [m]
  std::span<const double> h_face_m;  ///< film at the faces, size N−1 [m]
  double entrainment_m_s = 0.0;      ///< u, mean entrainment speed (+x toward crankcase) [m/s]
  double sliding_m_s = 0.0;          ///< U, liner velocity relative to the ring (= 2u) [m/s]
  double p_combustion_Pa = 0.0;      ///< edge pressure at node 0 (p_c) [Pa]
  double p_crankcase_Pa = 0.0;       ///< edge pressure at node N−1 (p_l) [Pa]
  double temperature_K = 313.15;     ///< oil temperature (isothermal conjunction) [K]
  /// Squeeze: ∂t(ρh) ≈ (ρh − rho_h_old)/dt (implicit Euler). dt_s = 0 means
  /// steady: no squeeze term, rho_h_old unused.
  double dt_s = 0.0;
  std::span<const double> rho_h_old_kg_m2;  ///< ρh of the previous step per node [kg/m²]
};

/// Per-call results of a solve; the pressure field lives in the workspace.
struct Reynolds1DSummary {
  bool converged = false;
  int iterations = 0;       ///< active-set iterations or SOR sweeps
  double change = 0.0;      ///< last Eq. 20 value Σ|Δp|/Σ|p − p_cav|
  int active_nodes = 0;     ///< cavitated (p = p_cav) interior nodes
  /// JFO only: > 0 when the active set stalled with a meniscus between two
  /// nodes and the best Newton-converged iterate was accepted; its largest
  /// complementarity violation (θ − 1, or (p_pin − p)/scale), ≤ 1e-3 [-].
  double complementarity_violation = 0.0;
};

/// Reused across calls so that the crank loop does not allocate. Holds the
/// solution (p, ρ, η per node) and is the warm start of the next solve.
struct Reynolds1DWorkspace {
  void Resize(int nodes);
  bool warm = false;              ///< p holds a usable starting guess
  std::vector<double> p_Pa;       ///< pressure, absolute [Pa]
  std::vector<double> rho_kg_m3;  ///< density at the nodes [kg/m³]
  std::vector<double> eta_Pa_s;   ///< effective viscosity at the nodes [Pa·s]
  std::vector<char> cavitated;    ///< 1 where p = p_cav was imposed (interior)
  // Assembly (the last one, unmodified by the solve) and solver scratch.
  std::vector<double> k_face;        ///< conductance ρh³/(12η) at the faces [kg/(Pa·s)]
  std::vector<double> couette_face;  ///< Couette mass flux u ρ h at the faces [kg/(m·s)]
  std::vector<double> drho_dp, dlneta_dp;  ///< pressure derivatives at the nodes
  std::vector<double> rho_over_eta, d_rho_over_eta_dp;  ///< ρ/η and d(ρ/η)/dp at the nodes
  /// Node properties are kept between iterations and solves: they are valid
  /// for the oil state `properties_oil` at the pressures p_properties_Pa.
  bool properties_valid = false;
  lubricant::IsothermalOil properties_oil;
  std::vector<double> p_properties_Pa;
  std::vector<double> thinning;   ///< Cross factor η/μ1 at the node shear rate [-]
  std::vector<double> residual;   ///< F(p) = A p − b at the interior nodes [kg/(m·s)]
  /// The last assembly: A and b of F(p) = A p − b, with lower/diag/upper
  /// holding the Newton Jacobian ∂F/∂p (= A when ρ, η do not depend on p).
  std::vector<double> lower, diag, upper, rhs;
  std::vector<double> a_diag;     ///< diagonal of A (scales the natural residual)
  std::vector<double> t_lower, t_diag, t_rhs, t_upper;  ///< Thomas-solve scratch
  std::vector<double> t_bound;    ///< lower bound p_cav − p of a direct complementarity step
  std::vector<double> p_prev, scratch;
  /// dp/dh_m of the last LoadSensitivity, valid while p is that solve's.
  std::vector<double> dp_dh;
  bool dp_dh_valid = false;
  /// Scratch of the bordered Newton iteration (film_balance.hpp): −∂F/∂h_m
  /// per node and the Newton step for fixed h_m.
  std::vector<double> b_sensitivity, b_step, b_rhs;
};

/// Solves for p. Throws ringsim::SolverError only on invalid input sizes;
/// non-convergence is reported in the summary (the caller decides).
Reynolds1DSummary SolveReynolds1D(const Grid1D& grid, const lubricant::Lubricant& oil,
                                  const ReynoldsOptions& options,
                                  const Reynolds1DInput& input, Reynolds1DWorkspace& ws);

/// Mass flux ρ(u h − h³/(12η) ∂x p) through face i+1/2 of the last solve,
/// per unit circumferential length, +x toward the crankcase [kg/(m·s)].
double FaceMassFlux(const Grid1D& grid, const Reynolds1DWorkspace& ws, int face);

/// Cavitation boundaries of the last solve, walking downstream (in the
/// direction of u) from the pressure peak.
struct CavitationBoundaries {
  bool ruptured = false;     ///< a cavitated zone lies downstream of the peak
  double x_rupture_m = 0.0;  ///< film rupture (Reynolds exit); trailing edge if none
  double x_reformation_m = 0.0;  ///< end of that cavitated zone; trailing edge if none
};
CavitationBoundaries FindCavitationBoundaries(const Grid1D& grid, const Reynolds1DInput& input,
                                              const Reynolds1DWorkspace& ws);

/// Load sensitivity dW/dh_m [N/m per m] of the last solve for a uniform
/// shift of the film, for the converged active set, through the last
/// Jacobian ∂F/∂p (which includes ρ(p), η(p)): one extra tridiagonal solve. Used by the radial-balance Newton iteration.
double LoadSensitivity(const Grid1D& grid, const Reynolds1DInput& input, Reynolds1DWorkspace& ws);

/// First-order predictor of the warm start for a film shifted uniformly by
/// dh_m: p += dh_m · dp/dh_m (from the last LoadSensitivity), kept ≥ p_cav.
/// The next solve then starts with a residual of order dh², not dh. Does
/// nothing unless the workspace is warm and holds that sensitivity.
void PredictUniformShift(double dh_m, double p_cav_Pa, Reynolds1DWorkspace& ws);

}  // namespace ringsim::reynolds
