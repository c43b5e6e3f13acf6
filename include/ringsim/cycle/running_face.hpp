#pragma once
// The pressures on the ring at one crank angle of a simulated cycle, as
// plain values for the cross-section FE (section module, docs/theory.md
// "Cross-section FE: loads"): gas above, behind and below the ring, the
// film and asperity pressure across the running face, the ring tension.
#include <vector>

#include "ringsim/cycle/cycle_result.hpp"
#include "ringsim/cycle/problem.hpp"

namespace ringsim::cycle {

struct RunningFaceState {
  double crank_deg = 0.0;          ///< the cycle step used (nearest to the request) [°]
  double h_min_m = 0.0;            ///< h_m there [m]
  double sliding_m_s = 0.0;        ///< U = −U_p [m/s]
  double cylinder_Pa = 0.0;        ///< p_c, above and behind the ring [Pa]
  double below_ring_Pa = 0.0;      ///< p_l [Pa]
  double elastic_pressure_Pa = 0.0;  ///< p_e = 2F_t/(D b) [Pa]
  /// Conjunction grid positions across the face, combustion-side edge
  /// first: −b/2 … b/2 (the axial coordinate from the top is x − x_m.front()) [m].
  std::vector<double> x_m;
  std::vector<double> film_Pa;     ///< film pressure, absolute [Pa]
  std::vector<double> asperity_Pa; ///< Greenwood–Tripp asperity pressure [Pa]
  double film_N_per_m = 0.0;       ///< ∫ p dx re-solved here [N/m]
  double cycle_film_N_per_m = 0.0; ///< the same from the cycle result (a check) [N/m]
  double asperity_N_per_m = 0.0;   ///< ∫ p_a dx [N/m]
  double applied_N_per_m = 0.0;    ///< w_e + w_g [N/m]
};

/// Re-solves the conjunction of `result`'s step nearest `crank_deg` at its
/// h_m. With squeeze, the previous step's ρh comes from a steady solve at
/// that step's h_m (the density history differs from the cycle's only
/// through the pressure dependence of ρ).
RunningFaceState RunningFaceAt(const Problem& problem, const CycleResult& result, double crank_deg);

}  // namespace ringsim::cycle
