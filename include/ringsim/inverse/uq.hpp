#pragma once
// Uncertainty propagation (issue 8, parts 2–4): input distributions over
// ParameterSet paths, the sampling design (plain, or Saltelli's A, B, A_B^(i)
// for Sobol' indices), and the statistics of a finished study. The runs are
// sweep points (inverse/sweep.hpp): the same thread pool, the same outcome.
// Theory and citations: docs/theory.md, "Uncertainty propagation".
#include <Eigen/Core>
#include <array>
#include <string>
#include <vector>

#include "ringsim/inverse/sweep.hpp"

namespace ringsim::inverse {

enum class DistributionKind { kNormal, kLognormal, kUniform, kTriangular };

/// One independent input distribution, in the path's file unit.
///  normal:     a = mean, b = standard deviation (> 0)
///  lognormal:  a = mean, b = standard deviation (> 0) of the quantity itself (a > 0);
///              ln x is normal with σ² = ln(1 + b²/a²), μ = ln a − σ²/2
///  uniform:    a = lower, b = upper (a < b)
///  triangular: a = lower, b = mode, c = upper (a ≤ b ≤ c, a < c)
struct Distribution {
  DistributionKind kind = DistributionKind::kNormal;
  double a = 0.0;
  double b = 1.0;
  double c = 0.0;
  bool IsValid(std::string* why) const;
  /// The inverse CDF at u ∈ (0, 1).
  double Quantile(double u) const;
  /// The CDF at x (for the Kolmogorov–Smirnov tests).
  double Cdf(double x) const;
  double Mean() const;
};

struct UqInput {
  std::string path;  ///< a real-valued problem key
  Distribution distribution;
};

/// A multivariate normal over problem paths (a calibration result's values
/// and covariance, docs/formats.md "Calibration outputs"), sampled as
/// mean + L z with L the Cholesky factor of the covariance.
struct CorrelatedNormal {
  std::vector<std::string> paths;
  Eigen::VectorXd mean;        ///< file units
  Eigen::MatrixXd covariance;  ///< file units², symmetric positive definite
  std::string source;          ///< the file it came from, for messages
};

enum class Sampler { kMonteCarlo, kLatinHypercube, kSobol };

struct UqOptions {
  Sampler sampler = Sampler::kMonteCarlo;
  unsigned long seed = 1;      ///< every random choice (points, shifts, bootstrap) follows from it
  int samples = 64;            ///< N, ≥ 2: base samples (statistics use these)
  bool sobol_indices = false;  ///< add Saltelli's design: N(k + 2) runs in all
  int bootstrap = 200;         ///< resamples for the index confidence intervals, ≥ 10
  double confidence = 0.95;    ///< of those intervals, in (0, 1)
  int threads = 0;             ///< 0 → all cores
  /// Rules: samples ≥ 2, bootstrap ≥ 10, confidence in (0, 1), threads ≥ 0.
  bool IsValid(std::string* why) const;
};

struct UqStudy {
  CorrelatedNormal calibrated;  ///< may be empty (no from_calibration)
  std::vector<UqInput> inputs;  ///< independent inputs
  UqOptions options;
  /// The calibrated paths, then the independent ones: the design's columns.
  std::vector<std::string> paths() const;
  std::size_t dimension() const { return calibrated.paths.size() + inputs.size(); }
};

/// Saltelli's blocks: run r of a study is block r / N, row r % N.
enum class UqBlock { kA = 0, kB = 1 };  ///< block 2 + i is A_B^(i)

/// The runs of a study, one value per path each (file units).
struct UqDesign {
  std::vector<std::string> paths;
  int base_samples = 0;  ///< N
  int blocks = 1;        ///< 1, or k + 2 with Sobol' indices
  std::vector<std::vector<double>> runs;  ///< blocks · N rows
};

/// The design's points: uniform points in (0,1)^k (2k for Saltelli, A the
/// first k columns, B the next k) mapped through the inverse CDFs and, for
/// the calibrated block, L·Φ⁻¹(u). InputError-free: the study is valid.
UqDesign BuildUqDesign(const UqStudy& study);
/// Block name for samples.csv: "A", "B", "AB1" … "ABk".
std::string BlockName(int block);

/// The cycle outputs a study summarises, in SweepOutputNames() order.
struct UqStatistic {
  int count = 0;  ///< ok samples used
  double mean = 0.0, std = 0.0, p05 = 0.0, p50 = 0.0, p95 = 0.0;
};

struct SobolIndex {
  double first = 0.0, total = 0.0;
  double first_lo = 0.0, first_hi = 0.0;  ///< bootstrap percentile interval
  double total_lo = 0.0, total_hi = 0.0;
  int used = 0;  ///< rows where A, B and every A_B^(i) succeeded
};

struct UqBands {
  std::vector<double> crank_deg;
  std::vector<std::array<double, 3>> friction_N;  ///< P5, P50, P95 per angle
  std::vector<std::array<double, 3>> h_min_um;
};

struct UqConvergenceRow {
  int samples = 0;  ///< the first n base samples
  std::vector<UqStatistic> outputs;
};

struct UqResult {
  std::vector<std::string> output_names;
  std::vector<UqStatistic> outputs;
  std::vector<std::vector<SobolIndex>> sobol;  ///< [output][input]; empty without indices
  UqBands bands;
  std::vector<UqConvergenceRow> convergence;
  int failed = 0;  ///< failed runs, all blocks
};

/// Statistics of a finished study; outcomes indexed like design.runs.
UqResult AnalyseUq(const UqStudy& study, const UqDesign& design, const std::vector<SweepOutcome>& outcomes);

}  // namespace ringsim::inverse
