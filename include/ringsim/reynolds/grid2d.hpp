#pragma once
// 2D finite-volume grid of the ring–liner conjunction over (x, φ) (SPEC §5,
// Reynolds in (x, y = Rφ)): x across the face as Grid1D (Dirichlet p_c at
// node 0, p_l at node N−1), φ around the circumference, periodic, with
// n_phi uniform columns φ_j = φ_0 + j·2π/n_phi. An optional ring gap is an
// angular sector centred on gap_centre_rad where the film is open to the
// gas: its columns are held at the gap pressure (seed Eq. 35,
// p(x, 0) = p(x, 2π) = (p_l + p_c)/2 unless given).
#include <functional>
#include <limits>
#include <span>
#include <string>
#include <vector>

#include "ringsim/reynolds/grid.hpp"

namespace ringsim::reynolds {

/// The ring gap (seed Eq. 35). width_m = 0: no gap (fully periodic film).
struct RingGap {
  double width_m = 0.0;          ///< gap arc length at the bore radius [m], ≥ 0 (seed: 0.1–0.2 mm)
  double centre_rad = 0.0;       ///< φ of the gap centre [rad]
  /// Gap pressure [Pa]; NaN (default) means the Eq. 35 mean (p_c + p_l)/2.
  double pressure_Pa = std::numeric_limits<double>::quiet_NaN();
};

struct Grid2D {
  Grid2D() = default;
  /// Throws ringsim::InputError for face width ≤ 0, x_nodes < 3,
  /// phi_nodes < 4, radius ≤ 0, or a gap wider than half the bore.
  Grid2D(double face_width_m, int x_nodes, double bore_radius_m, int phi_nodes,
         const RingGap& gap = {});

  int nx() const { return x.nodes(); }
  int nphi() const { return static_cast<int>(phi_rad.size()); }
  int size() const { return nx() * nphi(); }
  /// Node index of (i across the face, j around): column-major by φ.
  int Index(int i, int j) const { return j * nx() + i; }

  Grid1D x;                       ///< the x-grid (identical to the 1D solver's)
  double radius_m = 0.0;          ///< bore radius R [m]
  double dphi_rad = 0.0;          ///< column spacing 2π/n_phi [rad]
  double dy_m = 0.0;              ///< R·dφ [m]
  std::vector<double> phi_rad;    ///< column angles [rad], φ_0 = 0
  RingGap gap;
  /// 1 for the columns inside the gap sector (|φ_j − φ_gap| ≤ width/(2R),
  /// and at least the nearest column when width > 0).
  std::vector<char> gap_column;
};

/// Circumferential film variation Δh(φ) [m] added to the face profile.
using CircumferentialShape = std::function<double(double phi_rad)>;

/// Bore distortion Σ_n a_n cos(nφ) + b_n sin(nφ): a[n], b[n] for order n
/// (index 0 is the mean offset a_0; b[0] unused). Positive Δh = wider gap.
CircumferentialShape FourierShape(std::vector<double> a_m, std::vector<double> b_m);

/// Periodic linear interpolation in a table (φ_k [rad] ascending in
/// [0, 2π), Δh_k [m]). Throws InputError for unsorted or mismatched tables.
CircumferentialShape TableShape(std::vector<double> phi_rad, std::vector<double> dh_m);

/// h(x_i, φ_j) = profile_i + h_m + Δh(φ_j) at the nodes, size nx·n_phi
/// (Grid2D::Index). profile has nx entries (face profile s(x) at the
/// x-nodes). Throws InputError when sizes differ or any h ≤ 0.
std::vector<double> ComposeFilm(const Grid2D& grid, std::span<const double> profile_m, double h_m,
                                const CircumferentialShape& shape);

}  // namespace ringsim::reynolds
