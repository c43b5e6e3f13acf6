#pragma once
// Options of the 1D Reynolds conjunction solver (SPEC §5).
#include <string>

namespace ringsim::reynolds {

/// Divergence bound of every film solver's Newton iteration (issue 9): a
/// film pressure above 10 GPa is ten times the highest elastohydrodynamic
/// pressures, and a few times below where the piezoviscous laws overflow
/// (exp(αp) at α = 20/GPa overflows near 35 GPa); an iterate past it is
/// diverging, and the solve reports it as such [Pa].
inline constexpr double kDivergedPressure_Pa = 1e10;

/// Cavitation condition. Swift–Stieber (Reynolds) is solved as a linear
/// complementarity problem p ≥ p_cav, A p − b ≥ 0, (p − p_cav)(A p − b) = 0.
/// kJfo: mass-conserving Jakobsson–Floberg–Olsson cavitation in the p–θ
/// complementarity form (Giacopini et al. 2010): p − p_cav ≥ 0, 1 − θ ≥ 0,
/// (p − p_cav)(1 − θ) = 0 with the mass balance of ρθh (jfo1d.hpp); needs
/// method = kLcp.
enum class Cavitation { kSwiftStieber, kJfo };

/// Oil supply at the leading edge (SPEC §5, §8). kFlooded: the gap is full
/// at the edge (the seed's assumption). kStarved: the liner brings a film of
/// supply_film_m ahead of the ring, entering with θ = 2 h_s / h (the layer
/// moves at U, the gap's Couette flux is U/2); the inlet meniscus follows
/// from mass conservation. Needs cavitation = kJfo.
enum class Inlet { kFlooded, kStarved };

/// Where a starved inlet's supply film comes from (SPEC §8). kConstant:
/// supply_film_m ahead of the ring on every stroke. kLiner: the film the ring
/// itself left on the liner on its previous pass, tracked along the liner
/// (cycle/liner_film.hpp); supply_film_m where it has not passed yet.
enum class Supply { kConstant, kLiner };

/// kLcp: primal–dual active-set (semismooth Newton) on the tridiagonal
/// system, with pressure-dependent viscosity/density updated inside the
/// same iteration. kSor: the seed's projected successive over-relaxation
/// with the relative-change stopping rule of its Eq. 20 (the baseline).
enum class Method { kLcp, kSor };

struct ReynoldsOptions {
  int nodes = 200;                    ///< grid nodes across the face [-], ≥ 5
  Cavitation cavitation = Cavitation::kSwiftStieber;
  Method method = Method::kLcp;
  Inlet inlet = Inlet::kFlooded;
  Supply supply = Supply::kConstant;  ///< starved inlet only
  double supply_film_m = 1e-6;        ///< starved inlet: oil film on the liner ahead of the ring [m], > 0
  double cavitation_pressure_Pa = 101325.0;  ///< p_cav, absolute [Pa]
  /// LCP convergence: the natural residual max|min(p − p_cav, F/A_ii)| is at
  /// most tolerance × the film's pressure scale. (SOR stops on sor_tolerance.)
  double tolerance = 1e-10;
  int max_iterations = 200;           ///< LCP iterations [-]; the solver allows at least `nodes`
  double sor_relaxation = 1.8;        ///< SOR over-relaxation γ (seed Eq. 19), in (0, 2)
  double sor_tolerance = 1e-5;        ///< SOR stopping value of Eq. 20 [-]
  int sor_max_sweeps = 2000000;       ///< SOR sweep limit [-]
  bool IsValid(std::string* why) const;
};

}  // namespace ringsim::reynolds
