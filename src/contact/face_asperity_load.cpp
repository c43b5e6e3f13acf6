// Tabulated face-integrated asperity load (SPEC §5, seed Eq. 22); see the
// header for why and how.
#include "ringsim/contact/face_asperity_load.hpp"

#include <algorithm>
#include <cmath>

#include "chebyshev.hpp"

namespace ringsim::contact {
namespace {

// Table on λ_m ∈ [0, 8] (the radial balance keeps h_m > 0; at and beyond
// the negligible-contact film 8σ there is no load). Intervals of 0.5 with
// 18 coefficients, as the Greenwood–Tripp tables of ln G_n.
constexpr double kLo = 0.0;
constexpr double kWidth = 0.5;
constexpr int kIntervals = 16;
constexpr int kCoefficients = 18;
constexpr double kHi = kLo + kWidth * kIntervals;
// Nodes up to 12σ enter the tabulated sums: beyond, F_{5/2} and F_{3/2} are
// below 1e-31, 1e-17 of their value at 8σ, so the sums are smooth in λ_m
// (no node drops out where it would still show).
constexpr double kTableCutoffSigma = 12.0;

// The area table: ln(A_e/A) = ln(π²(ζκσ)² F_2(λ)) on [0, 8] in intervals
// of 1/8 with 8 coefficients (4e-13 from the closed form, its own
// rounding level; 7 give the same). ln F_2 is analytic near the real axis
// (≈ −λ²/2 − 3 ln λ + const for large λ), so on short intervals a low
// degree reaches rounding level; the short Clenshaw chain is the point.
constexpr double kAreaWidth = 0.125;
constexpr int kAreaIntervals = 64;
constexpr int kAreaCoefficients = 8;
constexpr double kAreaHi = kAreaWidth * kAreaIntervals;

}  // namespace

FaceAsperityLoad::FaceAsperityLoad(const AsperityModel& model, std::vector<double> offsets_m,
                                   std::vector<double> weights_m)
    : model_(model), offsets_m_(std::move(offsets_m)), weights_m_(std::move(weights_m)) {
  // The seed polynomials are clamped at their roots (kinks), so they are
  // summed directly; so is a face without contact.
  if (!model.spec().enabled || model.spec().functions != GtFunctions::kExact) return;
  const double sigma = model.sigma_m();
  {
    // Tabulated only where the model's clamp to A_e ≤ A cannot act (F_2 is
    // largest at λ = 0).
    const auto x = detail::ChebyshevNodes(0.0, kAreaWidth, kAreaIntervals, kAreaCoefficients);
    std::vector<double> log_a(x.size());
    bool ok = model.AreaFraction(0.0) < 1.0;
    for (size_t k = 0; k < x.size() && ok; ++k) {
      const double a = model.AreaFraction(x[k] * sigma);
      ok = a > 0.0;
      log_a[k] = ok ? std::log(a) : 0.0;
    }
    if (ok) log_area_ = detail::ChebyshevFit(log_a, kAreaIntervals, kAreaCoefficients);
  }
  const auto x = detail::ChebyshevNodes(kLo, kWidth, kIntervals, kCoefficients);
  std::vector<double> log_w(x.size()), log_s(x.size());
  for (size_t k = 0; k < x.size(); ++k) {
    double w, s;
    Sum(x[k] * sigma, kTableCutoffSigma * sigma, &w, &s);
    if (!(w > 0.0 && s < 0.0)) return;  // nothing to take the log of: sum directly
    log_w[k] = std::log(w);
    log_s[k] = std::log(-s);
  }
  log_load_ = detail::ChebyshevFit(log_w, kIntervals, kCoefficients);
  log_slope_ = detail::ChebyshevFit(log_s, kIntervals, kCoefficients);
}

void FaceAsperityLoad::Sum(double h_min_m, double cutoff_m, double* load, double* slope) const {
  double w = 0.0, s = 0.0;
  for (size_t i = 0; i < offsets_m_.size(); ++i) {
    const double h = h_min_m + offsets_m_[i];
    if (h >= cutoff_m) continue;
    w += weights_m_[i] * model_.Pressure_Pa(h);
    s += weights_m_[i] * model_.PressureDerivative_Pa_m(h);
  }
  *load = w;
  *slope = s;
}

void FaceAsperityLoad::Evaluate(double h_min_m, double* load, double* slope) const {
  const double cutoff = model_.negligible_contact_film_m();
  if (h_min_m >= cutoff) {  // no node is in contact (offsets ≥ 0)
    *load = *slope = 0.0;
    return;
  }
  const double lambda = h_min_m / model_.sigma_m();
  if (!tabulated() || !(lambda >= kLo && lambda <= kHi)) {
    Sum(h_min_m, cutoff, load, slope);
    return;
  }
  const int i = std::min(static_cast<int>((lambda - kLo) / kWidth), kIntervals - 1);
  const double t = 2.0 * (lambda - (kLo + i * kWidth)) / kWidth - 1.0;
  *load = std::exp(detail::Clenshaw(log_load_.data() + i * kCoefficients, kCoefficients, t));
  *slope = -std::exp(detail::Clenshaw(log_slope_.data() + i * kCoefficients, kCoefficients, t));
}

double FaceAsperityLoad::AreaFraction(double h_m) const {
  const double lambda = h_m / model_.sigma_m();
  if (!area_tabulated() || !(lambda >= 0.0 && lambda <= kAreaHi)) return model_.AreaFraction(h_m);
  const int i = std::min(static_cast<int>(lambda / kAreaWidth), kAreaIntervals - 1);
  const double t = 2.0 * (lambda - i * kAreaWidth) / kAreaWidth - 1.0;
  return std::exp(detail::Clenshaw(log_area_.data() + i * kAreaCoefficients, kAreaCoefficients, t));
}

}  // namespace ringsim::contact
