#pragma once
// Private to the cycle module: the 2D conjunction (SPEC §5, film over
// (x, φ)) behind SolveConjunctionLoads / EvaluateConjunctionOutputs, and
// the 1D slice evaluation that each of its columns reuses.
#include "ringsim/cycle/conjunction.hpp"
#include "ringsim/reynolds/film_balance.hpp"

namespace ringsim::cycle {

/// Sliding speeds at or below this are a dead centre (U = 0 up to the
/// roundoff of sin θ at θ = 360°): nothing is entrained, so a starved inlet
/// acts as flooded there (robustness sweep, docs/reliability.md) [m/s].
inline constexpr double kDeadCentreSpeed_m_s = 1e-9;

/// β_j of this solve (empty: no twist); throws SolverError for a wrong size.
std::span<const double> Twists(const ConjunctionModel& model, const ConjunctionCondition& c);

/// The face profile tilted by the twist β (SPEC §3) at the film nodes:
/// s_i cos β + x_i sin β − min over the nodes (≥ 0, so h_m + Δ_j stays the
/// column's minimum film). `node_m` must have the grid's nodes; `face_m`
/// (x-faces, clamped ≥ 0) may be null. β = 0 gives profile_node_m() exactly.
void TiltedProfile(const ConjunctionModel& model, double twist_rad, double* node_m, double* face_m);

/// The film h(x, φ) = h_m + s(x; β_j) + Δ(φ_j) solved by the 2D Reynolds solver;
/// loads are means per unit circumferential length over the ring's columns.
ConjunctionLoads SolveConjunctionLoads2D(const ConjunctionModel& model, const ConjunctionCondition& c,
                                         double h_min_m, bool want_slope, ConjunctionWorkspace& ws);

/// The 2D JFO film and h_m in one bordered Newton iteration
/// (reynolds::SolveJfo2DWithLoad) for the load `applied_N_per_m`: the base
/// film Δ_j + s(x; β_j) of this condition, the flooded inlet, the
/// asperities without interference. Not applicable (result.applicable =
/// false): Swift–Stieber, a starved inlet (its θ = 2h_s/h depends on h_m),
/// or no warm start. On convergence the workspace holds the solution and
/// its per-column loads, as after SolveConjunctionLoads2D at that h_m;
/// otherwise it is as on entry.
reynolds::FilmLoadResult SolveFilmWithLoad2D(const ConjunctionModel& model, const ConjunctionCondition& c,
                                             double applied_N_per_m, double h_guess_m, ConjunctionWorkspace& ws);

/// Mean asperity load over the ring's columns at h_m with the mean-plane
/// interference δ [N/m], its slope d/dh_m in *slope; per column in
/// *column_N_per_m when given (size n_phi, 0 in the gap).
double AsperityLoad2D(const ConjunctionModel& model, const ConjunctionCondition& c, double h_min_m,
                      double interference_m, double* slope_N_per_m2, std::vector<double>* column_N_per_m,
                      std::vector<double>* column_slope_N_per_m2 = nullptr);

/// The film's stiffness per column, k_j = −d(W_h + W_a)_j/dh_m for a uniform
/// shift of the film [N/m²] (size n_phi, 0 in the gap), of the solve in `ws`
/// at h_m: the film part from the dp/dh_m that the slope of that solve left
/// (LoadSensitivity2D, the converged active set; the last solve must have
/// been SolveConjunctionLoads2D with want_slope), the asperity part from the
/// face table at the workspace's interference. False (k untouched) where no
/// such linearisation exists (SOR, JFO): the caller then differences two
/// film solves.
bool ColumnStiffness2D(const ConjunctionModel& model, const ConjunctionCondition& c, double h_min_m,
                       const ConjunctionWorkspace& ws, std::vector<double>& k);

/// Outputs of the last 2D solve, column by column through EvaluateSliceOutputs.
ConjunctionOutputs EvaluateConjunctionOutputs2D(const ConjunctionModel& model, const ConjunctionCondition& c,
                                                ConjunctionWorkspace& ws);

/// Outputs of one 1D slice held in ws (h_node_m, h_face_m, reynolds): the 1D
/// conjunction's evaluation, also applied to each 2D column.
ConjunctionOutputs EvaluateSliceOutputs(const ConjunctionModel& model, const ConjunctionCondition& c,
                                        ConjunctionWorkspace& ws);

}  // namespace ringsim::cycle
