#pragma once
// Thomas algorithm for a diagonally dominant tridiagonal system; private to
// the reynolds module. lower[i] multiplies x[i−1], upper[i] multiplies x[i+1].
//
// Twisted form: rows are eliminated from both ends toward the middle row
// and substituted back outward, two independent recurrences interleaved.
// Each recurrence is a chain of dependent divisions and multiplications,
// so running two at once roughly halves the time of a solve; the pivots
// are stored as reciprocals so that back substitution does not divide.
#include <algorithm>
#include <vector>

namespace ringsim::reynolds::detail {

/// Solves rows [first, last] (inclusive); x[first−1] and x[last+1] are known
/// values already folded into rhs by the caller. diag and rhs are scratch
/// copies (overwritten); the solution is written into x[first..last].
inline void SolveTridiagonal(const std::vector<double>& lower, std::vector<double>& diag,
                             const std::vector<double>& upper, std::vector<double>& rhs,
                             int first, int last, std::vector<double>& x) {
  const int mid = first + (last - first) / 2;
  const int n_left = mid - first, n_right = last - mid;  // n_left ≤ n_right
  for (int k = 0; k < n_right; ++k) {
    if (k < n_left) {  // rows first..mid−1, top down
      const int i = first + k;
      if (k > 0) {
        const double m = lower[i] * diag[i - 1];
        diag[i] -= m * upper[i - 1];
        rhs[i] -= m * rhs[i - 1];
      }
      diag[i] = 1.0 / diag[i];
    }
    const int j = last - k;  // rows last..mid+1, bottom up
    if (k > 0) {
      const double m = upper[j] * diag[j + 1];
      diag[j] -= m * lower[j + 1];
      rhs[j] -= m * rhs[j + 1];
    }
    diag[j] = 1.0 / diag[j];
  }
  double d = diag[mid], r = rhs[mid];
  if (n_left > 0) {
    const double m = lower[mid] * diag[mid - 1];
    d -= m * upper[mid - 1];
    r -= m * rhs[mid - 1];
  }
  if (n_right > 0) {
    const double m = upper[mid] * diag[mid + 1];
    d -= m * lower[mid + 1];
    r -= m * rhs[mid + 1];
  }
  x[mid] = r / d;
  for (int k = 1; k <= n_right; ++k) {
    if (k <= n_left) {
      const int i = mid - k;
      x[i] = (rhs[i] - upper[i] * x[i + 1]) * diag[i];
    }
    const int j = mid + k;
    x[j] = (rhs[j] - lower[j] * x[j - 1]) * diag[j];
  }
}

}  // namespace ringsim::reynolds::detail

namespace ringsim::reynolds::detail {

/// One Thomas pass for two right-hand sides of the same matrix (rows
/// [first, last], as SolveTridiagonal; the two substitutions interleave).
/// diag, rhs_a, rhs_b are overwritten; solutions into x_a, x_b.
inline void SolveTridiagonal2(const std::vector<double>& lower, std::vector<double>& diag,
                              const std::vector<double>& upper, std::vector<double>& rhs_a,
                              std::vector<double>& rhs_b, int first, int last,
                              std::vector<double>& x_a, std::vector<double>& x_b) {
  diag[first] = 1.0 / diag[first];
  for (int i = first + 1; i <= last; ++i) {
    const double m = lower[i] * diag[i - 1];
    diag[i] = 1.0 / (diag[i] - m * upper[i - 1]);
    rhs_a[i] -= m * rhs_a[i - 1];
    rhs_b[i] -= m * rhs_b[i - 1];
  }
  x_a[last] = rhs_a[last] * diag[last];
  x_b[last] = rhs_b[last] * diag[last];
  for (int i = last - 1; i >= first; --i) {
    x_a[i] = (rhs_a[i] - upper[i] * x_a[i + 1]) * diag[i];
    x_b[i] = (rhs_b[i] - upper[i] * x_b[i + 1]) * diag[i];
  }
}

}  // namespace ringsim::reynolds::detail
