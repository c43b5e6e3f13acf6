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

/// The residual shapes of the in-plane modes [first_truncated, size) at the
/// columns (modal_basis.hpp): w and v shapes (v of the same radial load),
/// and their compliances λ_r, dominant first.
void ResidualShapes(const RingModes& modes, int first_truncated, const std::vector<double>& columns,
                    const Eigen::VectorXd& length, Eigen::MatrixXd* psi_w, Eigen::MatrixXd* psi_v,
                    Eigen::VectorXd* lambda) {
  const FamilyModes& f = modes.in_plane;
  Eigen::MatrixXd w, v;
  SampleShapes(modes, f, first_truncated, f.size(), columns, &w, &v);
  const Eigen::VectorXd inv_omega2 = f.omega2.tail(f.size() - first_truncated).cwiseInverse();
  const Eigen::MatrixXd r_ww = w * inv_omega2.asDiagonal() * w.transpose();  // R_kl
  const Eigen::MatrixXd r_vw = v * inv_omega2.asDiagonal() * w.transpose();
  const Eigen::VectorXd root = length.cwiseSqrt();
  const Eigen::MatrixXd weighted = root.asDiagonal() * r_ww * root.asDiagonal();
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(weighted);
  if (eig.info() != Eigen::Success) throw std::invalid_argument("ring modal basis: residual flexibility eigen solve failed");
  const Eigen::VectorXd& values = eig.eigenvalues();  // ascending
  const int nc = static_cast<int>(columns.size());
  const double largest = values.size() > 0 ? values(nc - 1) : 0.0;
  int kept = 0;
  while (kept < nc && largest > 0.0 && values(nc - 1 - kept) >= kResidualShapeTolerance * largest) ++kept;
  psi_w->resize(nc, kept);
  psi_v->resize(nc, kept);
  lambda->resize(kept);
  for (int r = 0; r < kept; ++r) {
    const int e = nc - 1 - r;
    const Eigen::VectorXd sv = root.cwiseProduct(eig.eigenvectors().col(e));
    (*lambda)(r) = values(e);
    psi_w->col(r) = r_ww * sv / values(e);
    psi_v->col(r) = r_vw * sv / values(e);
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
  const int kept_in = fi.rigid + in_plane - first_in;
  const int n_out = fo.rigid + out_of_plane - first_out;
  Eigen::MatrixXd w_kept, v_kept, psi_w, psi_v;
  Eigen::VectorXd lambda;
  SampleShapes(modes, fi, first_in, first_in + kept_in, columns_, &w_kept, &v_kept);
  if (static_correction && fi.rigid + in_plane < fi.size())
    ResidualShapes(modes, fi.rigid + in_plane, columns_, length_, &psi_w, &psi_v, &lambda);
  n_residual_ = static_cast<int>(lambda.size());
  n_in_ = kept_in + n_residual_;
  const int nc = columns();
  omega_.resize(n_in_ + n_out);
  quasi_static_.assign(n_in_ + n_out, 0);
  w_.resize(nc, n_in_);
  v_.resize(nc, n_in_);
  w_.leftCols(kept_in) = w_kept;
  v_.leftCols(kept_in) = v_kept;
  for (int j = 0; j < kept_in; ++j) omega_(j) = fi.OmegaRadS(first_in + j);
  for (int r = 0; r < n_residual_; ++r) {
    w_.col(kept_in + r) = psi_w.col(r);
    v_.col(kept_in + r) = psi_v.col(r);
    omega_(kept_in + r) = 1.0 / std::sqrt(lambda(r));
    quasi_static_[kept_in + r] = 1;
  }
  SampleShapes(modes, fo, first_out, first_out + n_out, columns_, &u_, &b_);
  for (int j = 0; j < n_out; ++j) omega_(n_in_ + j) = fo.OmegaRadS(first_out + j);
  lw_ = length_.asDiagonal() * w_;
  lv_ = length_.asDiagonal() * v_;
  // The residual shapes answer radial loads only (their v is the radial
  // load's): a tangential load projects on the kept modes alone.
  lv_.rightCols(n_residual_).setZero();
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
