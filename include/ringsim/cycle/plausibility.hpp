#pragma once
// Checks on a finished cycle (issue 9): a result is finite or it is not a
// result, and a finite result far outside what a ring can do is flagged.
#include <string>
#include <vector>

#include "ringsim/cycle/cycle_result.hpp"
#include "ringsim/cycle/problem.hpp"

namespace ringsim::cycle {

/// Bounds of the plausibility warnings (documented in docs/reliability.md).
struct PlausibilityLimits {
  /// Ring FMEP above this is more than a whole engine's friction
  /// (1–2 bar at full load; a top ring is typically 0.05–0.3 bar) [Pa].
  double max_fmep_Pa = 1e5;
  /// Film thinner than the composite roughness (Λ = h_m/σ < 1) over more
  /// than this fraction of the cycle: mostly boundary lubrication, where
  /// Greenwood–Tripp and the smooth-film Reynolds equation are stretched [-].
  double max_thin_film_fraction = 0.5;
  /// Peak film pressure above this is elastohydrodynamic: the liner and
  /// ring faces deform, which the rigid-surface Reynolds model leaves out [Pa].
  double max_film_pressure_Pa = 1e9;
};

/// Throws ringsim::SolverError if any number of the result is NaN or
/// infinite, naming the crank angle and the quantity ("crank angle 372 deg:
/// friction_N is nan"); a summary value is named without an angle.
void CheckFiniteResult(const CycleResult& result);

/// Human-readable warnings for a finite but physically implausible result
/// (empty when none); they go to stderr and into the run summary.
std::vector<std::string> PlausibilityWarnings(const Problem& problem, const CycleResult& result,
                                              const PlausibilityLimits& limits = {});

}  // namespace ringsim::cycle
