#pragma once
// A design study (the [optimisation] section, docs/formats.md): which
// problem-file numbers are design variables, at which operating points the
// ring is judged, what is minimised and what must hold (docs/theory.md,
// "Design optimisation"). Values are in file units, as in the file.
#include <string>
#include <utility>
#include <vector>

#include "ringsim/inverse/optimiser.hpp"
#include "ringsim/inverse/parameter_set.hpp"

namespace ringsim::inverse {

/// The cycle output minimised (SPEC §7), weighted over the operating points.
enum class DesignObjective {
  kMeanPower,  ///< cycle-mean friction power [W]
  kFmep,       ///< ring friction mean effective pressure [Pa]
};

/// A cycle output that a constraint bounds; the unit is in the file name.
enum class DesignQuantity {
  kFilmMin,          ///< "h_min_um": min over the cycle of h_m(θ) [µm]
  kAsperityLoadMax,  ///< "asperity_load_max_N": max over the cycle of W_a [N]
  kOilFlowMax,       ///< "oil_flow_max_g_s": max over the cycle of |ṁ| [g/s]
  kOilFlowMean,      ///< "oil_flow_mean_g_s": cycle mean of |ṁ| [g/s]
  kTension,          ///< "tangential_tension_N": the ring's F_t (sealing) [N]
};

enum class BoundKind { kMin, kMax };  ///< quantity ≥ limit, or ≤ limit

/// How the film constraint is given to NLopt (docs/theory.md, KS aggregate).
enum class FilmAggregate {
  kAuto,  ///< KS for gradient algorithms (LD_…, or an LD_ local/polish), else kMin
  kMin,   ///< exact minimum of h_m over the cycle, one constraint per point
  kKs,    ///< Kreisselmeier–Steinhauser aggregate of every crank step and point
};

struct OperatingPoint {
  std::string name;
  double weight = 1.0;  ///< weight of this point's objective [-], > 0
  /// Problem keys overridden at this point: (path, TOML literal), e.g.
  /// ("engine.speed_rpm", "2000").
  std::vector<std::pair<std::string, std::string>> set;
};

struct DesignConstraint {
  DesignQuantity quantity = DesignQuantity::kFilmMin;
  BoundKind bound = BoundKind::kMin;
  double limit = 0.0;           ///< in the quantity's unit; > 0 for kFilmMin
  std::string operating_point;  ///< "" = at every operating point
};

struct DesignOptions {
  OptimiserOptions optimiser;
  DesignObjective objective = DesignObjective::kMeanPower;
  FilmAggregate film_aggregate = FilmAggregate::kAuto;
  /// KS sharpness ρ on the normalised film margin (h_lim − h)/h_lim [-]; > 0.
  /// The aggregate overestimates the worst margin by at most ln(N)/ρ.
  double ks_rho = 200.0;
  /// Threads over operating points; 0 = one per point (at most the cores).
  int threads = 0;
  /// Rules: the optimiser's; ks_rho > 0 and finite; threads ≥ 0.
  bool IsValid(std::string* why) const;
};

struct DesignStudy {
  std::vector<FreeParameter> variables;  ///< finite bounds each
  std::vector<OperatingPoint> points;    ///< at least one
  std::vector<DesignConstraint> constraints;
  DesignOptions options;
};

/// File names of the enums ("mean_power_W", "h_min_um", …).
const char* ToString(DesignObjective o);
const char* ToString(DesignQuantity q);
const char* ToString(FilmAggregate a);
/// "W" for mean power, "Pa" for FMEP.
const char* Unit(DesignObjective o);

}  // namespace ringsim::inverse
