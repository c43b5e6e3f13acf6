// The elastic ring coupled to the 2D film through the cycle (SPEC §3, §6;
// issue 4): in a round bore under uniform loads it is the rigid ring; in a
// distorted bore it conforms (the film varies far less around the ring
// than under the rigid ring, and the minimum film is thicker); the cycle is
// periodic with every step balanced and the coupling converges in a few
// iterations; an elastic ring with the 1D film is an input error.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include <Eigen/Dense>

#include "ringsim/common/input_error.hpp"
#include "ringsim/cycle/elastic_coupling.hpp"
#include "ringsim/cycle/simulator.hpp"
#include "ringsim/io/problem_loader.hpp"
#include "ringsim/ring/section_properties.hpp"

namespace ringsim::cycle {
namespace {

const std::string kSeed = std::string(RINGSIM_PROBLEMS_DIR) + "/seed_engine_1500rpm.toml";

Problem Coarse2D(int phi_nodes, double gap_m) {
  Problem p = io::LoadProblem(kSeed);
  p.reynolds.nodes = 30;
  p.cycle.crank_step_deg = 4.0;  // keeps the suite fast; each step's balance is exact anyway
  p.film.dimension = FilmDimension::k2D;
  p.film.phi_nodes = phi_nodes;
  p.ring.gap_width_m = gap_m;
  p.ring.structure.elements = 36;
  p.ring.structure.in_plane_modes = 8;
  p.ring.structure.out_of_plane_modes = 0;
  return p;
}

Problem Elastic(Problem p) {
  p.ring.structure.model = ring::RingModel::kElastic;
  return p;
}

/// Cycle mean over the steps of the film's variation around the ring's
/// columns, max − min of the columns' minimum film [m].
double MeanCircumferentialVariation(const CycleResult& r) {
  double sum = 0.0;
  for (const auto& col : r.circumferential.h_min_m) {
    double lo = INFINITY, hi = -INFINITY;
    for (std::size_t j = 0; j < col.size(); ++j) {
      if (r.circumferential.gap_column[j]) continue;
      lo = std::min(lo, col[j]);
      hi = std::max(hi, col[j]);
    }
    sum += hi - lo;
  }
  return sum / r.circumferential.h_min_m.size();
}

double CycleMinimumFilm(const CycleResult& r) {
  double h = INFINITY;
  for (const auto& s : r.steps) h = std::min(h, s.h_min_m);
  return h;
}

void ExpectPeriodicAndBalanced(const CycleResult& r, double load_tolerance) {
  EXPECT_EQ(r.summary.termination, CycleTermination::kPeriodic) << r.summary.message;
  EXPECT_LE(r.summary.max_balance_residual, load_tolerance);
  for (const auto& s : r.steps) EXPECT_GE(s.coupling_iterations, 1) << s.crank_deg;
}

TEST(ElasticCycle, RoundBoreUniformLoadsGiveTheRigidRing) {
  // SPEC §6: no gap, round bore — every column carries the same load, the
  // ring sees no net load and stays round.
  const Problem rigid = Coarse2D(16, 0.0), elastic = Elastic(rigid);
  const CycleResult a = SimulateCycle(rigid), b = SimulateCycle(elastic);
  ExpectPeriodicAndBalanced(b, elastic.cycle.load_tolerance);
  ASSERT_EQ(a.steps.size(), b.steps.size());
  std::printf("round bore, no gap: FMEP elastic %.6f vs rigid %.6f Pa; %.2f coupling iterations per step, %.2f vs %.2f solves\n",
              b.summary.fmep_Pa, a.summary.fmep_Pa, b.summary.mean_coupling_iterations, b.summary.mean_reynolds_solves, a.summary.mean_reynolds_solves);
  EXPECT_NEAR(b.summary.fmep_Pa, a.summary.fmep_Pa, 5e-3 * a.summary.fmep_Pa);
  double worst_h = 0.0, worst_f = 0.0;
  for (std::size_t k = 0; k < a.steps.size(); ++k) {
    const auto &x = a.steps[k], &y = b.steps[k];
    worst_h = std::max(worst_h, std::abs(y.h_min_m / x.h_min_m - 1.0));
    worst_f = std::max(worst_f, std::abs(y.friction_N - x.friction_N) / (std::abs(x.friction_N) + 1e-9));
    // Round within what the coupling resolves: Δ converges to its
    // tolerance (1 nm) and the film's loads to the solver's (the one-solve
    // iteration leaves deflections of up to 0.3 nm; the balance's extra
    // solves left under 1e-12 m).
    EXPECT_LT(std::abs(y.ring_deflection_max_m), elastic.ring.structure.coupling_tolerance_m) << x.crank_deg;
    EXPECT_LT(std::abs(y.ring_deflection_min_m), elastic.ring.structure.coupling_tolerance_m) << x.crank_deg;
  }
  std::printf("  worst step: h_m %.2e, friction %.2e relative\n", worst_h, worst_f);
  EXPECT_LT(worst_h, 5e-3);
  EXPECT_LT(worst_f, 5e-3);
  // The coupling costs next to nothing: its iterations are the film
  // solves of h_m's balance (ElasticCoupling::EvaluateOneSolve).
  EXPECT_LE(b.summary.mean_reynolds_solves, 1.1 * a.summary.mean_reynolds_solves);
  EXPECT_LE(b.summary.max_coupling_iterations, 4);
}

TEST(ElasticCycle, RoundBoreWithAGapStaysCloseToTheRigidRing) {
  // With a gap the columns next to it lose oil sideways and carry less:
  // the free ends bend out a little, which must not change the answer
  // beyond SPEC §6's 0.5 %.
  const Problem rigid = Coarse2D(24, 0.2e-3), elastic = Elastic(rigid);
  const CycleResult a = SimulateCycle(rigid), b = SimulateCycle(elastic);
  ExpectPeriodicAndBalanced(b, elastic.cycle.load_tolerance);
  double w_max = 0.0;
  for (const auto& s : b.steps) w_max = std::max({w_max, std::abs(s.ring_deflection_max_m), std::abs(s.ring_deflection_min_m)});
  std::printf("round bore, 0.2 mm gap: FMEP elastic %.4f vs rigid %.4f Pa, h_min %.5f vs %.5f um, "
              "max |w| %.3g um, %.2f coupling iterations per step\n",
              b.summary.fmep_Pa, a.summary.fmep_Pa, CycleMinimumFilm(b) * 1e6, CycleMinimumFilm(a) * 1e6,
              w_max * 1e6, b.summary.mean_coupling_iterations);
  EXPECT_NEAR(b.summary.fmep_Pa, a.summary.fmep_Pa, 5e-3 * a.summary.fmep_Pa);
  EXPECT_NEAR(CycleMinimumFilm(b), CycleMinimumFilm(a), 5e-3 * CycleMinimumFilm(a));
}

class DistortedBore : public ::testing::TestWithParam<ring::RingIntegrator> {};

TEST_P(DistortedBore, ElasticRingConforms) {
  Problem rigid = Coarse2D(24, 0.2e-3);
  // Motored (1 bar): the film stays hydrodynamic (the fired case is below).
  rigid.cylinder_pressure.source = CylinderPressureSource::kConstant;
  rigid.cylinder_pressure.constant_Pa = 1e5;
  rigid.bore.orders = {2};
  const double a2 = 2e-6;  // 2 µm ovality, more than the film
  rigid.bore.cos_m = {a2};
  rigid.bore.sin_m = {0.0};
  Problem elastic = Elastic(rigid);
  elastic.ring.structure.integrator = GetParam();
  // Without the ring's inertia the dead centres need damped updates.
  if (GetParam() == ring::RingIntegrator::kQuasiStatic) elastic.ring.structure.coupling_relaxation = 0.5;
  const CycleResult a = SimulateCycle(rigid), b = SimulateCycle(elastic);
  ExpectPeriodicAndBalanced(b, elastic.cycle.load_tolerance);
  const double var_rigid = MeanCircumferentialVariation(a), var_elastic = MeanCircumferentialVariation(b);
  std::printf("order-2 bore 2 um, motored (%s): film variation around the ring %.4f um elastic vs %.4f um rigid; "
              "min film %.4f vs %.4f um; FMEP %.1f vs %.1f Pa; %.2f coupling iterations per step (max %d), %.2f solves\n",
              GetParam() == ring::RingIntegrator::kNewmark ? "newmark" : "quasi-static", var_elastic * 1e6,
              var_rigid * 1e6, CycleMinimumFilm(b) * 1e6, CycleMinimumFilm(a) * 1e6, b.summary.fmep_Pa,
              a.summary.fmep_Pa, b.summary.mean_coupling_iterations, b.summary.max_coupling_iterations, b.summary.mean_reynolds_solves);
  EXPECT_LT(var_elastic, 0.1 * var_rigid);
  EXPECT_GT(CycleMinimumFilm(b), 2.0 * CycleMinimumFilm(a));
  // Newton on Δ: a few balances per step, also for the quasi-static ring
  // with its damped updates (relaxation ½): once an update has done what
  // the linear model predicted, the full step is trusted (8.9 balances per
  // step before, 2.3 with it).
  EXPECT_LT(b.summary.mean_coupling_iterations, 4.0);
  // The ring bends by about the distortion: Δ's range shrinks from 2 a_2.
  for (const auto& s : b.steps) {
    EXPECT_GT(s.ring_deflection_max_m - s.ring_deflection_min_m, 1.5 * a2) << s.crank_deg;
    EXPECT_LT(s.delta_max_m - s.delta_min_m, 0.5 * a2) << s.crank_deg;
  }
  for (const auto& s : a.steps) EXPECT_NEAR(s.delta_max_m - s.delta_min_m, 2.0 * a2, 0.1 * a2) << s.crank_deg;
}

INSTANTIATE_TEST_SUITE_P(Integrators, DistortedBore,
                         ::testing::Values(ring::RingIntegrator::kNewmark, ring::RingIntegrator::kQuasiStatic));

/// Least-squares cos nφ coefficient of `values` over the ring's columns
/// (with a constant and the sin nφ term, so an offset cannot leak in).
double CosineCoefficient(const CircumferentialResult& c, const std::vector<double>& values, int n) {
  Eigen::MatrixXd a(0, 3);
  Eigen::VectorXd b(0);
  for (std::size_t j = 0; j < values.size(); ++j) {
    if (c.gap_column[j]) continue;
    a.conservativeResize(a.rows() + 1, 3);
    b.conservativeResize(b.rows() + 1);
    a.row(a.rows() - 1) << 1.0, std::cos(n * c.phi_rad[j]), std::sin(n * c.phi_rad[j]);
    b(b.rows() - 1) = values[j];
  }
  return a.colPivHouseholderQr().solve(b)(1);
}

TEST(ElasticCycle, ConformabilityFollowsTheClosedFormCosineResponse) {
  // SPEC §6: a ring under a cos nφ radial load q_n bends by
  // w_n = q_n R⁴/(EI (n² − 1)²). In a 1 µm order-3 bore the film loads the
  // ring with exactly the q_3 that bends it to follow the bore: at every
  // hydrodynamic step of the cycle (no asperity load, mid-stroke) the cos 3φ
  // part of the ring's deflection must answer the cos 3φ part of the film's
  // load as the closed form says. The ring is split: its free ends make it
  // more compliant than the closed ring of the formula (the ratio ≥ 1) and
  // couple the orders near the gap, so the ratio must be near 1, above it.
  Problem rigid = Coarse2D(48, 0.05e-3);
  rigid.cylinder_pressure.source = CylinderPressureSource::kConstant;
  rigid.cylinder_pressure.constant_Pa = 1e5;
  const int n = 3;
  const double a3 = 1e-6;
  rigid.bore.orders = {n};
  rigid.bore.cos_m = {a3};
  rigid.bore.sin_m = {0.0};
  const Problem elastic = Elastic(rigid);
  const CycleResult r = SimulateCycle(elastic);
  ExpectPeriodicAndBalanced(r, elastic.cycle.load_tolerance);
  const auto& pr = elastic.ring;
  const ring::SectionProperties section = ring::RectangularRingSection(
      pr.face_width_m, pr.radial_width_m, elastic.engine.bore_m, pr.youngs_modulus_Pa, pr.poisson_ratio,
      pr.density_kg_m3);
  const double R = section.radius_m, EI = pr.youngs_modulus_Pa * section.in_plane_inertia_m4;
  const double compliance = std::pow(R, 4) / (EI * std::pow(n * n - 1.0, 2));
  const double face_to_axis = 0.5 * elastic.engine.bore_m / R;
  double worst = 0.0, sum = 0.0;
  int count = 0;
  for (std::size_t k = 0; k < r.steps.size(); ++k) {
    const auto& step = r.steps[k];
    if (step.asperity_load_N > 1e-3 * step.hydrodynamic_load_N || std::abs(std::sin(step.crank_deg * M_PI / 180.0)) < 0.7)
      continue;
    // The film's minimum per column is h_m + Δ_j, Δ_j = R_b − R_0 − w_j − min:
    // w_j = bore_j − (h_j − h_m) up to a constant.
    std::vector<double> w(r.circumferential.phi_rad.size()), q(w.size());
    for (std::size_t j = 0; j < w.size(); ++j) {
      w[j] = elastic.bore.Deviation_m(r.circumferential.phi_rad[j]) - (r.circumferential.h_min_m[k][j] - step.h_min_m);
      q[j] = -face_to_axis * r.circumferential.film_load_N_per_m[k][j];  // net load = mean − W_j
    }
    const double wn = CosineCoefficient(r.circumferential, w, n), qn = CosineCoefficient(r.circumferential, q, n);
    const double ratio = wn / (compliance * qn);
    worst = std::max(worst, std::abs(ratio - 1.0));
    sum += ratio;
    ++count;
  }
  ASSERT_GT(count, 20);
  std::printf("order-3 bore 1 um: ring cos 3phi deflection / closed form of the film's cos 3phi load: mean %.4f, "
              "worst |ratio - 1| %.4f over %d hydrodynamic steps\n",
              sum / count, worst, count);
  EXPECT_GT(sum / count, 1.0);
  EXPECT_LT(sum / count, 1.25);
  EXPECT_LT(worst, 0.25);
}

TEST(ElasticCycle, FiredDistortedBoreConvergesThroughFiringTdc) {
  // The seed's firing cylinder pressure with a 2 µm order-2 + 1 µm order-4
  // bore: near firing TDC the film is a few tens of nm, the asperities
  // carry most of the gas load and the film's stiffness times the ring's
  // compliance reaches 1e4, where the diagonal-film Newton alone stalls;
  // the modal Newton (finite-difference Jacobian) must carry every step.
  // The 8 kept modes alone (no static correction): their stiff ends make
  // the thinnest films and the hardest coupling (with the correction the
  // film at peak gas pressure is 0.135 µm against 0.074 µm here).
  Problem rigid = Coarse2D(24, 0.2e-3);
  rigid.bore.orders = {2, 4};
  rigid.bore.cos_m = {2e-6, 1e-6};
  rigid.bore.sin_m = {0.0, 0.5e-6};
  Problem elastic = Elastic(rigid);
  elastic.ring.structure.static_correction = false;
  const CycleResult a = SimulateCycle(rigid), b = SimulateCycle(elastic);
  ExpectPeriodicAndBalanced(b, elastic.cycle.load_tolerance);
  const double var_rigid = MeanCircumferentialVariation(a), var_elastic = MeanCircumferentialVariation(b);
  double peak_gas = 0.0, h_at_peak = 0.0;
  for (const auto& s : b.steps)
    if (s.cylinder_Pa > peak_gas) {
      peak_gas = s.cylinder_Pa;
      h_at_peak = s.h_min_m;
    }
  std::printf("fired, order-2 + order-4 bore: film variation around the ring %.4f um elastic vs %.4f um rigid; "
              "min film %.4f vs %.4f um (%.4f um at peak gas pressure %.1f bar); FMEP %.1f vs %.1f Pa; "
              "%.2f coupling iterations per step (max %d)\n",
              var_elastic * 1e6, var_rigid * 1e6, CycleMinimumFilm(b) * 1e6, CycleMinimumFilm(a) * 1e6,
              h_at_peak * 1e6, peak_gas * 1e-5, b.summary.fmep_Pa, a.summary.fmep_Pa,
              b.summary.mean_coupling_iterations, b.summary.max_coupling_iterations);
  EXPECT_GT(peak_gas, 30e5);  // really fired
  EXPECT_LT(h_at_peak, 0.1e-6);  // and in mixed lubrication there
  EXPECT_LT(var_elastic, 0.2 * var_rigid);
  for (const auto& s : b.steps) {
    EXPECT_TRUE(std::isfinite(s.friction_N)) << s.crank_deg;
    EXPECT_LT(s.delta_max_m - s.delta_min_m, 1.5e-6) << s.crank_deg;  // rigid: 2 (a_2 + a_4) ≈ 6 µm
  }
}

std::string ReadFile(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(ElasticCycle, ElasticRingWithThe1DFilmIsAnInputError) {
  std::string text = ReadFile(kSeed);
  const auto at = text.find("[ring]\n");
  ASSERT_NE(at, std::string::npos);
  text.insert(at + 7, "model = \"elastic\"\n");
  try {
    io::ParseProblem(text, "elastic_1d.toml", RINGSIM_PROBLEMS_DIR);
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "ring.model") << e.what();
    EXPECT_NE(std::string(e.what()).find("conjunction = \"2d\""), std::string::npos) << e.what();
  }
  // Assembled in code: the problem's rules and the simulator say the same.
  Problem p = io::LoadProblem(kSeed);
  p.ring.structure.model = ring::RingModel::kElastic;
  std::string why;
  EXPECT_FALSE(p.IsValid(&why));
  EXPECT_NE(why.find("conjunction = \"2d\""), std::string::npos) << why;
  EXPECT_THROW(SimulateCycle(p), InputError);
}

TEST(ElasticCycle, BoreOrdersMapByIndexAndATableGivesItsLowOrders) {
  BoreSpec bore;
  bore.orders = {4, 2};
  bore.cos_m = {1e-6, 2e-6};
  bore.sin_m = {0.5e-6, 0.0};
  const ring::BoreShape shape = RingBoreShape(bore);
  ASSERT_EQ(shape.cos_m.size(), 3u);
  EXPECT_EQ(shape.cos_m[0], 2e-6);
  EXPECT_EQ(shape.cos_m[2], 1e-6);
  EXPECT_EQ(shape.sin_m[2], 0.5e-6);
  for (double phi : {0.0, 0.7, 2.1, 4.0}) EXPECT_NEAR(shape.Deviation_m(phi), bore.Deviation_m(phi), 1e-18);
  // A measured table of 2 µm cos 2φ (72 points) added to those orders: the
  // ring's shape gains a_2 = 2 µm less the linear interpolation's loss,
  // (sin(πn/72)/(πn/72))² − 1 ≈ −0.25 % at n = 2, and nothing of order 3.
  for (int k = 0; k < 72; ++k) {
    bore.table_phi_rad.push_back(2.0 * M_PI * k / 72);
    bore.table_deviation_m.push_back(2e-6 * std::cos(2.0 * bore.table_phi_rad.back()));
  }
  const ring::BoreShape with_table = RingBoreShape(bore);
  ASSERT_EQ(with_table.cos_m.size(), 7u);
  const double x = M_PI * 2 / 72, sinc2 = std::pow(std::sin(x) / x, 2);
  EXPECT_NEAR(with_table.cos_m[0], 2e-6 + 2e-6 * sinc2, 1e-12);
  EXPECT_NEAR(with_table.cos_m[1], 0.0, 1e-12);
  EXPECT_NEAR(with_table.cos_m[2], 1e-6, 1e-12);
  bore.orders = {1};
  bore.cos_m = {1e-6};
  bore.sin_m = {0.0};
  EXPECT_THROW(RingBoreShape(bore), InputError);
}

}  // namespace
}  // namespace ringsim::cycle
