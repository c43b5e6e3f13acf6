#pragma once
// Private to the reynolds module: the finite-volume rows of the 2D JFO
// problem (jfo2d.hpp), their two Jacobian blocks ∂R/∂p and ∂R/∂θ on the
// 5-point pattern of reynolds2d's unknowns, and the mixed-unknown Newton
// step (p on full nodes, θ on cavitated ones).
#include <Eigen/SparseCore>
#include <Eigen/SparseLU>
#include <vector>

#include "assembly2d.hpp"
#include "line_krylov2d.hpp"
#include "line_operator2d.hpp"
#include "ringsim/reynolds/jfo1d.hpp"
#include "ringsim/reynolds/jfo2d.hpp"

namespace ringsim::reynolds {

struct Jfo2DWorkspace::Impl {
  // The Swift–Stieber numbering this was built for (Reynolds2DWorkspace::Impl).
  const Reynolds2DWorkspace::Impl* built_for = nullptr;
  int nx = 0, nphi = 0;
  std::vector<char> gap_column;
  double p_cav = 0.0;  ///< cavitation pressure of the last solve [Pa]
  double u_m_s = 0.0;  ///< entrainment speed of the last solve with u ≠ 0 [m/s]
  /// Couette coefficient u (ρh)_face per unit θ of the x-faces, index j·(nx−1)+i [kg/(m·s)].
  std::vector<double> a_x;
  /// Blow-through (jfo2d.cpp UpdatePinnedPressures): the inlet gas has
  /// reached the downstream edge from the upstream one during this crank
  /// step; closed_x[f] = 1 marks the exit x-faces of gas nodes, which carry
  /// no pressure-driven liquid flux (k_x = 0). Reset with inlet_gas.
  bool blown_through = false;
  std::vector<char> closed_x;
  /// Gas pressure of each gas node, and the scratch of its connected regions
  /// (jfo2d.cpp GasPressures); expand_pockets: the fallback pocket pressures
  /// are in use (after kSingleSwitchAfter iterations of a solve).
  std::vector<double> gas_p;
  bool expand_pockets = false;
  std::vector<int> gas_region, region_stack;
  std::vector<double> region_p;
  std::vector<char> region_edge, region_bridged;
  // Per unknown: mass residual R (divided by dy) [kg/(m·s)], ∂R/∂p of the
  // row's own node and its W, E, S, N neighbours, ∂R/∂θ of own, W, E (the
  // Couette flux is along x only), and the diagonal of A (scales).
  std::vector<double> residual, jp_c, jp_w, jp_e, jp_s, jp_n, jt_c, jt_w, jt_e, a_diag;
  // The mixed-unknown step: operator rows, right side, solution.
  std::vector<double> op_c, op_w, op_e, op_s, op_n;
  Eigen::VectorXd rhs, step;
  std::vector<double> krylov_weight;  ///< the outer test's row weights (StepWeights in jfo2d.cpp)
  Eigen::SparseMatrix<double> matrix;  ///< same pattern as the Swift–Stieber one
  Eigen::SparseLU<Eigen::SparseMatrix<double>> lu;
  bool lu_analyzed = false;
  detail::LineKrylovScratch krylov;
  /// d(p or θ)/dh_m per unknown of the last Jfo2DLoadSensitivity.
  std::vector<double> dz_dh;
  bool dz_dh_valid = false;
  std::vector<double> dk_y;  ///< FilmShiftColumn's 3 k/h of the φ-faces (scratch)
  /// SolveJfo2DWithLoad: the step at fixed h_m, and the state on entry
  /// (restored when the bordered iteration gives up).
  Eigen::VectorXd step0;
  std::vector<double> entry_p, entry_theta;
  std::vector<char> entry_full;
  // Cold start: the 1D JFO solution of each column.
  Reynolds1DWorkspace slice;
  Jfo1DWorkspace slice_jfo;
  std::vector<double> slice_node, slice_face, slice_old;
  /// The inlet-gas flags of the columns whose 1D solution is blown through
  /// (0 elsewhere), and whether any is (jfo2d.cpp GasOfTheColdStart).
  std::vector<char> slice_gas;
  bool slice_blown = false;
};

namespace detail {

/// Sizes the JFO state for the numbering in ws.impl (Prepare2D first);
/// rebuilds (and drops the warm start) when that changed.
void PrepareJfo2D(const Grid2D& g, const Reynolds2DWorkspace& ws, Jfo2DWorkspace& jws);

/// Node whose θ the x-face (lower node a, upper b) carries: upwind in u.
inline int UpwindNode(int a, int b, double u) { return u >= 0.0 ? a : b; }

/// Faces (conductances into ws.impl's k_x, k_y, h_x, h_y; a_x), residuals
/// and both Jacobian blocks at the current (p, θ); the rows of Assemble2D
/// with the Couette flux of each x-face times the upwind θ and the squeeze
/// content ρθh. ρ(p), η(p) enter ∂R/∂p as in Assemble2D.
void AssembleJfo2D(const Grid2D& g, const Reynolds2DInput& in, Reynolds2DWorkspace& ws, Jfo2DWorkspace& jws);

/// Rows of the Newton step in the mixed unknown (column of a full node:
/// ∂R/∂p, of a cavitated one: ∂R/∂θ) into op_*; with `load_rhs` the right
/// side −R minus the pinned variables' change (θ → 1 on full nodes, p →
/// p_pin on cavitated ones). A cavitated node without Couette or squeeze
/// (u = 0, steady) has no θ equation: its diagonal is floored, as in 1D.
void LoadJfoStep(const Reynolds2DWorkspace& ws, Jfo2DWorkspace& jws, double p_cav, bool load_rhs);

/// Solves the loaded step (op_*, rhs → step): x-line BiCGSTAB when asked
/// and it converges (to opt.krylov_tolerance or the outer stop), otherwise
/// SparseLU (analysis once per grid). `same_operator`: op_* unchanged since
/// the last call (a second right-hand side; the line factors are reused).
/// Adds the Krylov iterations to *krylov_iterations. Throws SolverError
/// when the factorisation fails.
void SolveJfoStep(const Reynolds2DWorkspace& ws, Jfo2DWorkspace& jws, const Reynolds2DOptions& opt,
                  int* krylov_iterations, OuterStop outer = {}, bool same_operator = false);

}  // namespace detail
}  // namespace ringsim::reynolds
