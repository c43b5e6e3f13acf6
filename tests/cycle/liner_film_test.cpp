// The liner's oil film (SPEC §8): band means and deposits by hand, and the
// starved ring fed by the film it left on its previous pass.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "ringsim/common/input_error.hpp"
#include "ringsim/cycle/liner_film.hpp"
#include "ringsim/cycle/simulator.hpp"
#include "ringsim/io/problem_loader.hpp"

namespace ringsim::cycle {
namespace {

TEST(LinerFilm, BandMeansAndDepositsByHand) {
  LinerFilm f(0.0, 4.0, 4, 1.0);  // cells [0,1), [1,2), [2,3), [3,4), film 1
  f.Deposit(0.5, 2.0, 3.0);       // half of cell 0, all of cell 1
  EXPECT_DOUBLE_EQ(f.film_m()[0], 2.0);  // ½·1 + ½·3
  EXPECT_DOUBLE_EQ(f.film_m()[1], 3.0);
  EXPECT_DOUBLE_EQ(f.film_m()[2], 1.0);
  EXPECT_DOUBLE_EQ(f.Volume_m2(), 2.0 + 3.0 + 1.0 + 1.0);
  EXPECT_DOUBLE_EQ(f.Mean(0.0, 2.0, 0.0), 2.5);
  EXPECT_DOUBLE_EQ(f.Mean(2.0, 0.0, 0.0), 2.5);       // either order
  EXPECT_DOUBLE_EQ(f.Mean(1.5, 1.5, 0.0), 3.0);       // a point: its cell
  EXPECT_DOUBLE_EQ(f.Mean(3.0, 5.0, 7.0), (1.0 + 7.0) / 2.0);  // half outside
  EXPECT_DOUBLE_EQ(f.Mean(-2.0, -1.0, 7.0), 7.0);
  EXPECT_THROW(LinerFilm(1.0, 1.0, 4, 1.0), SolverError);
}

TEST(LinerFilm, StarvedRingFedByItsOwnFilmIsPeriodicAndConservesOil) {
  Problem p = io::LoadProblem(std::string(RINGSIM_PROBLEMS_DIR) + "/starved_ring.toml");
  p.cycle.crank_step_deg = 1.0;
  Problem constant = p;
  p.reynolds.supply = reynolds::Supply::kLiner;
  const CycleResult tracked = SimulateCycle(p), fixed = SimulateCycle(constant);
  ASSERT_EQ(tracked.summary.termination, CycleTermination::kPeriodic) << tracked.summary.message;
  EXPECT_LT(tracked.summary.oil_balance_error, 1e-6);
  ASSERT_FALSE(tracked.liner_film_m.empty());
  double supply_min = INFINITY, supply_max = 0.0;
  for (const auto& row : tracked.steps) {
    EXPECT_GT(row.supply_film_m, 0.0) << row.crank_deg;
    supply_min = std::min(supply_min, row.supply_film_m);
    supply_max = std::max(supply_max, row.supply_film_m);
  }
  std::printf("tracked supply %.3f..%.3f um; FMEP tracked %.1f Pa vs constant 0.5 um supply %.1f Pa\n",
              supply_min * 1e6, supply_max * 1e6, tracked.summary.fmep_Pa, fixed.summary.fmep_Pa);
  // The supply varies along the liner (it is what the ring left there).
  EXPECT_GT(supply_max, 2.0 * supply_min);
  // Mid-stroke the ring leaves more than the 0.5 µm of the constant
  // supply, so its own film starves it less.
  EXPECT_LT(tracked.summary.fmep_Pa, fixed.summary.fmep_Pa);
  // The liner holds what the ring laid down: every tracked cell it swept
  // has a film within the range of films it left.
  double left_max = 0.0;
  for (const auto& row : tracked.steps) left_max = std::max(left_max, row.oil_film_left_m);
  for (double h : tracked.liner_film_m) EXPECT_LE(h, std::max(left_max, p.reynolds.supply_film_m) * (1 + 1e-12));
}

}  // namespace
}  // namespace ringsim::cycle
