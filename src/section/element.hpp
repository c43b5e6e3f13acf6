#pragma once
// Private to src/section: the axisymmetric quadrilateral element
// (docs/theory.md, "Cross-section FE", Eqs. S1–S5). Strains are ordered
// (ε_rr, ε_zz, ε_θθ, γ_rz); all integrals are per radian of the revolved
// body (the factor 2π is left out of stiffness and loads alike).
#include <Eigen/Dense>
#include <array>

#include "ringsim/section/mesh.hpp"

namespace ringsim::section::detail {

using Matrix4 = Eigen::Matrix4d;
using Vector4 = Eigen::Vector4d;

/// Isotropic elasticity matrix for (ε_rr, ε_zz, ε_θθ, γ_rz) → σ (Eq. S2).
Matrix4 ElasticityMatrix(double youngs_modulus_Pa, double poisson_ratio);

/// Shape functions and their (ξ, η) derivatives at a natural point.
struct Shape {
  int n = 0;
  std::array<double, 8> N{}, dxi{}, deta{};
};
Shape EvaluateShape(ElementType type, double xi, double eta);
/// Natural coordinates of node k.
std::array<double, 2> NaturalNode(ElementType type, int k);

/// Strain–displacement matrix B (4 × 2n, dofs (u_r, u_z) per node, Eq. S3)
/// at a natural point; also returns r and the Jacobian determinant.
struct BPoint {
  Eigen::Matrix<double, 4, 16> B = Eigen::Matrix<double, 4, 16>::Zero();
  double r = 0.0;
  double z = 0.0;
  double det_j = 0.0;
};
BPoint EvaluateB(ElementType type, const std::array<Node, 8>& x, double xi, double eta);

/// K_e = ∫ Bᵀ D B r dA (Eq. S4), Gauss 3×3 for kQuad8, 2×2 for kQuad4.
/// Returns false if the element is inverted (det J ≤ 0 at a Gauss point).
bool ElementStiffness(ElementType type, const std::array<Node, 8>& x, const Matrix4& D,
                      Eigen::Matrix<double, 16, 16>* K);

/// Gauss–Legendre points and weights on [−1, 1], n = 2, 3 or 4.
void GaussRule(int n, const double** points, const double** weights);

}  // namespace ringsim::section::detail
