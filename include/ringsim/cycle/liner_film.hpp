#pragma once
// The oil film on the liner along the ring's travel (SPEC §8, issue 3): a
// starved ring takes its supply from the film it left on the previous pass.
// The liner is divided into cells of equal length along z (the ring
// position below its TDC position, + toward BDC); each holds a film
// thickness [m], piecewise constant. Ahead of the moving ring the leading
// edge sweeps a band whose mean film is the supply of that crank step; the
// trailing edge lays down the film the conjunction leaves behind.
#include <vector>

namespace ringsim::cycle {

class LinerFilm {
 public:
  LinerFilm() = default;
  /// Cells over [z_begin, z_end] (> z_begin), count ≥ 1, all holding initial_m.
  LinerFilm(double z_begin_m, double z_end_m, int cells, double initial_m);

  /// Mean film over the band between a and b (either order) [m]; parts of
  /// the band outside the tracked liner count as outside_m. A band of zero
  /// length gives the film at that point.
  double Mean(double a_m, double b_m, double outside_m) const;
  /// Lays film h_m over the band between a and b: each cell takes the
  /// length-weighted mix of its old film and h_m over the part covered.
  void Deposit(double a_m, double b_m, double h_m);
  /// Oil on the tracked liner per unit circumferential length, Σ h·Δz [m²].
  double Volume_m2() const;

  const std::vector<double>& cell_centre_m() const { return centre_; }
  const std::vector<double>& film_m() const { return film_; }

 private:
  double z0_ = 0.0, dz_ = 1.0;
  std::vector<double> centre_, film_;
};

}  // namespace ringsim::cycle
