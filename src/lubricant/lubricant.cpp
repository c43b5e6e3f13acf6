// Lubricant model: construction (fits of the temperature laws) and the
// viscosity–pressure–temperature laws (SPEC §4).
#include "ringsim/lubricant/lubricant.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "constants.hpp"

namespace ringsim::lubricant {
namespace {

using namespace detail;

// Cap on ln η [ln Pa·s]: keeps η finite (≤ 1e299 Pa·s) at absurd pressures
// or temperatures instead of returning inf into the Reynolds coefficients.
constexpr double kMaxLogEta = 690.0;

double ExpCapped(double log_eta) { return std::exp(std::min(log_eta, kMaxLogEta)); }

}  // namespace

Lubricant::Lubricant(const OilSpec& spec) : spec_(spec) {
  std::string why;
  if (!spec.IsValid(&why)) throw std::invalid_argument("OilSpec: " + why);
  // Dynamic viscosities of the two data points, each with its own density
  // (SPEC §4: the kinematic inputs are converted with ρ(T, p_atm)).
  eta40_ = spec.kinematic_viscosity_40C_m2_s * Density_kg_m3(kT40_K, kAtmosphere_Pa);
  eta100_ = spec.kinematic_viscosity_100C_m2_s * Density_kg_m3(kT100_K, kAtmosphere_Pa);

  // Walther / ASTM D341: log10 log10(ν_cSt + 0.7) = A − B log10 T, through
  // the two kinematic points.
  auto y = [](double nu_m2_s) { return std::log10(std::log10(nu_m2_s * 1e6 + kWaltherOffset_cSt)); };
  const double y40 = y(spec.kinematic_viscosity_40C_m2_s);
  const double y100 = y(spec.kinematic_viscosity_100C_m2_s);
  walther_B_ = (y40 - y100) / (std::log10(kT100_K) - std::log10(kT40_K));
  walther_A_ = y40 + walther_B_ * std::log10(kT40_K);

  // Vogel (1921): η = a exp(b/(T − θ3)) through the two dynamic points.
  const double d40 = 1.0 / (kT40_K - spec.vogel_theta3_K);
  const double d100 = 1.0 / (kT100_K - spec.vogel_theta3_K);
  vogel_b_ = std::log(eta40_ / eta100_) / (d40 - d100);
  vogel_a_ = eta40_ * std::exp(-vogel_b_ * d40);

  // Houpert (1985) with T0 = 40 °C, η0 = η40: S0 chosen so the temperature
  // part alone returns η100 at 100 °C, i.e.
  //   ((T100−138)/(T0−138))^(−S0) = 1 + ln(η100/η0)/(ln η0 + 9.67).
  // (Equivalently β0 = S0 (ln η0 + 9.67)/(T0 − 138).) Validation guarantees
  // ln η0 + 9.67 > 0 and a positive right-hand side.
  houpert_L_ = std::log(eta40_) + kRoelandsLnEtaInf;
  const double q = 1.0 + std::log(eta100_ / eta40_) / houpert_L_;
  houpert_S0_ = -std::log(q) / std::log((kT100_K - kRoelandsTemperature_K) /
                                        (kT40_K - kRoelandsTemperature_K));
  houpert_Z_ = spec.pressure_viscosity_1_Pa / (kRoelandsZFactor_1_Pa * houpert_L_);
  if (spec.viscosity_model == ViscosityModel::kHoupert)
    houpert_table_ = MakeHoupertPressureTable(houpert_Z_);
}

namespace {

// Houpert's temperature factor ((T−138)/(T0−138))^(−S0); T − 138 is floored
// at 1 K (Roelands' pole) so a wild temperature cannot give NaN.
double HoupertThermal(double T_K, double S0) {
  const double r = std::max(T_K - kRoelandsTemperature_K, 1.0) / (kT40_K - kRoelandsTemperature_K);
  return std::pow(r, -S0);
}

}  // namespace

double Lubricant::BaseViscosity_Pa_s(double T_K) const {
  if (spec_.viscosity_model == ViscosityModel::kIsoviscous && spec_.isoviscous_Pa_s > 0.0) {
    return spec_.isoviscous_Pa_s;
  }
  if (spec_.viscosity_model == ViscosityModel::kHoupert) {
    // Houpert's own temperature part at p_atm: matches η40 and η100 exactly.
    return ExpCapped(std::log(eta40_) + houpert_L_ * (HoupertThermal(T_K, houpert_S0_) - 1.0));
  }
  if (spec_.temperature_law == TemperatureLaw::kVogel) {
    // T − θ3 floored at 1 K: the Vogel pole is far below any oil temperature.
    return ExpCapped(std::log(vogel_a_) + vogel_b_ / std::max(T_K - spec_.vogel_theta3_K, 1.0));
  }
  // Walther: ν = 10^(10^(A − B log10 T)) − 0.7 cSt (≥ 0.3 cSt, never ≤ 0);
  // the inner power is capped so that ν stays finite for T → 0.
  const double inner = std::min(walther_A_ - walther_B_ * std::log10(std::max(T_K, 1.0)), 2.4);
  const double nu_cSt = std::pow(10.0, std::pow(10.0, inner)) - kWaltherOffset_cSt;
  return nu_cSt * 1e-6 * Density_kg_m3(T_K, kAtmosphere_Pa);
}

double Lubricant::Viscosity_Pa_s(double T_K, double p_Pa) const {
  const double g = Gauge(p_Pa);
  switch (spec_.viscosity_model) {
    case ViscosityModel::kIsoviscous:
      return BaseViscosity_Pa_s(T_K);
    case ViscosityModel::kBarus:
      return ExpCapped(std::log(BaseViscosity_Pa_s(T_K)) + spec_.pressure_viscosity_1_Pa * g);
    case ViscosityModel::kHoupert: {
      // η = η0 exp{(ln η0 + 9.67)[((T−138)/(T0−138))^(−S0) (1 + g/1.96e8)^Z − 1]}
      const double P = std::pow(1.0 + g / kRoelandsPressure_Pa, houpert_Z_);
      return ExpCapped(std::log(eta40_) +
                       houpert_L_ * (HoupertThermal(T_K, houpert_S0_) * P - 1.0));
    }
  }
  return BaseViscosity_Pa_s(T_K);
}

double Lubricant::ViscosityPressureDerivative(double T_K, double p_Pa) const {
  if (p_Pa < 0.0) return 0.0;  // below the floor of Gauge(): η is flat there
  const double g = Gauge(p_Pa);
  switch (spec_.viscosity_model) {
    case ViscosityModel::kIsoviscous:
      return 0.0;
    case ViscosityModel::kBarus: {
      const double log_eta = std::log(BaseViscosity_Pa_s(T_K)) + spec_.pressure_viscosity_1_Pa * g;
      if (log_eta >= kMaxLogEta) return 0.0;  // on the cap: flat
      return spec_.pressure_viscosity_1_Pa * std::exp(log_eta);
    }
    case ViscosityModel::kHoupert: {
      const double base = 1.0 + g / kRoelandsPressure_Pa;
      const double thermal = HoupertThermal(T_K, houpert_S0_);
      const double log_eta =
          std::log(eta40_) + houpert_L_ * (thermal * std::pow(base, houpert_Z_) - 1.0);
      if (log_eta >= kMaxLogEta) return 0.0;  // on the cap: flat
      // d/dp of the exponent: L·thermal·Z·(1 + g/c)^(Z−1)/c.
      const double dx = houpert_L_ * thermal * houpert_Z_ * std::pow(base, houpert_Z_ - 1.0) /
                        kRoelandsPressure_Pa;
      return std::exp(log_eta) * dx;
    }
  }
  return 0.0;
}

double Lubricant::ShearThinned_Pa_s(double mu1_Pa_s, double shear_rate_1_s) const {
  if (!spec_.shear_thinning) return mu1_Pa_s;
  // Cross (1965), SPEC §4 Eq. 16: μ = μ2 + (μ1 − μ2)/(1 + β_c γ̇^k), μ2 = ratio·μ1.
  const double mu2 = spec_.second_newtonian_ratio * mu1_Pa_s;
  const double rate = std::abs(shear_rate_1_s);
  // β_c = 0 is Newtonian (and would give 0·∞ at γ̇ = ∞); NaN γ̇ is not sheared.
  if (spec_.cross_beta_s == 0.0 || std::isnan(rate)) return mu1_Pa_s;
  return mu2 + (mu1_Pa_s - mu2) / (1.0 + spec_.cross_beta_s * std::pow(rate, spec_.cross_k));
}

double Lubricant::Density_kg_m3(double T_K, double p_Pa) const {
  return detail::Density(spec_, T_K, p_Pa);
}

}  // namespace ringsim::lubricant
