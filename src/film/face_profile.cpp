// Ring face profile s(x) and its twisted form (SPEC §3).
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "ringsim/film/profile.hpp"

namespace ringsim::film {
namespace {

// Σ w_k ξ^k (1 − ξ)^(n−k) with w_k = C(n, k) c_k: Horner in ξ/(1 − ξ) on
// the left half and in (1 − ξ)/ξ on the right, so every power stays ≤ 1.
double BernsteinSum(const std::vector<double>& w, double xi) {
  const std::size_t n = w.size() - 1;
  if (xi <= 0.5) {
    const double t = xi / (1.0 - xi);
    double sum = w[n];
    for (std::size_t k = n; k-- > 0;) sum = sum * t + w[k];
    return sum * std::pow(1.0 - xi, static_cast<double>(n));
  }
  const double t = (1.0 - xi) / xi;
  double sum = w[0];
  for (std::size_t k = 1; k <= n; ++k) sum = sum * t + w[k];
  return sum * std::pow(xi, static_cast<double>(n));
}

// Minimum over ξ ∈ [0, 1]: the best of 16(n + 1) + 1 samples, refined by
// golden-section search between its neighbours (a polynomial of degree n
// has at most n − 1 interior extrema, several samples apart).
double BernsteinMinimum(const std::vector<double>& w) {
  const int samples = 16 * static_cast<int>(w.size()) + 1;
  int best = 0;
  double best_value = BernsteinSum(w, 0.0);
  for (int i = 1; i < samples; ++i) {
    const double v = BernsteinSum(w, static_cast<double>(i) / (samples - 1));
    if (v < best_value) best = i, best_value = v;
  }
  const double step = 1.0 / (samples - 1);
  double a = std::max(0.0, (best - 1) * step), b = std::min(1.0, (best + 1) * step);
  const double r = 0.5 * (std::sqrt(5.0) - 1.0);
  double c = b - r * (b - a), d = a + r * (b - a);
  double fc = BernsteinSum(w, c), fd = BernsteinSum(w, d);
  for (int it = 0; it < 80 && b - a > 1e-15; ++it) {
    if (fc < fd) {
      b = d, d = c, fd = fc;
      c = b - r * (b - a), fc = BernsteinSum(w, c);
    } else {
      a = c, c = d, fc = fd;
      d = a + r * (b - a), fd = BernsteinSum(w, d);
    }
  }
  return std::min({best_value, fc, fd});
}

// C(n, k) · c_k.
std::vector<double> Weights(const std::vector<double>& c) {
  const std::size_t n = c.size() - 1;
  std::vector<double> w(c.size());
  double binomial = 1.0;
  for (std::size_t k = 0; k <= n; ++k) {
    w[k] = binomial * c[k];
    binomial = binomial * static_cast<double>(n - k) / static_cast<double>(k + 1);
  }
  return w;
}

}  // namespace

FaceProfile::FaceProfile(const ProfileSpec& spec, double face_width_m)
    : spec_(spec), b_(face_width_m) {
  std::string why;
  if (!spec.IsValid(face_width_m, &why)) throw std::invalid_argument("ProfileSpec: " + why);
  if (spec_.kind == ProfileKind::kTable) {
    // Height_m is measured from the profile minimum (h_m is the minimum film,
    // SPEC §3), so a measured trace with an arbitrary datum is shifted to min 0.
    const double lowest = *std::min_element(spec_.table_s_m.begin(), spec_.table_s_m.end());
    for (double& s : spec_.table_s_m) s -= lowest;
  }
  if (spec_.kind == ProfileKind::kBernstein) {
    // The same datum for the polynomial: Σ_k B_k,n = 1, so subtracting the
    // minimum from every coefficient shifts s by exactly that constant.
    const double lowest = BernsteinMinimum(Weights(spec_.bernstein_m));
    for (double& c : spec_.bernstein_m) c -= lowest;
    bernstein_weights_ = Weights(spec_.bernstein_m);
  }
}

double FaceProfile::Height_m(double x_m) const {
  const double half = 0.5 * b_;
  switch (spec_.kind) {
    case ProfileKind::kParabolic: {
      const double r = (x_m - spec_.offset_m) / half;
      return spec_.crown_height_m * r * r;
    }
    case ProfileKind::kAsymmetric: {
      // Two parabolas meeting with zero slope at x_o, each scaled to its own
      // edge distance so that s(−b/2) = δ_top and s(b/2) = δ_bottom.
      const double d = x_m - spec_.offset_m;
      if (d < 0.0) {
        const double r = d / (spec_.offset_m + half);
        return spec_.crown_height_top_m * r * r;
      }
      const double r = d / (half - spec_.offset_m);
      return spec_.crown_height_bottom_m * r * r;
    }
    case ProfileKind::kTable: {
      const auto& xs = spec_.table_x_m;
      const auto& ss = spec_.table_s_m;
      if (!(x_m > xs.front())) return ss.front();  // clamp outside (and NaN)
      if (x_m >= xs.back()) return ss.back();
      // First knot above x; validation guarantees strictly increasing x.
      const auto it = std::upper_bound(xs.begin(), xs.end(), x_m);
      const std::size_t i = static_cast<std::size_t>(it - xs.begin());
      const double t = (x_m - xs[i - 1]) / (xs[i] - xs[i - 1]);
      return ss[i - 1] + t * (ss[i] - ss[i - 1]);
    }
    case ProfileKind::kBernstein:
      // ξ = (x + b/2)/b ∈ [0, 1] across the face.
      return BernsteinSum(bernstein_weights_, (x_m + half) / b_);
  }
  return 0.0;
}

double FaceProfile::TwistedHeight_m(double x_m, double twist_rad) const {
  // SPEC §3: s(x; β) = s(x) cos β + x sin β (rigid rotation of the face
  // about its centre for small β; x > 0 toward the crankcase).
  return Height_m(x_m) * std::cos(twist_rad) + x_m * std::sin(twist_rad);
}

}  // namespace ringsim::film
