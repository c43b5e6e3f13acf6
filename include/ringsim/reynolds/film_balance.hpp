#pragma once
// Reynolds with the radial balance of a rigid ring in one Newton iteration
// (SPEC §5, §7; docs/theory.md, "Film and load in one Newton iteration"):
// unknowns p (interior nodes) and h_m, equations the complementarity
// problem of reynolds1d.hpp on the film h = h_m + s(x) and
//   ∫ p dx + W_a(h_m) = w_applied.
// The Jacobian is the tridiagonal ∂F/∂p bordered by ∂F/∂h_m (a column) and
// the trapezoid weights (a row); it is solved by eliminating h_m with two
// right-hand sides of one Thomas pass. Every iteration costs one evaluation
// of the film, where solving Reynolds to convergence at each h_m of a
// Newton iteration on h_m costs two or more.
#include <cmath>
#include <span>
#include <vector>

#include "ringsim/lubricant/lubricant.hpp"
#include "ringsim/reynolds/grid.hpp"
#include "ringsim/reynolds/jfo1d.hpp"
#include "ringsim/reynolds/jfo2d.hpp"
#include "ringsim/reynolds/options.hpp"
#include "ringsim/reynolds/reynolds1d.hpp"

namespace ringsim::reynolds {

/// The rigid film and the load it must carry.
struct FilmLoadBalance {
  std::span<const double> s_node_m, s_face_m;  ///< face profile above h_m (nodes, faces) [m]
  double applied_N_per_m = 0.0;                ///< load to carry, ∫ p dx + W_a [N/m]
  double min_film_m = 0.0, max_film_m = 0.0;   ///< bounds of h_m [m]
  double load_tolerance = 1e-7;                ///< |residual| / applied at convergence [-]
  int max_iterations = 16;
  /// Asperity load W_a(h_m) [N/m] and its slope [N/m per m].
  void (*asperity)(const void* context, double h_min_m, double* load, double* slope) = nullptr;
  const void* asperity_context = nullptr;
};

struct FilmLoadResult {
  bool converged = false;
  bool applicable = true;   ///< false: this problem needs the separate iteration
  double h_min_m = 0.0;
  int evaluations = 0;      ///< film evaluations, each at a new h_m
  double film_N_per_m = 0.0, film_gauge_N_per_m = 0.0, asperity_N_per_m = 0.0;
  double slope_N_per_m2 = 0.0;     ///< d(film + asperity)/dh_m of the last step
  double relative_residual = 0.0;  ///< |∫p dx + W_a − applied| / applied
  Reynolds1DSummary reynolds;
};

/// One bordered iteration's load balance at h_m = h with the film load
/// ∫ p dx: records h, the film and asperity loads and the relative residual
/// in r, and returns the residual ∫ p dx + W_a − applied [N/m]; *asperity_slope
/// receives dW_a/dh_m. Shared by both bordered iterations below.
inline double RecordLoadBalance(const FilmLoadBalance& bal, double h, double film_N_per_m, FilmLoadResult& r,
                                double* asperity_slope) {
  double w_a;
  bal.asperity(bal.asperity_context, h, &w_a, asperity_slope);
  const double residual = film_N_per_m + w_a - bal.applied_N_per_m;
  r.h_min_m = h;
  r.film_N_per_m = film_N_per_m;
  r.asperity_N_per_m = w_a;
  r.relative_residual = std::abs(residual) / bal.applied_N_per_m;
  return residual;
}

/// Solves for p and h_m from the guess h_guess_m and the pressures in ws
/// (warm or not). `input` gives the condition; its film spans must view
/// h_node, h_face (sized N, N−1), which receive h_m + s. Applicable to the
/// LCP method without shear thinning (the thinning factor depends on h);
/// otherwise returns applicable = false at once. Not converged (within
/// max_iterations, or a step that leaves the bounds or a non-decreasing
/// load) leaves the caller to fall back on the separate iteration.
FilmLoadResult SolveReynoldsWithLoad(const Grid1D& grid, const lubricant::Lubricant& oil,
                                     const ReynoldsOptions& options, const Reynolds1DInput& input,
                                     std::vector<double>& h_node, std::vector<double>& h_face,
                                     double h_guess_m, const FilmLoadBalance& balance,
                                     Reynolds1DWorkspace& ws);

/// The same bordered Newton iteration for the mass-conserving JFO film
/// (jfo1d.hpp): unknowns the mixed p–θ field and h_m, the active set
/// switched by SolveJfo1D's primal–dual rule, converged when SolveJfo1D
/// would accept the film (no switch, mass residual within tolerance) and
/// the load balances. Flooded inlet only (a starved inlet's θ depends on
/// h_m) and warm only (jws from an earlier solve); applicable = false
/// otherwise. Not converged within its iterations (a set that keeps
/// switching, a non-decreasing load, a bound): ws and jws are restored to
/// their state on entry, so the caller's separate iteration on h_m starts
/// exactly where it would have without this attempt. Converged: jws.dz_dh
/// holds d(p, θ)/dh_m of the last step (for JfoPredictUniformShift).
FilmLoadResult SolveJfo1DWithLoad(const Grid1D& grid, const lubricant::Lubricant& oil,
                                  const ReynoldsOptions& options, const Jfo1DInput& input,
                                  std::vector<double>& h_node, std::vector<double>& h_face,
                                  double h_guess_m, const FilmLoadBalance& balance,
                                  Reynolds1DWorkspace& ws, Jfo1DWorkspace& jws);

/// The same bordered Newton iteration for the 2D JFO film (jfo2d.hpp) over
/// (x, φ): h = h_m + base, the base film above h_m in balance.s_node_m
/// (nx·n_phi nodes, Grid2D::Index) and balance.s_face_m ((nx−1)·n_phi
/// x-faces, j·(nx−1)+i); the film load is the mean over the columns
/// outside the ring gap of ∫ p dx (trapezoid) [N/m], as the cycle's 2D
/// conjunction reports it. `input`'s h_node_m and h_xface_m must view
/// h_node and h_face. Each iteration is one assembly and two x-line
/// BiCGSTAB solves with the same operator (∂R/∂z bordered by ∂R/∂h_m);
/// the separate iteration costs two to three assemblies per film solve and
/// two to three solves per h_m. Flooded inlet, no shear thinning, warm
/// (jws and ws from an earlier solve on this grid, same direction of u),
/// active-set method: otherwise applicable = false. Not converged: ws and
/// jws restored to their state on entry, as SolveJfo1DWithLoad. Converged:
/// jws holds d(p, θ)/dh_m of the last step for Jfo2DPredictUniformShift.
FilmLoadResult SolveJfo2DWithLoad(const Grid2D& grid, const lubricant::Lubricant& oil,
                                  const Reynolds2DOptions& options, const Reynolds2DInput& input,
                                  std::vector<double>& h_node, std::vector<double>& h_face,
                                  double h_guess_m, const FilmLoadBalance& balance,
                                  Reynolds2DWorkspace& ws, Jfo2DWorkspace& jws);

}  // namespace ringsim::reynolds
