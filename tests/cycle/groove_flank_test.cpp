// The groove flank's reaction on the twisting ring (SPEC §6, Eq. 4; issue 4,
// "twist" and "loads out of plane"; docs/theory.md, "Groove flank"):
//  (a) the closed ring under a uniform twisting moment m on a fully seated
//      flank: the uniform roll (stiffness E I_r/R² per length) in parallel
//      with the flank's k_β = k_n w_c³/12, β = m/(k_β + E I_r/R²), for a
//      flank as stiff as the ring and for the default one (k_β ≈ 1000×);
//  (b) a small axial force: the flank's moment saturates at |F| w_c/2 (the
//      ring pivots on the flank's edge), β = (m − |F| w_c/2) R²/(E I_r);
//  (c) the seed's fired cycle with twist on the flanks: periodic, the ring
//      on the lower flank around firing and its twist far below the free
//      ring's (tests/cycle/twist_test.cpp);
//  (d) bad [ring.structure] groove keys are InputErrors naming key and rule.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "../io/io_test_util.hpp"
#include "ringsim/cycle/groove_flank.hpp"
#include "ringsim/cycle/simulator.hpp"
#include "ringsim/engine/engine.hpp"
#include "ringsim/io/problem_loader.hpp"
#include "ringsim/io/result_writer.hpp"
#include "ringsim/ring/modal_basis.hpp"
#include "ringsim/ring/modes.hpp"
#include "ringsim/ring/section_properties.hpp"

namespace ringsim::cycle {
namespace {

const std::string kSeed = std::string(RINGSIM_PROBLEMS_DIR) + "/seed_engine_1500rpm.toml";

/// The seed's closed ring (48 elements) reduced to 40 out-of-plane modes at
/// 72 columns: β shapes, static compliance 1/ω², column lengths.
struct ClosedRing {
  ring::SectionProperties section;
  Eigen::MatrixXd B;
  Eigen::VectorXd compliance, length;
  double rolling_stiffness_N = 0.0;  ///< E I_r / R² [N·m/m per rad]
};

ClosedRing MakeClosedRing() {
  const Problem p = io::LoadProblem(kSeed);
  const auto& r = p.ring;
  ClosedRing c;
  c.section = ring::RectangularRingSection(r.face_width_m, r.radial_width_m, p.engine.bore_m, r.youngs_modulus_Pa,
                                           r.poisson_ratio, r.density_kg_m3);
  ring::RingGeometry g;
  g.closed = true;
  g.elements = 48;
  const ring::RingModes modes = ring::ComputeModes(ring::AssembleRing(c.section, g));
  const int nc = 72;
  std::vector<double> columns(nc);
  for (int k = 0; k < nc; ++k) columns[k] = (k + 0.5) * 2.0 * M_PI / nc;
  const ring::ModalBasis basis(modes, 0, 40, columns);
  c.B = basis.beta();
  c.compliance = basis.omega_rad_s().array().square().inverse().matrix();
  c.length = basis.column_length_m();
  const double R = c.section.radius_m;
  c.rolling_stiffness_N = c.section.youngs_modulus_Pa * c.section.out_of_plane_inertia_m4 / (R * R);
  return c;
}

GrooveFlank SeedFlank(double stiffness_Pa_per_m = 0.0) {
  ring::RingStructureSpec spec;
  spec.flank_stiffness_Pa_per_m = stiffness_Pa_per_m;
  return MakeGrooveFlank(spec, 3.2e-3);
}

TEST(GrooveFlank, DefaultsAndTheClampedRestraint) {
  const GrooveFlank f = SeedFlank();
  EXPECT_TRUE(f.enabled);
  EXPECT_EQ(f.contact_width_m, 3.2e-3);
  EXPECT_DOUBLE_EQ(f.stiffness_Pa_per_m, 70e9 / 3.2e-3);
  const double w = f.contact_width_m, kb = f.rotational_stiffness_N();
  EXPECT_NEAR(kb, 70e9 / 3.2e-3 * w * w * w / 12.0, 1e-9 * kb);
  const double F = 1e4, capacity = 0.5 * F * w;
  // −k_β β up to the capacity |F| w/2, then the capacity; it opposes β on
  // either flank.
  const double beta_edge = capacity / kb;
  const FlankMoment in = FlankReaction(f, F, 0.5 * beta_edge);
  EXPECT_FALSE(in.pivoting);
  EXPECT_DOUBLE_EQ(in.moment_N, -0.5 * capacity);
  EXPECT_EQ(in.stiffness_N, kb);
  for (double beta : {-3.0 * beta_edge, 1.001 * beta_edge, 40.0 * beta_edge}) {
    const FlankMoment m = FlankReaction(f, -F, beta);
    EXPECT_TRUE(m.pivoting);
    EXPECT_DOUBLE_EQ(m.moment_N, -std::copysign(capacity, beta));
    EXPECT_EQ(m.stiffness_N, 0.0);
  }
  EXPECT_EQ(FlankReaction(f, 0.0, 1e-3).moment_N, 0.0);  // between the flanks: free
  ring::RingStructureSpec none;
  none.groove = ring::GrooveModel::kNone;
  EXPECT_EQ(FlankReaction(MakeGrooveFlank(none, 3.2e-3), F, 1e-3).moment_N, 0.0);
}

TEST(GrooveFlank, AxialForceSignsOfGasFrictionAndInertia) {
  // Gas above the ring and friction toward the crankcase press it onto the
  // lower flank (F > 0); at TDC the piston's acceleration d²z/dt² > 0 (z
  // toward BDC) and the ring's inertia lifts it toward the upper flank.
  const double a = 3.2e-3, m = 7850.0 * a * 1.2e-3;
  EXPECT_DOUBLE_EQ(FlankAxialForce_N_per_m(50e5, 10e5, a, 0.0, m, 0.0), 40e5 * a);
  EXPECT_DOUBLE_EQ(FlankAxialForce_N_per_m(1e5, 1e5, a, 5.0, m, 0.0), 5.0);
  engine::EngineGeometry g;
  const double tdc = engine::PistonAcceleration_m_s2(g, 0.0), bdc = engine::PistonAcceleration_m_s2(g, M_PI);
  ASSERT_GT(tdc, 0.0);
  ASSERT_LT(bdc, 0.0);
  EXPECT_LT(FlankAxialForce_N_per_m(1e5, 1e5, a, 0.0, m, tdc), 0.0);
  EXPECT_GT(FlankAxialForce_N_per_m(1e5, 1e5, a, 0.0, m, bdc), 0.0);
  std::printf("seed ring inertia at 1500 rpm: TDC %.2f N/m, BDC %.2f N/m (gas at 1 bar over the face: %.0f N/m)\n",
              -m * tdc, -m * bdc, 1e5 * a);
}

TEST(GrooveFlank, SeatedClosedRingRollsAgainstRingAndFlankInParallel) {
  const ClosedRing ring = MakeClosedRing();
  const double m = 1.0;  // N·m/m along +β, uniform
  const Eigen::VectorXd applied = Eigen::VectorXd::Constant(ring.B.rows(), m);
  const double F = 16e3;  // ≈ 50 bar over the 3.2 mm flank: seated, fully in contact
  const double w = 3.2e-3;
  // A flank as stiff as the ring's roll (β halves), and the default one.
  const double soft = 12.0 * ring.rolling_stiffness_N / (w * w * w);
  for (double kn : {soft, 0.0}) {
    const GrooveFlank flank = SeedFlank(kn);
    const double kb = flank.rotational_stiffness_N();
    const FlankTwist t = SolveTwistOnFlank(ring.B, ring.compliance, ring.length, applied, F, flank, 1e-12, 20);
    const double expected = m / (kb + ring.rolling_stiffness_N);
    std::printf("closed ring on the flank, m = 1 N·m/m, F = %.0f N/m, k_beta = %.5g (ring %.5g) N·m/m/rad: beta "
                "%.7e..%.7e rad, closed form %.7e rad, %d Newton updates; flank moment %.6f N·m/m\n",
                F, kb, ring.rolling_stiffness_N, t.beta_rad.minCoeff(), t.beta_rad.maxCoeff(), expected,
                t.iterations, t.moment_N.mean());
    ASSERT_TRUE(t.converged);
    EXPECT_LE(t.iterations, 2);  // linear: one Newton update, however stiff the flank
    EXPECT_NEAR(t.beta_rad.minCoeff(), expected, 1e-5 * expected);
    EXPECT_NEAR(t.beta_rad.maxCoeff(), expected, 1e-5 * expected);
    EXPECT_NEAR(t.moment_N.mean(), -kb * expected, 1e-5 * m);
    EXPECT_LT(kb * expected, F * w / 2.0);  // within the capacity: seated
  }
}

TEST(GrooveFlank, LightlyLoadedFlankSaturatesAndTheRingPivotsOnItsEdge) {
  const ClosedRing ring = MakeClosedRing();
  const double m = 1.0, F = 100.0, w = 3.2e-3;  // capacity F w/2 = 0.16 N·m/m < m
  const GrooveFlank flank = SeedFlank();
  const Eigen::VectorXd applied = Eigen::VectorXd::Constant(ring.B.rows(), m);
  const FlankTwist t = SolveTwistOnFlank(ring.B, ring.compliance, ring.length, applied, F, flank, 1e-12, 20);
  ASSERT_TRUE(t.converged) << t.change_rad;
  const double kr = ring.rolling_stiffness_N, expected = (m - 0.5 * F * w) / kr;
  std::printf("closed ring on a lightly loaded flank (F = %.0f N/m, capacity %.3f N·m/m < m = 1): beta "
              "%.7e..%.7e rad, closed form (m - F w/2) R^2/(E I_r) = %.7e rad, free %.7e rad; flank moment %.6f "
              "N·m/m; %d Newton updates\n",
              F, 0.5 * F * w, t.beta_rad.minCoeff(), t.beta_rad.maxCoeff(), expected, m / kr, t.moment_N.mean(),
              t.iterations);
  EXPECT_NEAR(t.beta_rad.minCoeff(), expected, 1e-5 * expected);
  EXPECT_NEAR(t.beta_rad.maxCoeff(), expected, 1e-5 * expected);
  EXPECT_NEAR(t.moment_N.mean(), -0.5 * F * w, 1e-12);
  EXPECT_LE(t.iterations, 3);  // the active set: seated, then pivoting
  EXPECT_TRUE(FlankReaction(flank, F, t.beta_rad(0)).pivoting);
}

Problem FiredTwistProblem(ring::GrooveModel groove, ring::RingIntegrator integrator) {
  // twist_test.cpp's fired case (30 × 16 film, 4° steps, 36 elements, 8
  // in-plane and 16 out-of-plane modes, Newmark, 0.2 mm gap).
  Problem p = io::LoadProblem(kSeed);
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
  p.ring.structure.groove = groove;
  p.ring.structure.integrator = integrator;
  return p;
}

TEST(GrooveFlank, FiredCycleOnTheFlanksTwistsFarLessThanTheFreeRing) {
  // The default Newmark integrator: on the flanks the ring steps its
  // out-of-plane entries quasi-statically (elastic_ring.cpp); when they
  // were stepped by Newmark too, the flank's stiff roll rang (docs/theory.md,
  // "Groove flank") and the twist iteration failed at 300° of the 2nd cycle.
  const CycleResult r = SimulateCycle(FiredTwistProblem(ring::GrooveModel::kFlanks, ring::RingIntegrator::kNewmark));
  EXPECT_EQ(r.summary.termination, CycleTermination::kPeriodic) << r.summary.message;
  ASSERT_TRUE(r.out_of_plane);
  double lo = INFINITY, hi = -INFINITY, f_lo = INFINITY, f_hi = -INFINITY, moment = 0.0, pivot = 0.0;
  double f_firing = INFINITY, firing_twist = 0.0, at_most = 0.0;
  int upper = 0;
  for (const auto& s : r.steps) {
    lo = std::min(lo, s.twist_rad);
    hi = std::max(hi, s.twist_rad);
    f_lo = std::min(f_lo, s.flank_axial_force_N_per_m);
    f_hi = std::max(f_hi, s.flank_axial_force_N_per_m);
    moment = std::max(moment, s.flank_moment_max_abs_N);
    pivot = std::max(pivot, s.flank_pivot_fraction);
    if (s.flank_axial_force_N_per_m < 0.0) ++upper;
    if (std::abs(s.twist_rad) > std::max(std::abs(lo), std::abs(hi)) - 1e-15) at_most = s.crank_deg;
    if (s.crank_deg >= 340.0 && s.crank_deg <= 420.0) {
      f_firing = std::min(f_firing, s.flank_axial_force_N_per_m);
      firing_twist = std::max(firing_twist, std::abs(s.twist_rad));
    }
  }
  std::printf("fired cycle on the flanks (Newmark in plane): twist %.4e..%.4e rad (largest at %.0f deg; max |twist| "
              "over 340-420 deg %.4e rad; free ring, Newmark: -0.0100..+0.0037); flank force "
              "%.1f..%.1f N/m (min %.1f over 340-420 deg), %d of %zu steps on the upper flank; max |m_f| %.4f N·m/m; "
              "max pivoting fraction %.3f; %.2f coupling iterations per step (at most %d); FMEP %.2f Pa; %d cycles\n",
              lo, hi, at_most, firing_twist, f_lo, f_hi, f_firing, upper, r.steps.size(), moment, pivot,
              r.summary.mean_coupling_iterations, r.summary.max_coupling_iterations, r.summary.fmep_Pa, r.summary.cycles_to_periodic);
  EXPECT_GT(f_firing, 1e3);  // > 3 bar over the flank: pressed onto the lower flank around firing
  EXPECT_GT(f_hi, 1e4);
  EXPECT_LT(firing_twist, 1e-4);  // seated around firing; the free ring reaches 1e-2 there
  EXPECT_LT(std::max(std::abs(lo), std::abs(hi)), 3e-3);  // light axial loads: the ring pivots
  EXPECT_GT(moment, 0.1);  // the flank carries the face's moment (≈ 0.6 N·m/m at 50 bar)
  const std::string csv = io::CycleCsv(r);
  EXPECT_NE(csv.find("twist_rad"), std::string::npos);
  EXPECT_NE(csv.find(",flank_axial_force_N_per_m,flank_moment_max_abs_N,flank_pivot_fraction\n"),
            std::string::npos);
}

TEST(GrooveFlank, BadGrooveKeysNameKeyValueAndRule) {
  using io::testing::ExpectInputError;
  using io::testing::kDataDir;
  using io::testing::kMinimal;
  // [ring.structure] on line 15, its key on line 16.
  auto bad = [&](const std::string& key, int line, std::initializer_list<std::string> parts) {
    ExpectInputError([&] { io::ParseProblem(kMinimal + "[ring.structure]\n" + key, "bad.toml", kDataDir); }, line,
                     parts);
  };
  bad("groove = \"loose\"\n", 16,
      {"bad.toml:16: ring.structure.groove: unknown value \"loose\"; allowed values are \"flanks\", \"none\""});
  bad("flank_contact_width_mm = 0\n", 16, {"bad.toml:16: ring.structure.flank_contact_width_mm", "must be"});
  bad("flank_contact_width_mm = 4.5\n", 16,
      {"bad.toml:16: ring.structure.flank_contact_width_mm: 4.5 must be <= the ring's radial width 3.2 mm"});
  bad("flank_stiffness_Pa_per_m = -1e13\n", 16,
      {"bad.toml:16: ring.structure.flank_stiffness_Pa_per_m", "-1e13", "must be > 0"});
  bad("flank_stiffness_Pa_per_m = \"stiff\"\n", 16, {"bad.toml:16: ring.structure.flank_stiffness_Pa_per_m"});
  // Good values reach the spec in SI and are written back the same.
  const Problem p = io::ParseProblem(kMinimal + "[ring.structure]\ngroove = \"none\"\nflank_contact_width_mm = 2.5\n"
                                                "flank_stiffness_Pa_per_m = 3e13\n",
                                     "ok.toml", kDataDir);
  EXPECT_EQ(p.ring.structure.groove, ring::GrooveModel::kNone);
  EXPECT_DOUBLE_EQ(p.ring.structure.flank_contact_width_m, 2.5e-3);
  EXPECT_EQ(p.ring.structure.flank_stiffness_Pa_per_m, 3e13);
  const Problem back = io::ParseProblem(io::ToToml(p), "back.toml", kDataDir);
  EXPECT_EQ(back.ring.structure.groove, ring::GrooveModel::kNone);
  EXPECT_DOUBLE_EQ(back.ring.structure.flank_contact_width_m, 2.5e-3);
  EXPECT_EQ(back.ring.structure.flank_stiffness_Pa_per_m, 3e13);
  const Problem d = io::ParseProblem(kMinimal, "ok.toml", kDataDir);  // defaults: flanks, w_c = a, 70 GPa / a
  EXPECT_EQ(d.ring.structure.groove, ring::GrooveModel::kFlanks);
  const GrooveFlank f = MakeGrooveFlank(d.ring.structure, d.ring.radial_width_m);
  EXPECT_EQ(f.contact_width_m, d.ring.radial_width_m);
  EXPECT_DOUBLE_EQ(f.stiffness_Pa_per_m, 70e9 / d.ring.radial_width_m);
  // Assembled in code: the problem's rules say the same.
  Problem q = d;
  q.ring.structure.flank_contact_width_m = 4e-3;
  std::string why;
  EXPECT_FALSE(q.IsValid(&why));
  EXPECT_NE(why.find("flank_contact_width_m = 0.004: must be <= the ring's radial width 0.0032 m"), std::string::npos)
      << why;
  q = d;
  q.ring.structure.flank_stiffness_Pa_per_m = -1.0;
  EXPECT_FALSE(q.IsValid(&why));
  EXPECT_NE(why.find("flank_stiffness_Pa_per_m"), std::string::npos) << why;
}

}  // namespace
}  // namespace ringsim::cycle
