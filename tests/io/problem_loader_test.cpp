// Loading: shipped problems, unit conversion, defaults, data files.
#include "ringsim/io/problem_loader.hpp"

#include <gtest/gtest.h>

#include <set>

#include <filesystem>

#include "io_test_util.hpp"
#include "ringsim/io/enum_names.hpp"
#include "tolerance.hpp"

namespace ringsim::io {
namespace {

using testing::kDataDir;
using testing::kMinimal;
using testing::kProblemsDir;
using testing::Replace;

cycle::Problem Parse(const std::string& text) { return ParseProblem(text, "test.toml", kDataDir); }

// Every problem file shipped in problems/ (by name = file stem).
constexpr const char* kShipped[] = {"seed_engine_1000rpm",       "seed_engine_1500rpm",
                                    "seed_engine_2000rpm",       "seed_engine_1500rpm_trace",
                                    "analytic_parabolic_ring",   "optimise_profile",
                                    "calibrate_seed_engine",     "seed_engine_1500rpm_jfo",
                                    "starved_ring",              "coated_ring_section",
                                    "sweep_tension_crown",       "bore_distortion_2d",
                                    "bore_distortion_2d_elastic",
                                    "uq_calibrated",             "seed_rigid_vs_elastic",
                                    "seed_rigid_vs_elastic_distorted"};

class ShippedProblem : public ::testing::TestWithParam<const char*> {};

TEST_P(ShippedProblem, LoadsAndValidates) {
  const std::string path = kProblemsDir + "/" + GetParam() + ".toml";
  cycle::Problem p;
  ASSERT_NO_THROW(p = LoadProblem(path));
  std::string why;
  EXPECT_TRUE(p.IsValid(&why)) << why;
  EXPECT_EQ(p.name, GetParam());
  EXPECT_EQ(p.source_file, path);
}

INSTANTIATE_TEST_SUITE_P(Problems, ShippedProblem, ::testing::ValuesIn(kShipped));

TEST(ShippedProblems, EveryTomlInProblemsIsCovered) {
  std::set<std::string> found, listed(std::begin(kShipped), std::end(kShipped));
  for (const auto& entry : std::filesystem::directory_iterator(kProblemsDir))
    if (entry.path().extension() == ".toml") found.insert(entry.path().stem().string());
  EXPECT_EQ(found, listed) << "add new problems/ files to kShipped";
}

TEST(ShippedProblems, SeedValuesInSi) {
  const cycle::Problem p = LoadProblem(kProblemsDir + "/seed_engine_1000rpm.toml");
  EXPECT_REL_NEAR(p.engine.bore_m, 2 * 44.52e-3, 1e-15);  // seed Table 1 ring radius
  EXPECT_EQ(p.engine.speed_rpm, 1000.0);
  EXPECT_REL_NEAR(p.ring.face_width_m, 1.2e-3, 1e-15);
  EXPECT_REL_NEAR(p.ring.radial_width_m, 3.2e-3, 1e-15);
  EXPECT_REL_NEAR(p.ring.youngs_modulus_Pa, 205e9, 1e-15);
  EXPECT_EQ(p.ring.poisson_ratio, 0.27);
  EXPECT_EQ(p.ring.density_kg_m3, 7850.0);
  EXPECT_REL_NEAR(p.contact.liner_rq_m, 1.25 * 0.26e-6, 1e-15);
  EXPECT_REL_NEAR(p.contact.ring_rq_m, 1.25 * 0.408e-6, 1e-15);
  EXPECT_EQ(p.contact.boundary_shear_coefficient, 0.3038);
  EXPECT_REL_NEAR(p.oil.kinematic_viscosity_40C_m2_s, 59.99e-6, 1e-15);
  EXPECT_REL_NEAR(p.oil.kinematic_viscosity_100C_m2_s, 9.598e-6, 1e-15);
  EXPECT_EQ(p.oil.density_kg_m3, 833.8);
  EXPECT_REL_NEAR(p.oil.pressure_viscosity_1_Pa, 2e-8, 1e-15);
  EXPECT_EQ(p.oil.thermal_expansion_1_K, 6.5e-4);
  // The contact model takes the ring material from [ring].
  EXPECT_EQ(p.contact.ring_modulus_Pa, p.ring.youngs_modulus_Pa);
  EXPECT_EQ(p.contact.ring_poisson, p.ring.poisson_ratio);
  EXPECT_EQ(LoadProblem(kProblemsDir + "/seed_engine_2000rpm.toml").engine.speed_rpm, 2000.0);
}

TEST(ShippedProblems, TraceProblemMatchesItsWiebeTwin) {
  const cycle::Problem wiebe = LoadProblem(kProblemsDir + "/seed_engine_1500rpm.toml");
  const cycle::Problem trace = LoadProblem(kProblemsDir + "/seed_engine_1500rpm_trace.toml");
  ASSERT_EQ(trace.cylinder_pressure.source, cycle::CylinderPressureSource::kTrace);
  EXPECT_EQ(trace.cylinder_pressure.trace.crank_deg().size(), 721u);
  const CrankTrace reference =
      engine::WiebePressureTrace(wiebe.engine, wiebe.cylinder_pressure.wiebe, 0.25);
  for (double deg : {0.0, 180.0, 300.0, 360.0, 373.0, 400.0, 540.0, 700.0})
    EXPECT_REL_NEAR(trace.cylinder_pressure.trace.At(deg), reference.At(deg), 1e-5) << deg;
  EXPECT_EQ(trace.data_files.cylinder_pressure_trace,
            std::filesystem::absolute(kProblemsDir + "/data/seed_1500rpm_pressure.csv")
                .lexically_normal()
                .string());
}

TEST(ShippedProblems, AnalyticProblemIsSmoothIsoviscousAtmospheric) {
  const cycle::Problem p = LoadProblem(kProblemsDir + "/analytic_parabolic_ring.toml");
  EXPECT_EQ(p.oil.viscosity_model, lubricant::ViscosityModel::kIsoviscous);
  EXPECT_REL_NEAR(p.oil.isoviscous_Pa_s, 0.010, 1e-15);
  EXPECT_EQ(p.oil.density_model, lubricant::DensityModel::kConstant);
  EXPECT_FALSE(p.contact.enabled);
  EXPECT_EQ(p.cylinder_pressure.source, cycle::CylinderPressureSource::kConstant);
  EXPECT_REL_NEAR(p.cylinder_pressure.constant_Pa, 101325.0, 1e-15);
  EXPECT_EQ(p.below_ring.model, engine::BelowRingModel::kConstant);
  EXPECT_REL_NEAR(p.below_ring.constant_Pa, 101325.0, 1e-15);
  EXPECT_EQ(p.ring.profile.kind, film::ProfileKind::kParabolic);
  EXPECT_REL_NEAR(p.ring.profile.crown_height_m, 10e-6, 1e-15);
  EXPECT_REL_NEAR(p.ring.face_width_m, 1.2e-3, 1e-15);
}

TEST(ProblemLoader, UnitConversionToSi) {
  std::string text = kMinimal +
                     "[liner]\n"
                     "temperature_tdc_C = 150\n"
                     "temperature_bdc_C = 90.5\n"
                     "youngs_modulus_GPa = 110\n"
                     "[cylinder_pressure]\n"
                     "intake_pressure_bar = 0.9\n"
                     "[contact]\n"
                     "liner_rq_um = 0.3\n"
                     "ring_ra_um = 0.4\n"
                     "eyring_stress_MPa = 2.5\n"
                     "[solver]\n"
                     "cavitation_pressure_kPa = 50\n"
                     "initial_film_um = 3\n"
                     "periodic_tolerance_nm = 2\n";
  text = Replace(text, "[oil]\n", "[oil]\npressure_viscosity_per_GPa = 15\ndowson_higginson_a_per_GPa = 0.5\n"
                                  "density_reference_C = 15\n");
  const cycle::Problem p = Parse(text);
  EXPECT_REL_NEAR(p.engine.bore_m, 0.08904, 1e-15);      // mm → m
  EXPECT_REL_NEAR(p.engine.stroke_m, 0.0889, 1e-15);
  EXPECT_REL_NEAR(p.engine.conrod_m, 0.1455, 1e-15);
  EXPECT_EQ(p.engine.speed_rpm, 1500.0);                  // integer accepted as a float
  EXPECT_REL_NEAR(p.ring.face_width_m, 1.2e-3, 1e-15);
  EXPECT_REL_NEAR(p.ring.profile.crown_height_m, 10e-6, 1e-15);  // µm → m
  EXPECT_REL_NEAR(p.oil.kinematic_viscosity_40C_m2_s, 59.99e-6, 1e-15);  // cSt → m²/s
  EXPECT_REL_NEAR(p.oil.pressure_viscosity_1_Pa, 1.5e-8, 1e-15);  // 1/GPa → 1/Pa
  EXPECT_REL_NEAR(p.oil.dh_a_1_Pa, 0.5e-9, 1e-15);
  EXPECT_REL_NEAR(p.oil.density_reference_K, 288.15, 1e-15);      // °C → K
  EXPECT_REL_NEAR(p.liner.temperature_tdc_K, 423.15, 1e-15);
  EXPECT_REL_NEAR(p.liner.temperature_bdc_K, 363.65, 1e-15);
  EXPECT_REL_NEAR(p.contact.liner_modulus_Pa, 110e9, 1e-15);       // GPa → Pa
  EXPECT_REL_NEAR(p.cylinder_pressure.wiebe.intake_pressure_Pa, 0.9e5, 1e-15);  // bar → Pa
  EXPECT_REL_NEAR(p.contact.liner_rq_m, 0.3e-6, 1e-15);
  EXPECT_REL_NEAR(p.contact.ring_rq_m, 1.25 * 0.4e-6, 1e-15);      // Ra → Rq, Gaussian
  EXPECT_REL_NEAR(p.contact.eyring_stress_Pa, 2.5e6, 1e-15);       // MPa → Pa
  EXPECT_REL_NEAR(p.reynolds.cavitation_pressure_Pa, 50e3, 1e-15);  // kPa → Pa
  EXPECT_REL_NEAR(p.cycle.initial_film_m, 3e-6, 1e-15);
  EXPECT_REL_NEAR(p.cycle.periodic_tolerance_m, 2e-9, 1e-15);      // nm → m
}

TEST(ProblemLoader, DefaultsAreTheStructDefaults) {
  const cycle::Problem p = Parse(kMinimal);
  const cycle::Problem d;
  EXPECT_EQ(p.name, "test");  // the file stem
  EXPECT_EQ(p.cylinder_pressure.source, d.cylinder_pressure.source);
  EXPECT_EQ(p.cylinder_pressure.wiebe.heat_release_J, d.cylinder_pressure.wiebe.heat_release_J);
  EXPECT_EQ(p.cylinder_pressure.wiebe.combustion_start_deg, d.cylinder_pressure.wiebe.combustion_start_deg);
  EXPECT_EQ(p.cylinder_pressure.wiebe.intake_pressure_Pa, d.cylinder_pressure.wiebe.intake_pressure_Pa);
  EXPECT_EQ(p.below_ring.model, d.below_ring.model);
  EXPECT_EQ(p.below_ring.fraction, d.below_ring.fraction);
  EXPECT_EQ(p.below_ring.floor_Pa, d.below_ring.floor_Pa);
  EXPECT_EQ(p.ring.radial_width_m, d.ring.radial_width_m);
  EXPECT_EQ(p.ring.youngs_modulus_Pa, d.ring.youngs_modulus_Pa);
  EXPECT_EQ(p.ring.poisson_ratio, d.ring.poisson_ratio);
  EXPECT_EQ(p.ring.density_kg_m3, d.ring.density_kg_m3);
  EXPECT_EQ(p.ring.profile.kind, d.ring.profile.kind);
  EXPECT_EQ(p.ring.profile.offset_m, d.ring.profile.offset_m);
  EXPECT_EQ(p.liner.temperature_tdc_K, d.liner.temperature_tdc_K);
  EXPECT_EQ(p.liner.temperature_bdc_K, d.liner.temperature_bdc_K);
  EXPECT_EQ(p.contact.enabled, d.contact.enabled);
  EXPECT_EQ(p.contact.liner_rq_m, d.contact.liner_rq_m);
  EXPECT_EQ(p.contact.ring_rq_m, d.contact.ring_rq_m);
  EXPECT_EQ(p.contact.zeta_kappa_sigma, d.contact.zeta_kappa_sigma);
  EXPECT_EQ(p.contact.sigma_over_kappa, d.contact.sigma_over_kappa);
  EXPECT_EQ(p.contact.liner_modulus_Pa, d.contact.liner_modulus_Pa);
  EXPECT_EQ(p.contact.liner_poisson, d.contact.liner_poisson);
  EXPECT_EQ(p.contact.functions, d.contact.functions);
  EXPECT_EQ(p.contact.convention, d.contact.convention);
  EXPECT_EQ(p.contact.eyring_stress_Pa, d.contact.eyring_stress_Pa);
  EXPECT_EQ(p.contact.boundary_shear_coefficient, d.contact.boundary_shear_coefficient);
  EXPECT_EQ(p.oil.viscosity_model, d.oil.viscosity_model);
  EXPECT_EQ(p.oil.temperature_law, d.oil.temperature_law);
  EXPECT_EQ(p.oil.density_model, d.oil.density_model);
  EXPECT_EQ(p.oil.density_kg_m3, d.oil.density_kg_m3);
  EXPECT_EQ(p.oil.density_reference_K, d.oil.density_reference_K);
  EXPECT_EQ(p.oil.pressure_viscosity_1_Pa, d.oil.pressure_viscosity_1_Pa);
  EXPECT_EQ(p.oil.shear_thinning, d.oil.shear_thinning);
  EXPECT_EQ(p.oil.cross_beta_s, d.oil.cross_beta_s);
  EXPECT_EQ(p.oil.second_newtonian_ratio, d.oil.second_newtonian_ratio);
  EXPECT_EQ(p.reynolds.method, d.reynolds.method);
  EXPECT_EQ(p.reynolds.nodes, d.reynolds.nodes);
  EXPECT_EQ(p.reynolds.cavitation_pressure_Pa, d.reynolds.cavitation_pressure_Pa);
  EXPECT_EQ(p.reynolds.tolerance, d.reynolds.tolerance);
  EXPECT_EQ(p.reynolds.sor_relaxation, d.reynolds.sor_relaxation);
  EXPECT_EQ(p.reynolds.sor_max_sweeps, d.reynolds.sor_max_sweeps);
  EXPECT_EQ(p.cycle.crank_step_deg, d.cycle.crank_step_deg);
  EXPECT_EQ(p.cycle.squeeze, d.cycle.squeeze);
  EXPECT_EQ(p.cycle.initial_film_m, d.cycle.initial_film_m);
  EXPECT_EQ(p.cycle.max_cycles, d.cycle.max_cycles);
  EXPECT_EQ(p.cycle.periodic_tolerance_m, d.cycle.periodic_tolerance_m);
  EXPECT_EQ(p.cycle.load_tolerance, d.cycle.load_tolerance);
  EXPECT_EQ(p.cycle.max_balance_iterations, d.cycle.max_balance_iterations);
}

TEST(ProblemLoader, EnumsAndModes) {
  std::string text = kMinimal +
                     "[solver]\nmethod = \"sor\"\nnodes = 101\n"
                     "[contact]\nmodel = \"none\"\nfunctions = \"seed_polynomial\"\nconvention = \"seed\"\n";
  text = Replace(text, "[oil]\n", "[oil]\nviscosity_model = \"barus\"\ntemperature_law = \"vogel\"\n"
                                  "vogel_theta3_K = 100\ndensity_model = \"constant\"\nshear_thinning = true\n");
  const cycle::Problem p = Parse(text);
  EXPECT_EQ(p.reynolds.method, reynolds::Method::kSor);
  EXPECT_TRUE(p.cycle.squeeze);
  // Quasi-static mode needs the asperities (ProblemErrors.QuasiStaticWithoutContact).
  EXPECT_FALSE(Parse(kMinimal + "[solver]\nmode = \"quasi_static\"\n").cycle.squeeze);
  EXPECT_EQ(p.reynolds.nodes, 101);
  EXPECT_FALSE(p.contact.enabled);
  EXPECT_EQ(p.contact.functions, contact::GtFunctions::kSeedPolynomial);
  EXPECT_EQ(p.contact.convention, contact::GtConvention::kSeed);
  EXPECT_EQ(p.oil.viscosity_model, lubricant::ViscosityModel::kBarus);
  EXPECT_EQ(p.oil.temperature_law, lubricant::TemperatureLaw::kVogel);
  EXPECT_EQ(p.oil.vogel_theta3_K, 100.0);
  EXPECT_EQ(p.oil.density_model, lubricant::DensityModel::kConstant);
  EXPECT_TRUE(p.oil.shear_thinning);
}

TEST(ProblemLoader, NameKeyOverridesTheStem) {
  EXPECT_EQ(Parse(Replace(kMinimal, "format = 1\n", "format = 1\nname = \"my ring\"\n")).name, "my ring");
}

TEST(ProblemLoader, BernsteinProfile) {
  const cycle::Problem p = Parse(Replace(kMinimal, "crown_height_um = 10\n",
                                         "type = \"bernstein\"\nbernstein_um = [10, -10, 10.5]\n"));
  EXPECT_EQ(p.ring.profile.kind, film::ProfileKind::kBernstein);
  ASSERT_EQ(p.ring.profile.bernstein_m.size(), 3u);
  EXPECT_EQ(p.ring.profile.bernstein_m[1], -10e-6);
  EXPECT_EQ(p.ring.profile.bernstein_m[2], 10.5e-6);
}

TEST(ProblemLoader, BernsteinProfileErrors) {
  auto with = [](const std::string& lines) {
    return Replace(kMinimal, "crown_height_um = 10\n", "type = \"bernstein\"\n" + lines);
  };
  testing::ExpectInputError([&] { Parse(with("")); }, -1, {"ring.profile.bernstein_um", "missing required key"});
  testing::ExpectInputError([&] { Parse(with("bernstein_um = [3]\n")); }, 12,
                   {"test.toml:12", "ring.profile.bernstein_um", "has 1 values; at least 2 are needed"});
  testing::ExpectInputError([&] { Parse(with("bernstein_um = [3, \"x\"]\n")); }, 12,
                   {"ring.profile.bernstein_um[1]", "expected a number, got a string"});
  testing::ExpectInputError([&] { Parse(with("bernstein_um = 3\n")); }, 12,
                   {"ring.profile.bernstein_um", "expected an array of numbers"});
  testing::ExpectInputError([&] { Parse(with("bernstein_um = [1, 2]\noffset_um = 5\n")); }, 13,
                   {"ring.profile.offset_um", "type = \"parabolic\" or \"asymmetric\""});
  testing::ExpectInputError([&] { Parse(Replace(kMinimal, "crown_height_um = 10\n", "bernstein_um = [1, 2]\n")); },
                   11, {"ring.profile.bernstein_um", "type = \"bernstein\""});
}

TEST(ProblemLoader, AsymmetricAndTableProfiles) {
  const cycle::Problem a = Parse(Replace(kMinimal, "crown_height_um = 10\n",
                                         "type = \"asymmetric\"\ncrown_height_top_um = 12\n"
                                         "crown_height_bottom_um = 6\noffset_um = -50\n"));
  EXPECT_EQ(a.ring.profile.kind, film::ProfileKind::kAsymmetric);
  EXPECT_REL_NEAR(a.ring.profile.crown_height_top_m, 12e-6, 1e-15);
  EXPECT_REL_NEAR(a.ring.profile.crown_height_bottom_m, 6e-6, 1e-15);
  EXPECT_REL_NEAR(a.ring.profile.offset_m, -50e-6, 1e-15);

  const cycle::Problem t = Parse(
      Replace(kMinimal, "crown_height_um = 10\n", "type = \"table\"\nfile = \"profile_table.csv\"\n"));
  EXPECT_EQ(t.ring.profile.kind, film::ProfileKind::kTable);
  ASSERT_EQ(t.ring.profile.table_x_m.size(), 6u);
  EXPECT_EQ(t.ring.profile.table_x_m.front(), -0.5 * t.ring.face_width_m);  // snapped to the edge
  EXPECT_EQ(t.ring.profile.table_x_m.back(), 0.5 * t.ring.face_width_m);
  EXPECT_REL_NEAR(t.ring.profile.table_s_m.front(), 11.74e-6, 1e-15);
  EXPECT_EQ(t.data_files.profile_table,
            std::filesystem::absolute(kDataDir + "/profile_table.csv").lexically_normal().string());
}

TEST(ProblemLoader, TraceModelsReadCsvRelativeToBaseDir) {
  const std::string text = kMinimal +
                           "[cylinder_pressure]\nmodel = \"trace\"\nfile = \"trace_kpa.csv\"\n"
                           "[below_ring]\nmodel = \"trace\"\nfile = \"trace_kpa.csv\"\n";
  const cycle::Problem p = Parse(text);
  EXPECT_REL_NEAR(p.cylinder_pressure.trace.At(360.0), 250e3, 1e-15);
  EXPECT_REL_NEAR(p.below_ring.trace.At(270.0), 0.5 * (101325.0 + 250e3), 1e-15);
  EXPECT_FALSE(p.data_files.cylinder_pressure_trace.empty());
  EXPECT_EQ(p.data_files.below_ring_trace, p.data_files.cylinder_pressure_trace);
}

TEST(ProblemLoader, ConstantModels) {
  const cycle::Problem p = Parse(kMinimal +
                                 "[cylinder_pressure]\nmodel = \"constant\"\npressure_bar = 2\n"
                                 "[below_ring]\nmodel = \"constant\"\npressure_bar = 1.5\n");
  EXPECT_REL_NEAR(p.cylinder_pressure.constant_Pa, 2e5, 1e-15);
  EXPECT_REL_NEAR(p.below_ring.constant_Pa, 1.5e5, 1e-15);
}

TEST(ProblemLoader, EnumNamesRoundTrip) {
  for (const auto& [e, name] : EnumNames<reynolds::Method>::entries) {
    EXPECT_EQ(ToString(e), name);
    EXPECT_EQ(FromString<reynolds::Method>(name), e);
  }
  EXPECT_FALSE(FromString<film::ProfileKind>("Parabolic").has_value());
  EXPECT_EQ(AllowedNames<engine::BelowRingModel>(), "\"fraction\", \"trace\", \"constant\"");
}

}  // namespace
}  // namespace ringsim::io
