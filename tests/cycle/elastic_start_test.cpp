// The elastic ring's static start with many in-plane modes (issue 4, part
// 1): at 0° of problems/bore_distortion_2d_elastic.toml (fired, 2 µm order
// 2 + 1 µm order 4, 0.2 mm gap) the ring is put at rest in static
// equilibrium under the film's loads. With 20 in-plane modes the modal
// Newton's full step used to leave three quarters of the mismatch and the
// start did not converge (docs/theory.md, "Elastic ring in the cycle").
// The start must converge, balance the load, and agree with the ring's
// static answer to the loads of its own film.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "ringsim/cycle/elastic_coupling.hpp"
#include "ringsim/cycle/simulator.hpp"
#include "ringsim/engine/engine.hpp"
#include "ringsim/io/problem_loader.hpp"

namespace ringsim::cycle {
namespace {

const std::string kDistorted = std::string(RINGSIM_PROBLEMS_DIR) + "/bore_distortion_2d_elastic.toml";

Problem StartProblem(int nodes, int phi_nodes, int modes, double step_deg) {
  Problem p = io::LoadProblem(kDistorted);
  p.cycle.crank_step_deg = step_deg;
  p.reynolds.nodes = nodes;
  p.film.phi_nodes = phi_nodes;
  p.ring.structure.in_plane_modes = modes;
  p.ring.structure.elements = std::max(p.ring.structure.elements, 4 * modes);
  return p;
}

/// The simulator's first crank step (0°), the static start, alone.
CouplingSummary StaticStart(const Problem& p) {
  const ConjunctionModel model(p);
  const engine::GasPressures gas(CylinderPressureTrace(p), p.below_ring);
  const auto& geo = p.engine;
  const int steps = static_cast<int>(std::lround(720.0 / p.cycle.crank_step_deg));
  const double dt = 720.0 / steps * M_PI / 180.0 / geo.omega_rad_s();
  ElasticCoupling coupling(model, dt);
  const engine::GasState gs = gas.At(0.0);
  ConjunctionCondition c;
  c.sliding_m_s = -engine::PistonVelocity_m_s(geo, 0.0);
  c.p_combustion_Pa = gs.cylinder_Pa;
  c.p_crankcase_Pa = gs.below_ring_Pa;
  c.temperature_K = LinerTemperature_K(p, engine::PistonPosition_m(geo, 0.0));
  c.dt_s = dt;
  std::vector<double> rho_h;
  const double h0 = p.cycle.initial_film_m;
  ElasticRestingOilContent(model, h0, model.oil().Density_kg_m3(c.temperature_K, p.reynolds.cavitation_pressure_Pa),
                           rho_h);
  c.rho_h_old_kg_m2 = rho_h;
  const double b = p.ring.face_width_m;
  const double applied = engine::ElasticPressure_Pa(p.ring.tangential_tension_N, geo.bore_m, b) * b + gs.cylinder_Pa * b;
  ConjunctionWorkspace ws;
  return coupling.Step(c, applied, h0, ws);
}

TEST(ElasticStart, TwentyModesStaticStartConverges) {
  // The shipped grid (40 × 48) with 20 in-plane modes (80 elements): the
  // failure reproduced there (and at 30 × 48), not at 90 or 180 columns.
  const Problem p = StartProblem(40, 48, 20, 0.5);
  const CouplingSummary s = StaticStart(p);
  std::printf("static start, %d in-plane modes, %d x %d film: converged %d, %d iterations, %d solves, change %.3g m, "
              "h_m %.4f um, balance residual %.2e; %s\n",
              p.ring.structure.in_plane_modes, p.reynolds.nodes, p.film.phi_nodes, s.converged, s.iterations,
              s.reynolds_solves, s.change_m, s.balance.h_min_m * 1e6, s.balance.relative_residual, s.message.c_str());
  ASSERT_TRUE(s.converged) << s.message;
  EXPECT_LE(s.change_m, p.ring.structure.coupling_tolerance_m);
  EXPECT_TRUE(s.balance.converged);
  EXPECT_LE(s.balance.relative_residual, p.cycle.load_tolerance);
  EXPECT_LT(s.iterations, 20);
  // The ring bends to follow most of the 2 + 1 µm bore: the film reference
  // R_b − R_0 − w varies around the ring far less than the bore (6 µm).
  EXPECT_GT(s.deflection_max_m - s.deflection_min_m, 3e-6);
  EXPECT_LT(s.delta_max_m - s.delta_min_m, 1.5e-6);
}

TEST(ElasticStart, TwentyModesFiredCycleIsPeriodicAndBalanced) {
  // The whole fired cycle with 20 in-plane modes on the 48 columns, at a
  // coarse step to keep the suite fast: every step converges and balances.
  Problem p = StartProblem(30, 48, 20, 4.0);
  const CycleResult r = SimulateCycle(p);
  std::printf("fired cycle, 20 in-plane modes, 30 x 48 film, 4 deg: %s; FMEP %.1f Pa; %.2f coupling iterations per "
              "step (max %d); %.2f solves per step\n",
              r.summary.message.c_str(), r.summary.fmep_Pa, r.summary.mean_coupling_iterations,
              r.summary.max_coupling_iterations, r.summary.mean_reynolds_solves);
  EXPECT_EQ(r.summary.termination, CycleTermination::kPeriodic) << r.summary.message;
  EXPECT_LE(r.summary.max_balance_residual, p.cycle.load_tolerance);
  for (const auto& s : r.steps) {
    EXPECT_GE(s.coupling_iterations, 1) << s.crank_deg;
    EXPECT_LT(s.delta_max_m - s.delta_min_m, 1.5e-6) << s.crank_deg;
  }
}

}  // namespace
}  // namespace ringsim::cycle
