#pragma once
// Lubricant rheology (SPEC §4): viscosity–pressure–temperature (Houpert /
// Roelands, Barus, isoviscous), η0(T) from two kinematic viscosities (Walther,
// ASTM D341, or Vogel), density (Dowson–Higginson with a thermal term) and
// shear thinning (Cross). Pressures are absolute [Pa]; the models act on
// the gauge p − p_atm.
#include <memory>
#include <string>
#include <vector>

namespace ringsim::lubricant {

inline constexpr double kAtmosphere_Pa = 101325.0;

enum class ViscosityModel { kIsoviscous, kBarus, kHoupert };
enum class TemperatureLaw { kWalther, kVogel };
enum class DensityModel { kConstant, kDowsonHigginson };

struct OilSpec {
  ViscosityModel viscosity_model = ViscosityModel::kHoupert;
  TemperatureLaw temperature_law = TemperatureLaw::kWalther;
  DensityModel density_model = DensityModel::kDowsonHigginson;
  double kinematic_viscosity_40C_m2_s = 59.99e-6;   ///< ν at 40 °C [m²/s] (seed Table 3)
  double kinematic_viscosity_100C_m2_s = 9.598e-6;  ///< ν at 100 °C [m²/s] (SPEC §10 erratum)
  /// Used only by the Vogel law (three-parameter fit needs a third point):
  /// Vogel is fitted through 40 °C and 100 °C with this fixed θ3 [K].
  double vogel_theta3_K = 95.0;
  double density_kg_m3 = 833.8;          ///< ρ0 at the reference temperature [kg/m³]
  double density_reference_K = 313.15;   ///< temperature of ρ0 [K] (40 °C)
  double thermal_expansion_1_K = 6.5e-4; ///< thermal term of Eq. 15 [1/K] (SPEC: 0.65e-3)
  double dh_a_1_Pa = 0.6e-9;             ///< Dowson–Higginson numerator constant [1/Pa]
  double dh_b_1_Pa = 1.7e-9;             ///< Dowson–Higginson denominator constant [1/Pa]
  double pressure_viscosity_1_Pa = 2.0e-8;  ///< α0, piezo-viscous coefficient [1/Pa]
  /// Isoviscous model only: the constant dynamic viscosity [Pa·s]; 0 = take
  /// η0(T) from the kinematic viscosities.
  double isoviscous_Pa_s = 0.0;
  // Cross shear thinning (Eq. 16): μ = μ2 + (μ1 − μ2)/(1 + β_c γ̇^k).
  bool shear_thinning = false;
  double cross_beta_s = 1.0e-6;      ///< β_c [s^k]
  double cross_k = 0.8;              ///< Cross exponent k [-]
  double second_newtonian_ratio = 0.3;  ///< μ2/μ1 [-], in [0, 1]
  bool IsValid(std::string* why) const;
};

/// Houpert's pressure factor q(x) = (1 + x)^Z, x = g/1.96e8, for one oil (Z
/// does not depend on temperature): uniform pieces of x, on each the
/// binomial (Taylor) series about the piece centre truncated where its
/// remainder is below 1e-17 q. Within roundoff of std::pow, so the pieces
/// join continuously to the last bits (docs/theory.md, Lubricant).
struct HoupertPressureTable {
  double x_lo = 0.0;         ///< first piece starts here (g = −p_atm)
  double width = 0.0, inv_width = 0.0;
  int pieces = 0;
  int terms = 0;             ///< coefficients per piece (degree + 1)
  std::vector<double> centre;  ///< x at the centre of each piece
  std::vector<double> coef;    ///< pieces × terms, a_j of Σ a_j (x − centre)^j
};

/// The oil at one temperature, reduced to a few constants so that the film
/// solver can evaluate η(p), ρ(p) and their pressure derivatives at every
/// node and iteration cheaply (Houpert: a short polynomial for (1 + x)^Z
/// and one exponential per node, both without libm calls).
/// Same models and results as Lubricant (within 1e-15 relative); built by
/// Lubricant::AtTemperature.
struct IsothermalOil {
  ViscosityModel model = ViscosityModel::kIsoviscous;
  double log_eta_offset = 0.0;  ///< iso/Barus: ln η0(T); Houpert: ln η40 − (ln η40 + 9.67)
  double houpert_scale = 0.0;   ///< Houpert: (ln η40 + 9.67)·((T−138)/(T0−138))^(−S0)
  double houpert_z = 0.0;       ///< Houpert Z [-]
  double alpha_1_Pa = 0.0;      ///< Barus α0 [1/Pa]
  bool dowson_higginson = false;
  double rho_T_kg_m3 = 0.0;     ///< ρ0 × thermal factor at this temperature [kg/m³]
  double dh_a_1_Pa = 0.0, dh_b_1_Pa = 0.0;
  /// Houpert: the oil's table of (1 + x)^Z (shared, immutable; null = std::pow).
  std::shared_ptr<const HoupertPressureTable> houpert_table;

  /// Low-shear viscosity η(p) [Pa·s] and d ln η/dp [1/Pa].
  void Viscosity(double p_Pa, double* eta_Pa_s, double* dlneta_dp) const;
  /// ρ(p) [kg/m³] and dρ/dp [kg/(m³·Pa)].
  void Density(double p_Pa, double* rho_kg_m3, double* drho_dp) const;
  /// η and ρ do not depend on pressure (isoviscous, constant density): the
  /// film solvers then evaluate them once instead of at every node.
  bool PressureIndependent() const { return model == ViscosityModel::kIsoviscous && !dowson_higginson; }
  /// Same constants, same results (lets the film solver keep evaluations).
  bool operator==(const IsothermalOil&) const = default;
};

/// Immutable oil model built once from an OilSpec; all evaluations are
/// cheap and allocation-free (called at every grid node, every iteration).
class Lubricant {
 public:
  explicit Lubricant(const OilSpec& spec);

  /// Low-shear dynamic viscosity η0(T) at atmospheric pressure [Pa·s].
  double BaseViscosity_Pa_s(double T_K) const;
  /// Low-shear dynamic viscosity μ1 = η(T, p) [Pa·s] (model per spec).
  double Viscosity_Pa_s(double T_K, double p_Pa) const;
  /// ∂η/∂p at (T, p) [Pa·s/Pa].
  double ViscosityPressureDerivative(double T_K, double p_Pa) const;
  /// Effective viscosity with Cross shear thinning at shear rate γ̇ [1/s];
  /// returns mu1 unchanged when shear thinning is off.
  double ShearThinned_Pa_s(double mu1_Pa_s, double shear_rate_1_s) const;
  /// ρ(T, p) [kg/m³] (Eq. 15 or constant).
  double Density_kg_m3(double T_K, double p_Pa) const;
  /// The oil at temperature T_K for fast evaluation along a film.
  IsothermalOil AtTemperature(double T_K) const;
  /// Dynamic viscosity at 40 °C and 100 °C from the kinematic inputs [Pa·s].
  double eta40_Pa_s() const { return eta40_; }
  double eta100_Pa_s() const { return eta100_; }
  /// Houpert constants fitted at construction (docs/theory.md, Lubricant):
  /// S0 [-] reproduces η100 from η40 at p_atm; Z = α0/(5.1e-9 (ln η0 + 9.67)) [-].
  double houpert_S0() const { return houpert_S0_; }
  double houpert_Z() const { return houpert_Z_; }
  const OilSpec& spec() const { return spec_; }

 private:
  OilSpec spec_;
  double eta40_ = 0.0, eta100_ = 0.0;
  // Walther: log10 log10(ν_cSt + 0.7) = A − B log10 T.
  double walther_A_ = 0.0, walther_B_ = 0.0;
  // Vogel: η = a exp(b/(T − θ3)).
  double vogel_a_ = 0.0, vogel_b_ = 0.0;
  // Houpert (T0 = 40 °C, η0 = η40): ln η0 + 9.67, S0 and Z.
  double houpert_L_ = 0.0, houpert_S0_ = 0.0, houpert_Z_ = 0.0;
  std::shared_ptr<const HoupertPressureTable> houpert_table_;
};

}  // namespace ringsim::lubricant
