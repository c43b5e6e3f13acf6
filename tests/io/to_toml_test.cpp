// ToToml: Load → ToToml → Parse gives the same numbers, for every shipped
// problem and for variants that reach every model branch of the writer.
#include <gtest/gtest.h>

#include <filesystem>
#include <stdexcept>

#include "io_test_util.hpp"
#include "ringsim/io/problem_loader.hpp"
#include "tolerance.hpp"

namespace ringsim::io {
namespace {

using testing::kDataDir;
using testing::kMinimal;
using testing::kProblemsDir;
using testing::Replace;

// The writer picks, for every number, a decimal that the loader converts
// back to exactly the same double: the round trip is bit-exact.
constexpr double kRel = 0.0;

void ExpectSameTrace(const CrankTrace& a, const CrankTrace& b) {
  ASSERT_EQ(a.crank_deg().size(), b.crank_deg().size());
  for (std::size_t i = 0; i < a.crank_deg().size(); ++i) {
    EXPECT_EQ(a.crank_deg()[i], b.crank_deg()[i]);
    EXPECT_EQ(a.values()[i], b.values()[i]);
  }
}

void ExpectSameProblem(const cycle::Problem& a, const cycle::Problem& b) {
  EXPECT_EQ(a.name, b.name);
  EXPECT_REL_NEAR(b.engine.bore_m, a.engine.bore_m, kRel);
  EXPECT_REL_NEAR(b.engine.stroke_m, a.engine.stroke_m, kRel);
  EXPECT_REL_NEAR(b.engine.conrod_m, a.engine.conrod_m, kRel);
  EXPECT_REL_NEAR(b.engine.speed_rpm, a.engine.speed_rpm, kRel);

  const auto &ca = a.cylinder_pressure, &cb = b.cylinder_pressure;
  EXPECT_EQ(ca.source, cb.source);
  EXPECT_REL_NEAR(cb.wiebe.compression_ratio, ca.wiebe.compression_ratio, kRel);
  EXPECT_REL_NEAR(cb.wiebe.polytropic_index, ca.wiebe.polytropic_index, kRel);
  EXPECT_REL_NEAR(cb.wiebe.intake_pressure_Pa, ca.wiebe.intake_pressure_Pa, kRel);
  EXPECT_REL_NEAR(cb.wiebe.exhaust_pressure_Pa, ca.wiebe.exhaust_pressure_Pa, kRel);
  EXPECT_REL_NEAR(cb.wiebe.heat_release_J, ca.wiebe.heat_release_J, kRel);
  EXPECT_REL_NEAR(cb.wiebe.combustion_start_deg, ca.wiebe.combustion_start_deg, kRel);
  EXPECT_REL_NEAR(cb.wiebe.combustion_duration_deg, ca.wiebe.combustion_duration_deg, kRel);
  EXPECT_REL_NEAR(cb.wiebe.wiebe_a, ca.wiebe.wiebe_a, kRel);
  EXPECT_REL_NEAR(cb.wiebe.wiebe_m, ca.wiebe.wiebe_m, kRel);
  EXPECT_REL_NEAR(cb.constant_Pa, ca.constant_Pa, kRel);
  ExpectSameTrace(ca.trace, cb.trace);

  EXPECT_EQ(a.below_ring.model, b.below_ring.model);
  EXPECT_REL_NEAR(b.below_ring.fraction, a.below_ring.fraction, kRel);
  EXPECT_REL_NEAR(b.below_ring.floor_Pa, a.below_ring.floor_Pa, kRel);
  EXPECT_REL_NEAR(b.below_ring.constant_Pa, a.below_ring.constant_Pa, kRel);
  ExpectSameTrace(a.below_ring.trace, b.below_ring.trace);

  EXPECT_REL_NEAR(b.ring.face_width_m, a.ring.face_width_m, kRel);
  EXPECT_REL_NEAR(b.ring.radial_width_m, a.ring.radial_width_m, kRel);
  EXPECT_REL_NEAR(b.ring.youngs_modulus_Pa, a.ring.youngs_modulus_Pa, kRel);
  EXPECT_REL_NEAR(b.ring.poisson_ratio, a.ring.poisson_ratio, kRel);
  EXPECT_REL_NEAR(b.ring.density_kg_m3, a.ring.density_kg_m3, kRel);
  EXPECT_REL_NEAR(b.ring.tangential_tension_N, a.ring.tangential_tension_N, kRel);
  const auto &pa = a.ring.profile, &pb = b.ring.profile;
  EXPECT_EQ(pa.kind, pb.kind);
  EXPECT_REL_NEAR(pb.crown_height_m, pa.crown_height_m, kRel);
  EXPECT_TOL_NEAR(pb.offset_m, pa.offset_m, kRel, 0.0);
  EXPECT_REL_NEAR(pb.crown_height_top_m, pa.crown_height_top_m, kRel);
  EXPECT_REL_NEAR(pb.crown_height_bottom_m, pa.crown_height_bottom_m, kRel);
  EXPECT_EQ(pa.table_x_m, pb.table_x_m);
  EXPECT_EQ(pa.table_s_m, pb.table_s_m);
  EXPECT_EQ(pa.bernstein_m, pb.bernstein_m);

  EXPECT_REL_NEAR(b.liner.temperature_tdc_K, a.liner.temperature_tdc_K, kRel);
  EXPECT_REL_NEAR(b.liner.temperature_bdc_K, a.liner.temperature_bdc_K, kRel);

  const auto &ka = a.contact, &kb = b.contact;
  EXPECT_EQ(ka.enabled, kb.enabled);
  EXPECT_EQ(ka.functions, kb.functions);
  EXPECT_EQ(ka.convention, kb.convention);
  EXPECT_REL_NEAR(kb.liner_rq_m, ka.liner_rq_m, kRel);
  EXPECT_REL_NEAR(kb.ring_rq_m, ka.ring_rq_m, kRel);
  EXPECT_REL_NEAR(kb.zeta_kappa_sigma, ka.zeta_kappa_sigma, kRel);
  EXPECT_REL_NEAR(kb.sigma_over_kappa, ka.sigma_over_kappa, kRel);
  EXPECT_REL_NEAR(kb.liner_modulus_Pa, ka.liner_modulus_Pa, kRel);
  EXPECT_REL_NEAR(kb.liner_poisson, ka.liner_poisson, kRel);
  EXPECT_REL_NEAR(kb.ring_modulus_Pa, ka.ring_modulus_Pa, kRel);
  EXPECT_REL_NEAR(kb.ring_poisson, ka.ring_poisson, kRel);
  EXPECT_REL_NEAR(kb.eyring_stress_Pa, ka.eyring_stress_Pa, kRel);
  EXPECT_REL_NEAR(kb.boundary_shear_coefficient, ka.boundary_shear_coefficient, kRel);

  const auto &oa = a.oil, &ob = b.oil;
  EXPECT_EQ(oa.viscosity_model, ob.viscosity_model);
  EXPECT_EQ(oa.temperature_law, ob.temperature_law);
  EXPECT_EQ(oa.density_model, ob.density_model);
  EXPECT_REL_NEAR(ob.kinematic_viscosity_40C_m2_s, oa.kinematic_viscosity_40C_m2_s, kRel);
  EXPECT_REL_NEAR(ob.kinematic_viscosity_100C_m2_s, oa.kinematic_viscosity_100C_m2_s, kRel);
  EXPECT_REL_NEAR(ob.vogel_theta3_K, oa.vogel_theta3_K, kRel);
  EXPECT_REL_NEAR(ob.density_kg_m3, oa.density_kg_m3, kRel);
  EXPECT_REL_NEAR(ob.density_reference_K, oa.density_reference_K, kRel);
  EXPECT_REL_NEAR(ob.thermal_expansion_1_K, oa.thermal_expansion_1_K, kRel);
  EXPECT_REL_NEAR(ob.dh_a_1_Pa, oa.dh_a_1_Pa, kRel);
  EXPECT_REL_NEAR(ob.dh_b_1_Pa, oa.dh_b_1_Pa, kRel);
  EXPECT_TOL_NEAR(ob.pressure_viscosity_1_Pa, oa.pressure_viscosity_1_Pa, kRel, 0.0);
  EXPECT_TOL_NEAR(ob.isoviscous_Pa_s, oa.isoviscous_Pa_s, kRel, 0.0);
  EXPECT_EQ(oa.shear_thinning, ob.shear_thinning);
  EXPECT_REL_NEAR(ob.cross_beta_s, oa.cross_beta_s, kRel);
  EXPECT_REL_NEAR(ob.cross_k, oa.cross_k, kRel);
  EXPECT_REL_NEAR(ob.second_newtonian_ratio, oa.second_newtonian_ratio, kRel);

  const auto &ra = a.reynolds, &rb = b.reynolds;
  EXPECT_EQ(ra.method, rb.method);
  EXPECT_EQ(ra.cavitation, rb.cavitation);
  EXPECT_EQ(ra.nodes, rb.nodes);
  EXPECT_REL_NEAR(rb.cavitation_pressure_Pa, ra.cavitation_pressure_Pa, kRel);
  EXPECT_REL_NEAR(rb.tolerance, ra.tolerance, kRel);
  EXPECT_EQ(ra.max_iterations, rb.max_iterations);
  EXPECT_REL_NEAR(rb.sor_relaxation, ra.sor_relaxation, kRel);
  EXPECT_REL_NEAR(rb.sor_tolerance, ra.sor_tolerance, kRel);
  EXPECT_EQ(ra.sor_max_sweeps, rb.sor_max_sweeps);

  const auto &ya = a.cycle, &yb = b.cycle;
  EXPECT_REL_NEAR(yb.crank_step_deg, ya.crank_step_deg, kRel);
  EXPECT_EQ(ya.squeeze, yb.squeeze);
  EXPECT_REL_NEAR(yb.initial_film_m, ya.initial_film_m, kRel);
  EXPECT_EQ(ya.max_cycles, yb.max_cycles);
  EXPECT_REL_NEAR(yb.periodic_tolerance_m, ya.periodic_tolerance_m, kRel);
  EXPECT_REL_NEAR(yb.load_tolerance, ya.load_tolerance, kRel);
  EXPECT_EQ(ya.max_balance_iterations, yb.max_balance_iterations);
}

class RoundTrip : public ::testing::TestWithParam<const char*> {};

TEST_P(RoundTrip, ShippedProblemSurvivesToToml) {
  const cycle::Problem a = LoadProblem(kProblemsDir + "/" + GetParam() + ".toml");
  const std::string text = ToToml(a);
  const cycle::Problem b = ParseProblem(text, "written.toml", "");
  ExpectSameProblem(a, b);
  // Written twice gives the same text: the writer is a fixed point.
  EXPECT_EQ(ToToml(b), text);
}

INSTANTIATE_TEST_SUITE_P(Problems, RoundTrip,
                         ::testing::Values("seed_engine_1000rpm", "seed_engine_1500rpm",
                                           "seed_engine_2000rpm", "seed_engine_1500rpm_trace",
                                           "analytic_parabolic_ring"));

TEST(ToToml, VariantsReachEveryWriterBranch) {
  std::string text = kMinimal +
                     "[cylinder_pressure]\nmodel = \"trace\"\nfile = \"trace_kpa.csv\"\n"
                     "[below_ring]\nmodel = \"constant\"\npressure_bar = 1.2\n"
                     "[liner]\ntemperature_tdc_C = 133.3\n"
                     "[contact]\nmodel = \"none\"\nliner_rq_um = 0.31\nfunctions = \"seed_polynomial\"\n"
                     "[solver]\nmethod = \"sor\"\nsor_relaxation = 1.3\n"
                     "crank_step_deg = 0.25\nnodes = 57\n";
  text = Replace(text, "[oil]\n", "[oil]\ntemperature_law = \"vogel\"\nvogel_theta3_K = 101.5\n"
                                  "density_model = \"constant\"\nshear_thinning = true\ncross_k = 0.7\n");
  text = Replace(text, "crown_height_um = 10\n",
                 "type = \"asymmetric\"\ncrown_height_top_um = 13.3\ncrown_height_bottom_um = 7.1\n"
                 "offset_um = 33.3\n");
  const cycle::Problem a = ParseProblem(text, "variant.toml", kDataDir);
  ExpectSameProblem(a, ParseProblem(ToToml(a), "w.toml", ""));
  // Quasi-static mode needs asperity contact, so it is a variant of its own.
  const cycle::Problem q = ParseProblem(kMinimal + "[solver]\nmode = \"quasi_static\"\n", "quasi.toml", kDataDir);
  ExpectSameProblem(q, ParseProblem(ToToml(q), "w.toml", ""));

  std::string table = Replace(kMinimal, "crown_height_um = 10\n", "type = \"table\"\nfile = \"profile_table.csv\"\n");
  table = Replace(table, "[oil]\n", "[oil]\nviscosity_model = \"isoviscous\"\ndynamic_viscosity_mPa_s = 12.5\n");
  table += "[cylinder_pressure]\nmodel = \"constant\"\npressure_bar = 3.3\n"
           "[below_ring]\nmodel = \"trace\"\nfile = \"trace_kpa.csv\"\n";
  const cycle::Problem t = ParseProblem(table, "table.toml", kDataDir);
  ExpectSameProblem(t, ParseProblem(ToToml(t), "w.toml", ""));
}

TEST(ToToml, BernsteinCoefficientsRoundTripBitForBit) {
  const std::string text = Replace(kMinimal, "crown_height_um = 10\n",
                                   "type = \"bernstein\"\nbernstein_um = [12.3, -4, 0.1, 7.77e-1]\n");
  const cycle::Problem a = ParseProblem(text, "b.toml", "");
  const std::string written = ToToml(a);
  EXPECT_NE(written.find("bernstein_um = [12.3, -4.0, 0.1, 0.777]\n"), std::string::npos) << written;
  const cycle::Problem b = ParseProblem(written, "w.toml", "");
  ExpectSameProblem(a, b);
  ASSERT_EQ(b.ring.profile.bernstein_m.size(), 4u);
  EXPECT_EQ(b.ring.profile.bernstein_m[0], 12.3e-6);  // the decimal, not 12.3 × 1e-6
}

TEST(ToToml, DataPathsRelativeToTheOutputFolder) {
  const cycle::Problem p = LoadProblem(kProblemsDir + "/seed_engine_1500rpm_trace.toml");
  const std::string text = ToToml(p, kProblemsDir);
  EXPECT_NE(text.find("file = \"data/seed_1500rpm_pressure.csv\""), std::string::npos) << text;
  ExpectSameProblem(p, ParseProblem(text, "again.toml", kProblemsDir));
  // Without a folder the stored absolute path is written.
  EXPECT_NE(ToToml(p).find("file = \"" + p.data_files.cylinder_pressure_trace + "\""), std::string::npos);
}

TEST(ToToml, TraceWithoutFileIsAnError) {
  cycle::Problem p = LoadProblem(kProblemsDir + "/seed_engine_1500rpm_trace.toml");
  p.data_files.cylinder_pressure_trace.clear();
  EXPECT_THROW(ToToml(p), std::invalid_argument);
}

TEST(ToToml, StringsAreEscaped) {
  cycle::Problem p = LoadProblem(kProblemsDir + "/seed_engine_1500rpm.toml");
  p.name = "a \"quoted\" \\ name";
  EXPECT_EQ(ParseProblem(ToToml(p), "w.toml", "").name, p.name);
}

}  // namespace
}  // namespace ringsim::io
