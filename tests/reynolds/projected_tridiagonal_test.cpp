// The direct complementarity steps of src/reynolds/projected_tridiagonal.hpp
// on tridiagonal M-matrix problems with a known solution.
#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "reynolds/projected_tridiagonal.hpp"

namespace ringsim::reynolds::detail {
namespace {

/// A diagonally dominant M-matrix (negative couplings) on rows [1, n−2],
/// rows 0 and n−1 unused (as the Reynolds solver's Dirichlet edges), and a
/// right-hand side for which x* solves the LCP: x* = lo with a positive
/// residual on `active` rows, J x* = r elsewhere.
struct Problem {
  std::vector<double> lower, diag, upper, rhs, lo, x_star;
};

Problem Make(int n, const std::vector<char>& active, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.2, 1.0);
  Problem p;
  p.lower.assign(n, 0.0);
  p.upper.assign(n, 0.0);
  p.diag.assign(n, 0.0);
  p.rhs.assign(n, 0.0);
  p.lo.assign(n, 0.0);
  p.x_star.assign(n, 0.0);
  for (int i = 1; i + 1 < n; ++i) {
    p.lower[i] = i > 1 ? -u(rng) : 0.0;
    p.upper[i] = i + 2 < n ? -u(rng) : 0.0;
    p.diag[i] = -p.lower[i] - p.upper[i] + 0.1 * u(rng);
    p.lo[i] = -u(rng);
    p.x_star[i] = active[i] ? p.lo[i] : p.lo[i] + u(rng);
  }
  for (int i = 1; i + 1 < n; ++i) {
    const double jx = p.diag[i] * p.x_star[i] + p.lower[i] * p.x_star[i - 1] + p.upper[i] * p.x_star[i + 1];
    p.rhs[i] = active[i] ? jx - u(rng) : jx;  // J x* − r > 0 where active
  }
  return p;
}

std::vector<char> Pattern(const char* s) {
  std::vector<char> a;
  for (; *s; ++s) a.push_back(*s == 'c' ? 1 : 0);
  return a;
}

TEST(ProjectedTridiagonal, SeveralBlocksSolvedExactlyWithOneSidedSegments) {
  // Cavitated blocks (c) with free runs between them, including blocks that
  // touch the edges and single nodes, as the Reynolds film shows near dead
  // centres. Splits follow reynolds1d.cpp's rule: after a block with active
  // nodes right of its split, the next block's first node.
  struct Case {
    const char* pattern;
    std::vector<int> splits;
    std::vector<char> free_left;  // per segment (0 and m unused)
  };
  const std::vector<Case> cases = {
      {".ccccccc............................c.", {3, 36}, {1, 0, 0}},
      {".c.......cccccccccc..........", {1, 13}, {1, 1, 0}},
      {"..cccc.........ccc.......ccccc...c..", {3, 15, 25, 33}, {1, 0, 0, 0, 0}},
      {".ccccc.............c.", {5, 19}, {1, 1, 0}},  // first block split at its last node
  };
  for (const auto& c : cases) {
    const auto active = Pattern(c.pattern);
    const int n = static_cast<int>(active.size());
    for (unsigned seed = 1; seed <= 5; ++seed) {
      Problem p = Make(n, active, seed);
      const int last = n - 2;
      std::vector<double> x(n, 0.0);
      auto diag = p.diag;
      auto rhs = p.rhs;
      SolveMultiSplitProjected(p.lower, diag, p.upper, rhs, p.lo, 1, last, c.splits, c.free_left,
                               static_cast<int>(c.splits.size()), x);
      for (int i = 1; i <= last; ++i)
        EXPECT_NEAR(x[i], p.x_star[i], 1e-12) << c.pattern << " seed " << seed << " node " << i;
    }
  }
}

TEST(ProjectedTridiagonal, OneBlockAgreesWithTheInterleavedSolve) {
  const auto active = Pattern("..........cccccccccccccc.........");
  const int n = static_cast<int>(active.size());
  Problem p = Make(n, active, 7);
  std::vector<double> x_multi(n, 0.0), x_split(n, 0.0);
  auto d1 = p.diag, r1 = p.rhs, d2 = p.diag, r2 = p.rhs;
  SolveMultiSplitProjected(p.lower, d1, p.upper, r1, p.lo, 1, n - 2, {15}, {0, 0}, 1, x_multi);
  SolveSplitProjected(p.lower, d2, p.upper, r2, p.lo, 1, n - 2, 15, x_split);
  for (int i = 1; i + 1 < n; ++i) {
    EXPECT_NEAR(x_multi[i], p.x_star[i], 1e-12) << i;
    EXPECT_NEAR(x_split[i], p.x_star[i], 1e-12) << i;
  }
}

/// y of the two-right-hand-side solves: the equality system with the
/// active rows (x* = lo) pinned at 0, by a plain elimination.
std::vector<double> PinnedSolve(const Problem& p, const std::vector<char>& active,
                                const std::vector<double>& rhs_b) {
  const int n = static_cast<int>(p.diag.size());
  std::vector<double> l(n), d(n), u(n), r(n), y(n, 0.0);
  for (int i = 1; i + 1 < n; ++i) {
    l[i] = active[i] ? 0.0 : p.lower[i];
    u[i] = active[i] ? 0.0 : p.upper[i];
    d[i] = active[i] ? 1.0 : p.diag[i];
    r[i] = active[i] ? 0.0 : rhs_b[i];
  }
  for (int i = 2; i + 1 < n; ++i) {  // Thomas, top down
    const double m = l[i] / d[i - 1];
    d[i] -= m * u[i - 1];
    r[i] -= m * r[i - 1];
  }
  for (int i = n - 2; i >= 1; --i) y[i] = (r[i] - (i + 2 < n ? u[i] * y[i + 1] : 0.0)) / d[i];
  return y;
}

TEST(ProjectedTridiagonal, SecondRightHandSideSolvedOnTheFreeRowsOfTheSetFound) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  {
    const auto active = Pattern("........cccccccccccc..............");
    const int n = static_cast<int>(active.size());
    const Problem p = Make(n, active, 3);
    std::vector<double> rhs_b(n, 0.0);
    for (int i = 1; i + 1 < n; ++i) rhs_b[i] = u(rng);
    const auto y_ref = PinnedSolve(p, active, rhs_b);
    std::vector<double> x(n, 0.0), y(n, 0.0);
    auto d = p.diag, r = p.rhs, rb = rhs_b;
    SolveSplitProjected2(p.lower, d, p.upper, r, rb, p.lo, 1, n - 2, 14, x, y);
    for (int i = 1; i + 1 < n; ++i) {
      EXPECT_NEAR(x[i], p.x_star[i], 1e-12) << i;
      EXPECT_NEAR(y[i], y_ref[i], 1e-12) << i;
    }
  }
  {
    const auto active = Pattern("..cccc.........ccc.......ccccc...c..");
    const int n = static_cast<int>(active.size());
    const Problem p = Make(n, active, 4);
    std::vector<double> rhs_b(n, 0.0);
    for (int i = 1; i + 1 < n; ++i) rhs_b[i] = u(rng);
    const auto y_ref = PinnedSolve(p, active, rhs_b);
    std::vector<double> x(n, 0.0), y(n, 0.0);
    auto d = p.diag, r = p.rhs, rb = rhs_b;
    SolveMultiSplitProjected2(p.lower, d, p.upper, r, rb, p.lo, 1, n - 2, {3, 15, 25, 33},
                              {1, 0, 0, 0, 0}, 4, x, y);
    for (int i = 1; i + 1 < n; ++i) {
      EXPECT_NEAR(x[i], p.x_star[i], 1e-12) << i;
      EXPECT_NEAR(y[i], y_ref[i], 1e-12) << i;
    }
  }
}

}  // namespace
}  // namespace ringsim::reynolds::detail
