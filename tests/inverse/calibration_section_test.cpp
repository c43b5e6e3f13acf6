// [calibration] section: what it reads, and each rejection named by
// file:line: calibration.key: reason.
#include "ringsim/io/calibration_section.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <sstream>

#include "ringsim/common/input_error.hpp"

namespace ringsim::io {
namespace {

const std::string kData = std::string(RINGSIM_TEST_DATA_DIR) + "/inverse";

std::string Base() {
  std::ifstream in(kData + "/twin_calibration.toml");
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

ProblemDocument Doc(const std::string& text) { return ProblemDocument::FromText(text, "cal.toml", kData); }

std::string Replaced(std::string text, const std::string& from, const std::string& to) {
  const auto pos = text.find(from);
  EXPECT_NE(pos, std::string::npos) << from;
  if (pos != std::string::npos) text.replace(pos, from.size(), to);
  return text;
}

std::string ErrorOf(const std::string& text) {
  try {
    (void)ReadCalibrationSection(Doc(text));
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(CalibrationSection, ReadsParametersTracesAndOptions) {
  const std::string text = Replaced(
      Replaced(Base(), "max_iterations = 20",
               "max_iterations = 7\nloss = \"huber\"\nloss_scale = 2.5\ntrust_region = \"dogleg\""),
      "file = \"twin_1500rpm.csv\"",
      "file = \"twin_1500rpm.csv\"\nset = { \"engine.speed_rpm\" = 1200.0 }\nfit_phase = true\nphase_limit_deg = 3.0\n"
      "fit_offset = true\nsigma_N = 0.4");
  const CalibrationSetup s = ReadCalibrationSection(Doc(text));
  EXPECT_EQ(s.options.max_iterations, 7);
  EXPECT_EQ(s.options.loss, inverse::RobustLoss::kHuber);
  EXPECT_EQ(s.options.loss_scale, 2.5);
  EXPECT_EQ(s.options.trust_region, inverse::TrustRegion::kDogleg);
  ASSERT_EQ(s.parameters.size(), 1u);
  EXPECT_EQ(s.parameters[0].path, "ring.tangential_tension_N");
  EXPECT_EQ(s.parameters[0].initial, 8.0);
  EXPECT_EQ(s.parameters[0].lower, 2.0);
  ASSERT_EQ(s.traces.size(), 1u);
  const auto& t = s.traces[0];
  EXPECT_EQ(t.name, "1500rpm");
  EXPECT_EQ(t.measured.crank_deg.size(), 120u);
  EXPECT_TRUE(t.fit_phase);
  EXPECT_EQ(t.phase_limit_deg, 3.0);
  EXPECT_TRUE(t.fit_offset);
  EXPECT_EQ(t.sigma_N, 0.4);
  EXPECT_EQ(t.problem.Build().engine.speed_rpm, 1200.0);  // the override
}

TEST(CalibrationSection, PriorsNeedBothKeys) {
  const std::string with_prior =
      Replaced(Base(), "upper = 40.0", "upper = 40.0\nprior_mean = 12.0\nprior_sigma = 1.5");
  const CalibrationSetup s = ReadCalibrationSection(Doc(with_prior));
  ASSERT_TRUE(s.parameters[0].prior.has_value());
  EXPECT_EQ(s.parameters[0].prior->sigma, 1.5);
  EXPECT_NE(ErrorOf(Replaced(Base(), "upper = 40.0", "upper = 40.0\nprior_mean = 12.0"))
                .find("calibration.parameter[1].prior_mean: a Gaussian prior needs both"),
            std::string::npos);
}

TEST(CalibrationSection, BadSectionsNameTheKeyAndTheRule) {
  struct Case {
    std::string from, to, expected;
  };
  const std::vector<Case> cases = {
      {"path = \"ring.tangential_tension_N\"", "path = \"ring.tension_N\"",
       "calibration.parameter[1].path: \"ring.tension_N\" is not a key of this problem"},
      {"path = \"ring.tangential_tension_N\"", "path = \"solver.nodes\"", "is an integer key"},
      {"lower = 2.0", "lower = 50.0", "calibration.parameter[1].lower: 50.0 must be below upper"},
      {"initial = 8.0", "initial = 80.0", "calibration.parameter[1].initial: 80.0 is outside the bounds"},
      {"lower = 2.0", "lower = -2.0\nlog_scale = true", "calibration.parameter[1].log_scale: needs positive"},
      {"max_iterations = 20", "max_iterations = 0", "calibration.max_iterations"},
      {"max_iterations = 20", "loss = \"square\"", "calibration.loss: unknown value \"square\""},
      {"max_iterations = 20", "colour = 1", "colour"},
      {"file = \"twin_1500rpm.csv\"", "file = \"missing.csv\"", "missing.csv"},
      {"file = \"twin_1500rpm.csv\"", "file = \"twin_1500rpm.csv\"\nset = { \"engine.speed_rpm\" = -5.0 }",
       "calibration.trace[1].set.engine.speed_rpm"},
      {"file = \"twin_1500rpm.csv\"",
       "file = \"twin_1500rpm.csv\"\nset = { \"ring.tangential_tension_N\" = 9.0 }",
       "is a calibrated parameter"},
      {"name = \"1500rpm\"\nfile = \"twin_1500rpm.csv\"", "name = \"1500rpm\"", "calibration.trace[1].file: missing"},
  };
  for (const Case& c : cases) {
    const std::string what = ErrorOf(Replaced(Base(), c.from, c.to));
    EXPECT_NE(what.find(c.expected), std::string::npos) << "got: " << what << "\nwanted: " << c.expected;
    EXPECT_EQ(what.rfind("cal.toml:", 0) == 0 || what.find(".csv") != std::string::npos, true) << what;
  }
  // No traces, no parameters.
  const std::string base = Base();
  const std::string no_trace = base.substr(0, base.find("[[calibration.trace]]"));
  EXPECT_NE(ErrorOf(no_trace).find("at least one [[calibration.trace]]"), std::string::npos);
}

TEST(CalibrationSection, AProblemWithoutTheSectionSaysSo) {
  const std::string base = Base();
  EXPECT_NE(ErrorOf(base.substr(0, base.find("\n[calibration]"))).find("has no [calibration] section"),
            std::string::npos);
}

}  // namespace
}  // namespace ringsim::io

#include "ringsim/common/validation.hpp"
#include "ringsim/io/design_enum_names.hpp"

namespace ringsim::io {
namespace {

// docs/formats.md's [calibration] table states the CalibrationOptions defaults.
TEST(CalibrationSection, DocumentedDefaultsMatchTheOptionsStruct) {
  std::ifstream in(std::string(RINGSIM_PROBLEMS_DIR) + "/../docs/formats.md");
  ASSERT_TRUE(in);
  std::map<std::string, std::string> documented;
  std::string line;
  bool in_table = false;
  while (std::getline(in, line)) {
    if (line.rfind("### ", 0) == 0) in_table = line == "### [calibration]";
    if (!in_table || line.rfind("| `", 0) != 0) continue;
    const auto key_end = line.find('`', 3);
    const std::string key = line.substr(3, key_end - 3);
    std::vector<std::string> cells;
    std::stringstream row(line);
    std::string cell;
    while (std::getline(row, cell, '|')) cells.push_back(cell);
    std::string d = cells.size() > 3 ? cells[3] : "";
    d.erase(0, d.find_first_not_of(' '));
    d.erase(d.find_last_not_of(' ') + 1);
    documented[key] = d;
  }
  const inverse::CalibrationOptions o;
  using validation::FormatNumber;
  const std::map<std::string, std::string> code = {
      {"trust_region", "`\"" + std::string(ToString(o.trust_region)) + "\"`"},
      {"loss", "`\"" + std::string(ToString(o.loss)) + "\"`"},
      {"loss_scale", FormatNumber(o.loss_scale)},
      {"max_iterations", std::to_string(o.max_iterations)},
      {"function_tolerance", FormatNumber(o.function_tolerance)},
      {"gradient_tolerance", FormatNumber(o.gradient_tolerance)},
      {"parameter_tolerance", FormatNumber(o.parameter_tolerance)},
      {"difference_step", FormatNumber(o.difference_step)},
      {"threads", std::to_string(o.threads)},
      {"inner_load_tolerance", FormatNumber(o.inner_load_tolerance)},
      {"identifiability_threshold", FormatNumber(o.identifiability_threshold)},
      {"max_relative_std_error", FormatNumber(o.max_relative_std_error)},
      {"correlation_warning", FormatNumber(o.correlation_warning)},
  };
  EXPECT_EQ(documented, code);
}

}  // namespace
}  // namespace ringsim::io
