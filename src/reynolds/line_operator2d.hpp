#pragma once
// Private to the reynolds module: the 5-point operator on the unknowns of
// the 2D solvers and the scratch of its x-line preconditioned BiCGSTAB
// (line_krylov2d.hpp), shared by the Swift–Stieber and JFO steps.
#include <Eigen/Core>
#include <vector>

namespace ringsim::reynolds::detail {

/// A 5-point operator on the unknowns of Reynolds2DWorkspace::Impl (x fastest:
/// the unknowns of one x-line are contiguous, nb_w[r] = r − 1 when it
/// exists). Row r: c[r] x_r + w[r] x_W + e[r] x_E + s[r] x_S + n[r] x_N over
/// the neighbours that are unknowns (nb_* ≥ 0); a coefficient of 0 decouples.
/// Contract: the coefficient of an absent neighbour (nb_* < 0) is 0, so the
/// line solver uses the arrays as they are (no copy per operator).
struct LineOperator2D {
  int size = 0;
  const int *nb_w = nullptr, *nb_e = nullptr, *nb_s = nullptr, *nb_n = nullptr;
  const double *c = nullptr, *w = nullptr, *e = nullptr, *s = nullptr, *n = nullptr;
};

/// Thomas factors of the x-line blocks and the BiCGSTAB vectors (kept so
/// that repeated steps do not allocate).
struct LineKrylovScratch {
  std::vector<double> inv, cp;  ///< Thomas: 1/pivot and the eliminated super-diagonal
  /// The pattern (built once per scratch: its numbering is fixed for the
  /// life of the workspace that holds both): S/N neighbours with an absent
  /// one as the row itself (coefficient 0), so that the product has no
  /// branches, and the x-lines as [line_begin[l], line_begin[l + 1]).
  std::vector<int> nb_s, nb_n, line_begin;
  int pattern_size = -1;    ///< op.size the pattern was built for (−1: none)
  bool pattern_ok = false;  ///< the rows have the x-line layout
  bool factored = false;  ///< the factors above are those of the last operator
  Eigen::VectorXd r, rhat, p, v, y, z, t, sv;
};

}  // namespace ringsim::reynolds::detail
