// Issue 9, part 3: a written result is finite; an implausible one is flagged.
#include "ringsim/cycle/plausibility.hpp"

#include <cmath>
#include <cstdio>
#include <numbers>
#include <sstream>
#include <utility>

#include "ringsim/common/input_error.hpp"

namespace ringsim::cycle {
namespace {

using Field = std::pair<const char*, double>;

// Every number of a row that goes into cycle.csv (io/result_writer.cpp).
std::vector<Field> RowFields(const CrankStepResult& r) {
  return {{"piston_position_m", r.piston_position_m},
          {"piston_velocity_m_s", r.piston_velocity_m_s},
          {"cylinder_Pa", r.cylinder_Pa},
          {"below_ring_Pa", r.below_ring_Pa},
          {"liner_temperature_K", r.liner_temperature_K},
          {"viscosity_Pa_s", r.viscosity_Pa_s},
          {"h_min_m", r.h_min_m},
          {"lambda", r.lambda},
          {"asperity_interference_m", r.asperity_interference_m},
          {"applied_load_N", r.applied_load_N},
          {"hydrodynamic_load_N", r.hydrodynamic_load_N},
          {"asperity_load_N", r.asperity_load_N},
          {"friction_viscous_N", r.friction_viscous_N},
          {"friction_boundary_N", r.friction_boundary_N},
          {"friction_N", r.friction_N},
          {"power_W", r.power_W},
          {"oil_flow_kg_s", r.oil_flow_kg_s},
          {"p_max_Pa", r.p_max_Pa},
          {"x_rupture_m", r.x_rupture_m},
          {"x_reformation_m", r.x_reformation_m},
          {"cavitated_fraction", r.cavitated_fraction},
          {"trailing_film_fraction", r.trailing_film_fraction},
          {"oil_film_left_m", r.oil_film_left_m},
          {"supply_film_m", r.supply_film_m},
          {"oil_net_inflow_kg_s", r.oil_net_inflow_kg_s},
          {"oil_content_kg", r.oil_content_kg},
          {"twist_rad", r.twist_rad},
          {"delta_min_m", r.delta_min_m},
          {"delta_max_m", r.delta_max_m},
          {"ring_deflection_min_m", r.ring_deflection_min_m},
          {"ring_deflection_max_m", r.ring_deflection_max_m},
          {"balance_residual", r.balance_residual},
          {"complementarity_violation", r.complementarity_violation}};
}

std::string Number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4g", v);
  return buf;
}

}  // namespace

void CheckFiniteResult(const CycleResult& result) {
  for (const CrankStepResult& row : result.steps) {
    for (const auto& [name, value] : RowFields(row))
      if (!std::isfinite(value)) {
        std::ostringstream os;
        os << "crank angle " << row.crank_deg << " deg: " << name << " is " << value
           << " (a non-finite result is never written; the film and load solution at this step is not valid)";
        throw SolverError(os.str());
      }
  }
  const auto& c = result.circumferential;
  for (std::size_t k = 0; k < c.h_min_m.size() && k < result.steps.size(); ++k) {
    for (std::size_t j = 0; j < c.h_min_m[k].size(); ++j) {
      const double h = c.h_min_m[k][j];
      const double w = j < c.film_load_N_per_m[k].size() ? c.film_load_N_per_m[k][j] : 0.0;
      if (!std::isfinite(h) || !std::isfinite(w)) {
        std::ostringstream os;
        os << "crank angle " << result.steps[k].crank_deg << " deg: column " << j << " (phi "
           << c.phi_rad[j] * 180.0 / std::numbers::pi << " deg): " << (std::isfinite(h) ? "film_load_N_per_m" : "h_min_m")
           << " is " << (std::isfinite(h) ? w : h) << " (a non-finite result is never written)";
        throw SolverError(os.str());
      }
    }
  }
  const CycleSummary& s = result.summary;
  const Field summary[] = {{"cycle_mean_power_W", s.cycle_mean_power_W},
                           {"energy_per_cycle_J", s.energy_per_cycle_J},
                           {"fmep_Pa", s.fmep_Pa},
                           {"max_balance_residual", s.max_balance_residual},
                           {"oil_balance_error", s.oil_balance_error},
                           {"oil_net_per_cycle_kg", s.oil_net_per_cycle_kg},
                           {"oil_exchanged_per_cycle_kg", s.oil_exchanged_per_cycle_kg},
                           {"mean_oil_film_left_m", s.mean_oil_film_left_m}};
  for (const auto& [name, value] : summary)
    if (!std::isfinite(value)) {
      std::ostringstream os;
      os << "cycle summary: " << name << " is " << value << " (a non-finite result is never written)";
      throw SolverError(os.str());
    }
  for (const StrokeSummary& st : result.strokes)
    for (const Field& f : {Field{"h_min_m", st.h_min_m}, Field{"h_max_m", st.h_max_m},
                           Field{"power_max_W", st.power_max_W}, Field{"oil_flow_max_kg_s", st.oil_flow_max_kg_s}})
      if (!std::isfinite(f.second)) {
        std::ostringstream os;
        os << st.name << " stroke: " << f.first << " is " << f.second << " (a non-finite result is never written)";
        throw SolverError(os.str());
      }
}

std::vector<std::string> PlausibilityWarnings(const Problem& problem, const CycleResult& result,
                                              const PlausibilityLimits& limits) {
  std::vector<std::string> out;
  if (result.steps.empty()) return out;
  const CycleSummary& s = result.summary;
  if (s.fmep_Pa > limits.max_fmep_Pa) {
    std::ostringstream os;
    os << "implausible friction: ring FMEP " << Number(s.fmep_Pa * 1e-5) << " bar (cycle mean power "
       << Number(s.cycle_mean_power_W) << " W) exceeds " << Number(limits.max_fmep_Pa * 1e-5)
       << " bar, more than a whole engine's friction; check the loads, the oil and the roughness";
    out.push_back(os.str());
  }
  if (problem.contact.enabled) {
    int thin = 0;
    double worst = INFINITY;
    for (const CrankStepResult& r : result.steps) {
      if (r.lambda < 1.0) ++thin;
      worst = std::min(worst, r.lambda);
    }
    const double fraction = static_cast<double>(thin) / static_cast<double>(result.steps.size());
    if (fraction > limits.max_thin_film_fraction) {
      std::ostringstream os;
      os << "film below the composite roughness (lambda = h_m/sigma < 1) over "
         << Number(100.0 * fraction) << " % of the cycle (lowest lambda " << Number(worst)
         << "): mostly boundary lubrication, outside the smooth-film model's range";
      out.push_back(os.str());
    }
  }
  {
    // Mean-plane interference (radial_balance.hpp): the load exceeded what
    // film and asperities carry at the smallest film allowed, or at the
    // thinnest film whose piezoviscous pressure stays finite.
    int steps = 0;
    double deepest = 0.0, deepest_deg = 0.0, lambda = 0.0;
    for (const CrankStepResult& r : result.steps)
      if (r.asperity_interference_m > 0.0) {
        ++steps;
        if (r.asperity_interference_m > deepest)
          deepest = r.asperity_interference_m, deepest_deg = r.crank_deg, lambda = r.lambda;
      }
    if (steps > 0) {
      std::ostringstream os;
      os << "ring overload: at " << steps << " crank step(s) the load exceeded what the film and the "
         << "asperities carry at the smallest film allowed (or the thinnest one whose pressure stays finite), "
         << "and the asperities' mean planes interfere "
         << "(deepest " << Number(deepest * 1e6) << " um, lambda " << Number(lambda) << ", at crank angle "
         << Number(deepest_deg) << " deg): scuffing risk; Greenwood-Tripp is stretched there";
      out.push_back(os.str());
    }
  }
  double p_max = 0.0, p_max_deg = 0.0;
  for (const CrankStepResult& r : result.steps)
    if (r.p_max_Pa > p_max) p_max = r.p_max_Pa, p_max_deg = r.crank_deg;
  if (p_max > limits.max_film_pressure_Pa) {
    std::ostringstream os;
    os << "film pressure " << Number(p_max * 1e-6) << " MPa at crank angle " << Number(p_max_deg)
       << " deg exceeds " << Number(limits.max_film_pressure_Pa * 1e-6)
       << " MPa: elastohydrodynamic, beyond the rigid-surface Reynolds model";
    out.push_back(os.str());
  }
  return out;
}

}  // namespace ringsim::cycle
