// ProfileSpec::IsValid: each failure names the field, its value and the rule
// (DESIGN.md, conventions).
#include "ringsim/common/validation.hpp"
#include <cmath>
#include <cstddef>
#include <sstream>
#include <string>

#include "ringsim/film/profile.hpp"

namespace ringsim::film {
namespace {

std::string Str(double v) {
  std::ostringstream os;
  os << v;
  return os.str();
}

std::string Indexed(const char* name, std::size_t i) {
  return std::string(name) + "[" + std::to_string(i) + "]";
}

}  // namespace

bool ProfileSpec::IsValid(double face_width_m, std::string* why) const {
  if (!(std::isfinite(face_width_m) && face_width_m > 0.0)) {
    return validation::RejectField(why, "face_width_m", face_width_m, "must be > 0");
  }
  const double half = 0.5 * face_width_m;
  const std::string inside = "|offset_m| must be < b/2 = " + Str(half) + " m";
  switch (kind) {
    case ProfileKind::kParabolic:
      if (!(std::isfinite(crown_height_m) && crown_height_m >= 0.0)) {
        return validation::RejectField(why, "crown_height_m", crown_height_m, "must be >= 0");
      }
      if (!(std::abs(offset_m) < half)) return validation::RejectField(why, "offset_m", offset_m, inside);
      return true;
    case ProfileKind::kAsymmetric:
      if (!(std::isfinite(crown_height_top_m) && crown_height_top_m >= 0.0)) {
        return validation::RejectField(why, "crown_height_top_m", crown_height_top_m, "must be >= 0");
      }
      if (!(std::isfinite(crown_height_bottom_m) && crown_height_bottom_m >= 0.0)) {
        return validation::RejectField(why, "crown_height_bottom_m", crown_height_bottom_m, "must be >= 0");
      }
      // Strict: each side's parabola is scaled by its distance to the edge.
      if (!(std::abs(offset_m) < half)) return validation::RejectField(why, "offset_m", offset_m, inside);
      return true;
    case ProfileKind::kTable: {
      const std::size_t n = table_x_m.size();
      if (n < 2) {
        return validation::RejectField(why, "table_x_m.size()", static_cast<double>(n),
                    "a table profile needs at least 2 points");
      }
      if (table_s_m.size() != n) {
        return validation::RejectField(why, "table_s_m.size()", static_cast<double>(table_s_m.size()),
                    "must equal table_x_m.size() = " + std::to_string(n));
      }
      for (std::size_t i = 0; i < n; ++i) {
        if (!std::isfinite(table_x_m[i])) {
          return validation::RejectField(why, Indexed("table_x_m", i), table_x_m[i], "must be finite");
        }
        if (i > 0 && !(table_x_m[i] > table_x_m[i - 1])) {
          return validation::RejectField(why, Indexed("table_x_m", i), table_x_m[i],
                      "must be strictly increasing (previous " + Str(table_x_m[i - 1]) + ")");
        }
        if (!(std::isfinite(table_s_m[i]) && table_s_m[i] >= 0.0)) {
          return validation::RejectField(why, Indexed("table_s_m", i), table_s_m[i], "must be finite and >= 0");
        }
      }
      // Coverage with a little slack for µm → m round-off of the file values.
      const double slack = 1e-6 * face_width_m;
      if (table_x_m.front() > -half + slack) {
        return validation::RejectField(why, "table_x_m[0]", table_x_m.front(),
                    "table must cover the face: first x must be <= -b/2 = " + Str(-half) + " m");
      }
      if (table_x_m.back() < half - slack) {
        return validation::RejectField(why, Indexed("table_x_m", n - 1), table_x_m.back(),
                    "table must cover the face: last x must be >= b/2 = " + Str(half) + " m");
      }
      return true;
    }
    case ProfileKind::kBernstein: {
      if (bernstein_m.size() < 2) {
        return validation::RejectField(why, "bernstein_m.size()", static_cast<double>(bernstein_m.size()),
                                       "a Bernstein profile needs at least 2 coefficients (degree >= 1)");
      }
      for (std::size_t i = 0; i < bernstein_m.size(); ++i) {
        if (!std::isfinite(bernstein_m[i])) {
          return validation::RejectField(why, Indexed("bernstein_m", i), bernstein_m[i], "must be finite");
        }
      }
      return true;
    }
  }
  return validation::RejectField(why, "kind", static_cast<double>(static_cast<int>(kind)), "unknown profile kind");
}

}  // namespace ringsim::film
