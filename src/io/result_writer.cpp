#include "ringsim/io/result_writer.hpp"

#include <cmath>
#include <numbers>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <sstream>

#include "ringsim/io/atomic_file.hpp"

namespace ringsim::io {
namespace {

struct Column {
  const char* header;
  double (*value)(const cycle::CrankStepResult&);
};

// SI inside; the file shows engineering units named in each header.
const Column kColumns[] = {
    {"crank_deg", [](const cycle::CrankStepResult& r) { return r.crank_deg; }},
    {"piston_position_mm", [](const cycle::CrankStepResult& r) { return r.piston_position_m * 1e3; }},
    {"piston_velocity_m_s", [](const cycle::CrankStepResult& r) { return r.piston_velocity_m_s; }},
    {"cylinder_pressure_bar", [](const cycle::CrankStepResult& r) { return r.cylinder_Pa * 1e-5; }},
    {"below_ring_pressure_bar", [](const cycle::CrankStepResult& r) { return r.below_ring_Pa * 1e-5; }},
    {"liner_temperature_C", [](const cycle::CrankStepResult& r) { return r.liner_temperature_K - 273.15; }},
    {"viscosity_mPa_s", [](const cycle::CrankStepResult& r) { return r.viscosity_Pa_s * 1e3; }},
    {"h_min_um", [](const cycle::CrankStepResult& r) { return r.h_min_m * 1e6; }},
    {"lambda", [](const cycle::CrankStepResult& r) { return r.lambda; }},
    {"asperity_interference_um", [](const cycle::CrankStepResult& r) { return r.asperity_interference_m * 1e6; }},
    {"applied_load_N", [](const cycle::CrankStepResult& r) { return r.applied_load_N; }},
    {"hydrodynamic_load_N", [](const cycle::CrankStepResult& r) { return r.hydrodynamic_load_N; }},
    {"asperity_load_N", [](const cycle::CrankStepResult& r) { return r.asperity_load_N; }},
    {"friction_viscous_N", [](const cycle::CrankStepResult& r) { return r.friction_viscous_N; }},
    {"friction_boundary_N", [](const cycle::CrankStepResult& r) { return r.friction_boundary_N; }},
    {"friction_N", [](const cycle::CrankStepResult& r) { return r.friction_N; }},
    {"power_W", [](const cycle::CrankStepResult& r) { return r.power_W; }},
    {"oil_flow_g_s", [](const cycle::CrankStepResult& r) { return r.oil_flow_kg_s * 1e3; }},
    {"p_max_MPa", [](const cycle::CrankStepResult& r) { return r.p_max_Pa * 1e-6; }},
    {"x_rupture_mm", [](const cycle::CrankStepResult& r) { return r.x_rupture_m * 1e3; }},
    {"x_reformation_mm", [](const cycle::CrankStepResult& r) { return r.x_reformation_m * 1e3; }},
    {"cavitated_fraction", [](const cycle::CrankStepResult& r) { return r.cavitated_fraction; }},
    {"trailing_film_fraction", [](const cycle::CrankStepResult& r) { return r.trailing_film_fraction; }},
    {"oil_film_left_um", [](const cycle::CrankStepResult& r) { return r.oil_film_left_m * 1e6; }},
    {"supply_film_um", [](const cycle::CrankStepResult& r) { return r.supply_film_m * 1e6; }},
    {"oil_net_in_g_s", [](const cycle::CrankStepResult& r) { return r.oil_net_inflow_kg_s * 1e3; }},
    {"oil_content_mg", [](const cycle::CrankStepResult& r) { return r.oil_content_kg * 1e6; }},
    {"twist_rad", [](const cycle::CrankStepResult& r) { return r.twist_rad; }},
    {"delta_min_um", [](const cycle::CrankStepResult& r) { return r.delta_min_m * 1e6; }},
    {"delta_max_um", [](const cycle::CrankStepResult& r) { return r.delta_max_m * 1e6; }},
    {"ring_deflection_min_um", [](const cycle::CrankStepResult& r) { return r.ring_deflection_min_m * 1e6; }},
    {"ring_deflection_max_um", [](const cycle::CrankStepResult& r) { return r.ring_deflection_max_m * 1e6; }},
    {"coupling_iterations", [](const cycle::CrankStepResult& r) { return double(r.coupling_iterations); }},
    {"balance_residual", [](const cycle::CrankStepResult& r) { return r.balance_residual; }},
    {"reynolds_solves", [](const cycle::CrankStepResult& r) { return double(r.reynolds_solves); }},
};

// With twist (CycleResult::out_of_plane) only, after kColumns: the groove
// flank (cycle/groove_flank.hpp); a cycle without it keeps its file as before.
const Column kFlankColumns[] = {
    {"flank_axial_force_N_per_m", [](const cycle::CrankStepResult& r) { return r.flank_axial_force_N_per_m; }},
    {"flank_moment_max_abs_N", [](const cycle::CrankStepResult& r) { return r.flank_moment_max_abs_N; }},
    {"flank_pivot_fraction", [](const cycle::CrankStepResult& r) { return r.flank_pivot_fraction; }},
};

const char* TerminationName(cycle::CycleTermination t) {
  switch (t) {
    case cycle::CycleTermination::kPeriodic: return "periodic";
    case cycle::CycleTermination::kNotPeriodic: return "not_periodic";
    case cycle::CycleTermination::kQuasiStatic: return "quasi_static";
  }
  return "unknown";
}

}  // namespace

std::string CycleCsv(const cycle::CycleResult& result) {
  std::string out;
  out.reserve(result.steps.size() * 400);
  const size_t extra = result.out_of_plane ? std::size(kFlankColumns) : 0;
  const size_t count = std::size(kColumns) + extra;
  auto column = [&](size_t c) -> const Column& {
    return c < std::size(kColumns) ? kColumns[c] : kFlankColumns[c - std::size(kColumns)];
  };
  for (size_t c = 0; c < count; ++c) {
    if (c) out += ',';
    out += column(c).header;
  }
  out += '\n';
  char buf[32];
  for (const auto& row : result.steps) {
    for (size_t c = 0; c < count; ++c) {
      if (c) out += ',';
      std::snprintf(buf, sizeof buf, "%.9g", column(c).value(row));
      out += buf;
    }
    out += '\n';
  }
  return out;
}

std::string SummaryJson(const cycle::Problem& problem, const cycle::CycleResult& result) {
  const auto& s = result.summary;
  nlohmann::ordered_json j;
  j["problem"] = problem.name;
  j["speed_rpm"] = problem.engine.speed_rpm;
  j["termination"] = TerminationName(s.termination);
  j["message"] = s.message;
  j["cycles_to_periodic"] = s.cycles_to_periodic;
  j["periodic_error_um"] = std::isfinite(s.periodic_error_m) ? s.periodic_error_m * 1e6 : -1.0;
  j["cycle_mean_power_W"] = s.cycle_mean_power_W;
  j["energy_per_cycle_J"] = s.energy_per_cycle_J;
  j["fmep_Pa"] = s.fmep_Pa;
  j["crank_steps"] = result.steps.size();
  j["mean_reynolds_solves_per_step"] = s.mean_reynolds_solves;
  j["total_reynolds_solves"] = s.total_reynolds_solves;
  j["mean_coupling_iterations_per_step"] = s.mean_coupling_iterations;
  j["max_coupling_iterations_per_step"] = s.max_coupling_iterations;
  j["max_balance_residual"] = s.max_balance_residual;
  j["stalled_meniscus_steps"] = s.stalled_meniscus_steps;
  j["max_complementarity_violation"] = s.max_complementarity_violation;
  j["oil_balance_error"] = s.oil_balance_error;
  j["oil_net_per_cycle_mg"] = s.oil_net_per_cycle_kg * 1e6;
  j["oil_exchanged_per_cycle_mg"] = s.oil_exchanged_per_cycle_kg * 1e6;
  j["mean_oil_film_left_um"] = s.mean_oil_film_left_m * 1e6;
  j["wall_time_s"] = s.wall_time_s;
  j["warnings"] = s.warnings;
  nlohmann::ordered_json strokes;
  for (const auto& st : result.strokes) {
    strokes[st.name] = {{"h_min_um", st.h_min_m * 1e6},
                        {"h_max_um", st.h_max_m * 1e6},
                        {"power_max_W", st.power_max_W},
                        {"oil_flow_max_g_s", st.oil_flow_max_kg_s * 1e3}};
  }
  j["strokes"] = strokes;
  return j.dump(2) + "\n";
}

std::string CircumferentialCsv(const cycle::CycleResult& result) {
  const auto& c = result.circumferential;
  if (c.phi_rad.empty()) return {};
  std::ostringstream os;
  os.precision(10);
  os << "crank_deg,phi_deg,in_gap,h_min_um,film_load_N_per_mm\n";
  for (std::size_t k = 0; k < result.steps.size() && k < c.h_min_m.size(); ++k)
    for (std::size_t j = 0; j < c.phi_rad.size(); ++j)
      os << result.steps[k].crank_deg << ',' << c.phi_rad[j] * 180.0 / std::numbers::pi << ',' << int(c.gap_column[j]) << ','
         << c.h_min_m[k][j] * 1e6 << ',' << c.film_load_N_per_m[k][j] * 1e-3 << '\n';
  return os.str();
}

void WriteCycleOutputs(const std::string& dir, const cycle::Problem& problem,
                       const cycle::CycleResult& result) {
  // Render all before writing any, so a failure leaves none behind.
  const std::string csv = CycleCsv(result);
  const std::string json = SummaryJson(problem, result);
  const std::string around = CircumferentialCsv(result);
  std::string liner;
  if (!result.liner_z_m.empty()) {
    std::ostringstream os;
    os.precision(10);
    os << "z_mm,film_um\n";
    for (std::size_t k = 0; k < result.liner_z_m.size(); ++k)
      os << result.liner_z_m[k] * 1e3 << ',' << result.liner_film_m[k] * 1e6 << '\n';
    liner = os.str();
  }
  WriteFileAtomically(dir + "/cycle.csv", csv);
  WriteFileAtomically(dir + "/summary.json", json);
  if (!around.empty()) WriteFileAtomically(dir + "/film_phi.csv", around);
  if (!liner.empty()) WriteFileAtomically(dir + "/liner_film.csv", liner);
}

}  // namespace ringsim::io
