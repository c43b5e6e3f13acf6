#pragma once
// Private to the reynolds module: the 2D finite-volume system of
// reynolds2d.hpp (SPEC §5), its unknown numbering, sparse pattern and
// factorisations.
#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>
#include <Eigen/SparseLU>
#include <vector>

#include "ringsim/reynolds/reynolds1d.hpp"
#include "line_operator2d.hpp"
#include "ringsim/reynolds/reynolds2d.hpp"

namespace ringsim::reynolds {

struct Reynolds2DWorkspace::Impl {
  // Grid the numbering and pattern were built for.
  int nx = 0, nphi = 0;
  std::vector<char> gap_column;
  // Unknowns: interior x-nodes of the columns outside the gap.
  std::vector<int> node_of;   ///< unknown → node
  /// Per unknown: its column j and the nodes S (j − 1) and N (j + 1),
  /// periodic in φ, so that the row loops need no integer division (four
  /// per row otherwise, a large part of an assembly's cost). The x-faces
  /// of the row are node − j − 1 (i − ½) and node − j (i + ½).
  std::vector<int> col_of, node_s, node_n;
  std::vector<int> unknown_of;  ///< node → unknown, −1 for Dirichlet nodes
  // Node properties (SPEC §4, isothermal) and their pressure derivatives.
  std::vector<double> thinning, drho_dp, m, dm_dp;  ///< m = ρ/η
  /// The pressure each node's properties were last evaluated at [Pa]: within
  /// a solve (same oil, temperature and thinning) a node whose p has not
  /// changed (cavitated, pinned, Dirichlet: half the nodes or more) keeps them.
  std::vector<double> p_properties;
  /// The next first UpdateProperties2D may keep nodes whose p equals
  /// p_properties: set by the cold start (reynolds2d.cpp SliceGuess), which
  /// filled them for this solve's oil state and marked the rest stale.
  bool properties_preset = false;
  // Face quantities: x-faces (i+½, j) at j·(nx−1)+i, φ-faces (i, j+½) at j·nx+i.
  std::vector<double> h_x, h_y, k_x, k_y, couette_x;
  // Per unknown: F(p) = A p − b, diag A_ii, and the Jacobian row values
  // (diagonal, W, E, S, N neighbours; 0 for Dirichlet neighbours).
  std::vector<double> residual, a_diag;
  /// Per unknown: C_{i+½} − C_{i−½} + (dx/Δt)(ρh − (ρh)_old), the p-free part of F.
  std::vector<double> source;
  std::vector<double> j_c, j_w, j_e, j_s, j_n;
  // Positions of the row entries in the matrix value array (−1: none).
  std::vector<int> pos_c, pos_w, pos_e, pos_s, pos_n;
  // Neighbour unknowns per unknown (−1: Dirichlet), the operator of the
  // iterative step and its scratch (line_krylov2d.hpp).
  std::vector<int> nb_w, nb_e, nb_s, nb_n;
  std::vector<double> op_c, op_w, op_e, op_s, op_n;
  std::vector<double> krylov_weight;  ///< the outer test's row weights (line_krylov2d.hpp OuterStop)
  detail::LineKrylovScratch krylov;
  Eigen::SparseMatrix<double> matrix;
  Eigen::VectorXd rhs, step;
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt;
  Eigen::SparseLU<Eigen::SparseMatrix<double>> lu;
  bool ldlt_analyzed = false, lu_analyzed = false;
  bool symmetric_jacobian = true;  ///< the last active-set solve factorised by LDLT
  std::vector<double> p_prev;
  // Cold-start guess: the 1D solution of each column (reynolds2d.cpp).
  Reynolds1DWorkspace slice;
  std::vector<double> slice_node, slice_face, slice_rho_h_old;
};

namespace detail {

/// f(j, r0) for every column j outside the gap, r0 the row of its first
/// interior node (i = 1). The unknowns run column by column, x fastest
/// (Prepare2D), so column j's interior nodes are rows r0 … r0 + nx − 3 and
/// their φ-neighbours the same i of the columns j ∓ 1 (periodic): a row
/// loop per column reads every node array contiguously.
template <class F>
void ForUnknownColumns(const Grid2D& g, F&& f) {
  int r0 = 0;
  for (int j = 0; j < g.nphi(); ++j) {
    if (g.gap_column[j]) continue;
    f(j, r0);
    r0 += g.nx() - 2;
  }
}

/// Column j's indices for a row loop over its interior nodes i = 1 … nx − 2
/// (ForUnknownColumns): node (i, j) is c + i, its φ-neighbours (i, j ∓ 1)
/// cs + i and cn + i (periodic), its x-faces i ∓ ½ fx + i − 1 and fx + i,
/// its φ-faces j ∓ ½ indexed by their lower node, cs + i and c + i.
struct ColumnIndex {
  ColumnIndex(const Grid2D& g, int j)
      : c(j * g.nx()), cs(((j + g.nphi() - 1) % g.nphi()) * g.nx()), cn(((j + 1) % g.nphi()) * g.nx()),
        fx(j * (g.nx() - 1)) {}
  int c, cs, cn, fx;
};

/// The row's conductances over dx (x-faces kx[i − 1], kx[i], kx offset by
/// fx) and times dx/dy² (φ-faces ky[S], ky[node]), and their sum A_ii.
struct RowConductances {
  RowConductances(const double* kx, const double* ky, int i, int node, int S, double inv_dx, double cy)
      : w(kx[i - 1] * inv_dx), e(kx[i] * inv_dx), s(ky[S] * cy), n(ky[node] * cy), diag(w + e + s + n) {}
  double w, e, s, n, diag;
};

/// Seed Eq. 35: the gap pressure, the mean of the two edge pressures unless given.
double GapPressure2D(const Grid2D& g, const Reynolds2DInput& in);

/// Throws InputError for invalid options, sizes that do not match the grid,
/// a non-positive / non-finite film, a negative time step or non-finite
/// speeds and pressures (reynolds2d.hpp).
void CheckInput2D(const Grid2D& g, const Reynolds2DOptions& opt, const Reynolds2DInput& in);

/// Builds numbering, pattern and scratch for `grid` unless already built.
void Prepare2D(const Grid2D& grid, Reynolds2DWorkspace& ws);

/// ρ, η, ρ/η and pressure derivatives at every node (SPEC §4), shear
/// thinning at the Couette rate |U|/h as the 1D solver. `first`: the first
/// call of a solve (new oil temperature or film: every node evaluated);
/// later calls of the same solve evaluate only the nodes whose p changed.
void UpdateProperties2D(const lubricant::Lubricant& oil, const lubricant::IsothermalOil& iso,
                        const Reynolds2DInput& in, bool first, Reynolds2DWorkspace& ws);

/// Face conductances, F(p) and A_ii per unknown; with `jacobian` the row
/// values j_* hold ∂F/∂p including ρ(p), η(p); otherwise A.
void Assemble2D(const Grid2D& g, const Reynolds2DInput& in, Reynolds2DWorkspace& ws, bool jacobian);

}  // namespace detail
}  // namespace ringsim::reynolds
