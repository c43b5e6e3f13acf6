// Validation of a whole Problem: each sub-spec checks its own rules; this
// file adds the rules that belong to no module (ring material, liner
// temperatures, crank stepping) and the cross-section consistency, and
// prefixes each reason with the problem-file section it belongs to.
#include "ringsim/common/validation.hpp"
#include "ringsim/cycle/problem.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <set>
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
  if (!NonNegative("gap_width_m", r.gap_width_m, why)) return false;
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

double BoreSpec::Deviation_m(double phi) const {
  double d = 0.0;
  for (std::size_t k = 0; k < orders.size(); ++k)
    d += cos_m[k] * std::cos(orders[k] * phi) + sin_m[k] * std::sin(orders[k] * phi);
  if (!table_phi_rad.empty()) {
    // Periodic linear interpolation of the measured table.
    constexpr double kTwoPi = 2.0 * std::numbers::pi;
    double x = std::fmod(phi, kTwoPi);
    if (x < 0.0) x += kTwoPi;
    const auto& t = table_phi_rad;
    const std::size_t n = t.size();
    const std::size_t hi = static_cast<std::size_t>(std::upper_bound(t.begin(), t.end(), x) - t.begin());
    const std::size_t a = hi == 0 ? n - 1 : hi - 1, b = hi == n ? 0 : hi;
    double ta = t[a], tb = t[b];
    if (hi == 0) ta -= kTwoPi;
    if (hi == n) tb += kTwoPi;
    const double w = tb > ta ? (x - ta) / (tb - ta) : 0.0;
    d += (1.0 - w) * table_deviation_m[a] + w * table_deviation_m[b];
  }
  return d;
}

bool BoreSpec::IsValid(std::string* why) const {
  if (cos_m.size() != orders.size() || sin_m.size() != orders.size())
    return validation::Reject(why, "distortion_cos_um and distortion_sin_um need one value per entry of distortion_orders (" +
                                       std::to_string(orders.size()) + ")");
  std::set<int> seen;
  for (std::size_t k = 0; k < orders.size(); ++k) {
    if (orders[k] < 2 || orders[k] > 8)
      return validation::Reject(why, "distortion order " + std::to_string(orders[k]) +
                                         " must be in 2..8 (order 0 is a bore size change, order 1 an offset of the bore axis)");
    if (!seen.insert(orders[k]).second)
      return validation::Reject(why, "distortion order " + std::to_string(orders[k]) + " is given twice");
    if (!std::isfinite(cos_m[k]) || !std::isfinite(sin_m[k]))
      return validation::Reject(why, "distortion amplitudes must be finite");
  }
  if (table_phi_rad.size() != table_deviation_m.size())
    return validation::Reject(why, "table: phi and deviation columns differ in length");
  for (std::size_t k = 0; k < table_phi_rad.size(); ++k) {
    if (!(table_phi_rad[k] >= 0.0 && table_phi_rad[k] < 2.0 * std::numbers::pi))
      return validation::Reject(why, "table: phi = " + validation::FormatNumber(table_phi_rad[k]) + " rad must be in [0, 2 pi)");
    if (k > 0 && !(table_phi_rad[k] > table_phi_rad[k - 1]))
      return validation::Reject(why, "table: phi must increase strictly");
    if (!std::isfinite(table_deviation_m[k])) return validation::Reject(why, "table: deviation must be finite");
  }
  return true;
}

bool FilmModelSpec::IsValid(std::string* why) const {
  if (dimension == FilmDimension::k2D && phi_nodes < 8)
    return validation::Reject(why, "phi_nodes = " + std::to_string(phi_nodes) + " must be >= 8");
  return true;
}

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
        if (!ring.structure.IsValid(w)) return false;
        if (ring.structure.flank_contact_width_m > ring.radial_width_m) {
          char radial[32];
          std::snprintf(radial, sizeof radial, "%.6g", ring.radial_width_m);
          return validation::RejectField(w, "flank_contact_width_m", ring.structure.flank_contact_width_m,
                                         std::string("must be <= the ring's radial width ") + radial + " m");
        }
        // At least 8 elements per wavelength of the highest bore order keeps
        // the Hermite interpolation of cos nφ below ~1e-4 relative.
        int highest = 0;
        for (int n : bore.orders) highest = std::max(highest, n);
        const int needed = std::max(12, 8 * highest);
        return ring.structure.model != ring::RingModel::kElastic || ring.structure.elements >= needed ||
               validation::RejectField(w, "elements", ring.structure.elements,
                                       "must be >= " + std::to_string(needed) + " (8 per wave of bore order " +
                                           std::to_string(highest) + ")");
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
  if (!Section("bore", why, [&](std::string* w) { return bore.IsValid(w); })) return false;
  if (!(ring.gap_width_m < 0.5 * std::numbers::pi * engine.bore_m))
    return validation::Reject(why, "ring: gap_width_m = " + validation::FormatNumber(ring.gap_width_m) +
                                       " must be less than half the bore circumference");
  // The elastic split ring: keep the gap well inside the circumference.
  if (ring.structure.model == ring::RingModel::kElastic && !(ring.gap_width_m < 0.25 * std::numbers::pi * engine.bore_m))
    return validation::Reject(why, "ring: gap_width_m = " + validation::FormatNumber(ring.gap_width_m) +
                                       " must be less than a quarter of the bore circumference (elastic ring)");
  if (!Section("solver", why, [&](std::string* w) { return film.IsValid(w); })) return false;
  // The elastic ring bends around the circumference: only the 2D film sees
  // Δ(φ) (SPEC §3, §6; cycle/elastic_coupling.hpp).
  if (ring.structure.model == ring::RingModel::kElastic && film.dimension != FilmDimension::k2D)
    return validation::Reject(why, "ring: model = \"elastic\" needs [solver] conjunction = \"2d\" (the 1D film has "
                                   "no circumference for the ring to bend along)");
  if (!Section("solver", why, [&](std::string* w) { return reynolds.IsValid(w); })) return false;
  if (!cycle.squeeze && !contact.enabled)
    return validation::Reject(why, std::string("solver: ") + kQuasiStaticNeedsContact);
  return Section("solver", why, [&](std::string* w) { return cycle.IsValid(w); });
}

}  // namespace ringsim::cycle
