#pragma once
// Piecewise Chebyshev interpolation on uniform intervals; private to the
// contact module. A table is `intervals` × `n` coefficients, interval i
// covering [lo + i·width, lo + (i+1)·width].
#include <cmath>
#include <numbers>
#include <vector>

namespace ringsim::contact::detail {

/// The first-kind Chebyshev nodes where the caller samples the function:
/// sample j of interval i is at index i·n + j.
inline std::vector<double> ChebyshevNodes(double lo, double width, int intervals, int n) {
  std::vector<double> x(static_cast<size_t>(intervals) * n);
  for (int i = 0; i < intervals; ++i)
    for (int j = 0; j < n; ++j)
      x[i * n + j] = lo + width * (i + 0.5 * (std::cos(std::numbers::pi * (j + 0.5) / n) + 1.0));
  return x;
}

/// Coefficients from the samples at ChebyshevNodes (discrete cosine sums).
inline std::vector<double> ChebyshevFit(const std::vector<double>& samples, int intervals, int n) {
  std::vector<double> c(samples.size(), 0.0);
  for (int i = 0; i < intervals; ++i)
    for (int k = 0; k < n; ++k) {
      double s = 0.0;
      for (int j = 0; j < n; ++j)
        s += samples[i * n + j] * std::cos(std::numbers::pi * k * (j + 0.5) / n);
      c[i * n + k] = (k == 0 ? 1.0 : 2.0) / n * s;
    }
  return c;
}

/// Clenshaw recurrence on the coefficients of one interval, t ∈ [−1, 1].
inline double Clenshaw(const double* c, int n, double t) {
  double b1 = 0.0, b2 = 0.0;
  for (int k = n - 1; k >= 1; --k) {
    const double b0 = 2.0 * t * b1 - b2 + c[k];
    b2 = b1;
    b1 = b0;
  }
  return t * b1 - b2 + c[0];
}

}  // namespace ringsim::contact::detail
