// The samplers of a UQ study: Φ⁻¹ to full precision, Kolmogorov–Smirnov
// marginals of Monte Carlo and Latin hypercube points for each distribution,
// LHS stratification, the low discrepancy of the shifted Sobol' points, and a
// covariance reproduced through the Cholesky map.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "ringsim/inverse/sampling.hpp"

namespace ringsim::inverse {
namespace {

TEST(NormalQuantile, InvertsTheCdfToRoundOff) {
  // Reference values of Φ⁻¹ (Wolfram: InverseCDF[NormalDistribution[], p]).
  EXPECT_NEAR(NormalQuantile(0.975), 1.959963984540054, 2e-15);
  EXPECT_NEAR(NormalQuantile(1e-10), -6.361340902404056, 1e-14);
  EXPECT_EQ(NormalQuantile(0.5), 0.0);
  EXPECT_EQ(NormalQuantile(0.0), -INFINITY);
  EXPECT_EQ(NormalQuantile(1.0), INFINITY);
  double worst = 0.0;
  for (double e = -300.0; e <= -0.302; e += 0.173) {
    const double p = std::pow(10.0, e);
    // Φ's condition number x φ(x)/Φ(x) ≈ x² in the tail turns one ulp of x
    // into x² ulp of p: that is the round-off floor, the bound is a few times it.
    const double x = NormalQuantile(p);
    worst = std::max(worst, std::abs(NormalCdf(x) - p) / p / (1.0 + x * x));
    // Upper half: symmetric, compared in the complement.
    const double q = 1.0 - p;
    if (q < 1.0) {
      const double y = NormalQuantile(q);
      worst = std::max(worst, std::abs(NormalCdf(-y) - (1.0 - q)) / (1.0 - q) / (1.0 + y * y));
    }
  }
  EXPECT_LT(worst, 8.0 * 2.2e-16);
}

const Distribution kDistributions[] = {
    {DistributionKind::kNormal, 2.0, 0.5, 0.0},
    {DistributionKind::kLognormal, 10.0, 3.0, 0.0},
    {DistributionKind::kUniform, -1.0, 3.0, 0.0},
    {DistributionKind::kTriangular, 0.0, 1.0, 4.0},
};

// sup |F_n − F| of the sample against the distribution's CDF.
double KolmogorovSmirnov(std::vector<double> x, const Distribution& d) {
  std::sort(x.begin(), x.end());
  const double n = static_cast<double>(x.size());
  double worst = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double f = d.Cdf(x[i]);
    worst = std::max({worst, std::abs((i + 1) / n - f), std::abs(f - i / n)});
  }
  return worst;
}

TEST(UnitSamples, MonteCarloAndLatinHypercubeMarginalsPassKolmogorovSmirnov) {
  const int n = 2000;
  // Critical value at α = 1 % for large n: 1.628/√n (Smirnov's asymptotic law).
  const double critical = 1.628 / std::sqrt(n);
  for (Sampler sampler : {Sampler::kMonteCarlo, Sampler::kLatinHypercube}) {
    const auto u = UnitSamples(sampler, n, 4, 7);
    for (int j = 0; j < 4; ++j) {
      const Distribution& d = kDistributions[j];
      ASSERT_TRUE(d.IsValid(nullptr));
      std::vector<double> x;
      for (const auto& row : u) x.push_back(d.Quantile(row[static_cast<std::size_t>(j)]));
      const double ks = KolmogorovSmirnov(x, d);
      EXPECT_LT(ks, critical) << "sampler " << static_cast<int>(sampler) << " distribution " << j;
      // Stratified: the empirical CDF is within one stratum of the truth.
      if (sampler == Sampler::kLatinHypercube) {
        EXPECT_LE(ks, 1.0 / n + 1e-12) << j;
      }
      double mean = 0.0;
      for (double v : x) mean += v;
      mean /= n;
      // 4 standard errors; the distributions' σ are at most 3.
      EXPECT_NEAR(mean, d.Mean(), 4.0 * 3.0 / std::sqrt(n)) << j;
    }
  }
  // The test can fail: a shifted normal is far from the claimed one.
  std::vector<double> x;
  for (const auto& row : UnitSamples(Sampler::kMonteCarlo, n, 1, 7)) x.push_back(2.1 + 0.5 * NormalQuantile(row[0]));
  EXPECT_GT(KolmogorovSmirnov(x, kDistributions[0]), critical);
}

TEST(UnitSamples, LatinHypercubeHasOnePointPerStratum) {
  const int n = 37;
  const auto u = UnitSamples(Sampler::kLatinHypercube, n, 5, 3);
  for (int j = 0; j < 5; ++j) {
    std::vector<int> hits(n, 0);
    for (const auto& row : u) {
      ASSERT_GT(row[static_cast<std::size_t>(j)], 0.0);
      ASSERT_LT(row[static_cast<std::size_t>(j)], 1.0);
      ++hits[static_cast<std::size_t>(std::floor(row[static_cast<std::size_t>(j)] * n))];
    }
    EXPECT_EQ(std::count(hits.begin(), hits.end(), 1), n) << "dimension " << j;
  }
}

// Warnock's closed form of the squared L2-star discrepancy.
double L2StarDiscrepancySquared(const std::vector<std::vector<double>>& x) {
  const double n = static_cast<double>(x.size());
  const std::size_t d = x[0].size();
  double single = 0.0, pair = 0.0;
  for (const auto& a : x) {
    double p = 1.0;
    for (double v : a) p *= 1.0 - v * v;
    single += p;
    for (const auto& b : x) {
      double q = 1.0;
      for (std::size_t k = 0; k < d; ++k) q *= 1.0 - std::max(a[k], b[k]);
      pair += q;
    }
  }
  return std::pow(3.0, -static_cast<double>(d)) - std::pow(2.0, 1.0 - static_cast<double>(d)) / n * single +
         pair / (n * n);
}

TEST(UnitSamples, SobolIsLowDiscrepancy) {
  // The first two Sobol' coordinates form a (0, m, 2)-net: 256 points put
  // exactly one in each of the 16 × 16 cells (any seed: the digital shift
  // permutes the cells); Monte Carlo leaves many cells empty.
  for (unsigned long seed : {1ul, 99ul}) {
    for (Sampler sampler : {Sampler::kSobol, Sampler::kMonteCarlo}) {
      std::vector<int> cells(256, 0);
      for (const auto& row : UnitSamples(sampler, 256, 2, seed))
        ++cells[static_cast<std::size_t>(std::floor(row[0] * 16) * 16 + std::floor(row[1] * 16))];
      const auto singles = std::count(cells.begin(), cells.end(), 1);
      if (sampler == Sampler::kSobol) {
        EXPECT_EQ(singles, 256) << seed;
      } else {
        EXPECT_LT(singles, 150) << seed;  // expected 256 · (1 − 1/256)^255 ≈ 94
      }
    }
  }
  // In 5 dimensions: far below Monte Carlo's expected (2⁻ᵈ − 3⁻ᵈ)/n.
  const int n = 512, d = 5;
  const double mc_expected = (std::pow(2.0, -d) - std::pow(3.0, -d)) / n;
  const double sobol = L2StarDiscrepancySquared(UnitSamples(Sampler::kSobol, n, d, 5));
  const double lhs = L2StarDiscrepancySquared(UnitSamples(Sampler::kLatinHypercube, n, d, 5));
  const double mc = L2StarDiscrepancySquared(UnitSamples(Sampler::kMonteCarlo, n, d, 5));
  EXPECT_LT(sobol, 0.2 * mc_expected) << "sobol " << sobol << " lhs " << lhs << " mc " << mc;
  EXPECT_GT(mc, 0.2 * mc_expected);
}

TEST(BuildUqDesign, CholeskyReproducesTheCovariance) {
  UqStudy study;
  study.calibrated.paths = {"a", "b", "c"};
  study.calibrated.mean = Eigen::Vector3d(1.0, -2.0, 50.0);
  Eigen::Matrix3d cov;
  cov << 4.0, 1.2, -0.6, 1.2, 1.0, -0.1, -0.6, -0.1, 0.25;
  study.calibrated.covariance = cov;
  study.inputs.push_back({"d", {DistributionKind::kUniform, 0.0, 1.0, 0.0}});
  study.options.samples = 20000;
  for (Sampler sampler : {Sampler::kMonteCarlo, Sampler::kLatinHypercube, Sampler::kSobol}) {
    study.options.sampler = sampler;
    const UqDesign design = BuildUqDesign(study);
    ASSERT_EQ(design.runs.size(), 20000u);
    ASSERT_EQ(design.paths, (std::vector<std::string>{"a", "b", "c", "d"}));
    const double n = static_cast<double>(design.runs.size());
    Eigen::Vector4d mean = Eigen::Vector4d::Zero();
    for (const auto& r : design.runs) mean += Eigen::Vector4d(r[0], r[1], r[2], r[3]);
    mean /= n;
    Eigen::Matrix4d c = Eigen::Matrix4d::Zero();
    for (const auto& r : design.runs) {
      const Eigen::Vector4d e = Eigen::Vector4d(r[0], r[1], r[2], r[3]) - mean;
      c += e * e.transpose();
    }
    c /= n - 1.0;
    for (int i = 0; i < 3; ++i) {
      EXPECT_NEAR(mean(i), study.calibrated.mean(i), 4.0 * std::sqrt(cov(i, i) / n));
      for (int j = 0; j < 3; ++j)
        // Standard error of a sample covariance: √((σ_ii σ_jj + σ_ij²)/n).
        EXPECT_NEAR(c(i, j), cov(i, j), 4.0 * std::sqrt((cov(i, i) * cov(j, j) + cov(i, j) * cov(i, j)) / n))
            << i << "," << j << " sampler " << static_cast<int>(sampler);
    }
    // The independent input stays independent of the correlated block.
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(c(i, 3), 0.0, 4.0 * std::sqrt(cov(i, i) / 12.0 / n));
  }
  Eigen::MatrixXd lower;
  Eigen::Matrix2d indefinite;
  indefinite << 1.0, 2.0, 2.0, 1.0;
  EXPECT_FALSE(CholeskyFactor(indefinite, &lower));
}

// Ishigami & Homma (1990): f = sin x1 + a sin² x2 + b x3⁴ sin x1 on
// U(−π, π)³; with a = 7, b = 0.1 the indices are known in closed form.
double Ishigami(const std::vector<double>& x) {
  return std::sin(x[0]) + 7.0 * std::pow(std::sin(x[1]), 2) + 0.1 * std::pow(x[2], 4) * std::sin(x[0]);
}

TEST(SobolIndices, IshigamiWithinTheBootstrapInterval) {
  const double first[] = {0.3139, 0.4424, 0.0};
  const double total[] = {0.5576, 0.4424, 0.2437};
  for (Sampler sampler : {Sampler::kSobol, Sampler::kMonteCarlo}) {
    UqStudy study;
    for (const char* name : {"x1", "x2", "x3"})
      study.inputs.push_back({name, {DistributionKind::kUniform, -std::numbers::pi, std::numbers::pi, 0.0}});
    study.options.sampler = sampler;
    study.options.samples = 4096;
    study.options.sobol_indices = true;
    study.options.bootstrap = 300;
    const UqDesign design = BuildUqDesign(study);
    ASSERT_EQ(design.runs.size(), 4096u * 5);
    std::vector<double> f;
    for (const auto& x : design.runs) f.push_back(Ishigami(x));
    const int n = 4096;
    auto block = [&](int b) { return std::vector<double>(f.begin() + b * n, f.begin() + (b + 1) * n); };
    // 99 % intervals: twelve 95 % intervals would all hold only ~54 % of the time.
    const auto indices = EstimateSobolIndices(block(0), block(1), {block(2), block(3), block(4)},
                                              study.options.bootstrap, 0.99, 11);
    ASSERT_EQ(indices.size(), 3u);
    for (int i = 0; i < 3; ++i) {
      const SobolIndex& s = indices[static_cast<std::size_t>(i)];
      EXPECT_EQ(s.used, n);
      // The published values are rounded to 4 digits.
      EXPECT_LE(s.first_lo, first[i] + 5e-5) << "S" << i + 1 << " = " << s.first;
      EXPECT_GE(s.first_hi, first[i] - 5e-5) << "S" << i + 1 << " = " << s.first;
      EXPECT_LE(s.total_lo, total[i] + 5e-5) << "ST" << i + 1 << " = " << s.total << " sampler " << static_cast<int>(sampler);
      EXPECT_GE(s.total_hi, total[i] - 5e-5) << "ST" << i + 1 << " = " << s.total << " sampler " << static_cast<int>(sampler);
      EXPECT_LT(s.first_hi - s.first_lo, 0.15) << i;  // the intervals say something
      // Quasi-random points converge much faster than the bootstrap's iid
      // view assumes: at N = 4096 Sobol' is within 1e-3, Monte Carlo ~5e-2.
      const double tolerance = sampler == Sampler::kSobol ? 0.005 : 0.06;
      EXPECT_NEAR(s.first, first[i], tolerance) << i;
      EXPECT_NEAR(s.total, total[i], tolerance) << i;
    }
  }
}

TEST(SobolIndices, FailedRowsAreLeftOut) {
  std::vector<double> a = {1, 2, 3, 4}, b = {2, 1, 4, 3}, ab = {1, NAN, 4, 4};
  const auto s = EstimateSobolIndices(a, b, {ab}, 20, 0.9, 1);
  EXPECT_EQ(s[0].used, 3);
  EXPECT_TRUE(std::isfinite(s[0].first));
}

TEST(Describe, MomentsAndPercentilesOfTheFiniteValues) {
  const UqStatistic s = Describe({4.0, 1.0, NAN, 3.0, 2.0, 5.0});
  EXPECT_EQ(s.count, 5);
  EXPECT_DOUBLE_EQ(s.mean, 3.0);
  EXPECT_DOUBLE_EQ(s.std, std::sqrt(2.5));
  EXPECT_DOUBLE_EQ(s.p50, 3.0);
  EXPECT_DOUBLE_EQ(s.p05, 1.2);  // numpy.percentile([1..5], 5)
  EXPECT_DOUBLE_EQ(s.p95, 4.8);
}

}  // namespace
}  // namespace ringsim::inverse
