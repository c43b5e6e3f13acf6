// Statistics of a finished UQ study: per-output moments and percentiles,
// trace bands, convergence with sample count, Sobol' indices (see inverse/uq.hpp).
#include <algorithm>
#include <cmath>

#include "ringsim/common/resample.hpp"
#include "ringsim/inverse/sampling.hpp"
#include "ringsim/inverse/uq.hpp"

namespace ringsim::inverse {

namespace {

// Output o of every run, NaN for a failed one.
std::vector<double> Column(const std::vector<SweepOutcome>& outcomes, std::size_t o, int begin, int count) {
  std::vector<double> v;
  for (int r = begin; r < begin + count; ++r) {
    const SweepOutcome& x = outcomes[static_cast<std::size_t>(r)];
    v.push_back(x.ok ? SweepOutputValues(x)[o] : std::nan(""));
  }
  return v;
}

std::array<double, 3> Band(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return {SortedPercentile(v, 0.05), SortedPercentile(v, 0.50), SortedPercentile(v, 0.95)};
}

// P5/P50/P95 of the traces of the ok base samples at each angle of the
// first one's crank grid; a sample on another grid (a sampled crank step)
// is interpolated onto it periodically (common/resample.hpp).
UqBands Bands(const std::vector<SweepOutcome>& outcomes, int n) {
  UqBands bands;
  std::vector<std::vector<double>> friction, film;
  for (int j = 0; j < n; ++j) {
    const SweepOutcome& x = outcomes[static_cast<std::size_t>(j)];
    if (!x.ok || x.crank_deg.empty()) continue;
    if (bands.crank_deg.empty()) bands.crank_deg = x.crank_deg;
    if (x.crank_deg == bands.crank_deg) {
      friction.push_back(x.friction_N);
      film.push_back(x.h_min_trace_um);
    } else {
      friction.push_back(ResampleOntoGrid(x.crank_deg, x.friction_N, bands.crank_deg));
      film.push_back(ResampleOntoGrid(x.crank_deg, x.h_min_trace_um, bands.crank_deg));
    }
  }
  for (std::size_t s = 0; s < bands.crank_deg.size(); ++s) {
    std::vector<double> f, h;
    for (std::size_t j = 0; j < friction.size(); ++j) {
      f.push_back(friction[j][s]);
      h.push_back(film[j][s]);
    }
    bands.friction_N.push_back(Band(f));
    bands.h_min_um.push_back(Band(h));
  }
  return bands;
}

}  // namespace

UqResult AnalyseUq(const UqStudy& study, const UqDesign& design, const std::vector<SweepOutcome>& outcomes) {
  UqResult r;
  r.output_names = SweepOutputNames();
  const int n = design.base_samples;
  for (const auto& o : outcomes) r.failed += o.ok ? 0 : 1;
  std::vector<std::vector<double>> base;
  for (std::size_t o = 0; o < r.output_names.size(); ++o) {
    base.push_back(Column(outcomes, o, 0, n));
    r.outputs.push_back(Describe(base.back()));
  }
  r.bands = Bands(outcomes, n);
  // The statistics of the first m base samples, m = 2, 4, 8, … and N: how
  // far they have settled (each prefix is itself a sample of the design).
  std::vector<int> counts;
  for (int m = 2; m < n; m *= 2) counts.push_back(m);
  counts.push_back(n);
  for (int m : counts) {
    UqConvergenceRow row;
    row.samples = m;
    for (const auto& column : base) row.outputs.push_back(Describe({column.begin(), column.begin() + m}));
    r.convergence.push_back(std::move(row));
  }
  if (design.blocks > 1) {
    const int k = design.blocks - 2;
    // Its own stream: the bootstrap does not reuse the sampler's draws.
    const unsigned long bootstrap_seed = study.options.seed ^ 0x9e3779b97f4a7c15ul;
    for (std::size_t o = 0; o < r.output_names.size(); ++o) {
      std::vector<std::vector<double>> ab;
      for (int i = 0; i < k; ++i) ab.push_back(Column(outcomes, o, (2 + i) * n, n));
      r.sobol.push_back(EstimateSobolIndices(base[o], Column(outcomes, o, n, n), ab, study.options.bootstrap,
                                             study.options.confidence, bootstrap_seed));
    }
  }
  return r;
}

}  // namespace ringsim::inverse
