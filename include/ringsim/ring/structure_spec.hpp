#pragma once
// How the ring's structure is modelled: rigid (the seed's "rigid ring") or
// an elastic split ring reduced to its modes (SPEC §6). Read from [ring]
// model and [ring.structure] (docs/formats.md); SI units inside.
#include <string>
#include <vector>

namespace ringsim::ring {

/// [ring] model: the ring as one rigid body (h_m only), or elastic (modes).
enum class RingModel { kRigid, kElastic };

/// How the modal coordinates follow the loads through the cycle.
enum class RingIntegrator {
  kNewmark,     ///< Newmark average acceleration, unconditionally stable
  kQuasiStatic  ///< stiffness only: ζ = Q/ω² for every flexible mode
};

/// Bore distortion R_b(φ) = R_0 + Σ_n (a_n cos nφ + b_n sin nφ), n = 2, 3, …
/// (SPEC §6), φ from the ring gap centre. Element i of each array is order
/// n = i + 2; the arrays may have different lengths (missing terms are 0).
struct BoreShape {
  std::vector<double> cos_m;  ///< a_2, a_3, … [m]
  std::vector<double> sin_m;  ///< b_2, b_3, … [m]
  /// R_b(φ) − R_0 [m].
  double Deviation_m(double phi_rad) const;
  bool Round() const;
  bool IsValid(std::string* why) const;
};

struct RingStructureSpec {
  RingModel model = RingModel::kRigid;     ///< [ring] model
  int elements = 72;                       ///< curved-beam elements over the arc [-]
  int in_plane_modes = 10;                 ///< flexible in-plane modes kept for the cycle [-]
  int out_of_plane_modes = 10;             ///< flexible out-of-plane modes kept for the cycle [-]
  double damping_ratio = 0.02;             ///< modal damping ratio ζ of every kept mode [-]
  /// Ring gap, measured along the bore (outer face) [m]. SPEC §6 and the seed
  /// (§2.8, after Mishra et al.) give 0.1–0.2 mm for the fitted ring.
  double gap_at_bore_m = 0.15e-3;
  RingIntegrator integrator = RingIntegrator::kNewmark;
  BoreShape bore;                          ///< bore distortion orders 2… [m]
  bool IsValid(std::string* why) const;
};

}  // namespace ringsim::ring
