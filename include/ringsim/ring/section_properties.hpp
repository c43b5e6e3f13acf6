#pragma once
// Properties of the ring's solid rectangular cross-section (SPEC §6, seed
// Table 1), SI units. The section is a (radial) × b (axial).
namespace ringsim::ring {

struct SectionProperties {
  double radius_m = 0.0;             ///< neutral-axis (centroid) radius R [m]
  double area_m2 = 0.0;              ///< A = a b [m²]
  double in_plane_inertia_m4 = 0.0;  ///< I_z = b a³/12, bending in the ring plane (w) [m⁴]
  double out_of_plane_inertia_m4 = 0.0;  ///< I_r = a b³/12, bending out of the plane (u) [m⁴]
  double torsion_constant_m4 = 0.0;  ///< St-Venant J of the rectangle [m⁴]
  double polar_inertia_m4 = 0.0;     ///< I_p = I_z + I_r, twist inertia per ρ [m⁴]
  double youngs_modulus_Pa = 0.0;    ///< E [Pa]
  double shear_modulus_Pa = 0.0;     ///< G = E/(2(1+ν)) [Pa]
  double density_kg_m3 = 0.0;        ///< ρ [kg/m³]

  /// EI_z/(ρ A R⁴) [1/s²]: the frequency scale of in-plane bending.
  double InPlaneScale() const;
  /// EI_r/(ρ A R⁴) [1/s²]: the frequency scale of out-of-plane bending.
  double OutOfPlaneScale() const;
};

/// St-Venant torsion constant of a solid rectangle with sides `a`, `b` [m]
/// (Timoshenko & Goodier 1951, §109): with t = min, s = max,
/// J = s t³/3 · [1 − (192/π⁵)(t/s) Σ_{k odd} tanh(kπs/(2t))/k⁵].
double RectangleTorsionConstant_m4(double a_m, double b_m);

/// The section of a ring of radial width `radial_width_m` (a) and axial face
/// width `axial_width_m` (b) fitted in a bore of diameter `bore_m`: the
/// neutral axis is at R = (bore − a)/2.
SectionProperties RectangularRingSection(double axial_width_m, double radial_width_m, double bore_m,
                                         double youngs_modulus_Pa, double poisson_ratio,
                                         double density_kg_m3);

}  // namespace ringsim::ring
