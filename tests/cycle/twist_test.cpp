// Twist of the elastic ring (SPEC §3, §6; issue 4 part 4): the out-of-plane
// modes under the film's twisting moments tilt the face per column,
// s_j(x) = s(x) cos β_j + x sin β_j.
//  (a) a uniform twisting moment m on the closed ring gives the closed-form
//      "rolling" twist β = m R²/(E I_r), I_r = a b³/12 (about the radial
//      axis: the hoop strain of a section point at axial z is z β/R);
//  (b) a symmetric face with equal edge pressures (squeeze film, U = 0)
//      has no moment and no twist; a crown offset toward the crankcase
//      puts the pressure peak at x > 0 and twists the ring to β > 0;
//  (c) a short fired 2D cycle with out-of-plane modes is periodic and
//      reports a non-zero twist.
// The coupled cases take groove = "none" (the free ring, no flank
// reaction); tests/cycle/groove_flank_test.cpp puts the ring on its flanks.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "ringsim/cycle/elastic_coupling.hpp"
#include "ringsim/cycle/simulator.hpp"
#include "ringsim/io/problem_loader.hpp"
#include "ringsim/ring/modal_basis.hpp"
#include "ringsim/ring/modes.hpp"
#include "ringsim/ring/section_properties.hpp"

namespace ringsim::cycle {
namespace {

const std::string kSeed = std::string(RINGSIM_PROBLEMS_DIR) + "/seed_engine_1500rpm.toml";

ring::SectionProperties SeedSection(const Problem& p) {
  const auto& r = p.ring;
  return ring::RectangularRingSection(r.face_width_m, r.radial_width_m, p.engine.bore_m, r.youngs_modulus_Pa,
                                      r.poisson_ratio, r.density_kg_m3);
}

std::vector<double> Columns(int n) {
  std::vector<double> c(n);
  for (int k = 0; k < n; ++k) c[k] = (k + 0.5) * 2.0 * M_PI / n;
  return c;
}

TEST(Twist, UniformMomentOnTheClosedRingGivesTheRollingTwist) {
  const Problem p = io::LoadProblem(kSeed);
  const ring::SectionProperties sec = SeedSection(p);
  ring::RingGeometry g;
  g.closed = true;
  g.elements = 48;
  const ring::RingModes modes = ring::ComputeModes(ring::AssembleRing(sec, g));
  const int nc = 72;
  const ring::ModalBasis basis(modes, 0, 40, Columns(nc));
  const double m = 1.0;  // N·m/m along +β
  const Eigen::VectorXd mt = Eigen::VectorXd::Constant(nc, m);
  Eigen::VectorXd Q(basis.size()), zeta(basis.size()), beta(nc);
  basis.Project({}, {}, {}, mt, &Q);
  for (int j = 0; j < basis.size(); ++j) zeta(j) = Q(j) / std::pow(basis.omega_rad_s()(j), 2);
  basis.Reconstruct(zeta, nullptr, nullptr, nullptr, &beta);
  const double R = sec.radius_m;
  const double expected = m * R * R / (sec.youngs_modulus_Pa * sec.out_of_plane_inertia_m4);
  std::printf("closed ring, uniform m = 1 N·m/m: beta %.6e..%.6e rad, closed form m R^2/(E I_r) = %.6e rad\n",
              beta.minCoeff(), beta.maxCoeff(), expected);
  EXPECT_NEAR(beta.mean(), expected, 0.01 * expected);
  EXPECT_NEAR(beta.minCoeff(), expected, 0.02 * expected);
  EXPECT_NEAR(beta.maxCoeff(), expected, 0.02 * expected);
}

TEST(Twist, UniformMomentOnTheSplitRingTwistsItTheSameWayOnTheMean) {
  // The split ring's free ends carry no moment, so its twist is not uniform
  // (the hoop bending moment grows from 0 at the ends to 2mR opposite the
  // gap, mR on the mean, as in the closed ring); β is of the same sign and
  // order, largest opposite the gap.
  const Problem p = io::LoadProblem(kSeed);
  const ring::SectionProperties sec = SeedSection(p);
  ring::RingStructureSpec spec;
  spec.model = ring::RingModel::kElastic;
  spec.elements = 48;
  spec.in_plane_modes = 4;
  spec.out_of_plane_modes = 40;
  spec.integrator = ring::RingIntegrator::kQuasiStatic;
  const int nc = 72;
  const ring::ElasticRing ring(sec, spec, 0.15e-3, p.engine.bore_m, {}, Columns(nc), 1e-4);
  ring::RingWorkspace ws = ring.MakeWorkspace();
  const Eigen::VectorXd mt = Eigen::VectorXd::Constant(nc, 1.0);
  ring.Start(Eigen::VectorXd::Zero(nc), {}, {}, mt, &ws);
  const double R = sec.radius_m;
  const double expected = R * R / (sec.youngs_modulus_Pa * sec.out_of_plane_inertia_m4);
  std::printf("split ring, uniform m = 1 N·m/m: beta mean %.4e, %.4e..%.4e rad (closed ring %.4e)\n",
              ws.beta.mean(), ws.beta.minCoeff(), ws.beta.maxCoeff(), expected);
  EXPECT_GT(ws.beta.mean(), 0.3 * expected);
  EXPECT_LT(ws.beta.mean(), 3.0 * expected);
  EXPECT_EQ(ws.w.cwiseAbs().maxCoeff(), 0.0);  // the families decouple
}

Problem SqueezeProblem(double crown_offset_m) {
  Problem p = io::LoadProblem(kSeed);
  p.reynolds.nodes = 31;  // odd: a node at the face centre, symmetric grid
  p.film.dimension = FilmDimension::k2D;
  p.film.phi_nodes = 16;
  p.ring.gap_width_m = 0.2e-3;
  p.ring.profile.offset_m = crown_offset_m;
  p.ring.structure.model = ring::RingModel::kElastic;
  p.ring.structure.elements = 36;
  p.ring.structure.in_plane_modes = 6;
  p.ring.structure.out_of_plane_modes = 16;
  p.ring.structure.groove = ring::GrooveModel::kNone;  // the free ring (groove_flank_test.cpp: on the flanks)
  return p;
}

CouplingSummary SqueezeStep(const Problem& p, std::vector<double>* beta) {
  const ConjunctionModel model(p);
  const double dt = 1e-4;
  ElasticCoupling coupling(model, dt);
  ConjunctionCondition c;
  c.sliding_m_s = 0.0;  // squeeze only: no direction in x
  c.p_combustion_Pa = c.p_crankcase_Pa = 10e5;
  c.temperature_K = 373.15;
  c.dt_s = dt;
  std::vector<double> rho_h;
  const double h0 = 2e-6;
  ElasticRestingOilContent(model, h0, model.oil().Density_kg_m3(c.temperature_K, 0.0), rho_h);
  c.rho_h_old_kg_m2 = rho_h;
  const double b = p.ring.face_width_m;
  const double applied = 2.0 * p.ring.tangential_tension_N / p.engine.bore_m + c.p_combustion_Pa * b;
  ConjunctionWorkspace ws;
  const CouplingSummary s = coupling.Step(c, applied, h0, ws);
  beta->assign(coupling.twists().begin(), coupling.twists().end());
  return s;
}

TEST(Twist, SymmetricFaceHasNoTwistAndAnOffsetCrownTwistsTowardItsMoment) {
  std::vector<double> beta0, beta1;
  const CouplingSummary s0 = SqueezeStep(SqueezeProblem(0.0), &beta0);
  ASSERT_TRUE(s0.converged) << s0.message;
  double most0 = 0.0;
  for (double b : beta0) most0 = std::max(most0, std::abs(b));
  const CouplingSummary s1 = SqueezeStep(SqueezeProblem(0.2e-3), &beta1);
  ASSERT_TRUE(s1.converged) << s1.message;
  std::printf("squeeze film, equal edge pressures: symmetric face max |beta| %.3e rad (h_m %.4f um); crown "
              "offset +0.2 mm: mean beta %.4e rad, max |beta| %.4e rad, %d twist updates, h_m %.4f um\n",
              most0, s0.balance.h_min_m * 1e6, s1.twist_mean_rad, s1.twist_max_abs_rad, s1.twist_iterations,
              s1.balance.h_min_m * 1e6);
  EXPECT_LT(most0, 1e-10);
  EXPECT_GT(s1.twist_mean_rad, 1e-6);  // the pressure peak at x > 0 opens the film there
  EXPECT_LT(s1.twist_max_abs_rad, 1e-2);
  EXPECT_LE(s1.twist_change_rad, 1e-6);
}

TEST(Twist, FiredCycleWithOutOfPlaneModesIsPeriodicAndTwists) {
  Problem p = io::LoadProblem(kSeed);
  // Newmark keeps the stiff rolling mode (6.6 kHz, ωΔt ≈ 18 at 4°) ringing
  // with little dissipation: h_m(0°) settles to within ~9 nm from cycle to
  // cycle, not the default 1 nm (docs/theory.md, "Twist").
  p.cycle.periodic_tolerance_m = 1e-8;
  p.reynolds.nodes = 30;
  p.cycle.crank_step_deg = 4.0;
  p.film.dimension = FilmDimension::k2D;
  p.film.phi_nodes = 16;
  p.ring.gap_width_m = 0.2e-3;
  p.ring.structure.model = ring::RingModel::kElastic;
  p.ring.structure.elements = 36;
  p.ring.structure.in_plane_modes = 8;
  p.ring.structure.out_of_plane_modes = 16;
  p.ring.structure.groove = ring::GrooveModel::kNone;  // the free ring (groove_flank_test.cpp: on the flanks)
  const CycleResult r = SimulateCycle(p);
  EXPECT_EQ(r.summary.termination, CycleTermination::kPeriodic) << r.summary.message;
  double lo = INFINITY, hi = -INFINITY, sum = 0.0;
  for (const auto& s : r.steps) {
    lo = std::min(lo, s.twist_rad);
    hi = std::max(hi, s.twist_rad);
    sum += s.twist_rad;
  }
  std::printf("periodic error %.3g m, %s\n", r.summary.periodic_error_m, r.summary.message.c_str());
  std::printf("fired cycle with twist: beta mean %.4e rad over the cycle, %.4e..%.4e rad; %.2f coupling "
              "iterations per step (at most %d); FMEP %.2f Pa; %d cycles\n",
              sum / r.steps.size(), lo, hi, r.summary.mean_coupling_iterations, r.summary.max_coupling_iterations,
              r.summary.fmep_Pa, r.summary.cycles_to_periodic);
  EXPECT_GT(std::max(std::abs(lo), std::abs(hi)), 1e-6);
  EXPECT_LT(std::max(std::abs(lo), std::abs(hi)), 0.05);  // no groove flank holds it (docs)
}

}  // namespace
}  // namespace ringsim::cycle
