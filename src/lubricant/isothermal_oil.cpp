// SPEC §4 models at a fixed temperature (the isothermal conjunction): the
// temperature parts are evaluated once per crank step, the pressure parts
// per node with their derivatives for the Newton iteration of the film.
#include <algorithm>
#include <cmath>

#include "constants.hpp"
#include "exp_kernel.hpp"
#include <array>
#include "ringsim/lubricant/lubricant.hpp"

namespace ringsim::lubricant {

namespace {
using namespace detail;
constexpr double kMaxLogEta = 690.0;  // as Lubricant: keeps η finite
// Floor of ln η for the exponential kernel (η ≥ 1e-304 Pa·s; no oil is
// within 290 decades of it).
constexpr double kMinLogEta = -700.0;

// The table of (1 + x)^Z: pieces of width 1/128 in x from g = −p_atm up to
// x = 4 (g ≈ 784 MPa); above, std::pow. On a piece with centre u_c = 1 + x_c
//   (1 + x)^Z = u_c^Z Σ_j C(Z, j) (d/u_c)^j,  d = x − x_c, |d/u_c| ≤ 0.0039,
// a binomial series whose terms shrink at least 250× each for moderate Z
// (8 terms for the seed oil). Short pieces keep the polynomial short: its
// Horner chain and the exponential's are the latency of a node.
constexpr double kPieceWidth = 1.0 / 128.0;
constexpr int kPieces = 513;
constexpr int kMaxTerms = 12;

/// Horner on N coefficients for the value and the slope in d.
template <int N>
inline void Horner(const double* a, double d, double* q, double* dq) {
  double v = a[N - 1], s = 0.0;
  for (int j = N - 2; j >= 0; --j) {
    s = s * d + v;
    v = v * d + a[j];
  }
  *q = v;
  *dq = s;
}
}  // namespace

std::shared_ptr<const HoupertPressureTable> detail::MakeHoupertPressureTable(double Z) {
  auto t = std::make_shared<HoupertPressureTable>();
  t->x_lo = -kAtmosphere_Pa / kRoelandsPressure_Pa;
  t->width = kPieceWidth;
  t->inv_width = 1.0 / kPieceWidth;
  t->pieces = kPieces;
  // Terms needed: the series' remainder is bounded by its first omitted term
  // times 1/(1 − ratio) (|C(Z, j+1)/C(Z, j)| → 1 and the ratio d/u_c ≤ 1/32),
  // worst on the first piece (smallest u_c); ask for 1e-17 relative.
  const double ratio = 0.5 * kPieceWidth / (1.0 + t->x_lo + 0.5 * kPieceWidth);
  int terms = 0;
  {
    double c = 1.0;  // C(Z, j)
    for (int j = 1; j < kMaxTerms; ++j) {
      c *= (Z - (j - 1)) / j;
      if (j >= 2 && std::abs(c) * std::pow(ratio, j) < 1e-17 * (1.0 - ratio)) {
        terms = j;  // terms 0 … j−1; term j is the first omitted
        break;
      }
    }
  }
  if (terms == 0) return nullptr;  // an extreme Z: evaluate with std::pow
  t->terms = terms;
  t->centre.resize(kPieces);
  t->coef.resize(static_cast<size_t>(kPieces) * terms);
  for (int k = 0; k < kPieces; ++k) {
    const double xc = t->x_lo + (k + 0.5) * kPieceWidth;
    const double uc = 1.0 + xc;
    t->centre[k] = xc;
    double a = std::pow(uc, Z);  // u_c^Z C(Z, j) / u_c^j
    for (int j = 0; j < terms; ++j) {
      if (j > 0) a *= (Z - (j - 1)) / (j * uc);
      t->coef[static_cast<size_t>(k) * terms + j] = a;
    }
  }
  return t;
}

IsothermalOil Lubricant::AtTemperature(double T_K) const {
  IsothermalOil o;
  o.model = spec_.viscosity_model;
  switch (o.model) {
    case ViscosityModel::kIsoviscous:
      o.log_eta_offset = std::log(Viscosity_Pa_s(T_K, kAtmosphere_Pa));
      break;
    case ViscosityModel::kBarus:
      o.log_eta_offset = std::log(BaseViscosity_Pa_s(T_K));
      o.alpha_1_Pa = spec_.pressure_viscosity_1_Pa;
      break;
    case ViscosityModel::kHoupert: {
      // ln η = ln η40 + L[θ(T) (1 + g/1.96e8)^Z − 1], L = ln η40 + 9.67.
      const double r = std::max(T_K - kRoelandsTemperature_K, 1.0) /
                       (kT40_K - kRoelandsTemperature_K);
      o.log_eta_offset = std::log(eta40_) - houpert_L_;
      o.houpert_scale = houpert_L_ * std::pow(r, -houpert_S0_);
      o.houpert_z = houpert_Z_;
      o.houpert_table = houpert_table_;
      break;
    }
  }
  o.dowson_higginson = spec_.density_model == DensityModel::kDowsonHigginson;
  o.rho_T_kg_m3 = detail::Density(spec_, T_K, kAtmosphere_Pa);  // ρ at gauge 0
  o.dh_a_1_Pa = spec_.dh_a_1_Pa;
  o.dh_b_1_Pa = spec_.dh_b_1_Pa;
  return o;
}

void IsothermalOil::Viscosity(double p_Pa, double* eta, double* dlneta_dp) const {
  static const std::array<double, 64>& exp2_table = Exp2Sixty4ths();
  const bool floored = p_Pa < 0.0;  // Gauge() floors negative absolute pressure
  const double g = Gauge(p_Pa);
  double log_eta = log_eta_offset, slope = 0.0;
  if (model == ViscosityModel::kBarus) {
    log_eta += alpha_1_Pa * g;
    slope = alpha_1_Pa;
  } else if (model == ViscosityModel::kHoupert) {
    const double x = g / kRoelandsPressure_Pa;
    const HoupertPressureTable* t = houpert_table.get();
    double q, dq;  // (1 + g/1.96e8)^Z and its derivative in x
    const double s = t != nullptr ? (x - t->x_lo) * t->inv_width : -1.0;
    if (s >= 0.0 && s < t->pieces) {
      const int k = static_cast<int>(s);
      const double d = x - t->centre[k];
      const double* a = t->coef.data() + static_cast<size_t>(k) * t->terms;
      switch (t->terms) {  // unrolled for the usual lengths
        case 2: Horner<2>(a, d, &q, &dq); break;
        case 3: Horner<3>(a, d, &q, &dq); break;
        case 4: Horner<4>(a, d, &q, &dq); break;
        case 5: Horner<5>(a, d, &q, &dq); break;
        case 6: Horner<6>(a, d, &q, &dq); break;
        case 7: Horner<7>(a, d, &q, &dq); break;
        case 8: Horner<8>(a, d, &q, &dq); break;
        case 9: Horner<9>(a, d, &q, &dq); break;
        case 10: Horner<10>(a, d, &q, &dq); break;
        default: Horner<kMaxTerms - 1>(a, d, &q, &dq); break;  // 11 terms
      }
    } else {
      q = std::exp(houpert_z * std::log1p(x));
      dq = houpert_z * q / (1.0 + x);
    }
    log_eta += houpert_scale * q;
    slope = houpert_scale * dq / kRoelandsPressure_Pa;
  }
  if (log_eta >= kMaxLogEta || floored) slope = 0.0;
  *eta = ExpKernel(std::clamp(log_eta, kMinLogEta, kMaxLogEta), exp2_table);
  *dlneta_dp = slope;
}

void IsothermalOil::Density(double p_Pa, double* rho, double* drho_dp) const {
  if (!dowson_higginson) {
    *rho = rho_T_kg_m3;
    *drho_dp = 0.0;
    return;
  }
  // Eq. 15: ρ = ρ_T [1 + a g/(1 + b g)], dρ/dg = ρ_T a/(1 + b g)².
  const double g = Gauge(p_Pa);
  const double d = 1.0 + dh_b_1_Pa * g;
  *rho = rho_T_kg_m3 * (1.0 + dh_a_1_Pa * g / d);
  *drho_dp = p_Pa < 0.0 ? 0.0 : rho_T_kg_m3 * dh_a_1_Pa / (d * d);
}

}  // namespace ringsim::lubricant
