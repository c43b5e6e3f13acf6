// [uq] section: options, each distribution, from_calibration (the marginal
// of a calibration result's normal), the design's shape, and bad sections →
// file:line: key: reason.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <unistd.h>

#include "minimal_problem.hpp"
#include "ringsim/common/input_error.hpp"
#include "ringsim/inverse/uq.hpp"
#include "ringsim/io/problem_document.hpp"
#include "ringsim/io/uq_section.hpp"

namespace ringsim::io {
namespace {

namespace fs = std::filesystem;

// Line numbers are part of the tests: the [uq] section starts at line 15.
const std::string kProblem = ringsim::testing::kMinimalProblem +  // lines 1–14
                             "[uq]\n";                             // 15

inverse::UqStudy Read(const std::string& uq, const std::string& base_dir = "") {
  return ReadUqSection(ProblemDocument::FromText(kProblem + uq, "u.toml", base_dir));
}

void ExpectError(const std::string& uq, const std::string& message, const std::string& base_dir = "") {
  try {
    Read(uq, base_dir);
    ADD_FAILURE() << "no error, expected: " << message;
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), message);
  }
}

const std::string kTension =
    "[[uq.input]]\npath = \"ring.tangential_tension_N\"\ndistribution = \"normal\"\nmean = 12\nstd = 1\n";

TEST(UqSection, OptionsAndDistributions) {
  const auto s = Read(
      "sampler = \"latin_hypercube\"\nseed = 42\nsamples = 16\nsobol_indices = true\nbootstrap = 50\n"
      "confidence = 0.9\nthreads = 2\n" +
      kTension +
      "[[uq.input]]\npath = \"ring.profile.crown_height_um\"\ndistribution = \"triangular\"\n"
      "lower = 5\nmode = 8\nupper = 15\n"
      "[[uq.input]]\npath = \"oil.kinematic_viscosity_40C_cSt\"\ndistribution = \"lognormal\"\nmean = 60\nstd = 6\n"
      "[[uq.input]]\npath = \"engine.speed_rpm\"\ndistribution = \"uniform\"\nlower = 1400\nupper = 1600\n");
  EXPECT_EQ(s.options.sampler, inverse::Sampler::kLatinHypercube);
  EXPECT_EQ(s.options.seed, 42ul);
  EXPECT_EQ(s.options.samples, 16);
  EXPECT_TRUE(s.options.sobol_indices);
  EXPECT_EQ(s.options.bootstrap, 50);
  EXPECT_EQ(s.options.confidence, 0.9);
  EXPECT_EQ(s.options.threads, 2);
  ASSERT_EQ(s.inputs.size(), 4u);
  EXPECT_EQ(s.inputs[1].distribution.kind, inverse::DistributionKind::kTriangular);
  EXPECT_EQ(s.inputs[1].distribution.b, 8.0);
  EXPECT_EQ(s.inputs[2].distribution.kind, inverse::DistributionKind::kLognormal);
  EXPECT_EQ(s.inputs[3].distribution.b, 1600.0);
  // Saltelli's design: N (k + 2) runs; A_B^(i) differs from A in column i only.
  const auto d = inverse::BuildUqDesign(s);
  ASSERT_EQ(d.runs.size(), 16u * 6);
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) {
      const auto& a = d.runs[3];
      const auto& ab = d.runs[static_cast<std::size_t>((2 + i) * 16 + 3)];
      if (i == j) EXPECT_EQ(ab[static_cast<std::size_t>(j)], d.runs[16 + 3][static_cast<std::size_t>(j)]);
      else EXPECT_EQ(ab[static_cast<std::size_t>(j)], a[static_cast<std::size_t>(j)]);
    }
  // Lognormal: positive, around its mean.
  for (const auto& r : d.runs) EXPECT_GT(r[2], 0.0);
  // Defaults.
  const auto t = Read(kTension);
  EXPECT_EQ(t.options.sampler, inverse::Sampler::kMonteCarlo);
  EXPECT_EQ(t.options.samples, 64);
  EXPECT_FALSE(t.options.sobol_indices);
  EXPECT_EQ(inverse::BuildUqDesign(t).runs.size(), 64u);
}

TEST(UqSection, BadSections) {
  ExpectError("", "u.toml:15: uq.input: needs [[uq.input]] blocks or from_calibration = \"…/calibration.json\"");
  ExpectError("sampler = \"grid\"\n" + kTension,
              "u.toml:16: uq.sampler: unknown value \"grid\"; allowed values are \"monte_carlo\", "
              "\"latin_hypercube\", \"sobol\"");
  ExpectError("samples = 1\n" + kTension, "u.toml:16: uq.samples: 1 must be >= 2");
  ExpectError("confidence = 1.0\n" + kTension, "u.toml:16: uq.confidence: 1.0 must be in (0, 1)");
  ExpectError("seeds = 3\n" + kTension, "u.toml:16: uq.seeds: unknown key in [uq]; allowed keys are sampler, seed, samples, sobol_indices, "
              "bootstrap, confidence, threads, from_calibration, input");
  ExpectError("[[uq.input]]\npath = \"ring.tangential_tension\"\ndistribution = \"normal\"\nmean = 1\nstd = 1\n",
              "u.toml:17: uq.input[1].path: \"ring.tangential_tension\" is not a key of this problem (format 1 keys "
              "of the selected models: docs/formats.md)");
  ExpectError("[[uq.input]]\npath = \"solver.nodes\"\ndistribution = \"normal\"\nmean = 1\nstd = 1\n",
              "u.toml:17: uq.input[1].path: \"solver.nodes\" is an integer key; only real-valued keys can be sampled");
  ExpectError("[[uq.input]]\npath = \"ring.tangential_tension_N\"\ndistribution = \"normal\"\nmean = 12\nstd = 0\n",
              "u.toml:20: uq.input[1].std: 0 must be > 0");
  ExpectError(
      "[[uq.input]]\npath = \"ring.tangential_tension_N\"\ndistribution = \"uniform\"\nmean = 12\nlower = 1\n",
      "u.toml:19: uq.input[1].mean: is not a parameter of a \"uniform\" distribution");
  ExpectError("[[uq.input]]\npath = \"ring.tangential_tension_N\"\ndistribution = \"triangular\"\n"
              "lower = 8\nmode = 20\nupper = 16\n",
              "u.toml:20: uq.input[1].mode: 20 must be in [lower, upper] = [8, 16]");
  ExpectError("[[uq.input]]\npath = \"ring.tangential_tension_N\"\ndistribution = \"lognormal\"\nmean = -1\nstd = 1\n",
              "u.toml:19: uq.input[1].mean: -1 must be > 0 (the mean of a lognormal quantity)");
  ExpectError(kTension + kTension, "u.toml:22: uq.input[2].path: \"ring.tangential_tension_N\" is sampled twice");
  // Centred where the model refuses to run: a file error, not failed samples.
  ExpectError("[[uq.input]]\npath = \"ring.tangential_tension_N\"\ndistribution = \"normal\"\nmean = -3\nstd = 1\n",
              "u.toml:15: uq: the problem does not build with every input at its mean: ring.tangential_tension_N: "
              "-3 must be in [0, 50000]");
  ExpectError("from_calibration = \"nowhere/calibration.json\"\n",
              "u.toml:16: uq.from_calibration: nowhere/calibration.json: cannot read the calibration result");
}

TEST(UqOptions, RulesNameTheField) {
  inverse::UqOptions o;
  std::string why;
  EXPECT_TRUE(o.IsValid(&why));
  o.bootstrap = 5;
  EXPECT_FALSE(o.IsValid(&why));
  EXPECT_EQ(why, "bootstrap must be >= 10");
  o = {};
  o.threads = -1;
  EXPECT_FALSE(o.IsValid(&why));
  EXPECT_EQ(why, "threads must be >= 0 (0 = all cores)");
  inverse::Distribution d{inverse::DistributionKind::kTriangular, 0.0, 5.0, 4.0};
  EXPECT_FALSE(d.IsValid(&why));
  EXPECT_EQ(why, "mode must be in [lower, upper]");
}

// A calibration result as `ringsim calibrate` writes it (the keys read).
const char* kCalibration = R"({
  "parameter_order": ["ring.tangential_tension_N", "t1.phase_deg", "oil.kinematic_viscosity_40C_cSt"],
  "parameters": {
    "ring.tangential_tension_N": {"value": 10.5, "nuisance": false},
    "t1.phase_deg": {"value": 0.3, "nuisance": true},
    "oil.kinematic_viscosity_40C_cSt": {"value": 55.0, "nuisance": false}
  },
  "covariance": [[0.04, 0.001, 0.06], [0.001, 0.0001, 0.0], [0.06, 0.0, 0.25]]
})";

TEST(UqSection, FromCalibrationTakesTheFittedParametersMarginal) {
  const fs::path dir = fs::temp_directory_path() / ("ringsim_uq_section" + std::to_string(::getpid()));
  fs::create_directories(dir / "cal");
  std::ofstream(dir / "cal" / "calibration.json") << kCalibration;
  const auto s = Read("from_calibration = \"cal/calibration.json\"\nsamples = 8\n" +
                          std::string("[[uq.input]]\npath = \"engine.speed_rpm\"\ndistribution = \"uniform\"\n"
                                      "lower = 1400\nupper = 1600\n"),
                      dir.string());
  EXPECT_EQ(s.paths(),
            (std::vector<std::string>{"ring.tangential_tension_N", "oil.kinematic_viscosity_40C_cSt", "engine.speed_rpm"}));
  EXPECT_EQ(s.calibrated.mean(1), 55.0);
  EXPECT_EQ(s.calibrated.covariance(0, 1), 0.06);
  EXPECT_EQ(s.calibrated.covariance(1, 1), 0.25);
  // A fitted parameter sampled twice; an unidentifiable one (null covariance).
  ExpectError("from_calibration = \"cal/calibration.json\"\n" + kTension,
              "u.toml:18: uq.input[1].path: \"ring.tangential_tension_N\" is sampled twice (it is a parameter of "
              "from_calibration)",
              dir.string());
  std::string unidentifiable = kCalibration;
  unidentifiable.replace(unidentifiable.find("0.25"), 4, "null");
  std::ofstream(dir / "cal" / "calibration.json") << unidentifiable;
  ExpectError("from_calibration = \"cal/calibration.json\"\n",
              "u.toml:16: uq.from_calibration: " + (dir / "cal" / "calibration.json").string() +
                  ": covariance: no covariance for oil.kinematic_viscosity_40C_cSt and "
                  "oil.kinematic_viscosity_40C_cSt (not identifiable in the fit); it cannot be sampled from this result",
              dir.string());
  fs::remove_all(dir);
}

}  // namespace
}  // namespace ringsim::io
