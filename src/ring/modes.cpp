// Generalized symmetric eigenproblem per family (Eigen, dense; the mass is
// SPD because every dof carries consistent translational or twist inertia).
#include "ringsim/ring/modes.hpp"

#include <algorithm>
#include <cmath>

#include "ringsim/common/input_error.hpp"

namespace ringsim::ring {
namespace {

// A ring free in space has exactly three rigid-body motions per family
// (in plane: two translations, the rotation; out of plane: the axial
// translation, two tilts), split or closed. Hermite cubics in φ represent
// cos φ, sin φ only to O(h⁴), so the FE gives them a tiny ω² instead of 0
// (≈ 1e-7 EI/(ρAR⁴) at 72 elements, far below the lowest flexible ω², which
// is O(0.1–1) of that scale): the three lowest are the rigid-body modes.
constexpr int kRigidPerFamily = 3;

FamilyModes Solve(ModeFamily family, const Eigen::MatrixXd& K, const Eigen::MatrixXd& M, double scale) {
  Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> solver(K, M, Eigen::ComputeEigenvectors | Eigen::Ax_lBx);
  if (solver.info() != Eigen::Success)
    throw SolverError(std::string("ring modal analysis: the ") +
                      (family == ModeFamily::kInPlane ? "in-plane" : "out-of-plane") +
                      " eigenproblem failed (mass not positive definite?)");
  FamilyModes f;
  f.family = family;
  f.omega2 = solver.eigenvalues();
  f.shapes = solver.eigenvectors();
  f.rigid = std::min(kRigidPerFamily, f.size());
  // Rigid-body modes are strain-free exactly; what the FE gives them
  // (interpolation error and round-off) is kept for the record.
  for (int j = 0; j < f.rigid; ++j) {
    f.rigid_residual = std::max(f.rigid_residual, std::abs(f.omega2(j)) / scale);
    f.omega2(j) = 0.0;
  }
  return f;
}

}  // namespace

double FamilyModes::OmegaRadS(int j) const { return std::sqrt(std::max(omega2(j), 0.0)); }
double FamilyModes::FrequencyHz(int j) const { return OmegaRadS(j) / (2.0 * M_PI); }

RingModes ComputeModes(const RingFeModel& model) {
  RingModes m;
  m.geometry = model.geometry;
  m.section = model.section;
  m.in_plane = Solve(ModeFamily::kInPlane, model.in_plane_stiffness, model.in_plane_mass,
                     model.section.InPlaneScale());
  m.out_of_plane = Solve(ModeFamily::kOutOfPlane, model.out_of_plane_stiffness, model.out_of_plane_mass,
                         model.section.OutOfPlaneScale());
  return m;
}

}  // namespace ringsim::ring
