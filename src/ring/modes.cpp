// Generalized symmetric eigenproblem per family (Eigen, dense; the mass is
// SPD because every dof carries consistent translational or twist inertia).
#include "ringsim/ring/modes.hpp"

#include <algorithm>
#include <cmath>

#include "ringsim/common/input_error.hpp"

namespace ringsim::ring {
namespace {

// Below this fraction of EI/(ρAR⁴) an eigenvalue is a rigid-body mode: the
// lowest flexible ω² of a ring (split or closed) is O(1) of that scale, the
// rigid ones round-off (≈ 1e-12 of the largest ω²).
constexpr double kRigidFraction = 1e-6;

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
  while (f.rigid < f.size() && std::abs(f.omega2(f.rigid)) < kRigidFraction * scale) ++f.rigid;
  // Rigid-body modes are strain-free exactly; what the solver returns for
  // them is round-off of the largest ω² (kept for the record).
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
