// Rectangular ring section (SPEC §6, §10: I = b a³/12 about the axial axis).
#include "ringsim/ring/section_properties.hpp"

#include <algorithm>
#include <cmath>

namespace ringsim::ring {

double SectionProperties::InPlaneScale() const {
  return youngs_modulus_Pa * in_plane_inertia_m4 / (density_kg_m3 * area_m2 * std::pow(radius_m, 4));
}

double SectionProperties::OutOfPlaneScale() const {
  return youngs_modulus_Pa * out_of_plane_inertia_m4 / (density_kg_m3 * area_m2 * std::pow(radius_m, 4));
}

double RectangleTorsionConstant_m4(double a_m, double b_m) {
  const double s = std::max(a_m, b_m), t = std::min(a_m, b_m);
  // The series converges like k⁻⁵; tanh → 1 quickly. 50 odd terms leave
  // < 1e-9 relative.
  double sum = 0.0;
  for (int k = 1; k < 100; k += 2) sum += std::tanh(k * M_PI * s / (2.0 * t)) / std::pow(k, 5);
  return s * t * t * t / 3.0 * (1.0 - 192.0 / std::pow(M_PI, 5) * (t / s) * sum);
}

SectionProperties RectangularRingSection(double b, double a, double bore_m, double E, double nu, double rho) {
  SectionProperties s;
  s.radius_m = 0.5 * (bore_m - a);
  s.area_m2 = a * b;
  s.in_plane_inertia_m4 = b * a * a * a / 12.0;
  s.out_of_plane_inertia_m4 = a * b * b * b / 12.0;
  s.polar_inertia_m4 = s.in_plane_inertia_m4 + s.out_of_plane_inertia_m4;
  s.torsion_constant_m4 = RectangleTorsionConstant_m4(a, b);
  s.youngs_modulus_Pa = E;
  s.shear_modulus_Pa = E / (2.0 * (1.0 + nu));
  s.density_kg_m3 = rho;
  return s;
}

}  // namespace ringsim::ring
