// The radial balance at the piezoviscous limit of the film (issue 4: the
// elastic 2D cycle at 0.5° on 200 × 180 film nodes stopped at 361°). Below
// a critical film the Houpert pressure runs away (the film solvers report
// a peak above 10 GPa as diverged) while the film's load there stays finite
// (−ln(1 − αq) is integrable), so a load above film + asperities at that
// film has no balance with finite pressures. The balance then holds the
// film at the thinnest one whose pressures stay finite and lets the
// asperities' mean planes interfere (docs/theory.md, "Mean-plane
// interference"), as it does at the 1 nm floor; before, it bisected between
// the diverged and the converged film until the bracket collapsed, and the
// run stopped with "radial balance not converged".
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "ringsim/cycle/conjunction.hpp"
#include "ringsim/cycle/radial_balance.hpp"
#include "ringsim/io/problem_loader.hpp"

namespace ringsim::cycle {
namespace {

/// The film solve at h diverged (the solvers' guard: non-finite change).
bool Diverged(const ConjunctionModel& model, const ConjunctionCondition& c, double h, ConjunctionWorkspace& ws,
              ConjunctionLoads* loads) {
  ws.reynolds.warm = ws.jfo.warm = ws.reynolds2d.warm = ws.jfo2d.warm = false;
  ws.last_h_min_m = 0.0;
  ws.asperity_interference_m = 0.0;
  *loads = SolveConjunctionLoads(model, c, h, /*want_slope=*/false, ws);
  return !std::isfinite(loads->reynolds.change) || !std::isfinite(loads->film_N_per_m);
}

TEST(ElasticRheologyLimit, BalanceBeyondThePiezoviscousLimitIsCarriedByMeanPlaneInterference) {
  const Problem p = io::LoadProblem(std::string(RINGSIM_PROBLEMS_DIR) + "/seed_engine_1500rpm.toml");
  const ConjunctionModel model(p);
  ConjunctionCondition c;
  c.sliding_m_s = 15.0;  // mid-stroke speed: the pressure runs away at a film far above the 1 nm floor
  c.temperature_K = 400.0;
  c.p_combustion_Pa = c.p_crankcase_Pa = 1e5;
  ConjunctionWorkspace ws;
  ConjunctionLoads loads;
  // The critical film h_c by bisection in ln h: diverged below, finite above.
  double thin = p.cycle.min_film_m, thick = 10e-6;
  ASSERT_TRUE(Diverged(model, c, thin, ws, &loads)) << "no run-away at the floor: the test needs a faster ring";
  ASSERT_FALSE(Diverged(model, c, thick, ws, &loads));
  for (int i = 0; i < 60 && thick / thin > 1.0 + 1e-6; ++i) {
    const double h = std::sqrt(thin * thick);
    (Diverged(model, c, h, ws, &loads) ? thin : thick) = h;
  }
  ASSERT_FALSE(Diverged(model, c, thick, ws, &loads));
  const double capacity = loads.film_N_per_m + loads.asperity_N_per_m;  // at the thinnest finite film
  std::printf("piezoviscous limit at U = %.0f m/s: h_c = %.4g um, film %.1f + asperities %.3g N/m\n", c.sliding_m_s,
              thick * 1e6, loads.film_N_per_m, loads.asperity_N_per_m);
  ASSERT_GT(thick, 100.0 * p.cycle.min_film_m);  // far above the floor: not the floor's fallback

  // Just below the capacity: an ordinary balance, no interference.
  const BalanceSummary below = SolveRadialBalance(model, c, 0.97 * capacity, 2.0 * thick, ws);
  ASSERT_TRUE(below.converged) << below.message;
  EXPECT_EQ(below.interference_m, 0.0);
  EXPECT_GT(below.h_min_m, thick);

  // Beyond it: the film stays at the limit, the asperities carry the rest.
  // Where exactly the pressure diverges depends on the solver's start (a
  // warm start converges a little below the cold h_c), so the loads step up
  // from the cold capacity until the fallback takes over; every balance on
  // the way must converge (before, the first beyond the limit failed).
  int interfering = 0;
  for (double f = 1.0; f < 1.6 && interfering < 2; f *= 1.05) {
    const double applied = f * capacity;
    ConjunctionWorkspace fresh;
    const BalanceSummary over = SolveRadialBalance(model, c, applied, 2.0 * thick, fresh);
    ASSERT_TRUE(over.converged) << "at " << f << " x the capacity: " << over.message;
    EXPECT_TRUE(std::isfinite(over.loads.film_N_per_m));
    EXPECT_NEAR(over.loads.film_N_per_m + over.loads.asperity_N_per_m, applied,
                2.0 * p.cycle.load_tolerance * applied);
    if (over.interference_m > 0.0) {
      ++interfering;
      std::printf("%.2f x the capacity: h_m %.4g um, interference %.4g um, asperities %.4g N/m\n", f,
                  over.h_min_m * 1e6, over.interference_m * 1e6, over.loads.asperity_N_per_m);
      EXPECT_GT(over.h_min_m, 0.9 * thick);  // held at the limit, not at the 1 nm floor
      EXPECT_LT(over.h_min_m, 1.1 * thick);
      EXPECT_GT(over.loads.asperity_N_per_m, loads.asperity_N_per_m);
      EXPECT_DOUBLE_EQ(fresh.asperity_interference_m, over.interference_m);
    } else {
      EXPECT_GT(over.h_min_m, 0.9 * thick);
    }
  }
  EXPECT_GE(interfering, 1);

  // Far beyond (λ = −3 cannot carry it): a failure that names the run-away.
  const BalanceSummary bad = SolveRadialBalance(model, c, 1e3 * capacity, 2.0 * thick, ws);
  EXPECT_FALSE(bad.converged);
  EXPECT_NE(bad.message.find("piezoviscous run-away"), std::string::npos) << bad.message;
}

}  // namespace
}  // namespace ringsim::cycle
