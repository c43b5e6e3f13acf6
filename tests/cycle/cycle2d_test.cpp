// The 2D film in the cycle (SPEC §3, §5, §7; issue 3): a uniform film
// reproduces the 1D cycle, the ring gap is held at the seed's Eq. 35
// pressure, a cos(2φ) bore distortion redistributes the load around the
// circumference symmetrically about the gap, and the distorted cycle is
// periodic with its radial balance met at every step.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "ringsim/cycle/conjunction.hpp"
#include "ringsim/cycle/radial_balance.hpp"
#include "ringsim/cycle/simulator.hpp"
#include "ringsim/io/problem_loader.hpp"

namespace ringsim::cycle {
namespace {

Problem Coarse2D(int phi_nodes, double gap_m) {
  Problem p = io::LoadProblem(std::string(RINGSIM_PROBLEMS_DIR) + "/seed_engine_1500rpm.toml");
  p.reynolds.nodes = 40;
  p.cycle.crank_step_deg = 4.0;  // keeps the suite fast; each step's balance is exact anyway
  p.film.dimension = FilmDimension::k2D;
  p.film.phi_nodes = phi_nodes;
  p.ring.gap_width_m = gap_m;
  return p;
}

TEST(Cycle2D, UniformFilmReproducesThe1DCycle) {
  Problem two = Coarse2D(12, 0.0);
  Problem one = two;
  one.film.dimension = FilmDimension::k1D;
  const CycleResult r1 = SimulateCycle(one), r2 = SimulateCycle(two);
  ASSERT_EQ(r2.summary.termination, CycleTermination::kPeriodic) << r2.summary.message;
  ASSERT_EQ(r1.steps.size(), r2.steps.size());
  std::printf("uniform 2D vs 1D: FMEP %.6f vs %.6f Pa\n", r2.summary.fmep_Pa, r1.summary.fmep_Pa);
  EXPECT_NEAR(r2.summary.fmep_Pa, r1.summary.fmep_Pa, 1e-3 * r1.summary.fmep_Pa);
  for (std::size_t k = 0; k < r1.steps.size(); ++k) {
    const auto &a = r1.steps[k], &b = r2.steps[k];
    EXPECT_NEAR(b.h_min_m, a.h_min_m, 1e-3 * a.h_min_m) << a.crank_deg;
    EXPECT_NEAR(b.friction_N, a.friction_N, 1e-3 * std::abs(a.friction_N) + 1e-9) << a.crank_deg;
    EXPECT_NEAR(b.oil_flow_kg_s, a.oil_flow_kg_s, 1e-3 * std::abs(a.oil_flow_kg_s) + 1e-12) << a.crank_deg;
  }
  // Every column carries the same load.
  const auto& loads = r2.circumferential.film_load_N_per_m[r2.steps.size() / 2];
  for (double w : loads) EXPECT_NEAR(w, loads.front(), 1e-9 * loads.front());
}

// One steady solve at a fixed film, mid-stroke, for the conjunction-level checks.
ConjunctionCondition MidStroke() {
  ConjunctionCondition c;
  c.sliding_m_s = -8.0;
  c.p_combustion_Pa = 10e5;
  c.p_crankcase_Pa = 1e5;
  c.temperature_K = 373.15;
  return c;
}

TEST(Cycle2D, GapSectorHeldAtTheMeanOfTheEdgePressures) {
  const ConjunctionModel model(Coarse2D(36, 0.2e-3));
  const auto& g = model.grid2d();
  ASSERT_EQ(std::count(g.gap_column.begin(), g.gap_column.end(), 1), 1);  // 0.2 mm < one column
  ASSERT_TRUE(g.gap_column[0]);  // φ from the gap centre (SPEC §1)
  ConjunctionWorkspace ws;
  const ConjunctionCondition c = MidStroke();
  const ConjunctionLoads loads = SolveConjunctionLoads(model, c, 1e-6, false, ws);
  ASSERT_TRUE(loads.reynolds.converged);
  const double p_gap = 0.5 * (c.p_combustion_Pa + c.p_crankcase_Pa);  // seed Eq. 35
  for (int i = 1; i + 1 < g.nx(); ++i) EXPECT_DOUBLE_EQ(ws.reynolds2d.p_Pa[g.Index(i, 0)], p_gap);
  // The gap carries no ring: the mean load is over the other 35 columns.
  double sum = 0.0;
  for (int j = 1; j < g.nphi(); ++j) sum += ws.column_load_N_per_m[j];
  EXPECT_NEAR(loads.film_N_per_m, sum / 35.0, 1e-12 * loads.film_N_per_m);
  EXPECT_EQ(model.ring_columns().size(), 35u);
}

TEST(Cycle2D, Cos2PhiDistortionRedistributesTheLoadSymmetrically) {
  Problem p = Coarse2D(36, 0.0);
  p.bore.orders = {2};
  p.bore.cos_m = {1e-6};  // tightest at φ = 90° and 270°
  p.bore.sin_m = {0.0};
  const ConjunctionModel model(p);
  const ConjunctionModel round(Coarse2D(36, 0.0));
  const auto& g = model.grid2d();
  ConjunctionWorkspace ws, ws_round;
  const ConjunctionCondition c = MidStroke();
  const double h_m = 1e-6;
  const ConjunctionLoads loads = SolveConjunctionLoads(model, c, h_m, false, ws);
  const ConjunctionLoads uniform = SolveConjunctionLoads(round, c, h_m, false, ws_round);
  ASSERT_TRUE(loads.reynolds.converged && uniform.reynolds.converged);
  const auto& w = ws.column_load_N_per_m;
  // Offsets: zero at the tight columns, 2 µm at φ = 0 and 180°.
  EXPECT_NEAR(model.column_offset_m()[9], 0.0, 1e-15);
  EXPECT_NEAR(model.column_offset_m()[0], 2e-6, 1e-15);
  const double p_cav = p.reynolds.cavitation_pressure_Pa, b = p.ring.face_width_m;
  auto gauge = [&](int j) { return w[j] - p_cav * b; };
  EXPECT_GT(gauge(9), 1.5 * gauge(0));   // thinner film, more load
  EXPECT_GT(gauge(27), 1.5 * gauge(18));
  for (int j = 1; j < g.nphi(); ++j)  // symmetric about the gap centre φ = 0
    EXPECT_NEAR(w[j], w[g.nphi() - j], 1e-7 * w[j]) << j;
  // Every column is at least h_m: less load than the uniform film at h_m.
  EXPECT_LT(loads.film_gauge_N_per_m, uniform.film_gauge_N_per_m);
  // Circumferential flow: the tight column carries less than a uniform film
  // at its own clearance would (oil escapes sideways to where the film is
  // thicker: the columns are coupled, not independent slices).
  EXPECT_LT(gauge(9), ws_round.column_load_N_per_m[9] - p_cav * b);
}

TEST(Cycle2D, DistortedBoreCycleIsPeriodicAndBalanced) {
  Problem p = Coarse2D(16, 0.2e-3);
  p.bore.orders = {2, 4};
  p.bore.cos_m = {2e-6, 0.5e-6};
  p.bore.sin_m = {0.0, 0.0};
  const CycleResult r = SimulateCycle(p);
  const CycleResult round = SimulateCycle(Coarse2D(16, 0.2e-3));
  ASSERT_EQ(r.summary.termination, CycleTermination::kPeriodic) << r.summary.message;
  EXPECT_LE(r.summary.max_balance_residual, p.cycle.load_tolerance);
  double h_min = INFINITY, h_min_round = INFINITY;
  for (const auto& row : r.steps) h_min = std::min(h_min, row.h_min_m);
  for (const auto& row : round.steps) h_min_round = std::min(h_min_round, row.h_min_m);
  std::printf("distorted bore: min film %.4f um (round %.4f um), FMEP %.1f Pa (round %.1f Pa), %.2f solves/step\n",
              h_min * 1e6, h_min_round * 1e6, r.summary.fmep_Pa, round.summary.fmep_Pa,
              r.summary.mean_reynolds_solves);
  // A rigid ring cannot conform: the tight columns carry the load on a thinner film.
  EXPECT_LT(h_min, h_min_round);
  ASSERT_EQ(r.circumferential.h_min_m.size(), r.steps.size());
  ASSERT_EQ(r.circumferential.phi_rad.size(), 16u);
  for (std::size_t k = 0; k < r.steps.size(); ++k) {
    const auto& h = r.circumferential.h_min_m[k];
    EXPECT_NEAR(*std::min_element(h.begin() + 1, h.end()), r.steps[k].h_min_m, 1e-15);
    for (double w : r.circumferential.film_load_N_per_m[k]) EXPECT_TRUE(std::isfinite(w));
  }
}

// JFO (p–θ, SPEC §5) and the starved inlet (SPEC §8) in the 2D cycle: a
// uniform film gives the 1D JFO cycle, starved or flooded, and with a gap
// and a distorted bore the cycle's oil balance (film + gap leak) closes.
TEST(Cycle2D, JfoUniformFilmReproducesThe1DJfoCycleFloodedAndStarved) {
  for (const bool starved : {false, true}) {
    Problem two = Coarse2D(12, 0.0);
    two.reynolds.cavitation = reynolds::Cavitation::kJfo;
    if (starved) {
      two.reynolds.inlet = reynolds::Inlet::kStarved;
      two.reynolds.supply_film_m = 0.5e-6;
    }
    Problem one = two;
    one.film.dimension = FilmDimension::k1D;
    const CycleResult r1 = SimulateCycle(one), r2 = SimulateCycle(two);
    ASSERT_EQ(r2.summary.termination, CycleTermination::kPeriodic) << r2.summary.message;
    std::printf("JFO uniform 2D vs 1D (%s): FMEP %.6f vs %.6f Pa, oil balance %.1e\n", starved ? "starved" : "flooded",
                r2.summary.fmep_Pa, r1.summary.fmep_Pa, r2.summary.oil_balance_error);
    EXPECT_NEAR(r2.summary.fmep_Pa, r1.summary.fmep_Pa, 1e-3 * r1.summary.fmep_Pa);
    EXPECT_LT(r2.summary.oil_balance_error, 1e-6);
    for (std::size_t k = 0; k < r1.steps.size(); ++k) {
      EXPECT_NEAR(r2.steps[k].h_min_m, r1.steps[k].h_min_m, 1e-3 * r1.steps[k].h_min_m) << r1.steps[k].crank_deg;
      EXPECT_NEAR(r2.steps[k].oil_film_left_m, r1.steps[k].oil_film_left_m, 1e-3 * r1.steps[k].oil_film_left_m + 1e-12)
          << r1.steps[k].crank_deg;
    }
  }
}

TEST(Cycle2D, JfoDistortedBoreWithGapClosesTheOilBalance) {
  Problem p = Coarse2D(16, 0.2e-3);
  p.reynolds.cavitation = reynolds::Cavitation::kJfo;
  p.bore.orders = {2};
  p.bore.cos_m = {1e-6};
  p.bore.sin_m = {0.0};
  const CycleResult r = SimulateCycle(p);
  ASSERT_EQ(r.summary.termination, CycleTermination::kPeriodic) << r.summary.message;
  std::printf("JFO distorted bore with gap: oil balance %.2e, %.2f solves/step\n", r.summary.oil_balance_error,
              r.summary.mean_reynolds_solves);
  EXPECT_LT(r.summary.oil_balance_error, 1e-6);
  EXPECT_LE(r.summary.max_balance_residual, p.cycle.load_tolerance);
  for (const auto& row : r.steps) {
    EXPECT_GE(row.trailing_film_fraction, 0.0);
    EXPECT_LE(row.trailing_film_fraction, 1.0 + 1e-12);
  }
}

}  // namespace
}  // namespace ringsim::cycle
