// Moments and percentiles of a study's outputs (see inverse/sampling.hpp).
#include <algorithm>
#include <cmath>

#include "ringsim/inverse/sampling.hpp"

namespace ringsim::inverse {

double SortedPercentile(const std::vector<double>& sorted, double p) {
  if (sorted.empty()) return std::nan("");
  // Hyndman & Fan definition 7: position h = (n − 1) p, linear between
  // the order statistics on either side.
  const double h = (static_cast<double>(sorted.size()) - 1.0) * p;
  const auto lo = static_cast<std::size_t>(std::floor(h));
  const std::size_t hi = std::min(lo + 1, sorted.size() - 1);
  return sorted[lo] + (h - static_cast<double>(lo)) * (sorted[hi] - sorted[lo]);
}

UqStatistic Describe(const std::vector<double>& values) {
  std::vector<double> v;
  for (double x : values)
    if (std::isfinite(x)) v.push_back(x);
  UqStatistic s;
  s.count = static_cast<int>(v.size());
  if (v.empty()) {
    s.mean = s.std = s.p05 = s.p50 = s.p95 = std::nan("");
    return s;
  }
  // Two passes (mean, then squared deviations): no cancellation for outputs
  // whose spread is small beside their mean (FMEP in Pa).
  double sum = 0.0;
  for (double x : v) sum += x;
  s.mean = sum / static_cast<double>(v.size());
  double ss = 0.0;
  for (double x : v) ss += (x - s.mean) * (x - s.mean);
  s.std = v.size() > 1 ? std::sqrt(ss / static_cast<double>(v.size() - 1)) : 0.0;
  std::sort(v.begin(), v.end());
  s.p05 = SortedPercentile(v, 0.05);
  s.p50 = SortedPercentile(v, 0.50);
  s.p95 = SortedPercentile(v, 0.95);
  return s;
}

}  // namespace ringsim::inverse
