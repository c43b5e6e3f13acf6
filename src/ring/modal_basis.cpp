// Sampling the kept modes at the film columns and the quadrature of the
// modal forces (seed Eq. 9 with mass-normalised shapes: Q_j = ∫ q·φ_j ds).
#include "ringsim/ring/modal_basis.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace ringsim::ring {
namespace {

constexpr double kTwoPi = 2.0 * M_PI;

double Overlap(double lo, double hi, double a, double b) { return std::max(0.0, std::min(hi, b) - std::max(lo, a)); }

}  // namespace

Eigen::VectorXd ColumnLengths(const RingGeometry& g, double radius_m, const std::vector<double>& c) {
  const int n = static_cast<int>(c.size());
  if (n == 0) throw std::invalid_argument("ring modal basis: no columns");
  for (int k = 0; k < n; ++k)
    if (!std::isfinite(c[k]) || (k > 0 && !(c[k] > c[k - 1])))
      throw std::invalid_argument("ring modal basis: column angles must be finite and strictly increasing");
  if (!(c[n - 1] - c[0] < kTwoPi)) throw std::invalid_argument("ring modal basis: columns span more than one turn");
  Eigen::VectorXd len(n);
  for (int k = 0; k < n; ++k) {
    const double prev = k > 0 ? c[k - 1] : c[n - 1] - kTwoPi;
    const double next = k + 1 < n ? c[k + 1] : c[0] + kTwoPi;
    const double lo = 0.5 * (prev + c[k]), hi = 0.5 * (c[k] + next);
    double in_gap = 0.0;
    if (!g.closed)
      for (int m = -2; m <= 2; ++m)
        in_gap += Overlap(lo, hi, m * kTwoPi - 0.5 * g.gap_rad, m * kTwoPi + 0.5 * g.gap_rad);
    len(k) = radius_m * ((hi - lo) - in_gap);
  }
  return len;
}

ModalBasis::ModalBasis(const RingModes& modes, int in_plane, int out_of_plane, std::vector<double> columns_rad,
                       bool keep_rigid)
    : columns_(std::move(columns_rad)) {
  const FamilyModes& fi = modes.in_plane;
  const FamilyModes& fo = modes.out_of_plane;
  if (in_plane < 0 || in_plane > fi.flexible() || out_of_plane < 0 || out_of_plane > fo.flexible())
    throw std::invalid_argument("ring modal basis: asked for " + std::to_string(in_plane) + " in-plane and " +
                                std::to_string(out_of_plane) + " out-of-plane flexible modes; the model has " +
                                std::to_string(fi.flexible()) + " and " + std::to_string(fo.flexible()));
  length_ = ColumnLengths(modes.geometry, modes.section.radius_m, columns_);
  const int first_in = keep_rigid ? 0 : fi.rigid, first_out = keep_rigid ? 0 : fo.rigid;
  n_in_ = fi.rigid + in_plane - first_in;
  const int n_out = fo.rigid + out_of_plane - first_out;
  const int nc = columns();
  omega_.resize(n_in_ + n_out);
  w_.setZero(nc, n_in_);
  v_.setZero(nc, n_in_);
  u_.setZero(nc, n_out);
  b_.setZero(nc, n_out);
  for (int j = 0; j < n_in_; ++j) {
    omega_(j) = fi.OmegaRadS(first_in + j);
    const Eigen::VectorXd shape = fi.shapes.col(first_in + j);
    for (int k = 0; k < nc; ++k) {
      const FieldValue f = EvaluateField(modes.geometry, shape, columns_[k]);
      w_(k, j) = f.first;
      v_(k, j) = f.second;
    }
  }
  for (int j = 0; j < n_out; ++j) {
    omega_(n_in_ + j) = fo.OmegaRadS(first_out + j);
    const Eigen::VectorXd shape = fo.shapes.col(first_out + j);
    for (int k = 0; k < nc; ++k) {
      const FieldValue f = EvaluateField(modes.geometry, shape, columns_[k]);
      u_(k, j) = f.first;
      b_(k, j) = f.second;
    }
  }
  lw_ = length_.asDiagonal() * w_;
  lv_ = length_.asDiagonal() * v_;
  lu_ = length_.asDiagonal() * u_;
  lb_ = length_.asDiagonal() * b_;
}

void ModalBasis::Project(const Eigen::VectorXd& q_r, const Eigen::VectorXd& q_t, const Eigen::VectorXd& q_a,
                         const Eigen::VectorXd& m_t, Eigen::VectorXd* Q) const {
  const int n_out = size() - n_in_;
  auto in = Q->head(n_in_);
  auto out = Q->tail(n_out);
  in.setZero();
  out.setZero();
  if (q_r.size()) in.noalias() += lw_.transpose() * q_r;
  if (q_t.size()) in.noalias() += lv_.transpose() * q_t;
  if (q_a.size()) out.noalias() += lu_.transpose() * q_a;
  if (m_t.size()) out.noalias() += lb_.transpose() * m_t;
}

void ModalBasis::Reconstruct(const Eigen::VectorXd& zeta, Eigen::VectorXd* w, Eigen::VectorXd* v,
                             Eigen::VectorXd* u, Eigen::VectorXd* beta) const {
  const int n_out = size() - n_in_;
  if (w) w->noalias() = w_ * zeta.head(n_in_);
  if (v) v->noalias() = v_ * zeta.head(n_in_);
  if (u) u->noalias() = u_ * zeta.tail(n_out);
  if (beta) beta->noalias() = b_ * zeta.tail(n_out);
}

}  // namespace ringsim::ring
