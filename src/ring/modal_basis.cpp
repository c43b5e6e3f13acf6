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

namespace {

/// Columns × modes of the family's shapes [first, last) at the columns: the
/// first and second field (w, v in plane; u, β out of plane).
void SampleShapes(const RingModes& modes, const FamilyModes& f, int first, int last,
                  const std::vector<double>& columns, Eigen::MatrixXd* a, Eigen::MatrixXd* b) {
  const int nc = static_cast<int>(columns.size());
  a->setZero(nc, last - first);
  b->setZero(nc, last - first);
  for (int j = first; j < last; ++j) {
    const Eigen::VectorXd shape = f.shapes.col(j);
    for (int k = 0; k < nc; ++k) {
      const FieldValue v = EvaluateField(modes.geometry, shape, columns[k]);
      (*a)(k, j - first) = v.first;
      (*b)(k, j - first) = v.second;
    }
  }
}

/// The residual shapes of the family's modes [first_truncated, size) at the
/// columns (modal_basis.hpp) under the load of its `primary` field (0: the
/// first, w or u; 1: the second, β): both fields' shapes (the other field's
/// answer to that load), and their compliances λ_r, dominant first.
void ResidualShapes(const RingModes& modes, const FamilyModes& f, int first_truncated, int primary,
                    const std::vector<double>& columns, const Eigen::VectorXd& length, Eigen::MatrixXd* psi_a,
                    Eigen::MatrixXd* psi_b, Eigen::VectorXd* lambda) {
  Eigen::MatrixXd a, b;
  SampleShapes(modes, f, first_truncated, f.size(), columns, &a, &b);
  const Eigen::MatrixXd& loaded = primary == 0 ? a : b;
  const Eigen::VectorXd inv_omega2 = f.omega2.tail(f.size() - first_truncated).cwiseInverse();
  const Eigen::MatrixXd r_a = a * inv_omega2.asDiagonal() * loaded.transpose();  // R_kl of each field
  const Eigen::MatrixXd r_b = b * inv_omega2.asDiagonal() * loaded.transpose();
  const Eigen::MatrixXd& r_loaded = primary == 0 ? r_a : r_b;
  const Eigen::VectorXd root = length.cwiseSqrt();
  const Eigen::MatrixXd weighted = root.asDiagonal() * r_loaded * root.asDiagonal();
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(weighted);
  if (eig.info() != Eigen::Success) throw std::invalid_argument("ring modal basis: residual flexibility eigen solve failed");
  const Eigen::VectorXd& values = eig.eigenvalues();  // ascending
  const int nc = static_cast<int>(columns.size());
  const double largest = values(nc - 1);
  int kept = 0;
  while (kept < nc && largest > 0.0 && values(nc - 1 - kept) >= kResidualShapeTolerance * largest) ++kept;
  psi_a->resize(nc, kept);
  psi_b->resize(nc, kept);
  lambda->resize(kept);
  for (int r = 0; r < kept; ++r) {
    const int e = nc - 1 - r;
    const Eigen::VectorXd sv = root.cwiseProduct(eig.eigenvectors().col(e));
    (*lambda)(r) = values(e);
    psi_a->col(r) = r_a * sv / values(e);
    psi_b->col(r) = r_b * sv / values(e);
  }
}

}  // namespace

ModalBasis::ModalBasis(const RingModes& modes, int in_plane, int out_of_plane, std::vector<double> columns_rad,
                       bool keep_rigid, bool static_correction)
    : columns_(std::move(columns_rad)) {
  const FamilyModes& fi = modes.in_plane;
  const FamilyModes& fo = modes.out_of_plane;
  if (in_plane < 0 || in_plane > fi.flexible() || out_of_plane < 0 || out_of_plane > fo.flexible())
    throw std::invalid_argument("ring modal basis: asked for " + std::to_string(in_plane) + " in-plane and " +
                                std::to_string(out_of_plane) + " out-of-plane flexible modes; the model has " +
                                std::to_string(fi.flexible()) + " and " + std::to_string(fo.flexible()));
  length_ = ColumnLengths(modes.geometry, modes.section.radius_m, columns_);
  const int first_in = keep_rigid ? 0 : fi.rigid, first_out = keep_rigid ? 0 : fo.rigid;
  const int kept_in = fi.rigid + in_plane - first_in, kept_out = fo.rigid + out_of_plane - first_out;
  // Kept shapes, then (static correction) the residual shapes of the modes
  // not kept: under radial loads in plane (w), twisting moments out of
  // plane (β), the loads the coupling applies. A family without kept modes
  // is not coupled and gets none.
  Eigen::MatrixXd w_kept, v_kept, u_kept, b_kept, res_w, res_v, res_u, res_b;
  Eigen::VectorXd lambda_in, lambda_out;
  SampleShapes(modes, fi, first_in, first_in + kept_in, columns_, &w_kept, &v_kept);
  SampleShapes(modes, fo, first_out, first_out + kept_out, columns_, &u_kept, &b_kept);
  if (static_correction && in_plane > 0 && fi.rigid + in_plane < fi.size())
    ResidualShapes(modes, fi, fi.rigid + in_plane, 0, columns_, length_, &res_w, &res_v, &lambda_in);
  if (static_correction && out_of_plane > 0 && fo.rigid + out_of_plane < fo.size())
    ResidualShapes(modes, fo, fo.rigid + out_of_plane, 1, columns_, length_, &res_u, &res_b, &lambda_out);
  const int res_in = static_cast<int>(lambda_in.size()), res_out = static_cast<int>(lambda_out.size());
  n_residual_ = res_in + res_out;
  n_in_ = kept_in + res_in;
  const int n_out = kept_out + res_out;
  const int nc = columns();
  omega_.resize(n_in_ + n_out);
  quasi_static_.assign(n_in_ + n_out, 0);
  w_.resize(nc, n_in_);
  v_.resize(nc, n_in_);
  u_.resize(nc, n_out);
  b_.resize(nc, n_out);
  w_.leftCols(kept_in) = w_kept;
  v_.leftCols(kept_in) = v_kept;
  u_.leftCols(kept_out) = u_kept;
  b_.leftCols(kept_out) = b_kept;
  if (res_in > 0) w_.rightCols(res_in) = res_w, v_.rightCols(res_in) = res_v;
  if (res_out > 0) u_.rightCols(res_out) = res_u, b_.rightCols(res_out) = res_b;
  for (int j = 0; j < kept_in; ++j) omega_(j) = fi.OmegaRadS(first_in + j);
  for (int j = 0; j < kept_out; ++j) omega_(n_in_ + j) = fo.OmegaRadS(first_out + j);
  for (int r = 0; r < res_in; ++r) {
    omega_(kept_in + r) = 1.0 / std::sqrt(lambda_in(r));
    quasi_static_[kept_in + r] = 1;
  }
  for (int r = 0; r < res_out; ++r) {
    omega_(n_in_ + kept_out + r) = 1.0 / std::sqrt(lambda_out(r));
    quasi_static_[n_in_ + kept_out + r] = 1;
  }
  lw_ = length_.asDiagonal() * w_;
  lv_ = length_.asDiagonal() * v_;
  lu_ = length_.asDiagonal() * u_;
  lb_ = length_.asDiagonal() * b_;
  // The residual shapes answer their family's coupled load only (the other
  // field is that load's answer): tangential and axial loads project on the
  // kept modes alone.
  lv_.rightCols(res_in).setZero();
  lu_.rightCols(res_out).setZero();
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
