#pragma once
// The pure functions under a UQ study (docs/theory.md, "Uncertainty
// propagation"): the standard normal CDF and its inverse, point sets in the
// unit cube (Monte Carlo, Latin hypercube, Sobol'), the Cholesky map of a
// covariance, percentiles, and the Sobol' index estimators with their
// bootstrap. No simulation here: tests check them on analytic functions.
#include <Eigen/Core>
#include <random>
#include <vector>

#include "ringsim/inverse/uq.hpp"

namespace ringsim::inverse {

/// Φ(x) = ½ erfc(−x/√2).
double NormalCdf(double x);
/// Φ⁻¹(p) for p ∈ (0, 1), to a few ulp: Acklam's rational approximation
/// (relative error < 1.2e-9) refined by one Halley step on Φ(x) − p with
/// std::erfc (the step's error is cubic in the start's). ±∞ at 0 and 1.
double NormalQuantile(double p);

/// Uniform [0, 1) from one 64-bit draw: the top 53 bits, centred in their
/// cell, so never exactly 0 (inverse CDFs stay finite). Portable, unlike
/// std::uniform_real_distribution whose algorithm the library chooses.
double UnitFromBits(unsigned long long bits);
/// A uniform index in [0, n), n ≥ 1, by rejection: unbiased and, unlike
/// std::uniform_int_distribution, the same sequence on every library.
std::size_t UniformIndex(std::mt19937_64& rng, std::size_t n);

/// n points in (0, 1)^d, row-major (points[i][j]), from `seed`:
///  Monte Carlo: mt19937_64 draws;
///  Latin hypercube: per dimension a random permutation of the n strata
///    and a uniform position in each (McKay, Beckman & Conover 1979);
///  Sobol': Boost's sobol (Joe–Kuo direction numbers) with a seeded random
///    digital shift (XOR per dimension), which keeps its net structure.
std::vector<std::vector<double>> UnitSamples(Sampler sampler, int n, int d, unsigned long seed);

/// The lower Cholesky factor of `covariance`; false when it is not
/// symmetric positive definite.
bool CholeskyFactor(const Eigen::MatrixXd& covariance, Eigen::MatrixXd* lower);

/// The p-quantile (p ∈ [0, 1]) of sorted values, linear between order
/// statistics (Hyndman & Fan 1996, definition 7, numpy's default).
double SortedPercentile(const std::vector<double>& sorted, double p);
/// count, mean, sample std (n − 1) and P5/P50/P95 of the finite values.
UqStatistic Describe(const std::vector<double>& values);

/// Sobol' indices of one output from Saltelli's design: f_A, f_B (N values
/// each) and f_AB[i] (N values per input). NaN marks a failed run; a row is
/// used only when A, B and every A_B^(i) succeeded. First order by Saltelli
/// et al. (2010) S_i = mean((f_B − f̄) (f_ABi − f_A)) / V (f̄ the mean of
/// f_A and f_B: centring leaves the expectation and lowers the variance),
/// total by Jansen (1999)
/// S_Ti = mean((f_A − f_ABi)²) / (2V), V the variance of f_A and f_B
/// together. Intervals: `bootstrap` resamples of the rows (mt19937_64 from
/// `seed`), percentile interval at `confidence`.
std::vector<SobolIndex> EstimateSobolIndices(const std::vector<double>& f_A, const std::vector<double>& f_B,
                                             const std::vector<std::vector<double>>& f_AB, int bootstrap,
                                             double confidence, unsigned long seed);

}  // namespace ringsim::inverse
