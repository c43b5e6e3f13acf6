// Physical ranges of every numeric key (issue 9; docs/formats.md "allowed"):
// one test per class of implausible value, asserting on file, line, key,
// the value as written and the range; and the shipped and test problems
// all stay inside them.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "io_test_util.hpp"
#include "ringsim/io/problem_loader.hpp"

namespace ringsim::io {
namespace {

using testing::ExpectInputError;
using testing::kDataDir;
using testing::kMinimal;
using testing::kProblemsDir;
using testing::Replace;

void ExpectRejected(const std::string& text, int line, std::initializer_list<std::string> parts) {
  ExpectInputError([&] { ParseProblem(text, "bad.toml", kDataDir); }, line, parts);
}

TEST(ProblemRanges, EngineGeometryAndSpeed) {
  ExpectRejected(Replace(kMinimal, "bore_mm = 89.04", "bore_mm = 1e306"), 3,
                 {"bad.toml:3: engine.bore_mm: 1e306 must be in [10, 1000]"});
  ExpectRejected(Replace(kMinimal, "bore_mm = 89.04", "bore_mm = 5"), 3, {"engine.bore_mm: 5 must be in [10, 1000]"});
  ExpectRejected(Replace(kMinimal, "stroke_mm = 88.9", "stroke_mm = 9000"), 4,
                 {"bad.toml:4: engine.stroke_mm: 9000 must be in [5, 4000]"});
  ExpectRejected(Replace(kMinimal, "conrod_mm = 145.5", "conrod_mm = 2e4"), 5,
                 {"bad.toml:5: engine.conrod_mm: 2e4 must be in [5, 10000]"});
  ExpectRejected(Replace(kMinimal, "speed_rpm = 1500", "speed_rpm = 30000"), 6,
                 {"bad.toml:6: engine.speed_rpm: 30000 must be in [1, 20000]"});
  ExpectRejected(Replace(kMinimal, "speed_rpm = 1500", "speed_rpm = 0.5"), 6,
                 {"engine.speed_rpm: 0.5 must be in [1, 20000]"});
}

TEST(ProblemRanges, GasPressureModels) {
  ExpectRejected(kMinimal + "[cylinder_pressure]\ncompression_ratio = 100\n", 16,
                 {"bad.toml:16: cylinder_pressure.compression_ratio: 100 must be in (1, 40]"});
  ExpectRejected(kMinimal + "[cylinder_pressure]\npolytropic_index = 2\n", 16,
                 {"cylinder_pressure.polytropic_index: 2 must be in (1, 1.7]"});
  ExpectRejected(kMinimal + "[cylinder_pressure]\nintake_pressure_bar = 50\n", 16,
                 {"cylinder_pressure.intake_pressure_bar: 50 must be in [0.05, 10]"});
  ExpectRejected(kMinimal + "[cylinder_pressure]\nheat_release_J = 1e9\n", 16,
                 {"cylinder_pressure.heat_release_J: 1e9 must be in [0, 1e+07]"});
  ExpectRejected(kMinimal + "[cylinder_pressure]\ncombustion_duration_deg = 400\n", 16,
                 {"cylinder_pressure.combustion_duration_deg: 400 must be in (0, 180]"});
  ExpectRejected(kMinimal + "[cylinder_pressure]\nmodel = \"constant\"\npressure_bar = 5000\n", 17,
                 {"bad.toml:17: cylinder_pressure.pressure_bar: 5000 must be in (0, 500]"});
  ExpectRejected(kMinimal + "[below_ring]\nmodel = \"constant\"\npressure_bar = 600\n", 17,
                 {"below_ring.pressure_bar: 600 must be in [0, 500]"});
}

TEST(ProblemRanges, GasTraceAbove500Bar) {
  const auto dir = std::filesystem::temp_directory_path() / "ringsim_ranges_test";
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "hot.csv") << "crank_deg,pressure_bar\n0,1\n360,900\n720,1\n";
  ExpectInputError([&] { ParseProblem(kMinimal + "[cylinder_pressure]\nmodel = \"trace\"\nfile = \"hot.csv\"\n",
                                      "bad.toml", dir.string()); },
                   3, {"hot.csv:3: pressure_bar: 900 exceeds 500 bar"});
  std::filesystem::remove_all(dir);
}

TEST(ProblemRanges, RingDimensionsMaterialAndTension) {
  ExpectRejected(Replace(kMinimal, "face_width_mm = 1.2", "face_width_mm = 1e306"), 8,
                 {"bad.toml:8: ring.face_width_mm: 1e306 must be in [0.05, 50]"});
  ExpectRejected(Replace(kMinimal, "[ring]\n", "[ring]\nradial_width_mm = 300\n"), 8,
                 {"ring.radial_width_mm: 300 must be in [0.1, 100]"});
  ExpectRejected(Replace(kMinimal, "[ring]\n", "[ring]\nyoungs_modulus_GPa = 5000\n"), 8,
                 {"ring.youngs_modulus_GPa: 5000 must be in [0.1, 1000]"});
  ExpectRejected(Replace(kMinimal, "[ring]\n", "[ring]\ndensity_kg_m3 = 7.85\n"), 8,
                 {"ring.density_kg_m3: 7.85 must be in [100, 25000]"});
  ExpectRejected(Replace(kMinimal, "tangential_tension_N = 12", "tangential_tension_N = 1e6"), 9,
                 {"bad.toml:9: ring.tangential_tension_N: 1e6 must be in [0, 50000]"});
}

TEST(ProblemRanges, FaceProfileHeights) {
  ExpectRejected(Replace(kMinimal, "crown_height_um = 10", "crown_height_um = 5000"), 11,
                 {"bad.toml:11: ring.profile.crown_height_um: 5000 must be in [0, 1000]"});
  ExpectRejected(Replace(kMinimal, "crown_height_um = 10\n",
                         "type = \"bernstein\"\nbernstein_um = [10, -1e5, 10]\n"),
                 12, {"bad.toml:12: ring.profile.bernstein_um[1]: -1e5 must be in [-1000, 1000]"});
}

TEST(ProblemRanges, LinerAndOilTemperatures) {
  ExpectRejected(kMinimal + "[liner]\ntemperature_bdc_C = 1000\n", 16,
                 {"bad.toml:16: liner.temperature_bdc_C: 1000 must be in [-40, 350]"});
  ExpectRejected(Replace(kMinimal, "[oil]\n", "[oil]\ndensity_reference_C = 500\n"), 13,
                 {"oil.density_reference_C: 500 must be in [-40, 350]"});
}

TEST(ProblemRanges, RoughnessAndContact) {
  ExpectRejected(kMinimal + "[contact]\nliner_ra_um = 100\n", 16,
                 {"bad.toml:16: contact.liner_ra_um: 100 must be in [0, 20]"});
  ExpectRejected(kMinimal + "[contact]\nring_rq_um = 25\n", 16, {"contact.ring_rq_um: 25 must be in [0, 20]"});
  ExpectRejected(kMinimal + "[contact]\nsigma_over_kappa = 50\n", 16,
                 {"contact.sigma_over_kappa: 50 must be in (0, 10]"});
  ExpectRejected(kMinimal + "[contact]\nboundary_shear_coefficient = 8\n", 16,
                 {"contact.boundary_shear_coefficient: 8 must be in [0, 5]"});
}

TEST(ProblemRanges, OilViscosityAndDensity) {
  ExpectRejected(Replace(kMinimal, "kinematic_viscosity_40C_cSt = 59.99", "kinematic_viscosity_40C_cSt = 1e6"), 13,
                 {"bad.toml:13: oil.kinematic_viscosity_40C_cSt: 1e6 must be in [1, 10000]"});
  ExpectRejected(Replace(kMinimal, "kinematic_viscosity_100C_cSt = 9.598", "kinematic_viscosity_100C_cSt = 0.1"),
                 14, {"oil.kinematic_viscosity_100C_cSt: 0.1 must be in [0.5, 1000]"});
  ExpectRejected(Replace(kMinimal, "[oil]\n", "[oil]\ndensity_kg_m3 = 8338\n"), 13,
                 {"oil.density_kg_m3: 8338 must be in [500, 2000]"});
  ExpectRejected(Replace(kMinimal, "[oil]\n", "[oil]\npressure_viscosity_per_GPa = 2000\n"), 13,
                 {"oil.pressure_viscosity_per_GPa: 2000 must be in [0, 100]"});
}

TEST(ProblemRanges, BoreDistortionWithinOnePercent) {
  ExpectRejected(kMinimal + "[bore]\ndistortion_orders = [2]\ndistortion_cos_um = [2000]\n", 17,
                 {"bad.toml:17: bore.distortion_cos_um[0]: 2000 must be in [-890.4, 890.4]"});
}

TEST(ProblemRanges, SolverGridsStepsAndTolerances) {
  ExpectRejected(kMinimal + "[solver]\nnodes = 1000000\n", 16,
                 {"bad.toml:16: solver.nodes: 1000000 must be in [5, 100000]"});
  ExpectRejected(kMinimal + "[solver]\ncrank_step_deg = 0.001\n", 16,
                 {"solver.crank_step_deg: 0.001 must be in [0.01, 90]"});
  ExpectRejected(kMinimal + "[solver]\ntolerance = 0.5\n", 16, {"solver.tolerance: 0.5 must be in (0, 0.1]"});
  ExpectRejected(kMinimal + "[solver]\nmax_cycles = 5000\n", 16, {"solver.max_cycles: 5000 must be in [1, 1000]"});
  ExpectRejected(kMinimal + "[solver]\ncavitation_pressure_kPa = 1e4\n", 16,
                 {"solver.cavitation_pressure_kPa: 1e4 must be in [0, 1000]"});
}

TEST(ProblemRanges, RingStructureIterationLimits) {
  ExpectRejected(kMinimal + "[ring.structure]\nmax_coupling_iterations = 100000\n", 16,
                 {"bad.toml:16: ring.structure.max_coupling_iterations: 100000 must be in [1, 10000]"});
}

TEST(ProblemRanges, EveryTestProblemLoads) {
  namespace fs = std::filesystem;
  int loaded = 0;
  for (const std::string& dir : {kProblemsDir, std::string(RINGSIM_TEST_DATA_DIR) + "/inverse",
                                std::string(RINGSIM_TEST_DATA_DIR) + "/optimisation"})
    for (const auto& e : fs::directory_iterator(dir))
      if (e.path().extension() == ".toml") {
        EXPECT_NO_THROW(LoadProblem(e.path().string())) << e.path();
        ++loaded;
      }
  EXPECT_GE(loaded, 15);
}

}  // namespace
}  // namespace ringsim::io
