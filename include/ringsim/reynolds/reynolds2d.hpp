#pragma once
// 2D Reynolds equation of the ring–liner conjunction over (x, y = Rφ)
// (SPEC §5, seed Eq. 18 with the circumferential term):
//   ∂x(ρh³/(12η) ∂x p) + ∂y(ρh³/(12η) ∂y p) = u ∂x(ρh) + ∂t(ρh),
// steady or implicit Euler in time, finite volumes on Grid2D (5-point stencil, periodic in φ),
// Dirichlet p_c / p_l on the face edges and the gap pressure in the ring-gap
// sector (seed Eq. 35), ρ(p), η(p) and shear thinning as the 1D solver
// (node properties from lubricant::IsothermalOil), and Swift–Stieber
// cavitation as the linear complementarity problem
//   p − p_cav ≥ 0,  F(p) ≥ 0,  (p − p_cav)·F(p) = 0
// with F the negated mass residual of each control volume divided by dy
// (so that a uniform film gives exactly the 1D rows).
// Solved by a primal–dual active-set (semismooth Newton) iteration whose
// steps are sparse direct solves (SimplicialLDLT when ρ, η are constant and
// the system is symmetric, SparseLU otherwise; the symbolic analysis is done
// once per workspace and grid), or by the seed's projected SOR (Eqs. 19–20)
// extended to 2D, kept as the baseline.
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "ringsim/lubricant/lubricant.hpp"
#include "ringsim/reynolds/grid2d.hpp"
#include "ringsim/reynolds/reynolds1d.hpp"

namespace ringsim::reynolds {

enum class Method2D { kActiveSet, kSor };

/// Linear solve inside each active-set (Newton) step. kDirect: sparse
/// direct factorisation (the default). kLineBicgstab: BiCGSTAB
/// preconditioned by the x-line tridiagonal blocks (one Thomas solve per
/// column), O(nodes) per iteration; exploits the film's anisotropy
/// (φ-conductance ~(dx/dy)² of the x one) and falls back to the direct
/// solve if it does not reach krylov_tolerance.
enum class LinearSolver2D { kDirect, kLineBicgstab };

struct Reynolds2DOptions {
  Method2D method = Method2D::kActiveSet;
  double cavitation_pressure_Pa = 101325.0;  ///< p_cav, absolute [Pa]
  /// Active set: stop when the natural residual max|min(p − p_cav, F/A_ii)|
  /// ≤ tolerance × the film's pressure scale (as the 1D solver), > 0.
  double tolerance = 1e-10;
  int max_iterations = 200;        ///< active-set iterations [-], ≥ 1 (at least nx + n_phi are allowed)
  LinearSolver2D linear_solver = LinearSolver2D::kDirect;
  double krylov_tolerance = 1e-10;  ///< kLineBicgstab: ‖residual‖ ≤ this × ‖rhs‖ of each step, in (0, 1)
  int krylov_max_iterations = 200;  ///< kLineBicgstab iterations per step before the direct fallback, ≥ 1
  double sor_relaxation = 1.8;     ///< SOR over-relaxation γ (seed Eq. 19), in (0, 2)
  double sor_tolerance = 1e-5;     ///< SOR stopping value of seed Eq. 20 [-], > 0
  int sor_max_sweeps = 2000000;    ///< SOR sweep limit [-], ≥ 1
  bool IsValid(std::string* why) const;
};

struct Reynolds2DInput {
  /// Film at the nodes, size nx·n_phi, Grid2D::Index order [m], all > 0.
  std::span<const double> h_node_m;
  /// Optional film at the x-faces (i+½, j), size (nx−1)·n_phi, index
  /// j·(nx−1) + i [m]; empty: the mean of the two nodes. The φ-faces always
  /// take the mean of their two nodes.
  std::span<const double> h_xface_m;
  double entrainment_m_s = 0.0;   ///< u, mean entrainment speed (+x toward crankcase) [m/s]
  double sliding_m_s = 0.0;       ///< U, liner speed relative to the ring (= 2u) [m/s] (shear thinning)
  double p_combustion_Pa = 0.0;   ///< edge pressure at x-node 0 (p_c) [Pa]
  double p_crankcase_Pa = 0.0;    ///< edge pressure at x-node nx−1 (p_l) [Pa]
  double temperature_K = 313.15;  ///< oil temperature [K]
  /// Squeeze ∂t(ρh) ≈ (ρh − rho_h_old)/Δt (implicit Euler, as 1D). dt_s = 0:
  /// steady, rho_h_old unused.
  double dt_s = 0.0;
  std::span<const double> rho_h_old_kg_m2;  ///< ρh of the previous step per node, size nx·n_phi [kg/m²]
};

struct Reynolds2DSummary {
  bool converged = false;
  int iterations = 0;          ///< active-set iterations or SOR sweeps
  double residual = 0.0;       ///< last natural residual / pressure scale (active set)
  double change = 0.0;         ///< last Eq. 20 value (SOR)
  int active_nodes = 0;        ///< cavitated (p = p_cav) unknowns
  int unknowns = 0;            ///< interior nodes outside the gap
  int krylov_iterations = 0;   ///< kLineBicgstab iterations over all steps
  double cavitated_fraction() const { return unknowns > 0 ? double(active_nodes) / unknowns : 0.0; }
};

struct Reynolds2DWorkspace {
  Reynolds2DWorkspace();
  ~Reynolds2DWorkspace();
  Reynolds2DWorkspace(Reynolds2DWorkspace&&) noexcept;
  Reynolds2DWorkspace& operator=(Reynolds2DWorkspace&&) noexcept;

  bool warm = false;               ///< p holds a usable start (same grid)
  std::vector<double> p_Pa;        ///< pressure at the nodes, absolute [Pa]
  std::vector<double> rho_kg_m3;   ///< density at the nodes [kg/m³]
  std::vector<double> eta_Pa_s;    ///< effective viscosity at the nodes [Pa·s]
  std::vector<char> cavitated;     ///< 1 where p = p_cav was imposed
  /// The sparse system, its factorisations and scratch (reynolds2d.cpp).
  struct Impl;
  std::unique_ptr<Impl> impl;
};

/// Solves for p on `grid`. Throws ringsim::InputError for inconsistent array
/// sizes or a non-positive / non-finite film, and for invalid options;
/// ringsim::SolverError when a sparse factorisation fails. Non-convergence
/// is reported in the summary.
Reynolds2DSummary SolveReynolds2D(const Grid2D& grid, const lubricant::Lubricant& oil,
                                  const Reynolds2DOptions& options, const Reynolds2DInput& input,
                                  Reynolds2DWorkspace& ws);

/// Column j of the last solve as a 1D workspace: p, ρ, η, cavitated and the
/// x-face conductances and Couette fluxes (so FaceMassFlux and
/// FindCavitationBoundaries of reynolds1d.hpp apply to it). Resizes
/// `column` to nx; no allocation once sized.
void ExtractColumn(const Grid2D& grid, const Reynolds2DWorkspace& ws, int j, Reynolds1DWorkspace& column);

/// dW_total/dh_m [N/m] of the last converged active-set solve for a uniform
/// shift of the whole film (nodes and x-faces), for its final active set
/// (cavitated nodes stay at p_cav; ρ(p), η(p) enter through the final
/// Jacobian, the shear-thinning factor is held): one extra linear solve
/// with the final matrix (options.linear_solver as in the solve). `input`
/// and `options` must be those of that solve. Used by the cycle's Newton
/// iteration on h_m. Throws SolverError without a converged solve.
double LoadSensitivity2D(const Grid2D& grid, const Reynolds2DOptions& options, const Reynolds2DInput& input,
                         Reynolds2DWorkspace& ws);

/// Film load per unit circumferential length of each column,
/// w_j = ∫ (p − p_ref) dx (trapezoid over the x-nodes) [N/m].
std::vector<double> LoadPerLength(const Grid2D& grid, const Reynolds2DWorkspace& ws, double p_ref_Pa);

/// Total film load Σ_j w_j · R dφ [N].
double TotalLoad(const Grid2D& grid, const Reynolds2DWorkspace& ws, double p_ref_Pa);

/// dW_j/dh_m per unit circumferential length of every column j [N/m²] from
/// the dp/dh_m that the last LoadSensitivity2D left in `ws` (call it on
/// the workspace of that solve, before any other solve): the split of its
/// total by column, without a further linear solve. False (dw_dh untouched)
/// without such a state.
bool ColumnLoadSensitivity2D(const Grid2D& grid, const Reynolds2DWorkspace& ws, std::vector<double>& dw_dh);

}  // namespace ringsim::reynolds
