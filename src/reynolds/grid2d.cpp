// SPEC §5 (2D Reynolds over (x, φ)) and seed Eq. 35 (ring gap): the grid,
// the gap sector and the composition of h(x, φ).
#include "ringsim/reynolds/grid2d.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "ringsim/common/input_error.hpp"

namespace ringsim::reynolds {
namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;

/// Angular distance in [0, π].
double AngularDistance(double a, double b) {
  double d = std::fmod(std::abs(a - b), kTwoPi);
  return d > std::numbers::pi ? kTwoPi - d : d;
}

double Wrap(double phi) {
  double w = std::fmod(phi, kTwoPi);
  return w < 0.0 ? w + kTwoPi : w;
}

void Require(bool ok, const std::string& key, const std::string& why) {
  if (!ok) throw InputError("", 0, key, why);
}

}  // namespace

Grid2D::Grid2D(double face_width_m, int x_nodes, double bore_radius_m, int phi_nodes,
               const RingGap& g) {
  Require(face_width_m > 0.0 && std::isfinite(face_width_m), "reynolds2d.face_width",
          "must be positive");
  Require(x_nodes >= 3, "reynolds2d.x_nodes", "must be at least 3");
  Require(phi_nodes >= 4, "reynolds2d.phi_nodes", "must be at least 4");
  Require(bore_radius_m > 0.0 && std::isfinite(bore_radius_m), "reynolds2d.bore_radius",
          "must be positive");
  Require(g.width_m >= 0.0 && std::isfinite(g.width_m), "reynolds2d.gap_width",
          "must be finite and ≥ 0");
  Require(g.width_m < std::numbers::pi * bore_radius_m, "reynolds2d.gap_width",
          "must be less than half the bore circumference");
  x = Grid1D(face_width_m, x_nodes);
  radius_m = bore_radius_m;
  dphi_rad = kTwoPi / phi_nodes;
  dy_m = radius_m * dphi_rad;
  phi_rad.resize(phi_nodes);
  for (int j = 0; j < phi_nodes; ++j) phi_rad[j] = j * dphi_rad;
  gap = g;
  gap_column.assign(phi_nodes, 0);
  if (gap.width_m > 0.0) {
    const double half = 0.5 * gap.width_m / radius_m;
    int nearest = 0;
    double best = INFINITY;
    for (int j = 0; j < phi_nodes; ++j) {
      const double d = AngularDistance(phi_rad[j], gap.centre_rad);
      if (d <= half) gap_column[j] = 1;
      if (d < best) best = d, nearest = j;
    }
    gap_column[nearest] = 1;  // a gap narrower than dφ still opens one column
  }
}

CircumferentialShape FourierShape(std::vector<double> a_m, std::vector<double> b_m) {
  for (double v : a_m) Require(std::isfinite(v), "reynolds2d.fourier", "coefficients must be finite");
  for (double v : b_m) Require(std::isfinite(v), "reynolds2d.fourier", "coefficients must be finite");
  return [a = std::move(a_m), b = std::move(b_m)](double phi) {
    double s = a.empty() ? 0.0 : a[0];
    for (std::size_t n = 1; n < a.size(); ++n) s += a[n] * std::cos(n * phi);
    for (std::size_t n = 1; n < b.size(); ++n) s += b[n] * std::sin(n * phi);
    return s;
  };
}

CircumferentialShape TableShape(std::vector<double> phi, std::vector<double> dh) {
  Require(!phi.empty() && phi.size() == dh.size(), "reynolds2d.table",
          "needs equally many angles and film values (at least one)");
  for (std::size_t k = 0; k < phi.size(); ++k) {
    Require(std::isfinite(phi[k]) && std::isfinite(dh[k]), "reynolds2d.table", "values must be finite");
    Require(phi[k] >= 0.0 && phi[k] < kTwoPi, "reynolds2d.table", "angles must lie in [0, 2π)");
    Require(k == 0 || phi[k] > phi[k - 1], "reynolds2d.table", "angles must increase");
  }
  return [phi = std::move(phi), dh = std::move(dh)](double at) {
    const std::size_t n = phi.size();
    if (n == 1) return dh[0];
    const double w = Wrap(at);
    // Segment k → k+1 (the last one wraps through 2π).
    const auto it = std::upper_bound(phi.begin(), phi.end(), w);
    const std::size_t hi = it == phi.end() ? 0 : static_cast<std::size_t>(it - phi.begin());
    const std::size_t lo = hi == 0 ? n - 1 : hi - 1;
    double span = phi[hi] - phi[lo];
    double off = w - phi[lo];
    if (span <= 0.0) span += kTwoPi;
    if (off < 0.0) off += kTwoPi;
    const double t = off / span;
    return (1.0 - t) * dh[lo] + t * dh[hi];
  };
}

std::vector<double> ComposeFilm(const Grid2D& g, std::span<const double> profile, double h_m,
                                const CircumferentialShape& shape) {
  Require(static_cast<int>(profile.size()) == g.nx(), "reynolds2d.profile",
          "needs one value per x-node (" + std::to_string(g.nx()) + "), got " +
              std::to_string(profile.size()));
  std::vector<double> h(g.size());
  for (int j = 0; j < g.nphi(); ++j) {
    const double dh = shape ? shape(g.phi_rad[j]) : 0.0;
    for (int i = 0; i < g.nx(); ++i) {
      const double v = profile[i] + h_m + dh;
      Require(v > 0.0 && std::isfinite(v), "reynolds2d.film",
              "film thickness must be positive (column " + std::to_string(j) + ", node " +
                  std::to_string(i) + ")");
      h[g.Index(i, j)] = v;
    }
  }
  return h;
}

}  // namespace ringsim::reynolds
