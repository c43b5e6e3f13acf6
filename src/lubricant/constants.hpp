#pragma once
// Internal to the lubricant module: fixed points and constants of the laws
// (SPEC §4), shared by the model and its validation.
#include <algorithm>
#include <memory>

#include "ringsim/lubricant/lubricant.hpp"

namespace ringsim::lubricant::detail {

inline constexpr double kT40_K = 313.15;   ///< 40 °C, first viscosity point and Houpert T0
inline constexpr double kT100_K = 373.15;  ///< 100 °C, second viscosity point
/// Roelands (1966): 9.67 = −ln(6.315e-5 Pa·s), the pole viscosity in Pa·s.
inline constexpr double kRoelandsLnEtaInf = 9.67;
/// Roelands' pressure constant c_p = 1/5.1e-9 ≈ 1.96e8 Pa (SPEC §10: not 1.98e8).
inline constexpr double kRoelandsPressure_Pa = 1.96e8;
inline constexpr double kRoelandsZFactor_1_Pa = 5.1e-9;  ///< Z = α0/(5.1e-9 (ln η0 + 9.67))
inline constexpr double kRoelandsTemperature_K = 138.0;  ///< Roelands' T∞ (−135 °C)
/// Walther / ASTM D341 offset added to ν [cSt].
inline constexpr double kWaltherOffset_cSt = 0.7;

/// Houpert's (1 + x)^Z tabulated for the film solver (isothermal_oil.cpp);
/// null when Z is so large that the table would need too many terms.
std::shared_ptr<const HoupertPressureTable> MakeHoupertPressureTable(double Z);

/// Gauge pressure the models use. Absolute pressures below zero (solver
/// iterates, tension) are read as zero absolute, so g ≥ −p_atm keeps every
/// law finite and positive (1 + g/1.96e8 > 0, 1 + b g > 0).
inline double Gauge(double p_Pa) { return std::max(p_Pa, 0.0) - kAtmosphere_Pa; }

/// ρ(T, p), Dowson & Higginson (1966) with a linear thermal term (SPEC §4,
/// Eq. 15). The thermal factor is floored at 1e-3 so that an absurd
/// temperature cannot produce a non-positive density (validation keeps it
/// ≥ 1 − α·(100 °C − T_ref) > 0 over the data range).
inline double Density(const OilSpec& s, double T_K, double p_Pa) {
  if (s.density_model == DensityModel::kConstant) return s.density_kg_m3;
  const double thermal =
      std::max(1.0 - s.thermal_expansion_1_K * (T_K - s.density_reference_K), 1e-3);
  const double g = Gauge(p_Pa);
  return s.density_kg_m3 * thermal * (1.0 + s.dh_a_1_Pa * g / (1.0 + s.dh_b_1_Pa * g));
}

}  // namespace ringsim::lubricant::detail
