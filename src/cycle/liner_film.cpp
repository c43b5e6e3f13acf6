// SPEC §8: the liner's oil film, swept by the leading edge and laid down by
// the trailing edge of the ring.
#include "ringsim/cycle/liner_film.hpp"

#include <algorithm>
#include <cmath>

#include "ringsim/common/input_error.hpp"

namespace ringsim::cycle {

LinerFilm::LinerFilm(double z_begin_m, double z_end_m, int cells, double initial_m)
    : z0_(z_begin_m), dz_((z_end_m - z_begin_m) / cells) {
  if (!(z_end_m > z_begin_m) || cells < 1 || !(initial_m >= 0.0))
    throw SolverError("LinerFilm: needs z_end > z_begin, at least one cell and a film >= 0");
  centre_.resize(cells);
  for (int k = 0; k < cells; ++k) centre_[k] = z0_ + (k + 0.5) * dz_;
  film_.assign(cells, initial_m);
}

double LinerFilm::Mean(double a, double b, double outside_m) const {
  if (a > b) std::swap(a, b);
  const int n = static_cast<int>(film_.size());
  if (b - a <= 1e-12 * dz_) {  // a point: the film of its cell
    const int k = static_cast<int>(std::floor((a - z0_) / dz_));
    return k >= 0 && k < n ? film_[k] : outside_m;
  }
  const double z_end = z0_ + n * dz_;
  double sum = 0.0;
  // Outside the tracked liner.
  sum += outside_m * (std::max(0.0, std::min(b, z0_) - a) + std::max(0.0, b - std::max(a, z_end)));
  const int k0 = std::max(0, static_cast<int>(std::floor((a - z0_) / dz_)));
  const int k1 = std::min(n - 1, static_cast<int>(std::floor((b - z0_) / dz_)));
  for (int k = k0; k <= k1; ++k) {
    const double lo = std::max(a, z0_ + k * dz_), hi = std::min(b, z0_ + (k + 1) * dz_);
    if (hi > lo) sum += film_[k] * (hi - lo);
  }
  return sum / (b - a);
}

void LinerFilm::Deposit(double a, double b, double h_m) {
  if (a > b) std::swap(a, b);
  const int n = static_cast<int>(film_.size());
  const int k0 = std::max(0, static_cast<int>(std::floor((a - z0_) / dz_)));
  const int k1 = std::min(n - 1, static_cast<int>(std::floor((b - z0_) / dz_)));
  for (int k = k0; k <= k1; ++k) {
    const double lo = std::max(a, z0_ + k * dz_), hi = std::min(b, z0_ + (k + 1) * dz_);
    if (hi <= lo) continue;
    const double w = (hi - lo) / dz_;
    film_[k] = (1.0 - w) * film_[k] + w * h_m;
  }
}

double LinerFilm::Volume_m2() const {
  double v = 0.0;
  for (double h : film_) v += h;
  return v * dz_;
}

}  // namespace ringsim::cycle
