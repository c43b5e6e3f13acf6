#pragma once
// Modal analysis of the curved-beam ring: K φ = ω² M φ per family, solved
// with Eigen's GeneralizedSelfAdjointEigenSolver (dense). Mode shapes are
// mass-normalised (φᵀ M φ = 1, units m/√kg). Rigid-body modes (3 per family,
// split or closed: in plane two translations and the rotation; out of plane
// the axial translation and two tilts) are the three lowest of each family;
// they get ω = 0 exactly (what the FE gave them, O(h⁴) of EI/(ρAR⁴) since
// cubics in φ only approximate cos φ, sin φ, is kept in rigid_residual).
#include <Eigen/Dense>

#include "ringsim/ring/ring_model.hpp"

namespace ringsim::ring {

struct FamilyModes {
  ModeFamily family = ModeFamily::kInPlane;
  Eigen::VectorXd omega2;  ///< ω² ascending [rad²/s²]; rigid-body ones ≈ 0
  Eigen::MatrixXd shapes;  ///< column j: mode j's nodal vector, φᵀMφ = 1
  int rigid = 0;           ///< leading rigid-body modes [-]; their ω² is set to 0
  double rigid_residual = 0.0;  ///< max |ω²|/(EI/(ρAR⁴)) the solver gave them [-]
  int size() const { return static_cast<int>(omega2.size()); }
  int flexible() const { return size() - rigid; }
  double OmegaRadS(int j) const;    ///< √max(ω², 0) [rad/s]
  double FrequencyHz(int j) const;  ///< ω/2π [Hz]
};

struct RingModes {
  RingGeometry geometry;
  SectionProperties section;
  FamilyModes in_plane, out_of_plane;
  int rigid_body_modes() const { return in_plane.rigid + out_of_plane.rigid; }
  const FamilyModes& Family(ModeFamily f) const { return f == ModeFamily::kInPlane ? in_plane : out_of_plane; }
};

/// Solves both families. Throws SolverError if the eigen solver fails.
RingModes ComputeModes(const RingFeModel& model);

}  // namespace ringsim::ring
