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
/// are overwritten; the solution is written into x[first..last]. The two
/// sides are independent recurrences and run interleaved (as the twisted
/// Thomas solve in tridiagonal.hpp), pivots stored as reciprocals.
inline void SolveSplitProjected(const std::vector<double>& lower, std::vector<double>& diag,
                                const std::vector<double>& upper, std::vector<double>& rhs,
                                const std::vector<double>& lo, int first, int last, int split,
                                std::vector<double>& x) {
  x[split] = lo[split];
  const int n_left = split - first, n_right = last - split;
  const int n = std::max(n_left, n_right);
  // Elimination: side [first, split−1] from `first` (its free end) down,
  // side [split+1, last] from `last` up.
  for (int k = 0; k < n; ++k) {
    if (k < n_left) {
      const int i = first + k;
      if (k > 0) {
        const double m = lower[i] * diag[i - 1];
        diag[i] -= m * upper[i - 1];
        rhs[i] -= m * rhs[i - 1];
      }
      diag[i] = 1.0 / diag[i];
    }
    if (k < n_right) {
      const int j = last - k;
      if (k > 0) {
        const double m = upper[j] * diag[j + 1];
        diag[j] -= m * lower[j + 1];
        rhs[j] -= m * rhs[j + 1];
      }
      diag[j] = 1.0 / diag[j];
    }
  }
  // Projected substitution outward from `split` (the active end of both).
  for (int k = 1; k <= n; ++k) {
    if (k <= n_left) {
      const int i = split - k;
      x[i] = std::max(lo[i], (rhs[i] - upper[i] * x[i + 1]) * diag[i]);
    }
    if (k <= n_right) {
      const int j = split + k;
      x[j] = std::max(lo[j], (rhs[j] - lower[j] * x[j - 1]) * diag[j]);
    }
  }
}

/// One one-sided obstacle problem on rows [a, b] (a ≤ b): free toward row a
/// when `free_at_a` (else toward b), active toward the other end, whose
/// outer neighbour (x[b+1], resp. x[a−1]) is known in x and not folded.
/// The coupling at the free end must already be in rhs. As above:
/// eliminate from the free end, substitute back from the active end with
/// the projection onto x ≥ lo.
inline void SolveOneSidedProjected(const std::vector<double>& lower, std::vector<double>& diag,
                                   const std::vector<double>& upper, std::vector<double>& rhs,
                                   const std::vector<double>& lo, int a, int b, bool free_at_a,
                                   std::vector<double>& x) {
  if (free_at_a) {
    diag[a] = 1.0 / diag[a];
    for (int i = a + 1; i <= b; ++i) {
      const double m = lower[i] * diag[i - 1];
      diag[i] = 1.0 / (diag[i] - m * upper[i - 1]);
      rhs[i] -= m * rhs[i - 1];
    }
    for (int i = b; i >= a; --i) x[i] = std::max(lo[i], (rhs[i] - upper[i] * x[i + 1]) * diag[i]);
  } else {
    diag[b] = 1.0 / diag[b];
    for (int j = b - 1; j >= a; --j) {
      const double m = upper[j] * diag[j + 1];
      diag[j] = 1.0 / (diag[j] - m * lower[j + 1]);
      rhs[j] -= m * rhs[j + 1];
    }
    for (int j = a; j <= b; ++j) x[j] = std::max(lo[j], (rhs[j] - lower[j] * x[j - 1]) * diag[j]);
  }
}

/// The direct step for several active blocks: x = lo at the split nodes
/// splits[0] < … < splits[m−1] (one per block), which cut rows [first, last]
/// into m + 1 segments, each a one-sided obstacle problem (free toward its
/// left end when free_left[j], for segment j between splits j−1 and j).
/// Segment 0 must be free toward `first` and segment m toward `last`
/// (their outer couplings folded by the caller, as SolveSplitProjected);
/// the caller chooses the splits so that every middle segment has active
/// nodes on at most one side. Exact when that structure is the solution's;
/// otherwise a guess, as above.
inline void SolveMultiSplitProjected(const std::vector<double>& lower, std::vector<double>& diag,
                                     const std::vector<double>& upper, std::vector<double>& rhs,
                                     const std::vector<double>& lo, int first, int last,
                                     const std::vector<int>& splits, const std::vector<char>& free_left,
                                     int m, std::vector<double>& x) {
  for (int j = 0; j < m; ++j) x[splits[j]] = lo[splits[j]];
  for (int j = 0; j <= m; ++j) {
    const int a = j == 0 ? first : splits[j - 1] + 1;
    const int b = j == m ? last : splits[j] - 1;
    if (a > b) continue;
    const bool free_at_a = j == 0 ? true : (j == m ? false : free_left[j] != 0);
    // Fold the known split value next to the free end (the boundary
    // couplings at first/last are the caller's).
    if (free_at_a && a > first) rhs[a] -= lower[a] * x[a - 1];
    if (!free_at_a && b < last) rhs[b] -= upper[b] * x[b + 1];
    SolveOneSidedProjected(lower, diag, upper, rhs, lo, a, b, free_at_a, x);
  }
}

// Two right-hand sides: the direct step x for `rhs` as above, and, for the
// active set that step finds, the solution y of the equality system with
// `rhs_b` on the free rows and y = 0 on the active ones (the film balance's
// sensitivity dp/dh_m). The elimination is shared: from a free end, the
// rows eliminated are all free until the active end, where the projected
// substitution starts; y is pinned while x is, and free after the first
// free node.

/// SolveSplitProjected with a second right-hand side rhs_b (overwritten),
/// solved into y (y = 0 at the split and the active nodes).
inline void SolveSplitProjected2(const std::vector<double>& lower, std::vector<double>& diag,
                                 const std::vector<double>& upper, std::vector<double>& rhs,
                                 std::vector<double>& rhs_b, const std::vector<double>& lo, int first,
                                 int last, int split, std::vector<double>& x, std::vector<double>& y) {
  x[split] = lo[split];
  y[split] = 0.0;
  const int n_left = split - first, n_right = last - split;
  const int n = std::max(n_left, n_right);
  for (int k = 0; k < n; ++k) {
    if (k < n_left) {
      const int i = first + k;
      if (k > 0) {
        const double m = lower[i] * diag[i - 1];
        diag[i] -= m * upper[i - 1];
        rhs[i] -= m * rhs[i - 1];
        rhs_b[i] -= m * rhs_b[i - 1];
      }
      diag[i] = 1.0 / diag[i];
    }
    if (k < n_right) {
      const int j = last - k;
      if (k > 0) {
        const double m = upper[j] * diag[j + 1];
        diag[j] -= m * lower[j + 1];
        rhs[j] -= m * rhs[j + 1];
        rhs_b[j] -= m * rhs_b[j + 1];
      }
      diag[j] = 1.0 / diag[j];
    }
  }
  bool left_free = false, right_free = false;
  for (int k = 1; k <= n; ++k) {
    if (k <= n_left) {
      const int i = split - k;
      x[i] = std::max(lo[i], (rhs[i] - upper[i] * x[i + 1]) * diag[i]);
      left_free = left_free || x[i] > lo[i];
      y[i] = left_free ? (rhs_b[i] - upper[i] * y[i + 1]) * diag[i] : 0.0;
    }
    if (k <= n_right) {
      const int j = split + k;
      x[j] = std::max(lo[j], (rhs[j] - lower[j] * x[j - 1]) * diag[j]);
      right_free = right_free || x[j] > lo[j];
      y[j] = right_free ? (rhs_b[j] - lower[j] * y[j - 1]) * diag[j] : 0.0;
    }
  }
}

/// SolveOneSidedProjected with a second right-hand side (as above); the
/// known neighbour at the active end has y = 0.
inline void SolveOneSidedProjected2(const std::vector<double>& lower, std::vector<double>& diag,
                                    const std::vector<double>& upper, std::vector<double>& rhs,
                                    std::vector<double>& rhs_b, const std::vector<double>& lo, int a,
                                    int b, bool free_at_a, std::vector<double>& x,
                                    std::vector<double>& y) {
  bool free = false;
  if (free_at_a) {
    diag[a] = 1.0 / diag[a];
    for (int i = a + 1; i <= b; ++i) {
      const double m = lower[i] * diag[i - 1];
      diag[i] = 1.0 / (diag[i] - m * upper[i - 1]);
      rhs[i] -= m * rhs[i - 1];
      rhs_b[i] -= m * rhs_b[i - 1];
    }
    for (int i = b; i >= a; --i) {
      x[i] = std::max(lo[i], (rhs[i] - upper[i] * x[i + 1]) * diag[i]);
      free = free || x[i] > lo[i];
      y[i] = free ? (rhs_b[i] - upper[i] * y[i + 1]) * diag[i] : 0.0;
    }
  } else {
    diag[b] = 1.0 / diag[b];
    for (int j = b - 1; j >= a; --j) {
      const double m = upper[j] * diag[j + 1];
      diag[j] = 1.0 / (diag[j] - m * lower[j + 1]);
      rhs[j] -= m * rhs[j + 1];
      rhs_b[j] -= m * rhs_b[j + 1];
    }
    for (int j = a; j <= b; ++j) {
      x[j] = std::max(lo[j], (rhs[j] - lower[j] * x[j - 1]) * diag[j]);
      free = free || x[j] > lo[j];
      y[j] = free ? (rhs_b[j] - lower[j] * y[j - 1]) * diag[j] : 0.0;
    }
  }
}

/// SolveMultiSplitProjected with a second right-hand side (as above).
inline void SolveMultiSplitProjected2(const std::vector<double>& lower, std::vector<double>& diag,
                                      const std::vector<double>& upper, std::vector<double>& rhs,
                                      std::vector<double>& rhs_b, const std::vector<double>& lo,
                                      int first, int last, const std::vector<int>& splits,
                                      const std::vector<char>& free_left, int m,
                                      std::vector<double>& x, std::vector<double>& y) {
  for (int j = 0; j < m; ++j) {
    x[splits[j]] = lo[splits[j]];
    y[splits[j]] = 0.0;
  }
  for (int j = 0; j <= m; ++j) {
    const int a = j == 0 ? first : splits[j - 1] + 1;
    const int b = j == m ? last : splits[j] - 1;
    if (a > b) continue;
    const bool free_at_a = j == 0 ? true : (j == m ? false : free_left[j] != 0);
    if (free_at_a && a > first) rhs[a] -= lower[a] * x[a - 1];  // y = 0 there
    if (!free_at_a && b < last) rhs[b] -= upper[b] * x[b + 1];
    SolveOneSidedProjected2(lower, diag, upper, rhs, rhs_b, lo, a, b, free_at_a, x, y);
  }
}

}  // namespace ringsim::reynolds::detail
