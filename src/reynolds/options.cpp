#include "ringsim/common/validation.hpp"
#include "ringsim/reynolds/options.hpp"

#include <cmath>
#include <sstream>

namespace ringsim::reynolds {
bool ReynoldsOptions::IsValid(std::string* why) const {
  if (nodes < 5) return validation::RejectField(why, "nodes", nodes, "must be at least 5");
  if (!std::isfinite(cavitation_pressure_Pa) || !(cavitation_pressure_Pa >= 0.0))
    return validation::RejectField(why, "cavitation_pressure_Pa", cavitation_pressure_Pa, "must be finite and >= 0");
  if (!(tolerance > 0.0) || tolerance >= 1.0) return validation::RejectField(why, "tolerance", tolerance, "must be in (0, 1)");
  if (max_iterations < 1) return validation::RejectField(why, "max_iterations", max_iterations, "must be at least 1");
  if (!(sor_relaxation > 0.0 && sor_relaxation < 2.0))
    return validation::RejectField(why, "sor_relaxation", sor_relaxation, "must be in (0, 2) (seed Eq. 19)");
  if (!(sor_tolerance > 0.0) || sor_tolerance >= 1.0)
    return validation::RejectField(why, "sor_tolerance", sor_tolerance, "must be in (0, 1)");
  if (cavitation == Cavitation::kJfo && method != Method::kLcp)
    return validation::Reject(why, "cavitation = \"jfo\": needs method = \"lcp\" (the SOR baseline "
                                   "solves Swift-Stieber only)");
  if (!std::isfinite(supply_film_m) || !(supply_film_m > 0.0))
    return validation::RejectField(why, "supply_film_m", supply_film_m, "must be finite and > 0");
  if (inlet == Inlet::kStarved && cavitation != Cavitation::kJfo)
    return validation::Reject(why, "inlet = \"starved\": needs cavitation = \"jfo\" (a starved inlet is a "
                                   "mass balance)");
  if (sor_max_sweeps < 1) return validation::RejectField(why, "sor_max_sweeps", sor_max_sweeps, "must be at least 1");
  return true;
}

}  // namespace ringsim::reynolds
