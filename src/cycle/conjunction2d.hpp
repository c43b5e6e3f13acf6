#pragma once
// Private to the cycle module: the 2D conjunction (SPEC §5, film over
// (x, φ)) behind SolveConjunctionLoads / EvaluateConjunctionOutputs, and
// the 1D slice evaluation that each of its columns reuses.
#include "ringsim/cycle/conjunction.hpp"

namespace ringsim::cycle {

/// Sliding speeds at or below this are a dead centre (U = 0 up to the
/// roundoff of sin θ at θ = 360°): nothing is entrained, so a starved inlet
/// acts as flooded there (robustness sweep, docs/reliability.md) [m/s].
inline constexpr double kDeadCentreSpeed_m_s = 1e-9;

/// The film h(x, φ) = h_m + s(x) + Δ(φ_j) solved by the 2D Reynolds solver;
/// loads are means per unit circumferential length over the ring's columns.
ConjunctionLoads SolveConjunctionLoads2D(const ConjunctionModel& model, const ConjunctionCondition& c,
                                         double h_min_m, bool want_slope, ConjunctionWorkspace& ws);

/// Mean asperity load over the ring's columns at h_m with the mean-plane
/// interference δ [N/m], its slope d/dh_m in *slope; per column in
/// *column_N_per_m when given (size n_phi, 0 in the gap).
double AsperityLoad2D(const ConjunctionModel& model, const ConjunctionCondition& c, double h_min_m,
                      double interference_m, double* slope_N_per_m2, std::vector<double>* column_N_per_m);

/// Outputs of the last 2D solve, column by column through EvaluateSliceOutputs.
ConjunctionOutputs EvaluateConjunctionOutputs2D(const ConjunctionModel& model, const ConjunctionCondition& c,
                                                ConjunctionWorkspace& ws);

/// Outputs of one 1D slice held in ws (h_node_m, h_face_m, reynolds): the 1D
/// conjunction's evaluation, also applied to each 2D column.
ConjunctionOutputs EvaluateSliceOutputs(const ConjunctionModel& model, const ConjunctionCondition& c,
                                        ConjunctionWorkspace& ws);

}  // namespace ringsim::cycle
