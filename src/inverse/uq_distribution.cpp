// Input distributions of a UQ study: rules, inverse CDFs, CDFs (see inverse/uq.hpp).
#include <cmath>

#include "ringsim/inverse/sampling.hpp"
#include "ringsim/inverse/uq.hpp"

namespace ringsim::inverse {

namespace {

// ln x ~ N(μ, σ²) with the quantity's own mean m and standard deviation s:
// m = exp(μ + σ²/2), s² = m² (exp(σ²) − 1).
void LogParameters(double mean, double std, double* mu, double* sigma) {
  const double s2 = std::log1p((std / mean) * (std / mean));
  *sigma = std::sqrt(s2);
  *mu = std::log(mean) - 0.5 * s2;
}

bool Fail(std::string* why, const std::string& text) {
  if (why) *why = text;
  return false;
}

}  // namespace

bool Distribution::IsValid(std::string* why) const {
  if (!std::isfinite(a) || !std::isfinite(b) || !std::isfinite(c)) return Fail(why, "parameters must be finite");
  switch (kind) {
    case DistributionKind::kNormal:
      if (!(b > 0.0)) return Fail(why, "std must be > 0");
      break;
    case DistributionKind::kLognormal:
      if (!(a > 0.0)) return Fail(why, "a lognormal mean must be > 0");
      if (!(b > 0.0)) return Fail(why, "std must be > 0");
      break;
    case DistributionKind::kUniform:
      if (!(a < b)) return Fail(why, "lower must be below upper");
      break;
    case DistributionKind::kTriangular:
      if (!(a < c)) return Fail(why, "lower must be below upper");
      if (!(a <= b && b <= c)) return Fail(why, "mode must be in [lower, upper]");
      break;
  }
  return true;
}

double Distribution::Quantile(double u) const {
  switch (kind) {
    case DistributionKind::kNormal:
      return a + b * NormalQuantile(u);
    case DistributionKind::kLognormal: {
      double mu, sigma;
      LogParameters(a, b, &mu, &sigma);
      return std::exp(mu + sigma * NormalQuantile(u));
    }
    case DistributionKind::kUniform:
      return a + (b - a) * u;
    case DistributionKind::kTriangular: {
      // F(mode) = (b − a)/(c − a) splits the two quadratic branches of the CDF.
      const double f_mode = (b - a) / (c - a);
      return u < f_mode ? a + std::sqrt(u * (c - a) * (b - a)) : c - std::sqrt((1.0 - u) * (c - a) * (c - b));
    }
  }
  return std::nan("");
}

double Distribution::Cdf(double x) const {
  switch (kind) {
    case DistributionKind::kNormal:
      return NormalCdf((x - a) / b);
    case DistributionKind::kLognormal: {
      if (!(x > 0.0)) return 0.0;
      double mu, sigma;
      LogParameters(a, b, &mu, &sigma);
      return NormalCdf((std::log(x) - mu) / sigma);
    }
    case DistributionKind::kUniform:
      return x <= a ? 0.0 : x >= b ? 1.0 : (x - a) / (b - a);
    case DistributionKind::kTriangular:
      if (x <= a) return 0.0;
      if (x >= c) return 1.0;
      return x <= b ? (x - a) * (x - a) / ((c - a) * (b - a)) : 1.0 - (c - x) * (c - x) / ((c - a) * (c - b));
  }
  return std::nan("");
}

double Distribution::Mean() const {
  switch (kind) {
    case DistributionKind::kNormal:
    case DistributionKind::kLognormal:
      return a;
    case DistributionKind::kUniform:
      return 0.5 * (a + b);
    case DistributionKind::kTriangular:
      return (a + b + c) / 3.0;
  }
  return std::nan("");
}

}  // namespace ringsim::inverse
