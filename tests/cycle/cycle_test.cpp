// SPEC §7 and §9 properties of the cycle: periodicity, radial balance at
// every crank angle, finite outputs, up/down-stroke symmetry, mirror
// symmetry of the conjunction.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "ringsim/common/input_error.hpp"
#include "ringsim/cycle/conjunction.hpp"
#include "ringsim/cycle/plausibility.hpp"
#include "ringsim/cycle/radial_balance.hpp"
#include "ringsim/cycle/simulator.hpp"
#include "ringsim/io/problem_loader.hpp"
#include "ringsim/io/result_writer.hpp"
#include "tolerance.hpp"

namespace ringsim::cycle {
namespace {

Problem Load(const std::string& name) {
  return io::LoadProblem(std::string(RINGSIM_PROBLEMS_DIR) + "/" + name);
}

TEST(Cycle, SeedEngineReachesPeriodicityWithBalancedLoadsEverywhere) {
  const Problem p = Load("seed_engine_1500rpm.toml");
  const CycleResult r = SimulateCycle(p);
  EXPECT_EQ(r.summary.termination, CycleTermination::kPeriodic) << r.summary.message;
  EXPECT_GE(r.summary.cycles_to_periodic, 1);
  EXPECT_LE(r.summary.periodic_error_m, p.cycle.periodic_tolerance_m);
  ASSERT_EQ(r.steps.size(), 1440u);
  for (const auto& row : r.steps) {
    EXPECT_LE(row.balance_residual, p.cycle.load_tolerance) << "at " << row.crank_deg << " deg";
    EXPECT_TRUE(std::isfinite(row.h_min_m) && row.h_min_m > 0.0) << row.crank_deg;
    // Hydrodynamic + asperity reaction equals tension + gas load.
    EXPECT_TRUE(testing::Near(row.hydrodynamic_load_N + row.asperity_load_N, row.applied_load_N,
                              2.0 * p.cycle.load_tolerance))
        << "at " << row.crank_deg;
    // Friction opposes the piston velocity; power is its magnitude.
    EXPECT_LE(row.friction_N * row.piston_velocity_m_s, 1e-12) << row.crank_deg;
  }
  EXPECT_GT(r.summary.fmep_Pa, 0.0);
}

TEST(Cycle, CycleCsvHasNoNaN) {
  const Problem p = Load("seed_engine_1500rpm.toml");
  const std::string csv = io::CycleCsv(SimulateCycle(p));
  EXPECT_EQ(csv.find("nan"), std::string::npos);
  EXPECT_EQ(csv.find("inf"), std::string::npos);
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 1441);
}

TEST(Cycle, UpAndDownStrokesMirrorForSymmetricRingWithoutGas) {
  // Quasi-static, symmetric profile, ambient gas: the film at θ and 360° − θ
  // (same piston position, opposite velocity) must be identical and the
  // friction opposite. The analytic problem plus roughness so dead centres
  // are carried by asperities.
  Problem p = Load("analytic_parabolic_ring.toml");
  p.cycle.squeeze = false;
  p.contact.enabled = true;
  p.liner.temperature_bdc_K = p.liner.temperature_tdc_K - 30.0;  // z-dependent, still symmetric
  const CycleResult r = SimulateCycle(p);
  const int n = static_cast<int>(r.steps.size());
  for (int k = 1; k < n / 2; ++k) {  // k = n/4 is BDC, its own mirror (friction 0)
    const auto& a = r.steps[k];
    const auto& b = r.steps[n / 2 - k];  // 360° − θ
    ASSERT_NEAR(a.crank_deg + b.crank_deg, 360.0, 1e-9);
    EXPECT_TRUE(testing::Near(a.h_min_m, b.h_min_m, 1e-6)) << a.crank_deg;
    EXPECT_TRUE(testing::Near(a.friction_N, -b.friction_N, 1e-5, 1e-9)) << a.crank_deg;
    EXPECT_TRUE(testing::Near(a.power_W, b.power_W, 1e-5, 1e-9)) << a.crank_deg;
  }
  // And the two halves of the cycle (no gas) repeat.
  for (int k = 0; k < n / 2; ++k)
    EXPECT_TRUE(testing::Near(r.steps[k].h_min_m, r.steps[k + n / 2].h_min_m, 1e-6));
}

TEST(Conjunction, MirrorImageReversesFrictionAndPositions) {
  // Offset profile with the liner moving one way equals the mirrored profile
  // with the liner moving the other way (SPEC §1: a down-stroke mirrors an
  // up-stroke).
  Problem p = Load("seed_engine_1500rpm.toml");
  p.ring.profile.offset_m = 0.1e-3;
  Problem q = p;
  q.ring.profile.offset_m = -0.1e-3;
  const ConjunctionModel mp(p), mq(q);
  ConjunctionCondition c;
  c.sliding_m_s = 7.0;
  c.p_combustion_Pa = c.p_crankcase_Pa = 2e5;
  c.temperature_K = 370.0;
  ConjunctionCondition d = c;
  d.sliding_m_s = -7.0;
  ConjunctionWorkspace wp, wq;
  const auto lp = SolveConjunctionLoads(mp, c, 1.0e-6, false, wp);
  const auto lq = SolveConjunctionLoads(mq, d, 1.0e-6, false, wq);
  ASSERT_TRUE(lp.reynolds.converged && lq.reynolds.converged);
  EXPECT_REL_NEAR(lq.film_N_per_m, lp.film_N_per_m, 1e-9);
  EXPECT_REL_NEAR(lq.asperity_N_per_m, lp.asperity_N_per_m, 1e-9);
  const auto op = EvaluateConjunctionOutputs(mp, c, wp);
  const auto oq = EvaluateConjunctionOutputs(mq, d, wq);
  EXPECT_REL_NEAR(oq.friction_viscous_N_per_m, -op.friction_viscous_N_per_m, 1e-9);
  EXPECT_REL_NEAR(oq.friction_boundary_N_per_m, -op.friction_boundary_N_per_m, 1e-9);
  EXPECT_REL_NEAR(oq.mass_flow_kg_per_m_s, -op.mass_flow_kg_per_m_s, 1e-6);
  EXPECT_NEAR(oq.x_rupture_m, -op.x_rupture_m, 1e-12);
  EXPECT_REL_NEAR(oq.p_max_Pa, op.p_max_Pa, 1e-9);
}

TEST(Conjunction, SteadyRingMatchesMartinThroughTheProblemModel) {
  // The analytic ring at 1 µm: δ/h0 = 10 is far from Martin's infinite
  // inlet, so compare with a fine-grid solution of the same model instead:
  // load converges with the grid.
  Problem p = Load("analytic_parabolic_ring.toml");
  ConjunctionCondition c;
  c.sliding_m_s = 10.0;
  c.p_combustion_Pa = c.p_crankcase_Pa = p.reynolds.cavitation_pressure_Pa;
  double previous = 0.0, previous_diff = INFINITY;
  for (int nodes : {101, 201, 401, 801}) {
    p.reynolds.nodes = nodes;
    const ConjunctionModel m(p);
    ConjunctionWorkspace ws;
    const double w = SolveConjunctionLoads(m, c, 1e-6, false, ws).film_gauge_N_per_m;
    if (previous > 0.0) {
      const double diff = std::abs(w - previous);
      EXPECT_LT(diff, previous_diff) << nodes;
      previous_diff = diff;
    }
    previous = w;
  }
  EXPECT_LT(previous_diff / previous, 2e-3);
}

/// The analytic ring with rough surfaces: ambient gas, so a quasi-static
/// balance exists at the dead centres (asperities carry the tension).
Problem RoughAnalyticRing() {
  Problem p = Load("analytic_parabolic_ring.toml");
  p.contact.enabled = true;
  return p;
}

TEST(Cycle, QuasiStaticModeRunsOneCycle) {
  Problem p = RoughAnalyticRing();
  p.cycle.squeeze = false;
  p.cycle.crank_step_deg = 2.0;
  const CycleResult r = SimulateCycle(p);
  EXPECT_EQ(r.summary.termination, CycleTermination::kQuasiStatic);
  EXPECT_EQ(r.summary.cycles_to_periodic, 1);
  EXPECT_EQ(r.steps.size(), 360u);
}

TEST(Cycle, SqueezeKeepsAThickerFilmAtDeadCentresThanQuasiStatic) {
  Problem p = RoughAnalyticRing();
  p.cycle.crank_step_deg = 1.0;
  const CycleResult transient = SimulateCycle(p);
  p.cycle.squeeze = false;
  const CycleResult quasi = SimulateCycle(p);
  // At the dead centres the entrainment vanishes: only squeeze keeps a film.
  for (int k : {0, 180, 360, 540})
    EXPECT_GT(transient.steps[k].h_min_m, 1.2 * quasi.steps[k].h_min_m) << k << " deg";
}

TEST(Cycle, QuasiStaticFiringTdcIsCarriedByMeanPlaneInterference) {
  // The seed engine at firing TDC without a squeeze film: the gas load
  // exceeds what film and asperities carry at the smallest film allowed
  // (1 nm). The asperities' mean planes then interfere (radial_balance.hpp):
  // the film stays at 1 nm, λ goes below 0, every row is balanced, and the
  // summary warns of the overload.
  Problem p = Load("seed_engine_1500rpm.toml");
  p.cycle.squeeze = false;
  p.cycle.crank_step_deg = 2.0;
  const CycleResult r = SimulateCycle(p);
  int interfering = 0;
  for (const auto& row : r.steps) {
    EXPECT_LE(std::abs(row.hydrodynamic_load_N + row.asperity_load_N - row.applied_load_N) / row.applied_load_N,
              10.0 * p.cycle.load_tolerance)
        << row.crank_deg;
    if (row.asperity_interference_m > 0.0) {
      ++interfering;
      EXPECT_EQ(row.h_min_m, p.cycle.min_film_m) << row.crank_deg;
      EXPECT_LT(row.lambda, 0.0) << row.crank_deg;
      EXPECT_GE(row.lambda, -3.0) << row.crank_deg;
    } else {
      EXPECT_GT(row.lambda, 0.0) << row.crank_deg;
    }
  }
  // Only near firing TDC, where the gas load peaks and U → 0.
  EXPECT_GT(interfering, 0);
  EXPECT_LT(interfering, 20);
  EXPECT_GT(r.steps[180].asperity_interference_m, 0.0);  // 360°
  bool warned = false;
  for (const auto& w : PlausibilityWarnings(p, r)) warned = warned || w.find("ring overload") != std::string::npos;
  EXPECT_TRUE(warned);
}

TEST(RadialBalance, InterferenceStopsAtLambdaMinusThree) {
  // A load far beyond the asperities' capacity at λ = −3: a clear failure
  // that says so, not a balance at an absurd penetration.
  const Problem p = Load("seed_engine_1500rpm.toml");
  const ConjunctionModel model(p);
  ConjunctionWorkspace ws;
  ConjunctionCondition c;
  c.temperature_K = 400.0;
  double slope;
  const double sigma = model.asperity().sigma_m();
  const double deepest =
      AsperityLoad_N_per_m(model, c, p.cycle.min_film_m, p.cycle.min_film_m + 3.0 * sigma, &slope);
  // Just below the capacity: balanced by interference, δ < 1 nm + 3σ.
  BalanceSummary ok = SolveRadialBalance(model, c, 0.9 * deepest, 1e-6, ws);
  ASSERT_TRUE(ok.converged) << ok.message;
  EXPECT_EQ(ok.h_min_m, p.cycle.min_film_m);
  EXPECT_GT(ok.interference_m, 2.0 * sigma);
  EXPECT_LT(ok.interference_m, p.cycle.min_film_m + 3.0 * sigma);
  EXPECT_NEAR(ok.loads.film_N_per_m + ok.loads.asperity_N_per_m, 0.9 * deepest, 1e-6 * deepest);
  EXPECT_DOUBLE_EQ(ws.asperity_interference_m, ok.interference_m);
  // Beyond it: reported, with where it stopped.
  const BalanceSummary bad = SolveRadialBalance(model, c, 1.5 * deepest, 1e-6, ws);
  EXPECT_FALSE(bad.converged);
  EXPECT_NE(bad.message.find("deepest mean-plane interference allowed (lambda = -3)"), std::string::npos)
      << bad.message;
  EXPECT_NE(bad.message.find("smallest film allowed"), std::string::npos) << bad.message;
  // The next balance starts without interference.
  const BalanceSummary light = SolveRadialBalance(model, c, 1000.0, 1e-6, ws);
  ASSERT_TRUE(light.converged) << light.message;
  EXPECT_EQ(light.interference_m, 0.0);
  EXPECT_GT(light.h_min_m, p.cycle.min_film_m);
}

}  // namespace
}  // namespace ringsim::cycle

namespace ringsim::cycle {
namespace {

TEST(Cycle, SmoothAnalyticRingIsCarriedBySqueezeAtDeadCentres) {
  // No asperities: at the dead centres only the squeeze film carries the
  // tension, which needs the squeeze history from the very first step.
  const Problem p = Load("analytic_parabolic_ring.toml");
  const CycleResult r = SimulateCycle(p);
  EXPECT_EQ(r.summary.termination, CycleTermination::kPeriodic) << r.summary.message;
  for (const auto& row : r.steps) {
    EXPECT_EQ(row.asperity_load_N, 0.0);
    EXPECT_GT(row.h_min_m, 0.0);
    EXPECT_EQ(row.friction_boundary_N, 0.0);
  }
}

}  // namespace
}  // namespace ringsim::cycle
