// Issue 9, parts 3 and 4: the finite-result check, the plausibility
// warnings, the robustness sweep's findings (each one a problem that used to
// fail and now runs) and the floating-point traps.
#include <gtest/gtest.h>

#include <algorithm>
#include <cfenv>
#include <cmath>
#include <cstdlib>
#include <string>

#include "ringsim/common/fp_exceptions.hpp"
#include "ringsim/common/input_error.hpp"
#include "ringsim/cycle/plausibility.hpp"
#include "ringsim/cycle/simulator.hpp"
#include "ringsim/io/problem_loader.hpp"

namespace ringsim::cycle {
namespace {

const std::string kData = std::string(RINGSIM_TEST_DATA_DIR) + "/robustness/";

CycleResult TwoRows() {
  CycleResult r;
  r.steps.resize(2);
  for (int k = 0; k < 2; ++k) {
    r.steps[k].crank_deg = 2.0 * k;
    r.steps[k].h_min_m = 1e-6;
    r.steps[k].lambda = 2.0;
    r.steps[k].applied_load_N = 100.0;
    r.steps[k].hydrodynamic_load_N = 100.0;
  }
  for (auto& s : r.strokes) s.name = "intake";
  return r;
}

// Every row: finite, h_m > 0, film + asperity load = applied within the tolerance.
void ExpectBalanced(const Problem& p, const CycleResult& r) {
  ASSERT_FALSE(r.steps.empty());
  for (const auto& row : r.steps) {
    ASSERT_TRUE(std::isfinite(row.friction_N) && std::isfinite(row.h_min_m)) << row.crank_deg;
    EXPECT_GT(row.h_min_m, 0.0);
    EXPECT_LE(std::abs(row.hydrodynamic_load_N + row.asperity_load_N - row.applied_load_N) / row.applied_load_N,
              10.0 * p.cycle.load_tolerance)
        << "crank " << row.crank_deg;
  }
}

TEST(FiniteResult, NaNNamesTheCrankAngleAndTheQuantity) {
  CycleResult r = TwoRows();
  r.steps[1].friction_N = NAN;
  try {
    CheckFiniteResult(r);
    ADD_FAILURE() << "expected a SolverError";
  } catch (const SolverError& e) {
    EXPECT_NE(std::string(e.what()).find("crank angle 2 deg: friction_N is nan"), std::string::npos) << e.what();
  }
  r = TwoRows();
  r.summary.fmep_Pa = INFINITY;
  try {
    CheckFiniteResult(r);
    ADD_FAILURE() << "expected a SolverError";
  } catch (const SolverError& e) {
    EXPECT_NE(std::string(e.what()).find("cycle summary: fmep_Pa is inf"), std::string::npos) << e.what();
  }
  EXPECT_NO_THROW(CheckFiniteResult(TwoRows()));
}

TEST(Plausibility, WarnsOnAbsurdFrictionThinFilmAndEhlPressure) {
  Problem p;
  CycleResult r = TwoRows();
  EXPECT_TRUE(PlausibilityWarnings(p, r).empty());
  r.summary.fmep_Pa = 1.1e7;  // 110 bar: the 77 kW of an 89 mm ring at 1500 rpm
  r.summary.cycle_mean_power_W = 77e3;
  for (auto& row : r.steps) row.lambda = 0.4;
  r.steps[0].p_max_Pa = 2e9;
  const auto w = PlausibilityWarnings(p, r);
  ASSERT_EQ(w.size(), 3u);
  EXPECT_NE(w[0].find("implausible friction: ring FMEP 110 bar (cycle mean power 7.7e+04 W) exceeds 1 bar"),
            std::string::npos) << w[0];
  EXPECT_NE(w[1].find("lambda = h_m/sigma < 1) over 100 % of the cycle"), std::string::npos) << w[1];
  EXPECT_NE(w[2].find("film pressure 2000 MPa at crank angle 0 deg exceeds 1000 MPa"), std::string::npos) << w[2];
  p.contact.enabled = false;  // smooth surfaces: Λ is not defined
  EXPECT_EQ(PlausibilityWarnings(p, r).size(), 2u);
}

TEST(Plausibility, ShippedSeedEngineRunsWithoutWarnings) {
  Problem p = io::LoadProblem(std::string(RINGSIM_PROBLEMS_DIR) + "/seed_engine_1500rpm.toml");
  p.reynolds.nodes = 60;
  p.cycle.crank_step_deg = 2.0;
  const CycleResult r = SimulateCycle(p);
  EXPECT_TRUE(r.summary.warnings.empty()) << r.summary.warnings.front();
}

// Robustness sweep findings (docs/reliability.md, "Findings"): each failed
// before its fix and must now end with a finite, balanced cycle.
TEST(RobustnessFindings, ShearThinningAtTheFirstStepDoesNotIterateOnNaN) {
  const Problem p = io::LoadProblem(kData + "shear_thinning_dead_centre.toml");
  ExpectBalanced(p, SimulateCycle(p));
}

TEST(RobustnessFindings, StarvedInletWithBoostAtADeadCentre) {
  const Problem p = io::LoadProblem(kData + "starved_boost_dead_centre.toml");
  ExpectBalanced(p, SimulateCycle(p));
}

// JFO with a starved inlet (the sweep's third cause, docs/reliability.md):
// balanced, periodic, the oil balance closed to SPEC §5's 1e-6 (over the
// cycle; quasi-static, where each step is steady: inflow = outflow at each
// step) and the film fractions in [0, 1].
void ExpectJfoCycleSettles(const Problem& p, const CycleResult& r) {
  ASSERT_EQ(p.reynolds.cavitation, reynolds::Cavitation::kJfo);
  ASSERT_EQ(p.reynolds.inlet, reynolds::Inlet::kStarved);
  ExpectBalanced(p, r);
  if (p.cycle.squeeze) {
    EXPECT_EQ(r.summary.termination, CycleTermination::kPeriodic) << r.summary.message;
    EXPECT_LT(r.summary.oil_balance_error, 1e-6);
  } else {
    EXPECT_EQ(r.summary.termination, CycleTermination::kQuasiStatic) << r.summary.message;
    double flow = 0.0;
    for (const auto& row : r.steps) flow = std::max(flow, std::abs(row.oil_flow_kg_s));
    for (const auto& row : r.steps) EXPECT_LE(std::abs(row.oil_net_inflow_kg_s), 1e-6 * flow) << row.crank_deg;
  }
  for (const auto& row : r.steps) {
    EXPECT_GE(row.trailing_film_fraction, 0.0) << row.crank_deg;
    EXPECT_LE(row.trailing_film_fraction, 1.0) << row.crank_deg;
    EXPECT_GE(row.cavitated_fraction, 0.0) << row.crank_deg;
    EXPECT_LE(row.cavitated_fraction, 1.0) << row.crank_deg;
  }
}

// One node inside the starved inlet's gas fills first and cuts a pocket of
// the gas off the edge: the pocket used to be re-pinned at p_cav, and the
// bridge then drained below p_in, cavitated, re-joined the gas, over-filled
// again (the active set cycled at 182°, problem 16 of the sweep).
TEST(RobustnessFindings, StarvedInletGasCutOffByABridgeKeepsTheEdgePressure) {
  const Problem p = io::LoadProblem(kData + "starved_inlet_gas_pocket.toml");
  ExpectJfoCycleSettles(p, SimulateCycle(p));
}

// The same in 2D (problem 110, 184°): the 2D set cycled on the same rule.
TEST(RobustnessFindings, StarvedInletGasPocketIn2D) {
  const Problem p = io::LoadProblem(kData + "starved_inlet_gas_pocket_2d.toml");
  ExpectJfoCycleSettles(p, SimulateCycle(p));
}

// Blow-through (problem 183, 198°): the combustion-side gas above a starved
// film (0.41 µm of supply) drained a one-node bridge and reached the
// trailing edge; as a cavity at p_cav it let the edge push oil into the
// first node, which filled and drained again: no set was consistent. The
// blown-through gap keeps the edge gas pressure with its exit closed to
// pressure-driven liquid flux (docs/theory.md "Starved inlet").
TEST(RobustnessFindings, StarvedFilmBlownThroughByTheEdgeGas) {
  const Problem p = io::LoadProblem(kData + "starved_blow_through.toml");
  ASSERT_EQ(p.film.dimension, FilmDimension::k1D);
  ExpectJfoCycleSettles(p, SimulateCycle(p));
}

// The same in 2D (problem 100, 184°).
TEST(RobustnessFindings, StarvedFilmBlownThroughIn2D) {
  const Problem p = io::LoadProblem(kData + "starved_blow_through_2d.toml");
  ASSERT_EQ(p.film.dimension, FilmDimension::k2D);
  ExpectJfoCycleSettles(p, SimulateCycle(p));
}

// A pocket of inlet gas that liquid below p_in surrounds (seed 1, problem 25,
// 356°, 2D): pinned at p_in it walked downstream one node per iteration and
// flooded the diverging cavity. When the set has not settled, such a pocket
// (not behind a one-node bridge) takes the pressure of the liquid around it.
TEST(RobustnessFindings, StarvedInletPocketIn2DExpandsToTheLiquidAroundIt) {
  const Problem p = io::LoadProblem(kData + "starved_pocket_expands_2d.toml");
  ASSERT_EQ(p.film.dimension, FilmDimension::k2D);
  ExpectJfoCycleSettles(p, SimulateCycle(p));
}

// The column-wise 1D cold start is blown through in the most starved
// columns near firing TDC (seed 1, problem 201, 356°): the 2D solve used to
// drop the inlet-gas flags of that start and grow the gas again from the
// edge, so its first iterate was the 1D pressures under pins that did not
// match them, and the set cycled at a short film between the gas and the
// trailing cavity. The start now carries the columns' gas and blow-through.
TEST(RobustnessFindings, StarvedColdStartKeepsTheColumnsBlowThroughIn2D) {
  const Problem p = io::LoadProblem(kData + "starved_blown_through_slices_2d.toml");
  ASSERT_EQ(p.film.dimension, FilmDimension::k2D);
  ExpectJfoCycleSettles(p, SimulateCycle(p));
}

// A starved film that cannot seal the gas at firing TDC (seed 2, problem
// 228, 348°): in the most starved columns no full node downstream of the
// inlet gas held its pressure, yet the trailing edge kept the last nodes
// full, so the 1D cold start of those columns never reached blow-through and
// the 2D solve from it cycled. The 1D fallback now blows such a film through
// (and lets trapped pockets expand, as in 2D).
TEST(RobustnessFindings, StarvedFilmThatCannotSealIsBlownThroughIn2D) {
  const Problem p = io::LoadProblem(kData + "starved_unsealed_film_2d.toml");
  ASSERT_EQ(p.film.dimension, FilmDimension::k2D);
  ExpectJfoCycleSettles(p, SimulateCycle(p));
}

// A cold start's Swift–Stieber guess that overflows (seed 2, problem 133,
// 405°): JFO took it for a diverged solve at its first iteration, the radial
// balance read "film too thin" at every h_m below the root and found none.
// The guess is now replaced by a full film at the edge pressure.
TEST(RobustnessFindings, StarvedJfoStartsOverAnOverflowingSwiftStieberGuess) {
  const Problem p = io::LoadProblem(kData + "starved_swift_stieber_guess_diverged.toml");
  ASSERT_EQ(p.film.dimension, FilmDimension::k1D);
  ExpectJfoCycleSettles(p, SimulateCycle(p));
}

// Quasi-static JFO at exactly 180°: U ~ 1e-15 m/s of roundoff was the only θ
// transport (the set never settled); at 585° the balance's Newton bounced
// between the ends of a bracket holding a kink of the load (problem 212).
TEST(RobustnessFindings, StarvedQuasiStaticJfoAtAnExactDeadCentre) {
  const Problem p = io::LoadProblem(kData + "starved_quasi_static_dead_centre.toml");
  ASSERT_FALSE(p.cycle.squeeze);
  ExpectJfoCycleSettles(p, SimulateCycle(p));
}

TEST(FloatingPointTraps, DefaultFollowsTheBuildType) {
#ifdef NDEBUG
  EXPECT_FALSE(FloatingPointExceptionsByDefault());
#else
  EXPECT_TRUE(FloatingPointExceptionsByDefault());
#endif
}

TEST(FloatingPointTrapsDeathTest, InvalidOperationStopsTheProgram) {
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  EXPECT_DEATH(
      {
        setenv("RINGSIM_FP_EXCEPTIONS", "1", 1);
        if (!EnableFloatingPointExceptions()) std::abort();  // no traps here: die anyway
        volatile double zero = 0.0;
        volatile double nan = zero / zero;  // FE_INVALID
        std::printf("%g\n", nan);
      },
      "");
}

}  // namespace
}  // namespace ringsim::cycle
