#pragma once
// Shared by the ring tests: the seed's ring (Table 1, SPEC §6) and the
// closed-form complete-ring frequencies the FE must reproduce.
#include <Eigen/Dense>
#include <cmath>

#include "ringsim/ring/modes.hpp"
#include "ringsim/ring/ring_model.hpp"
#include "ringsim/ring/section_properties.hpp"

namespace ringsim::ring::testing {

inline constexpr double kBore_m = 0.08904;
inline constexpr double kGap_m = 0.15e-3;  // [ring] gap_width_mm default (SPEC §6: 0.1–0.2 mm)

inline SectionProperties SeedSection() {
  return RectangularRingSection(1.2e-3, 3.2e-3, kBore_m, 205e9, 0.27, 7850.0);
}

inline RingGeometry Closed(int elements) {
  RingGeometry g;
  g.closed = true;
  g.elements = elements;
  return g;
}

/// Inextensible in-plane flexure (Hoppe 1871; SPEC §6):
/// ω_n² = EI/(ρAR⁴) n²(n²−1)²/(n²+1).
inline double InPlaneInextensible(const SectionProperties& s, int n) {
  const double n2 = n * n;
  return std::sqrt(s.InPlaneScale() * n2 * (n2 - 1) * (n2 - 1) / (n2 + 1));
}

/// Out-of-plane bending–torsion without twist inertia (Blevins 1979,
/// "Formulas for natural frequency and mode shape", Table 9-2):
/// ω_n² = EI_r n²(n²−1)² / (ρAR⁴ (n² + EI_r/GJ)).
inline double OutOfPlaneBlevins(const SectionProperties& s, int n) {
  const double n2 = n * n;
  const double ratio = s.youngs_modulus_Pa * s.out_of_plane_inertia_m4 / (s.shear_modulus_Pa * s.torsion_constant_m4);
  return std::sqrt(s.OutOfPlaneScale() * n2 * (n2 - 1) * (n2 - 1) / (n2 + ratio));
}

inline double LowerEigen(const Eigen::Matrix2d& K, const Eigen::Matrix2d& M) {
  Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::Matrix2d> es(K, M);
  return std::sqrt(es.eigenvalues()(0));
}

/// The same continuum with the FE's energies kept in full: extensible in
/// plane (w = W cos nφ, v = V sin nφ), twist inertia ρI_p out of plane
/// (u = U cos nφ, β = B cos nφ); the lower root of the 2×2 problem.
inline double InPlaneExact(const SectionProperties& s, int n) {
  const double R = s.radius_m, EA = s.youngs_modulus_Pa * s.area_m2, EI = s.youngs_modulus_Pa * s.in_plane_inertia_m4;
  const double n2 = n * n;
  Eigen::Matrix2d K;
  K << EA / (R * R) + EI * n2 * n2 / std::pow(R, 4), EA * n / (R * R) + EI * n2 * n / std::pow(R, 4),
      EA * n / (R * R) + EI * n2 * n / std::pow(R, 4), EA * n2 / (R * R) + EI * n2 / std::pow(R, 4);
  const Eigen::Matrix2d M = s.density_kg_m3 * s.area_m2 * Eigen::Matrix2d::Identity();
  return LowerEigen(K, M);
}

inline double OutOfPlaneExact(const SectionProperties& s, int n) {
  const double R = s.radius_m, EI = s.youngs_modulus_Pa * s.out_of_plane_inertia_m4;
  const double GJ = s.shear_modulus_Pa * s.torsion_constant_m4;
  const double n2 = n * n;
  Eigen::Matrix2d K;
  K << EI * n2 * n2 / std::pow(R, 4) + GJ * n2 / std::pow(R, 4), EI * n2 / std::pow(R, 3) + GJ * n2 / std::pow(R, 3),
      EI * n2 / std::pow(R, 3) + GJ * n2 / std::pow(R, 3), EI / (R * R) + GJ * n2 / (R * R);
  Eigen::Matrix2d M = Eigen::Matrix2d::Zero();
  M(0, 0) = s.density_kg_m3 * s.area_m2;
  M(1, 1) = s.density_kg_m3 * s.polar_inertia_m4;
  return LowerEigen(K, M);
}

}  // namespace ringsim::ring::testing
