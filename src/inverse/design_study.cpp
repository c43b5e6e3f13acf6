// Design-study options and enum names (see header).
#include "ringsim/inverse/design_study.hpp"

#include <cmath>

#include "ringsim/common/validation.hpp"
#include "ringsim/io/design_enum_names.hpp"

namespace ringsim::inverse {

bool DesignOptions::IsValid(std::string* why) const {
  if (!optimiser.IsValid(why)) return false;
  if (!(ks_rho > 0.0) || !std::isfinite(ks_rho))
    return validation::RejectField(why, "ks_rho", ks_rho, "must be > 0 and finite");
  if (threads < 0) return validation::RejectField(why, "threads", threads, "must be >= 0 (0 = one per point)");
  return true;
}

// The names live in the enum table of io (design_enum_names.hpp); the
// string_views there view literals, so data() is null-terminated.
const char* ToString(DesignObjective o) { return io::ToString(o).data(); }
const char* ToString(DesignQuantity q) { return io::ToString(q).data(); }
const char* ToString(FilmAggregate a) { return io::ToString(a).data(); }
const char* Unit(DesignObjective o) { return o == DesignObjective::kFmep ? "Pa" : "W"; }

}  // namespace ringsim::inverse
