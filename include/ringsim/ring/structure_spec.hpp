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

/// How the piston's groove holds the ring out of plane (SPEC §6, Eq. 4:
/// the groove reaction; docs/theory.md, "Groove flank").
enum class GrooveModel {
  kFlanks,  ///< the ring sits on the flank its axial load presses it onto; the flank restrains its twist
  kNone     ///< a free ring: no groove reaction (the twist of the film's moments alone)
};

/// The Winkler stiffness of the flank contact when none is given:
/// E_groove / w_c with E_groove = 70 GPa (the piston's aluminium alloy),
/// i.e. a contact layer as deep as it is wide (docs/theory.md, "Groove flank") [Pa].
inline constexpr double kDefaultGrooveModulus_Pa = 70e9;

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
  RingIntegrator integrator = RingIntegrator::kNewmark;
  // The film ↔ ring iteration of each crank step (cycle/elastic_coupling.hpp):
  // it stops when no column's film offset Δ_j moves more than the tolerance.
  double coupling_tolerance_m = 1e-9;      ///< max |Δ_j change| of a converged step [m]
  int max_coupling_iterations = 30;        ///< film ↔ ring iterations per crank step [-]
  /// Factor on the (Newton) updates of Δ, (0, 1] [-]: the first of a
  /// crank step's; once an update has done what its linear model predicted
  /// the later ones (and the next steps') take the full step, until a
  /// halving (docs/theory.md, "Elastic ring in the cycle", step 4).
  double coupling_relaxation = 1.0;
  /// Twist (out_of_plane_modes > 0): the step is converged when no ring
  /// column's twist β_j differs from the ring's answer by more than this [rad].
  double twist_tolerance_rad = 1e-6;
  /// Static correction of the truncated in-plane modes (mode acceleration):
  /// the flexible in-plane modes not kept answer the radial loads
  /// quasi-statically, through the few shapes of their residual flexibility
  /// at the film columns (ModalBasis). Off: the kept modes alone, whose
  /// ring ends are too stiff unless about one mode per 5 film columns is
  /// kept (docs/theory.md, "Static correction of the truncated modes").
  bool static_correction = true;
  /// Out of plane (out_of_plane_modes > 0): the groove's flank reaction.
  GrooveModel groove = GrooveModel::kFlanks;
  /// Radial width w_c of the flank contact [m]; 0: the ring's radial width a
  /// (cycle::RingSpec::radial_width_m). At most a (cycle::Problem::IsValid).
  double flank_contact_width_m = 0.0;
  /// Winkler stiffness k_n of the flank contact, contact pressure per unit
  /// axial closure [Pa/m]; 0: kDefaultGrooveModulus_Pa / w_c. The flank's
  /// rotational stiffness is k_β = k_n w_c³/12 per unit length [N·m/m per rad].
  double flank_stiffness_Pa_per_m = 0.0;
  // The gap ([ring] gap_width_mm) and the bore shape ([bore]) belong to the
  // whole problem (the 2D film uses them too): cycle::RingSpec::gap_width_m,
  // cycle::BoreSpec.
  bool IsValid(std::string* why) const;
};

}  // namespace ringsim::ring
