#pragma once
// The kept modes sampled at the film grid's circumferential columns: the
// bridge between the ring and a conjunction (seed Eqs. 8–10, SPEC §6).
//   Project:     Q_j = Σ_k ℓ_k [q_r w_j + q_t v_j + q_a u_j + m β_j](φ_k)
//   Reconstruct: w(φ_k) = Σ_j ζ_j w_j(φ_k), likewise v, u, β.
// ℓ_k is the neutral-axis arc length R·|cell_k ∩ ring| of column k (cells
// end halfway between neighbouring columns, periodically), so columns in the
// gap carry no load and the gap's share of a cell is left out. Loads are per
// unit length of the neutral axis (radius R); a load per unit length of the
// running face (radius D/2) is multiplied by (D/2)/R first.
// Modal coordinates ζ are those of mass-normalised shapes (kg^½·m). In-plane
// modes come first, then out-of-plane; each family in ascending frequency.
//
// Static correction (mode acceleration; docs/theory.md, "Static correction
// of the truncated modes"): the flexible modes not kept still answer a
// load, quasi-statically (their ω lies far above what the cycle excites).
// In plane, under the radial load q_r:
//   w_res(φ_k) = Σ_l R_kl ℓ_l q_r(φ_l),  R_kl = Σ_{t not kept} w_t(φ_k) w_t(φ_l) / ω_t²;
// out of plane likewise with β and the twisting moment m. The ℓ-weighted R
// is symmetric positive semi-definite: L^½ R L^½ = V Λ Vᵀ. Its dominant
// eigenpairs give residual shapes ψ_r = R L^½ v_r / λ_r (= L^-½ v_r on the
// ring), ℓ-orthonormal, with w_res = Σ_r ψ_r λ_r ψ_rᵀ L q_r: each is a
// quasi-static "mode" of compliance λ_r. They follow their family's kept
// modes (in_plane_count() includes the in-plane ones; quasi_static() marks
// them) with ω = 1/√λ_r, so that ζ = Q/ω² and every formula for the modes
// holds; that ω is no frequency. Their other field (v, u) is the answer to
// that load; tangential and axial loads do not project on them.
#include <Eigen/Dense>
#include <vector>

#include "ringsim/ring/modes.hpp"

namespace ringsim::ring {

class ModalBasis {
 public:
  /// Keeps the lowest `in_plane` and `out_of_plane` flexible modes (and the
  /// rigid-body modes when `keep_rigid`), sampled at `columns_rad` (angles
  /// from the gap centre, strictly increasing, within one turn).
  /// Throws std::invalid_argument for counts beyond the model or bad columns.
  /// With `static_correction`, the residual shapes of each coupled family's
  /// modes not kept follow its kept modes (see above).
  ModalBasis(const RingModes& modes, int in_plane, int out_of_plane, std::vector<double> columns_rad,
             bool keep_rigid = false, bool static_correction = false);

  int size() const { return static_cast<int>(omega_.size()); }
  int in_plane_count() const { return n_in_; }  ///< kept in-plane modes plus residual shapes
  int residual_shapes() const { return n_residual_; }
  /// Per entry of size(): 1 for a residual shape (always quasi-static).
  const std::vector<char>& quasi_static() const { return quasi_static_; }
  int columns() const { return static_cast<int>(columns_.size()); }
  const std::vector<double>& columns_rad() const { return columns_; }
  const Eigen::VectorXd& omega_rad_s() const { return omega_; }     ///< kept modes' ω [rad/s]
  const Eigen::VectorXd& column_length_m() const { return length_; }  ///< ℓ_k [m]
  ModeFamily family(int j) const { return j < n_in_ ? ModeFamily::kInPlane : ModeFamily::kOutOfPlane; }

  /// Modal forces of loads sampled at the columns: q_r, q_t, q_a [N/m] and
  /// the twisting moment m [N·m/m]; an empty vector is a zero load. `Q` must
  /// have size(); no allocation.
  void Project(const Eigen::VectorXd& q_r, const Eigen::VectorXd& q_t, const Eigen::VectorXd& q_a,
               const Eigen::VectorXd& m_t, Eigen::VectorXd* Q) const;
  /// Fields at the columns from modal coordinates; null outputs are skipped;
  /// each non-null output must have columns() entries. No allocation.
  void Reconstruct(const Eigen::VectorXd& zeta, Eigen::VectorXd* w, Eigen::VectorXd* v, Eigen::VectorXd* u,
                   Eigen::VectorXd* beta) const;

  /// Sampled shapes, columns × modes of the family (w, v: in plane; u, β: out).
  const Eigen::MatrixXd& w() const { return w_; }
  const Eigen::MatrixXd& v() const { return v_; }
  const Eigen::MatrixXd& u() const { return u_; }
  const Eigen::MatrixXd& beta() const { return b_; }

 private:
  std::vector<double> columns_;
  Eigen::VectorXd omega_, length_;
  int n_in_ = 0, n_residual_ = 0;
  std::vector<char> quasi_static_;
  Eigen::MatrixXd w_, v_, u_, b_;      // shapes at the columns
  Eigen::MatrixXd lw_, lv_, lu_, lb_;  // the same times ℓ_k (for Project)
};

/// Residual shapes kept: eigenvalues λ_r ≥ kResidualShapeTolerance · λ_max
/// of the ℓ-weighted residual flexibility (ModalBasis) [-].
inline constexpr double kResidualShapeTolerance = 1e-3;

/// ℓ_k for `columns_rad` on the arc of `g` at radius R (see ModalBasis).
Eigen::VectorXd ColumnLengths(const RingGeometry& g, double radius_m, const std::vector<double>& columns_rad);

}  // namespace ringsim::ring
