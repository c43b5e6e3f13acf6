// Point sets in the unit cube and the Cholesky map (see inverse/sampling.hpp).
#include <Eigen/Cholesky>
#include <boost/random/sobol.hpp>
#include <random>

#include "ringsim/inverse/sampling.hpp"

namespace ringsim::inverse {

double UnitFromBits(unsigned long long bits) {
  constexpr double kUlp = 1.0 / 9007199254740992.0;  // 2⁻⁵³
  return (static_cast<double>(bits >> 11) + 0.5) * kUlp;
}

std::size_t UniformIndex(std::mt19937_64& rng, std::size_t n) {
  const unsigned long long limit = ~0ull - (~0ull % n);
  unsigned long long x;
  do x = rng();
  while (x >= limit);
  return static_cast<std::size_t>(x % n);
}

std::vector<std::vector<double>> UnitSamples(Sampler sampler, int n, int d, unsigned long seed) {
  std::vector<std::vector<double>> out(static_cast<std::size_t>(n), std::vector<double>(static_cast<std::size_t>(d)));
  std::mt19937_64 rng(seed);
  switch (sampler) {
    case Sampler::kMonteCarlo:
      for (auto& row : out)
        for (double& u : row) u = UnitFromBits(rng());
      break;
    case Sampler::kLatinHypercube:
      // Each column: stratum i of n holds exactly one point, at a uniform
      // position inside it; the strata are paired across columns by
      // independent Fisher–Yates permutations.
      for (int j = 0; j < d; ++j) {
        std::vector<int> strata(static_cast<std::size_t>(n));
        for (int i = 0; i < n; ++i) strata[static_cast<std::size_t>(i)] = i;
        for (std::size_t i = strata.size(); i > 1; --i) std::swap(strata[i - 1], strata[UniformIndex(rng, i)]);
        for (int i = 0; i < n; ++i)
          out[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)] =
              (strata[static_cast<std::size_t>(i)] + UnitFromBits(rng())) / n;
      }
      break;
    case Sampler::kSobol: {
      // A random digital shift (x XOR s_j) maps every elementary interval of
      // base 2 onto another, so (t, m, s)-nets stay nets (Dick & Pillichshammer
      // 2010, §4.4), and it moves the sequence's first point off the origin.
      boost::random::sobol sobol(static_cast<std::size_t>(d));
      std::vector<unsigned long long> shift(static_cast<std::size_t>(d));
      for (auto& s : shift) s = rng();
      // Boost's first vector is the sequence's point 1; point 0 is the
      // origin, and points 0 … 2^m − 1 together are the net, so it leads.
      for (std::size_t i = 0; i < out.size(); ++i)
        for (std::size_t j = 0; j < out[i].size(); ++j)
          out[i][j] = UnitFromBits((i == 0 ? 0ull : static_cast<unsigned long long>(sobol())) ^ shift[j]);
      break;
    }
  }
  return out;
}

bool CholeskyFactor(const Eigen::MatrixXd& covariance, Eigen::MatrixXd* lower) {
  if (covariance.rows() != covariance.cols() || !covariance.allFinite()) return false;
  if (!covariance.isApprox(covariance.transpose(), 1e-12)) return false;
  const Eigen::LLT<Eigen::MatrixXd> llt(covariance);
  if (llt.info() != Eigen::Success) return false;
  *lower = llt.matrixL();
  return true;
}

}  // namespace ringsim::inverse
