#pragma once
// Curved-beam finite-element model of the ring (SPEC §6; docs/theory.md,
// "Ring structure"). Thin (Euler–Bernoulli) circular beam of radius R:
//   in plane:     radial w (outward), tangential v (along +φ);
//                 ε = (v' + w)/R, κ = (w'' − v')/R²            (′ = d/dφ)
//   out of plane: axial u, twist β of the section about the tangent;
//                 κ_b = (β − u''/R)/R, τ = (β' + u'/R)/R.
// Every field is a cubic Hermite polynomial in φ on each element, so the
// nodal unknowns are (w, w', v, v') in plane and (u, u', β, β') out of
// plane; the section rotation in plane is ψ = (w' − v)/R and the bending
// rotation out of plane u'/R. The two families decouple for the doubly
// symmetric rectangle and are kept as two systems.
//
// Angles: φ is measured from the centre of the ring gap (SPEC §1); the split
// ring occupies φ ∈ [g/2, 2π − g/2], g the gap angle; the closed ring 0…2π.
#include <Eigen/Dense>
#include <functional>
#include <string>

#include "ringsim/ring/section_properties.hpp"

namespace ringsim::ring {

enum class ModeFamily { kInPlane, kOutOfPlane };

inline constexpr int kDofsPerNode = 4;  ///< per family: f, f', g, g'

struct RingGeometry {
  bool closed = false;         ///< closed (periodic) ring, for validation
  double gap_rad = 0.0;        ///< gap angle g (split ring) [rad]
  int elements = 72;           ///< elements over the arc [-]
  double start_rad() const;    ///< first end of the arc: g/2 (0 when closed)
  double span_rad() const;     ///< arc length in angle: 2π − g (2π when closed)
  int nodes() const;           ///< elements + 1 (split) or elements (closed)
  bool IsValid(std::string* why) const;
};

/// The split ring of a gap measured along the bore: g = gap / (bore/2).
RingGeometry SplitRingGeometry(double gap_at_bore_m, double bore_m, int elements);

/// Assembled consistent mass and stiffness of both families (dense; the
/// system is small: 4 × nodes per family).
struct RingFeModel {
  RingGeometry geometry;
  SectionProperties section;
  Eigen::MatrixXd in_plane_stiffness, in_plane_mass;          ///< dofs (w, w', v, v') per node
  Eigen::MatrixXd out_of_plane_stiffness, out_of_plane_mass;  ///< dofs (u, u', β, β') per node
  int dofs() const { return kDofsPerNode * geometry.nodes(); }  ///< per family
};

/// Assembles the model; throws std::invalid_argument for invalid input.
RingFeModel AssembleRing(const SectionProperties& section, const RingGeometry& geometry);

/// φ mapped into the arc: the split ring's gap clamps to its nearer end.
double ClampToArc(const RingGeometry& g, double phi_rad);

/// The two fields of `family` and their φ-derivatives at φ from the nodal
/// vector `dofs` (w, v or u, β). φ in the gap takes the nearer end.
struct FieldValue {
  double first = 0.0;   ///< w or u [m]
  double second = 0.0;  ///< v [m] or β [rad]
};
FieldValue EvaluateField(const RingGeometry& g, const Eigen::VectorXd& dofs, double phi_rad);

/// Consistent nodal loads of distributed loads f1(φ), f2(φ) per unit arc
/// length (q_r, q_t [N/m] in plane; q_a [N/m], twisting moment m [N·m/m] out
/// of plane), by Gauss quadrature on each element.
/// An empty function counts as zero.
using LoadFunction = std::function<double(double phi_rad)>;
Eigen::VectorXd ConsistentLoad(const RingGeometry& g, double radius_m, const LoadFunction& f1,
                               const LoadFunction& f2);

}  // namespace ringsim::ring
