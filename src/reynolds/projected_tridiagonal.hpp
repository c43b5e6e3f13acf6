#pragma once
// Direct solve of a tridiagonal linear complementarity problem whose active
// set is one block; private to the reynolds module. lower[i] multiplies
// x[i−1], upper[i] multiplies x[i+1] (as tridiagonal.hpp).
//
//   x ≥ lo,  J x − r ≥ 0,  (x − lo)·(J x − r) = 0   on rows [first, last],
//
// J an M-matrix. When the solution is free–active–free and `split` lies in
// the active block, each side is a one-sided obstacle problem (free toward
// the outer end, active toward `split`), which Brennan & Schwartz's
// projected Gaussian elimination solves exactly: eliminate from the free
// end, back-substitute from the active end, projecting every value onto
// x ≥ lo (Brennan & Schwartz 1977; proof for M-matrices: Jaillet, Lamberton
// & Lapeyre 1990). The back-substituted candidate at an active node is the
// value with all nodes toward the free end unconstrained, which the
// M-matrix property keeps ≤ the obstacle, so the projection finds the
// block's edge in one pass — where an active-set iteration moves it about
// one node per iteration. For any other structure the result is only a
// good guess; the caller's complementarity test decides.
#include <algorithm>
#include <vector>

namespace ringsim::reynolds::detail {

/// x[first−1] and x[last+1] are known and already folded into rhs (and the
/// couplings lower[first], upper[last] zeroed) by the caller. diag and rhs
/// are overwritten; the solution is written into x[first..last].
inline void SolveSplitProjected(const std::vector<double>& lower, std::vector<double>& diag,
                                const std::vector<double>& upper, std::vector<double>& rhs,
                                const std::vector<double>& lo, int first, int last, int split,
                                std::vector<double>& x) {
  x[split] = lo[split];
  // Side [first, split−1]: free at `first`. Forward elimination, then
  // projected back substitution from the node next to `split`.
  if (split > first) {
    rhs[split - 1] -= upper[split - 1] * x[split];
    for (int i = first + 1; i < split; ++i) {
      const double m = lower[i] / diag[i - 1];
      diag[i] -= m * upper[i - 1];
      rhs[i] -= m * rhs[i - 1];
    }
    double next = x[split];
    for (int i = split - 1; i >= first; --i) {
      const double upper_term = i == split - 1 ? 0.0 : upper[i] * next;
      next = x[i] = std::max(lo[i], (rhs[i] - upper_term) / diag[i]);
    }
  }
  // Side [split+1, last]: free at `last`. Backward elimination, then
  // projected forward substitution from the node next to `split`.
  if (split < last) {
    rhs[split + 1] -= lower[split + 1] * x[split];
    for (int i = last - 1; i > split; --i) {
      const double m = upper[i] / diag[i + 1];
      diag[i] -= m * lower[i + 1];
      rhs[i] -= m * rhs[i + 1];
    }
    double previous = x[split];
    for (int i = split + 1; i <= last; ++i) {
      const double lower_term = i == split + 1 ? 0.0 : lower[i] * previous;
      previous = x[i] = std::max(lo[i], (rhs[i] - lower_term) / diag[i]);
    }
  }
}

}  // namespace ringsim::reynolds::detail
