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
  ModalBasis(const RingModes& modes, int in_plane, int out_of_plane, std::vector<double> columns_rad,
             bool keep_rigid = false);

  int size() const { return static_cast<int>(omega_.size()); }
  int in_plane_count() const { return n_in_; }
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
  int n_in_ = 0;
  Eigen::MatrixXd w_, v_, u_, b_;      // shapes at the columns
  Eigen::MatrixXd lw_, lv_, lu_, lb_;  // the same times ℓ_k (for Project)
};

/// ℓ_k for `columns_rad` on the arc of `g` at radius R (see ModalBasis).
Eigen::VectorXd ColumnLengths(const RingGeometry& g, double radius_m, const std::vector<double>& columns_rad);

}  // namespace ringsim::ring
