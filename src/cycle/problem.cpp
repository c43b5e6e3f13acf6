// Validation of a whole Problem: each sub-spec checks its own rules; this
// file adds the rules that belong to no module (ring material, liner
// temperatures, crank stepping) and the cross-section consistency, and
// prefixes each reason with the problem-file section it belongs to.
#include "ringsim/common/validation.hpp"
#include "ringsim/cycle/problem.hpp"

#include <cmath>
#include <cstdio>
#include <utility>

namespace ringsim::cycle {
namespace {

constexpr double kCycleDeg = 720.0;  // SPEC §1: four-stroke cycle

bool Positive(const char* name, double v, std::string* why) {
  if (std::isfinite(v) && v > 0.0) return true;
  return validation::Reject(why, std::string(name) + " = " + validation::FormatNumber(v) + " must be finite and > 0");
}

bool NonNegative(const char* name, double v, std::string* why) {
  if (std::isfinite(v) && v >= 0.0) return true;
  return validation::Reject(why, std::string(name) + " = " + validation::FormatNumber(v) + " must be finite and >= 0");
}

// Runs a sub-spec check and prefixes its reason with the section name.
template <class Check>
bool Section(const char* section, std::string* why, Check&& check) {
  std::string sub;
  if (check(&sub)) return true;
  return validation::Reject(why, std::string(section) + ": " + sub);
}

bool RingIsValid(const RingSpec& r, std::string* why) {
  if (!Positive("face_width_m", r.face_width_m, why)) return false;
  if (!Positive("radial_width_m", r.radial_width_m, why)) return false;
  if (!Positive("youngs_modulus_Pa", r.youngs_modulus_Pa, why)) return false;
  if (!(std::isfinite(r.poisson_ratio) && r.poisson_ratio >= 0.0 && r.poisson_ratio < 0.5))
    return validation::Reject(why, "poisson_ratio = " + validation::FormatNumber(r.poisson_ratio) + " must be in [0, 0.5)");
  if (!Positive("density_kg_m3", r.density_kg_m3, why)) return false;
  return NonNegative("tangential_tension_N", r.tangential_tension_N, why);
}

bool LinerIsValid(const LinerSpec& l, std::string* why) {
  return Positive("temperature_tdc_K", l.temperature_tdc_K, why) &&
         Positive("temperature_bdc_K", l.temperature_bdc_K, why);
}

bool CylinderPressureIsValid(const CylinderPressureSpec& c, std::string* why) {
  switch (c.source) {
    case CylinderPressureSource::kWiebe:
      return c.wiebe.IsValid(why);
    case CylinderPressureSource::kTrace: {
      if (c.trace.empty()) return validation::Reject(why, "trace: source is 'trace' but no trace was given");
      std::string sub;
      if (!c.trace.IsValid(&sub)) return validation::Reject(why, "trace: " + sub);
      for (double p : c.trace.values())
        if (!(p > 0.0)) return validation::Reject(why, "trace: pressure " + validation::FormatNumber(p) + " Pa must be > 0 (absolute)");
      return true;
    }
    case CylinderPressureSource::kConstant:
      return Positive("constant_Pa", c.constant_Pa, why);
  }
  return validation::Reject(why, "source: unknown cylinder pressure source");
}

}  // namespace

bool CycleOptions::IsValid(std::string* why) const {
  if (!(std::isfinite(crank_step_deg) && crank_step_deg > 0.0 && crank_step_deg <= kCycleDeg))
    return validation::Reject(why, "crank_step_deg = " + validation::FormatNumber(crank_step_deg) + " must be in (0, 720]");
  const double steps = kCycleDeg / crank_step_deg;
  if (std::abs(steps - std::round(steps)) > 1e-9 * steps)
    return validation::Reject(why, "crank_step_deg = " + validation::FormatNumber(crank_step_deg) +
                         " must divide 720 (720/step = " + validation::FormatNumber(steps) + " is not a whole number)");
  if (!Positive("min_film_m", min_film_m, why)) return false;
  if (!(std::isfinite(max_film_m) && max_film_m > min_film_m))
    return validation::Reject(why, "max_film_m = " + validation::FormatNumber(max_film_m) + " must exceed min_film_m = " + validation::FormatNumber(min_film_m));
  if (!(std::isfinite(initial_film_m) && initial_film_m >= min_film_m && initial_film_m <= max_film_m))
    return validation::Reject(why, "initial_film_m = " + validation::FormatNumber(initial_film_m) + " must be in [min_film_m, max_film_m] = [" +
                         validation::FormatNumber(min_film_m) + ", " + validation::FormatNumber(max_film_m) + "]");
  if (max_cycles < 1) return validation::Reject(why, "max_cycles = " + std::to_string(max_cycles) + " must be >= 1");
  if (!Positive("periodic_tolerance_m", periodic_tolerance_m, why)) return false;
  if (!Positive("load_tolerance", load_tolerance, why)) return false;
  if (max_balance_iterations < 1)
    return validation::Reject(why, "max_balance_iterations = " + std::to_string(max_balance_iterations) + " must be >= 1");
  return true;
}

bool Problem::IsValid(std::string* why) const {
  if (!Section("engine", why, [&](std::string* w) { return engine.IsValid(w); })) return false;
  if (!Section("cylinder_pressure", why,
               [&](std::string* w) { return CylinderPressureIsValid(cylinder_pressure, w); }))
    return false;
  if (!Section("below_ring", why, [&](std::string* w) { return below_ring.IsValid(w); })) return false;
  if (!Section("ring", why, [&](std::string* w) { return RingIsValid(ring, w); })) return false;
  if (!Section("ring.profile", why,
               [&](std::string* w) { return ring.profile.IsValid(ring.face_width_m, w); }))
    return false;
  if (!Section("ring.structure", why, [&](std::string* w) {
        // The gap is measured along the bore; keep it well inside the circumference.
        if (!ring.structure.IsValid(w)) return false;
        return ring.structure.gap_at_bore_m < 0.25 * M_PI * engine.bore_m ||
               validation::RejectField(w, "gap_at_bore_m", ring.structure.gap_at_bore_m,
                                       "must be < a quarter of the bore circumference");
      }))
    return false;
  if (!Section("liner", why, [&](std::string* w) { return LinerIsValid(liner, w); })) return false;
  if (!Section("oil", why, [&](std::string* w) { return oil.IsValid(w); })) return false;
  if (!Section("contact", why, [&](std::string* w) { return contact.IsValid(w); })) return false;
  // The contact model takes the ring's material from [ring] (docs/formats.md):
  // a Problem assembled in code must not let the two drift apart.
  if (contact.ring_modulus_Pa != ring.youngs_modulus_Pa)
    return validation::Reject(why, "contact: ring_modulus_Pa = " + validation::FormatNumber(contact.ring_modulus_Pa) +
                         " must equal ring.youngs_modulus_Pa = " + validation::FormatNumber(ring.youngs_modulus_Pa));
  if (contact.ring_poisson != ring.poisson_ratio)
    return validation::Reject(why, "contact: ring_poisson = " + validation::FormatNumber(contact.ring_poisson) +
                         " must equal ring.poisson_ratio = " + validation::FormatNumber(ring.poisson_ratio));
  if (!Section("solver", why, [&](std::string* w) { return reynolds.IsValid(w); })) return false;
  return Section("solver", why, [&](std::string* w) { return cycle.IsValid(w); });
}

}  // namespace ringsim::cycle
