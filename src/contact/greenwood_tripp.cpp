// Gaussian Greenwood–Tripp functions F_n(λ) = ∫_λ^∞ (s−λ)^n φ(s) ds
// (SPEC §5; Greenwood & Tripp 1970/71).
//
// n = 3/2, 5/2 have no elementary form (they are parabolic-cylinder functions
// U(n+½, λ)) and are called at every grid node of every Reynolds iteration,
// so they are read from piecewise Chebyshev tables of ln G_n(λ), G_n = F_n/φ,
// built once from an accurate quadrature. ln G_n is smooth and slowly varying
// on the whole line (≈ ln Γ(n+1) − (n+1) ln λ for λ ≫ 1, ≈ λ²/2 + n ln|λ| for
// λ ≪ −1), so an absolute error ε in it is a relative error ε in F_n,
// uniformly — including the tail where F_n spans 16 decades on [0, 8].
//
// n = 0, 1, 2: the exact closed forms. For λ > kClosedFormMax the closed
// forms of F_1 and F_2 lose ~λ² and ~λ⁴/2 ulps to cancellation (F_2: 1e-11
// relative at λ = 8, 3e-9 at λ = 20), so there the same functions come from
// the same ln G tables as the fractional ones (≤ 1e-14 relative).
#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

#include "gt_quadrature.hpp"
#include "ringsim/contact/contact.hpp"

namespace ringsim::contact {
namespace {

constexpr double kInvSqrt2Pi = 0.398942280401432677939946059934;  // 1/√(2π)

// Penetrations beyond this are clamped: keeps |λ|^n and λ² finite (λ = −∞
// would give ∞·0 = NaN in the closed forms).
constexpr double kMostNegative = -1e100;
// Closed forms of F_1, F_2 up to here (cancellation ≤ ~1e-13 relative).
constexpr double kClosedFormMax = 4.0;

double Phi(double lambda) { return kInvSqrt2Pi * std::exp(-0.5 * lambda * lambda); }

// Table layout: [kLo, kHi] in intervals of kWidth, kNodes Chebyshev
// coefficients each. Outside, asymptotic series take over (below).
constexpr double kLo = -12.0;
constexpr double kHi = 16.0;
constexpr double kWidth = 0.5;
constexpr int kIntervals = static_cast<int>((kHi - kLo) / kWidth);
constexpr int kNodes = 18;

enum Order { kOne = 0, kThreeHalves = 1, kTwo = 2, kFiveHalves = 3, kOrders = 4 };
constexpr double kOrderValue[kOrders] = {1.0, 1.5, 2.0, 2.5};

using Coefficients = std::array<double, kNodes>;

struct ChebTable {
  std::array<std::array<Coefficients, kIntervals>, kOrders> c{};
  ChebTable() {
    // Chebyshev interpolation at first-kind nodes (coefficients by the
    // discrete cosine sum); degree 17 over width 0.5 leaves ~1e-15.
    std::array<std::array<double, kNodes>, kOrders> f{};
    for (int i = 0; i < kIntervals; ++i) {
      const double a = kLo + i * kWidth;
      for (int j = 0; j < kNodes; ++j) {
        const double t = std::cos(std::numbers::pi * (j + 0.5) / kNodes);
        const detail::LogG g = detail::LogGQuadrature(a + 0.5 * kWidth * (t + 1.0));
        f[kOne][j] = g.n1;
        f[kThreeHalves][j] = g.n3_2;
        f[kTwo][j] = g.n2;
        f[kFiveHalves][j] = g.n5_2;
      }
      for (int n = 0; n < kOrders; ++n) {
        for (int k = 0; k < kNodes; ++k) {
          double s = 0.0;
          for (int j = 0; j < kNodes; ++j) {
            s += f[n][j] * std::cos(std::numbers::pi * k * (j + 0.5) / kNodes);
          }
          c[n][i][k] = (k == 0 ? 1.0 : 2.0) / kNodes * s;
        }
      }
    }
  }
};

const ChebTable& Table() {
  static const ChebTable table;  // built once (≈10 ms), thread-safe magic static
  return table;
}

double Clenshaw(const Coefficients& c, double t) {
  double b1 = 0.0, b2 = 0.0;
  for (int k = kNodes - 1; k >= 1; --k) {
    const double b0 = 2.0 * t * b1 - b2 + c[k];
    b2 = b1;
    b1 = b0;
  }
  return t * b1 - b2 + c[0];
}

// λ ≥ kHi: Watson's lemma on G_n = ∫ t^n e^{−λt} e^{−t²/2} dt gives
// G_n ~ Σ_k (−½)^k Γ(n+2k+1)/(k! λ^{n+2k+1}); at λ ≥ 16 the terms shrink by
// ≥ 30× each, so a dozen reach rounding level.
double UpperTail(double n, double lambda) {
  const double inv_l2 = 1.0 / (lambda * lambda);
  double term = std::tgamma(n + 1.0) / std::pow(lambda, n + 1.0);
  double sum = term;
  for (int k = 1; k < 16; ++k) {
    term *= -0.5 * (n + 2.0 * k - 1.0) * (n + 2.0 * k) * inv_l2 / k;
    sum += term;
    if (std::abs(term) < 1e-17 * sum) break;
  }
  return sum * Phi(lambda);  // underflows to +0 for λ ≳ 38.6, never negative
}

// λ < kLo: F_n(λ) = E[(s + a)^n], a = −λ > 12, up to a part of order φ(a):
// a^n Σ_k C(n, 2k) (2k−1)!! a^{−2k} (odd Gaussian moments vanish).
double LowerTail(double n, double lambda) {
  const double a = -lambda;
  const double inv_a2 = 1.0 / (a * a);
  double binom = 1.0, moment = 1.0, pow_a = 1.0, sum = 1.0;
  for (int k = 1; k < 12; ++k) {
    binom *= (n - 2.0 * k + 2.0) * (n - 2.0 * k + 1.0) / ((2.0 * k - 1.0) * (2.0 * k));
    moment *= 2.0 * k - 1.0;
    pow_a *= inv_a2;
    const double term = binom * moment * pow_a;
    sum += term;
    if (std::abs(term) < 1e-17 * sum) break;
  }
  return std::pow(a, n) * sum;
}

double FromTable(Order order, double lambda) {
  if (std::isnan(lambda)) return 0.0;  // never propagate NaN into the solver
  lambda = std::max(lambda, kMostNegative);
  const double n = kOrderValue[order];
  if (lambda >= kHi) return UpperTail(n, lambda);
  if (lambda < kLo) return LowerTail(n, lambda);
  int i = static_cast<int>((lambda - kLo) / kWidth);
  if (i >= kIntervals) i = kIntervals - 1;
  const double t = 2.0 * (lambda - (kLo + i * kWidth)) / kWidth - 1.0;
  const double log_g = Clenshaw(Table().c[order][i], t);
  return std::exp(log_g - 0.5 * lambda * lambda) * kInvSqrt2Pi;
}

}  // namespace

// F_0 = ½ erfc(λ/√2): the probability that an asperity is taller than λσ.
double GtF0(double lambda) {
  if (std::isnan(lambda)) return 0.0;
  return 0.5 * std::erfc(lambda / std::numbers::sqrt2);
}

// F_1 = φ(λ) − λ F_0 and F_2 = F_0 − λ F_1 = ½(1+λ²)erfc(λ/√2) − λφ(λ)
// (integration by parts: F_{n+1} = n F_{n−1} − λ F_n).
double GtF1(double lambda) {
  // NaN first, without an ordered comparison (FE_INVALID traps in debug builds).
  if (std::isnan(lambda) || lambda > kClosedFormMax) return FromTable(kOne, lambda);
  lambda = std::max(lambda, kMostNegative);
  return Phi(lambda) - lambda * GtF0(lambda);  // both terms > 0 for λ ≤ 0
}

double GtF2(double lambda) {
  if (std::isnan(lambda) || lambda > kClosedFormMax) return FromTable(kTwo, lambda);
  lambda = std::max(lambda, kMostNegative);
  return (1.0 + lambda * lambda) * GtF0(lambda) - lambda * Phi(lambda);
}

double GtF3_2(double lambda) { return FromTable(kThreeHalves, lambda); }
double GtF5_2(double lambda) { return FromTable(kFiveHalves, lambda); }

}  // namespace ringsim::contact
