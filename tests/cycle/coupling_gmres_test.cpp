// The elastic coupling's GMRES (src/cycle/coupling_gmres.hpp), on dense
// matrices where the answers are known:
//  (a) a nonsymmetric, well-conditioned system is solved to the tolerance
//      and agrees with a dense LU solve;
//  (b) after k products the iterate minimises ‖b − A x‖₂ over the Krylov
//      space span{b, Ab, …, A^{k−1} b} (the defining property, checked
//      against a least-squares fit on that space);
//  (c) A = −I (the coupling's preconditioned operator near its ideal) takes
//      one product; a zero right side takes none;
//  (d) an operator that fails stops the iteration with failed set and the
//      last good iterate.
#include <gtest/gtest.h>

#include <functional>
#include <random>

#include "cycle/coupling_gmres.hpp"

namespace ringsim::cycle {
namespace {

Eigen::MatrixXd TestMatrix(int n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Eigen::MatrixXd a(n, n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) a(i, j) = 0.3 * u(rng) / std::sqrt(static_cast<double>(n));
  a.diagonal().array() += 2.0;  // eigenvalues clustered around 2: a few dozen products
  return a;
}

Eigen::VectorXd TestVector(int n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Eigen::VectorXd b(n);
  for (int i = 0; i < n; ++i) b(i) = u(rng);
  return b;
}

/// v ↦ a v, always available.
std::function<bool(const Eigen::VectorXd&, Eigen::VectorXd&)> Product(const Eigen::MatrixXd& a) {
  return [&a](const Eigen::VectorXd& v, Eigen::VectorXd& av) {
    av = a * v;
    return true;
  };
}

TEST(CouplingGmres, SolvesNonsymmetricSystemAsLu) {
  const int n = 40;
  const Eigen::MatrixXd a = TestMatrix(n, 3);
  const Eigen::VectorXd b = TestVector(n, 4);
  const GmresResult r = SolveGmres(Product(a), b, 1e-12, n);
  EXPECT_FALSE(r.failed);
  EXPECT_LE(r.relative_residual, 1e-12);
  EXPECT_LT(r.iterations, n);  // clustered spectrum: well before n products
  const Eigen::VectorXd exact = a.partialPivLu().solve(b);
  EXPECT_LE((r.x - exact).norm(), 1e-10 * exact.norm());
  // Its own residual estimate is the true one.
  EXPECT_NEAR((b - a * r.x).norm() / b.norm(), r.relative_residual, 1e-13);
}

TEST(CouplingGmres, IterateMinimisesResidualOverKrylovSpace) {
  const int n = 25, k = 4;
  const Eigen::MatrixXd a = TestMatrix(n, 7);
  const Eigen::VectorXd b = TestVector(n, 8);
  const GmresResult r = SolveGmres(Product(a), b, 1e-300, k);
  ASSERT_EQ(r.iterations, k);
  Eigen::MatrixXd krylov(n, k);
  krylov.col(0) = b;
  for (int j = 1; j < k; ++j) krylov.col(j) = a * krylov.col(j - 1);
  const Eigen::VectorXd y = (a * krylov).colPivHouseholderQr().solve(b);
  const double best = (b - a * krylov * y).norm();
  EXPECT_NEAR((b - a * r.x).norm(), best, 1e-12 * b.norm());
  EXPECT_GT(best, 1e-6 * b.norm());  // not converged yet: the property is not trivially met
}

TEST(CouplingGmres, NegativeIdentityTakesOneProductAndZeroSideNone) {
  const Eigen::VectorXd b = TestVector(10, 1);
  int products = 0;
  auto minus = [&](const Eigen::VectorXd& v, Eigen::VectorXd& av) {
    ++products;
    av = -v;
    return true;
  };
  const GmresResult r = SolveGmres(minus, b, 1e-10, 20);
  EXPECT_EQ(r.iterations, 1);
  EXPECT_EQ(products, 1);
  EXPECT_LE((r.x + b).norm(), 1e-14 * b.norm());
  const GmresResult zero = SolveGmres(minus, Eigen::VectorXd::Zero(10), 1e-10, 20);
  EXPECT_EQ(zero.iterations, 0);
  EXPECT_EQ(zero.x.norm(), 0.0);
}

TEST(CouplingGmres, FailingOperatorKeepsLastGoodIterate) {
  const int n = 20;
  const Eigen::MatrixXd a = TestMatrix(n, 11);
  const Eigen::VectorXd b = TestVector(n, 12);
  int calls = 0;
  const GmresResult r = SolveGmres(
      [&](const Eigen::VectorXd& v, Eigen::VectorXd& av) {
        if (++calls > 3) return false;
        av = a * v;
        return true;
      },
      b, 1e-12, n);
  EXPECT_TRUE(r.failed);
  EXPECT_EQ(r.iterations, 3);
  const GmresResult three = SolveGmres(Product(a), b, 1e-300, 3);
  EXPECT_LE((r.x - three.x).norm(), 1e-14 * three.x.norm());
  EXPECT_LT((b - a * r.x).norm(), b.norm());
}

}  // namespace
}  // namespace ringsim::cycle
