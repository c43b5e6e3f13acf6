// Running-face pressures at one crank angle (see header).
#include "ringsim/cycle/running_face.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "ringsim/common/input_error.hpp"
#include "ringsim/cycle/conjunction.hpp"
#include "ringsim/cycle/simulator.hpp"
#include "ringsim/engine/engine.hpp"

namespace ringsim::cycle {

RunningFaceState RunningFaceAt(const Problem& problem, const CycleResult& result, double crank_deg) {
  if (result.steps.empty()) throw std::invalid_argument("RunningFaceAt: empty cycle result");
  const int n = static_cast<int>(result.steps.size());
  const double step_deg = 720.0 / n;
  const double wrapped = std::fmod(std::fmod(crank_deg, 720.0) + 720.0, 720.0);
  const int k = static_cast<int>(std::lround(wrapped / step_deg)) % n;
  const int k_prev = (k + n - 1) % n;
  const CrankStepResult& row = result.steps[k];

  const ConjunctionModel model(problem);
  ConjunctionCondition c;
  c.sliding_m_s = -row.piston_velocity_m_s;  // SPEC §1
  c.p_combustion_Pa = row.cylinder_Pa;
  c.p_crankcase_Pa = row.below_ring_Pa;
  c.temperature_K = row.liner_temperature_K;
  ConjunctionWorkspace ws;
  std::vector<double> rho_h;
  if (problem.cycle.squeeze) {
    const CrankStepResult& prev = result.steps[k_prev];
    ConjunctionCondition cp = c;
    cp.sliding_m_s = -prev.piston_velocity_m_s;
    cp.p_combustion_Pa = prev.cylinder_Pa;
    cp.p_crankcase_Pa = prev.below_ring_Pa;
    cp.temperature_K = prev.liner_temperature_K;
    (void)SolveConjunctionLoads(model, cp, prev.h_min_m, false, ws);
    rho_h.resize(ws.h_node_m.size());
    for (std::size_t i = 0; i < rho_h.size(); ++i) rho_h[i] = ws.reynolds.rho_kg_m3[i] * ws.h_node_m[i];
    c.dt_s = step_deg * std::numbers::pi / 180.0 / problem.engine.omega_rad_s();
    c.rho_h_old_kg_m2 = rho_h;
  }
  ws.asperity_interference_m = row.asperity_interference_m;
  const ConjunctionLoads loads = SolveConjunctionLoads(model, c, row.h_min_m, false, ws);
  if (!loads.reynolds.converged)
    throw SolverError("section loads: the Reynolds solve at crank angle " + std::to_string(row.crank_deg) +
                      " deg did not converge");

  RunningFaceState s;
  s.crank_deg = row.crank_deg;
  s.h_min_m = row.h_min_m;
  s.sliding_m_s = c.sliding_m_s;
  s.cylinder_Pa = row.cylinder_Pa;
  s.below_ring_Pa = row.below_ring_Pa;
  const double b = problem.ring.face_width_m;
  s.elastic_pressure_Pa = engine::ElasticPressure_Pa(problem.ring.tangential_tension_N, problem.engine.bore_m, b);
  s.x_m = model.grid().x_m;
  s.film_Pa = ws.reynolds.p_Pa;
  s.asperity_Pa.resize(s.x_m.size());
  for (std::size_t i = 0; i < s.x_m.size(); ++i) s.asperity_Pa[i] = model.asperity().Pressure_Pa(ws.h_node_m[i] - ws.asperity_interference_m);
  const double circ = model.circumference_m();
  s.film_N_per_m = loads.film_N_per_m;
  s.cycle_film_N_per_m = row.hydrodynamic_load_N / circ;
  s.asperity_N_per_m = loads.asperity_N_per_m;
  s.applied_N_per_m = row.applied_load_N / circ;
  return s;
}

}  // namespace ringsim::cycle
