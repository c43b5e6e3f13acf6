#pragma once
// Radial force balance of a rigid ring (SPEC §7): find h_m such that
//   w_e + w_g = W_h(h_m) + W_a(h_m)   (per unit circumferential length),
// with the squeeze term implicit in time. Safeguarded Newton in ln h_m with
// the analytic load slope, falling back to geometric bisection of the
// bracket whenever a step leaves it. Where even the thinnest film does not
// carry the load, the asperities' mean planes may interfere down to λ = −3
// (BalanceSummary::interference_m) before the balance reports failure.
#include "ringsim/cycle/conjunction.hpp"

namespace ringsim::cycle {

struct BalanceSummary {
  bool converged = false;
  double h_min_m = 0.0;
  double relative_residual = 0.0;  ///< |W_h + W_a − W_applied| / W_applied
  int iterations = 0;              ///< Newton/bisection iterations
  int reynolds_solves = 0;         ///< conjunction solves spent
  int fallbacks = 0;               ///< film solves repeated from a cold start (issue 9 guard)
  /// Mean-plane interference δ [m]: > 0 when the load exceeded what film and
  /// asperities carry at the thinnest film solved (h_min_m, then that floor),
  /// and the asperities carry the rest at the separation h_min_m − δ
  /// (Greenwood–Tripp down to λ = −3). The workspace keeps it for the outputs.
  double interference_m = 0.0;
  ConjunctionLoads loads;          ///< loads at the returned h_m
  std::string message;             ///< why it stopped, when not converged
};

BalanceSummary SolveRadialBalance(const ConjunctionModel& model, const ConjunctionCondition& c,
                                  double applied_N_per_m, double h_guess_m,
                                  ConjunctionWorkspace& ws);

}  // namespace ringsim::cycle
