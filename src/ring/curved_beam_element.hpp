#pragma once
// Private to src/ring: one curved-beam element of angle L (docs/theory.md,
// "Ring structure"). Element dofs: node a (f, f', g, g'), node b (f, f', g, g'),
// f = w or u, g = v or β, ′ = d/dφ.
#include <Eigen/Dense>

#include "ringsim/ring/section_properties.hpp"

namespace ringsim::ring::detail {

using ElementMatrix = Eigen::Matrix<double, 8, 8>;

/// Cubic Hermite shape functions on [0, L] at local angle s ∈ [0, L]:
/// value, first and second φ-derivatives of (h0, h1, h2, h3).
struct Hermite {
  Eigen::Vector4d n, d1, d2;
};
Hermite HermiteAt(double s_rad, double length_rad);

/// The element dofs of field f and field g among the 8.
inline constexpr int kFieldF[4] = {0, 1, 4, 5};
inline constexpr int kFieldG[4] = {2, 3, 6, 7};

struct ElementMatrices {
  ElementMatrix stiffness, mass;
};
/// In plane: ε = (v' + w)/R, κ = (w'' − v')/R²; mass ρA (w² + v²).
ElementMatrices InPlaneElement(const SectionProperties& s, double length_rad);
/// Out of plane: κ_b = (β − u''/R)/R, τ = (β' + u'/R)/R; mass ρA u² + ρI_p β².
ElementMatrices OutOfPlaneElement(const SectionProperties& s, double length_rad);

/// Gauss–Legendre points and weights on [0, 1].
struct GaussRule {
  int size;
  const double* x;
  const double* w;
};
GaussRule Gauss4();
GaussRule Gauss6();

}  // namespace ringsim::ring::detail
