// Sobol' index estimators and their bootstrap (see inverse/sampling.hpp).
#include <algorithm>
#include <cmath>
#include <random>

#include "ringsim/inverse/sampling.hpp"

namespace ringsim::inverse {

namespace {

struct Rows {
  const std::vector<double>& a;
  const std::vector<double>& b;
  const std::vector<std::vector<double>>& ab;
};

// S_i (Saltelli et al. 2010, Table 2 (b)) and S_Ti (Jansen 1999; Table 2 (f))
// of every input over the rows `use` (repeats allowed: a bootstrap draw).
void Estimate(const Rows& f, const std::vector<std::size_t>& use, std::vector<double>* first,
              std::vector<double>* total) {
  const double n = static_cast<double>(use.size());
  double mean = 0.0;
  for (std::size_t j : use) mean += f.a[j] + f.b[j];
  mean /= 2.0 * n;
  double var = 0.0;
  for (std::size_t j : use) var += (f.a[j] - mean) * (f.a[j] - mean) + (f.b[j] - mean) * (f.b[j] - mean);
  var /= 2.0 * n - 1.0;
  first->assign(f.ab.size(), std::nan(""));
  total->assign(f.ab.size(), std::nan(""));
  if (!(var > 0.0)) return;  // a constant output has no indices
  for (std::size_t i = 0; i < f.ab.size(); ++i) {
    double s = 0.0, t = 0.0;
    for (std::size_t j : use) {
      // f_B centred on the mean: the estimator's expectation is unchanged
      // (E[f_ABi − f_A] = 0) but its variance loses the mean² term, which
      // swamps it for outputs whose spread is small beside their level.
      s += (f.b[j] - mean) * (f.ab[i][j] - f.a[j]);
      t += (f.a[j] - f.ab[i][j]) * (f.a[j] - f.ab[i][j]);
    }
    (*first)[i] = s / n / var;
    (*total)[i] = t / (2.0 * n) / var;
  }
}

}  // namespace

std::vector<SobolIndex> EstimateSobolIndices(const std::vector<double>& f_A, const std::vector<double>& f_B,
                                             const std::vector<std::vector<double>>& f_AB, int bootstrap,
                                             double confidence, unsigned long seed) {
  std::vector<std::size_t> rows;
  for (std::size_t j = 0; j < f_A.size(); ++j) {
    bool ok = std::isfinite(f_A[j]) && std::isfinite(f_B[j]);
    for (const auto& ab : f_AB) ok = ok && std::isfinite(ab[j]);
    if (ok) rows.push_back(j);
  }
  std::vector<SobolIndex> out(f_AB.size());
  for (auto& x : out) x.used = static_cast<int>(rows.size());
  const double nan = std::nan("");
  if (rows.size() < 2) {
    for (auto& x : out) x.first = x.total = x.first_lo = x.first_hi = x.total_lo = x.total_hi = nan;
    return out;
  }
  const Rows f{f_A, f_B, f_AB};
  std::vector<double> first, total;
  Estimate(f, rows, &first, &total);
  // Percentile bootstrap (Efron & Tibshirani 1993, §13.3): resample the rows
  // with replacement, keeping each row's A, B and A_B^(i) values together.
  std::mt19937_64 rng(seed);
  std::vector<std::vector<double>> first_draws(f_AB.size()), total_draws(f_AB.size());
  std::vector<std::size_t> draw(rows.size());
  for (int r = 0; r < bootstrap; ++r) {
    for (auto& d : draw) d = rows[UniformIndex(rng, rows.size())];
    std::vector<double> s, t;
    Estimate(f, draw, &s, &t);
    for (std::size_t i = 0; i < f_AB.size(); ++i) {
      if (std::isfinite(s[i])) first_draws[i].push_back(s[i]);
      if (std::isfinite(t[i])) total_draws[i].push_back(t[i]);
    }
  }
  const double tail = 0.5 * (1.0 - confidence);
  for (std::size_t i = 0; i < f_AB.size(); ++i) {
    std::sort(first_draws[i].begin(), first_draws[i].end());
    std::sort(total_draws[i].begin(), total_draws[i].end());
    out[i].first = first[i];
    out[i].total = total[i];
    out[i].first_lo = SortedPercentile(first_draws[i], tail);
    out[i].first_hi = SortedPercentile(first_draws[i], 1.0 - tail);
    out[i].total_lo = SortedPercentile(total_draws[i], tail);
    out[i].total_hi = SortedPercentile(total_draws[i], 1.0 - tail);
  }
  return out;
}

}  // namespace ringsim::inverse
