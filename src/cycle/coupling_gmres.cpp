// GMRES without restart for the elastic coupling's Jacobian-free Newton
// step (coupling_gmres.hpp).
#include "coupling_gmres.hpp"

#include <cmath>
#include <vector>

namespace ringsim::cycle {

namespace {

/// x = V_k y with H_k y = g_k (upper triangular after the rotations).
Eigen::VectorXd Combine(const std::vector<Eigen::VectorXd>& v, const Eigen::MatrixXd& h, const Eigen::VectorXd& g,
                        int k) {
  Eigen::VectorXd x = Eigen::VectorXd::Zero(v.front().size());
  if (k == 0) return x;
  const Eigen::VectorXd y = h.topLeftCorner(k, k).triangularView<Eigen::Upper>().solve(g.head(k));
  for (int i = 0; i < k; ++i) x += y(i) * v[i];
  return x;
}

}  // namespace

GmresResult SolveGmres(const std::function<bool(const Eigen::VectorXd& v, Eigen::VectorXd& av)>& apply,
                       const Eigen::VectorXd& b, double relative_tolerance, int max_iterations) {
  GmresResult r;
  r.x = Eigen::VectorXd::Zero(b.size());
  const double beta = b.norm();
  if (!(beta > 0.0) || max_iterations < 1) {
    r.relative_residual = 0.0;
    return r;
  }
  const int m = max_iterations;
  std::vector<Eigen::VectorXd> v;
  v.reserve(m + 1);
  v.push_back(b / beta);
  Eigen::MatrixXd h = Eigen::MatrixXd::Zero(m + 1, m);
  Eigen::VectorXd g = Eigen::VectorXd::Zero(m + 1), cs = Eigen::VectorXd::Zero(m), sn = Eigen::VectorXd::Zero(m);
  g(0) = beta;
  int k = 0;  // columns of H done
  Eigen::VectorXd w(b.size());
  while (k < m) {
    if (!apply(v[k], w)) {
      r.failed = true;
      break;
    }
    ++r.iterations;
    // Modified Gram–Schmidt against the basis so far.
    for (int i = 0; i <= k; ++i) {
      h(i, k) = v[i].dot(w);
      w -= h(i, k) * v[i];
    }
    h(k + 1, k) = w.norm();
    // The earlier rotations on the new column, then the one that zeroes
    // its subdiagonal entry.
    for (int i = 0; i < k; ++i) {
      const double t = cs(i) * h(i, k) + sn(i) * h(i + 1, k);
      h(i + 1, k) = -sn(i) * h(i, k) + cs(i) * h(i + 1, k);
      h(i, k) = t;
    }
    const double rho = std::hypot(h(k, k), h(k + 1, k));
    if (!(rho > 0.0)) break;  // A v_k = 0 within the space: nothing more to gain
    cs(k) = h(k, k) / rho;
    sn(k) = h(k + 1, k) / rho;
    h(k, k) = rho;
    h(k + 1, k) = 0.0;
    g(k + 1) = -sn(k) * g(k);
    g(k) *= cs(k);
    ++k;
    r.relative_residual = std::abs(g(k)) / beta;
    if (r.relative_residual <= relative_tolerance) break;
    const double next_norm = w.norm();
    if (!(next_norm > 1e-14 * beta)) break;  // lucky breakdown: the solution is in the space
    v.push_back(w / next_norm);
  }
  r.x = Combine(v, h, g, k);
  return r;
}

}  // namespace ringsim::cycle
