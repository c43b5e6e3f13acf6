// Asperity load, real contact area and boundary friction per unit nominal
// area (SPEC §5, seed Eqs. 22, 25, 26; Greenwood & Tripp 1970/71, boundary
// shear after Styles et al. 2014).
#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include "ringsim/contact/contact.hpp"
#include "seed_polynomials.hpp"

namespace ringsim::contact {
namespace {

// Greenwood & Tripp's constant with E* = [(1−ν1²)/E1 + (1−ν2²)/E2]⁻¹. The
// seed prints 16√2π/15, which is this constant for the "E′ = 2E*" convention;
// multiplied by our E* it doubles the load (docs/theory.md).
constexpr double kGreenwoodTrippK = 8.0 * std::numbers::sqrt2 * std::numbers::pi / 15.0;

}  // namespace

AsperityModel::AsperityModel(const ContactSpec& spec) : spec_(spec) {
  std::string why;
  if (!spec.IsValid(&why)) throw std::invalid_argument("ContactSpec: " + why);
  sigma_ = std::hypot(spec.liner_rq_m, spec.ring_rq_m);
  e_star_ = 1.0 / ((1.0 - spec.liner_poisson * spec.liner_poisson) / spec.liner_modulus_Pa +
                   (1.0 - spec.ring_poisson * spec.ring_poisson) / spec.ring_modulus_Pa);
  if (!spec.enabled) return;  // factors stay 0: smooth surfaces, no contact
  const double k = spec.convention == GtConvention::kSeed ? 2.0 * kGreenwoodTrippK
                                                          : kGreenwoodTrippK;
  const double zks2 = spec.zeta_kappa_sigma * spec.zeta_kappa_sigma;
  load_factor_ = k * zks2 * std::sqrt(spec.sigma_over_kappa) * e_star_;
  area_factor_ = std::numbers::pi * std::numbers::pi * zks2;
}

double AsperityModel::F52(double lambda) const {
  return spec_.functions == GtFunctions::kSeedPolynomial ? SeedPolyF5_2(lambda)
                                                         : GtF5_2(lambda);
}

double AsperityModel::F2(double lambda) const {
  return spec_.functions == GtFunctions::kSeedPolynomial ? SeedPolyF2(lambda) : GtF2(lambda);
}

double AsperityModel::Pressure_Pa(double h_m) const {
  if (!spec_.enabled) return 0.0;
  return load_factor_ * F52(h_m / sigma_);
}

double AsperityModel::PressureDerivative_Pa_m(double h_m) const {
  if (!spec_.enabled) return 0.0;
  const double lambda = h_m / sigma_;
  // Exact: F_n' = −n F_{n−1} (differentiate under the integral), so
  // dF_5/2/dλ = −(5/2) F_3/2; the seed option differentiates its quintic.
  const double dF = spec_.functions == GtFunctions::kSeedPolynomial
                        ? detail::SeedPolyF5_2Derivative(lambda)
                        : -2.5 * GtF3_2(lambda);
  return load_factor_ * dF / sigma_;
}

double AsperityModel::AreaFraction(double h_m) const {
  if (!spec_.enabled) return 0.0;
  // The real area cannot exceed the nominal one; the GT form would for
  // deep (unphysical) penetrations.
  return std::clamp(area_factor_ * F2(h_m / sigma_), 0.0, 1.0);
}

double AsperityModel::BoundaryShear_Pa(double h_m) const {
  return BoundaryShear_Pa(h_m, AreaFraction(h_m));
}

double AsperityModel::BoundaryShear_Pa(double h_m, double area_fraction) const {
  if (!spec_.enabled) return 0.0;
  return spec_.eyring_stress_Pa * area_fraction + spec_.boundary_shear_coefficient * Pressure_Pa(h_m);
}

}  // namespace ringsim::contact
