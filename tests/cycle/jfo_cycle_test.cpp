// The cycle with mass-conserving JFO cavitation (SPEC §5, §7): θ carried
// between crank steps closes the conjunction's oil balance step by step
// and over the periodic cycle; film fractions stay in [0, 1]; the outputs
// of issue 3 (cavitated fraction, trailing film fraction, oil film left on
// the liner) are filled.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "ringsim/cycle/simulator.hpp"
#include "ringsim/io/problem_loader.hpp"
#include "ringsim/io/result_writer.hpp"
#include "tolerance.hpp"

namespace ringsim::cycle {
namespace {

Problem Load(const std::string& name) {
  Problem p = io::LoadProblem(std::string(RINGSIM_PROBLEMS_DIR) + "/" + name);
  p.cycle.crank_step_deg = 1.0;  // keeps the suite fast; the balance is exact per step anyway
  return p;
}

TEST(JfoCycle, OilBalanceClosesOverThePeriodicCycle) {
  const Problem p = Load("seed_engine_1500rpm_jfo.toml");
  ASSERT_EQ(p.reynolds.cavitation, reynolds::Cavitation::kJfo);
  const CycleResult r = SimulateCycle(p);
  const auto& s = r.summary;
  EXPECT_EQ(s.termination, CycleTermination::kPeriodic) << s.message;
  std::printf("JFO cycle: oil balance error %.2e, net %.3e mg of %.3e mg exchanged per cycle, "
              "%.2f solves per step, FMEP %.1f Pa\n",
              s.oil_balance_error, s.oil_net_per_cycle_kg * 1e6, s.oil_exchanged_per_cycle_kg * 1e6,
              s.mean_reynolds_solves, s.fmep_Pa);
  // Inflow = outflow + accumulation, summed over the cycle.
  EXPECT_LT(s.oil_balance_error, 1e-6);
  // Periodic: what the conjunction takes in over a cycle, it gives back.
  EXPECT_LT(std::abs(s.oil_net_per_cycle_kg), 1e-3 * s.oil_exchanged_per_cycle_kg);
  double cavitated = 0.0;
  for (const auto& row : r.steps) {
    EXPECT_LE(row.balance_residual, p.cycle.load_tolerance) << row.crank_deg;
    EXPECT_GE(row.trailing_film_fraction, 0.0) << row.crank_deg;
    EXPECT_LE(row.trailing_film_fraction, 1.0) << row.crank_deg;
    EXPECT_GE(row.oil_film_left_m, 0.0) << row.crank_deg;
    EXPECT_GE(row.cavitated_fraction, 0.0);
    EXPECT_LE(row.cavitated_fraction, 1.0);
    const double half = 0.5 * p.ring.face_width_m * (1.0 + 1e-12);
    EXPECT_LE(std::abs(row.x_rupture_m), half);
    EXPECT_LE(std::abs(row.x_reformation_m), half);
    cavitated = std::max(cavitated, row.cavitated_fraction);
  }
  EXPECT_GT(cavitated, 0.1);
  EXPECT_GT(s.mean_oil_film_left_m, 0.0);
  const std::string csv = io::CycleCsv(r);
  EXPECT_EQ(csv.find("nan"), std::string::npos);
  EXPECT_NE(csv.find("trailing_film_fraction,oil_film_left_um"), std::string::npos);
}

TEST(JfoCycle, SwiftStieberDoesNotConserveOilAndJfoStaysClose) {
  Problem jfo = Load("seed_engine_1500rpm_jfo.toml");
  Problem ss = jfo;
  ss.reynolds.cavitation = reynolds::Cavitation::kSwiftStieber;
  const CycleResult rj = SimulateCycle(jfo), rs = SimulateCycle(ss);
  std::printf("oil balance error over the cycle: Swift-Stieber %.3f, JFO %.2e; "
              "FMEP JFO/SS = %.4f, film left JFO %.3f um vs SS %.3f um\n",
              rs.summary.oil_balance_error, rj.summary.oil_balance_error,
              rj.summary.fmep_Pa / rs.summary.fmep_Pa, rj.summary.mean_oil_film_left_m * 1e6,
              rs.summary.mean_oil_film_left_m * 1e6);
  EXPECT_GT(rs.summary.oil_balance_error, 1e-2);
  EXPECT_LT(rj.summary.oil_balance_error, 1e-6);
  // The load path is the same full film; friction differs by the
  // cavitated zone's film fraction and the reformation, by a few per cent.
  EXPECT_REL_NEAR(rj.summary.fmep_Pa, rs.summary.fmep_Pa, 0.05);
  // The reduction of the minimum film due to starvation of the
  // reformed zone is modest for a flooded ring.
  for (size_t k = 0; k < rj.strokes.size(); ++k)
    EXPECT_REL_NEAR(rj.strokes[k].h_min_m, rs.strokes[k].h_min_m, 0.2) << rj.strokes[k].name;
}

TEST(JfoCycle, StarvedRingStaysPeriodicWithAThinnerFilm) {
  const Problem starved = Load("starved_ring.toml");
  ASSERT_EQ(starved.reynolds.inlet, reynolds::Inlet::kStarved);
  const Problem flooded = Load("seed_engine_1500rpm_jfo.toml");
  const CycleResult rs = SimulateCycle(starved), rf = SimulateCycle(flooded);
  EXPECT_EQ(rs.summary.termination, CycleTermination::kPeriodic) << rs.summary.message;
  EXPECT_LT(rs.summary.oil_balance_error, 1e-6);
  std::printf("starved ring (0.5 um supply): FMEP %.1f Pa vs flooded %.1f Pa; max film %.3f vs %.3f um\n",
              rs.summary.fmep_Pa, rf.summary.fmep_Pa, rs.strokes[0].h_max_m * 1e6, rf.strokes[0].h_max_m * 1e6);
  // Less oil at the inlet: thinner films in the mid-strokes, more friction.
  for (size_t k = 0; k < rs.strokes.size(); ++k)
    EXPECT_LT(rs.strokes[k].h_max_m, rf.strokes[k].h_max_m) << rs.strokes[k].name;
  EXPECT_GT(rs.summary.fmep_Pa, rf.summary.fmep_Pa);
}

// A thin supply film (0.2 µm) once stalled the active set just after BDC
// (540.5°): the inlet meniscus fell between two nodes and toggled. The
// single-switch phase with the stalled-meniscus fallback (jfo1d.cpp) lets
// the cycle finish, with the oil balance still closed and the accepted
// violations reported.
TEST(JfoCycle, ThinSupplyFilmFinishesWithTheOilBalanceClosed) {
  Problem p = io::LoadProblem(std::string(RINGSIM_PROBLEMS_DIR) + "/starved_ring.toml");
  p.reynolds.supply_film_m = 0.2e-6;  // at the file's 0.5° step, where it failed
  const CycleResult r = SimulateCycle(p);
  EXPECT_EQ(r.summary.termination, CycleTermination::kPeriodic) << r.summary.message;
  EXPECT_LT(r.summary.oil_balance_error, 1e-6);
  std::printf("0.2 um supply: %d steps with a stalled meniscus, largest violation %.2e; FMEP %.1f Pa\n",
              r.summary.stalled_meniscus_steps, r.summary.max_complementarity_violation, r.summary.fmep_Pa);
  EXPECT_LE(r.summary.max_complementarity_violation, 1e-3);
  EXPECT_LT(r.summary.stalled_meniscus_steps, static_cast<int>(r.steps.size()) / 50);
  for (const auto& row : r.steps) {
    EXPECT_TRUE(std::isfinite(row.friction_N)) << row.crank_deg;
    EXPECT_LE(row.balance_residual, p.cycle.load_tolerance) << row.crank_deg;
  }
}

}  // namespace
}  // namespace ringsim::cycle
