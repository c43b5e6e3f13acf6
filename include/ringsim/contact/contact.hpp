#pragma once
// Rough-surface contact (SPEC §5): Greenwood–Tripp statistical functions
// F_n(λ), asperity load and real contact area per unit nominal area, and
// boundary friction f_b = τ0 A_e + ς W_a (Styles et al. 2014).
#include <string>

namespace ringsim::contact {

/// Gaussian Greenwood–Tripp function F_n(λ) = ∫_λ^∞ (s−λ)^n φ(s) ds with φ
/// the standard normal density. Exact closed forms for n = 0, 1, 2; n = 3/2
/// and 5/2 by high-accuracy quadrature / special functions (relative error
/// ≤ 1e-10 on λ ∈ [0, 8]). For λ > 8, the values are below 1e-16 and the
/// functions return the asymptotic tail (never negative, never NaN).
double GtF0(double lambda);
double GtF1(double lambda);
double GtF2(double lambda);
double GtF3_2(double lambda);
double GtF5_2(double lambda);

/// The seed's fitted polynomials (seed Eq. 23 and its F_2 twin), clamped to
/// zero at and above their first positive root (λ ≈ 2.22 for F_5/2,
/// λ ≈ 2.29 for F_2) and for λ < 0 evaluated as written.
double SeedPolyF5_2(double lambda);
double SeedPolyF2(double lambda);
/// First root of the seed polynomials (found numerically, cached).
double SeedPolyF5_2Root();
double SeedPolyF2Root();

enum class GtFunctions { kExact, kSeedPolynomial };
/// kGreenwoodTripp: K = 8√2π/15 with E* = [(1−ν1²)/E1 + (1−ν2²)/E2]⁻¹.
/// kSeed: the seed's literal K = 16√2π/15 multiplied by the same E*, i.e.
/// twice the Greenwood–Tripp load (the seed's E′ convention; docs/theory.md).
enum class GtConvention { kGreenwoodTripp, kSeed };

struct ContactSpec {
  bool enabled = true;                  ///< false: smooth surfaces, no asperity contact
  GtFunctions functions = GtFunctions::kExact;
  GtConvention convention = GtConvention::kGreenwoodTripp;
  double liner_rq_m = 0.26e-6 * 1.25;   ///< liner RMS roughness Rq [m] (Rq ≈ 1.25 Ra, Gaussian)
  double ring_rq_m = 0.408e-6 * 1.25;   ///< ring face RMS roughness Rq [m]
  double zeta_kappa_sigma = 0.04;       ///< roughness parameter ζκσ [-] (seed Table 2 gives 0.074)
  double sigma_over_kappa = 1.0e-3;     ///< asperity slope measure σ/κ [-] (seed's 0.309 implausible, SPEC §10)
  double liner_modulus_Pa = 92.3e9;     ///< liner Young's modulus E1 [Pa] (grey cast iron)
  double liner_poisson = 0.211;         ///< liner Poisson ratio ν1 [-]
  double ring_modulus_Pa = 205e9;       ///< ring Young's modulus E2 [Pa] (seed Table 1)
  double ring_poisson = 0.27;           ///< ring Poisson ratio ν2 [-] (seed Table 1)
  double eyring_stress_Pa = 2.0e6;      ///< τ0, limiting (Eyring) shear stress [Pa]
  double boundary_shear_coefficient = 0.3038;  ///< ς, pressure coefficient of boundary shear [-] (new ring, seed)
  bool IsValid(std::string* why) const;
};

/// Precomputed constants of the asperity model; evaluations are per unit
/// nominal area at a local film thickness h.
class AsperityModel {
 public:
  explicit AsperityModel(const ContactSpec& spec);

  double sigma_m() const { return sigma_; }            ///< composite Rq √(σ1²+σ2²) [m]
  double reduced_modulus_Pa() const { return e_star_; }  ///< E* [Pa]
  /// Films above this carry no asperity load that matters: at λ = 8,
  /// F_{5/2} and F_2 are below 1e-15 (relative 1e-15 of their λ = 0 values),
  /// so integrations over the face may skip such nodes [m].
  double negligible_contact_film_m() const { return spec_.enabled ? 8.0 * sigma_ : 0.0; }
  /// Asperity pressure W_a/A at film h [Pa] (Eq. 22), 0 when disabled.
  double Pressure_Pa(double h_m) const;
  /// d(W_a/A)/dh [Pa/m].
  double PressureDerivative_Pa_m(double h_m) const;
  /// Real-to-nominal area ratio A_e/A at film h [-] (Eq. 26), in [0, 1].
  double AreaFraction(double h_m) const;
  /// Boundary shear stress f_b/A = τ0 A_e/A + ς W_a/A [Pa] (Eq. 25), ≥ 0.
  double BoundaryShear_Pa(double h_m) const;
  /// The same with A_e/A = AreaFraction(h_m) already known (saves its evaluation).
  double BoundaryShear_Pa(double h_m, double area_fraction) const;
  const ContactSpec& spec() const { return spec_; }

 private:
  double F52(double lambda) const;
  double F2(double lambda) const;
  ContactSpec spec_;
  double sigma_ = 0.0, e_star_ = 0.0;
  double load_factor_ = 0.0;  ///< K (ζκσ)² √(σ/κ) E* [Pa]
  double area_factor_ = 0.0;  ///< π² (ζκσ)² [-]
};

}  // namespace ringsim::contact
