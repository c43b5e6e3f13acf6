// [study] section (the rigid-vs-elastic study): defaults, values as written,
// and bad sections → file:line: key: reason naming the value.
#include <gtest/gtest.h>

#include <string>

#include "io_test_util.hpp"
#include "ringsim/io/problem_document.hpp"
#include "ringsim/io/ring_model_study_section.hpp"

namespace ringsim::io {
namespace {

using testing::kMinimal;

// Line numbers are part of the tests: [study] is line 17, its keys from 18.
const std::string k2D = kMinimal +                 // lines 1–14
                        "[solver]\n"               // 15
                        "conjunction = \"2d\"\n";  // 16

inverse::RingModelStudy Read(const std::string& study, const std::string& base = k2D) {
  return ReadRingModelStudySection(ProblemDocument::FromText(base + "[study]\n" + study, "st.toml", ""));
}

void ExpectError(const std::string& study, const std::string& message, const std::string& base = k2D) {
  try {
    Read(study, base);
    ADD_FAILURE() << "no error, expected: " << message;
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), message);
  }
}

TEST(RingModelStudySection, DefaultsAreTheSeedsStudy) {
  const auto s = Read("");
  ASSERT_EQ(s.models.size(), 2u);
  EXPECT_EQ(s.models[0], ring::RingModel::kRigid);
  EXPECT_EQ(s.models[1], ring::RingModel::kElastic);
  EXPECT_EQ(s.speeds_rpm, (std::vector<double>{1000.0, 1500.0, 2000.0}));
  EXPECT_EQ(s.options.threads, 0);
  EXPECT_EQ(s.options.trace_window_deg, 40.0);
}

TEST(RingModelStudySection, ReadsModelsSpeedsAndOptions) {
  const auto s = Read("models = [\"elastic\"]\nspeeds_rpm = [1200, 1800.5]\nthreads = 3\ntrace_window_deg = 25\n");
  ASSERT_EQ(s.models.size(), 1u);
  EXPECT_EQ(s.models[0], ring::RingModel::kElastic);
  EXPECT_EQ(s.speeds_rpm, (std::vector<double>{1200.0, 1800.5}));
  EXPECT_EQ(s.options.threads, 3);
  EXPECT_EQ(s.options.trace_window_deg, 25.0);
}

TEST(RingModelStudySection, RigidOnlyRunsOnThe1DFilm) {
  EXPECT_NO_THROW(Read("models = [\"rigid\"]\n", kMinimal));
}

TEST(RingModelStudySection, BadModels) {
  ExpectError("models = [\"rigid\", \"stiff\"]\n",
              "st.toml:18: study.models[1]: unknown model \"stiff\"; allowed values are \"rigid\", \"elastic\"");
  ExpectError("models = [\"rigid\", \"rigid\"]\n", "st.toml:18: study.models[1]: \"rigid\" is listed twice");
  ExpectError("models = [1]\n", "st.toml:18: study.models[0]: expected a model name (a string), got 1");
  ExpectError("models = []\n",
              "st.toml:18: study.models: is empty; list at least one of the ring models (\"rigid\", \"elastic\")");
  ExpectError("models = \"rigid\"\n",
              "st.toml:18: study.models: expected an array of ring models (\"rigid\", \"elastic\"), got \"rigid\"");
}

TEST(RingModelStudySection, BadSpeeds) {
  ExpectError("speeds_rpm = []\n", "st.toml:18: study.speeds_rpm: is empty; list at least one of the engine speeds [rpm]");
  ExpectError("speeds_rpm = [1000, -1500]\n", "st.toml:18: study.speeds_rpm[1]: -1500 must be > 0");
  ExpectError("speeds_rpm = [0]\n", "st.toml:18: study.speeds_rpm[0]: 0 must be > 0");
  ExpectError("speeds_rpm = [1000, 1000.0]\n", "st.toml:18: study.speeds_rpm[1]: 1000.0 is listed twice");
  ExpectError("speeds_rpm = [\"fast\"]\n",
              "st.toml:18: study.speeds_rpm[0]: expected a speed in rpm (a number), got \"fast\"");
  // Each element's own line when the array spans several.
  ExpectError("speeds_rpm = [\n  1000,\n  nan,\n]\n", "st.toml:20: study.speeds_rpm[1]: nan must be > 0");
}

TEST(RingModelStudySection, BadOptionsAndKeys) {
  ExpectError("threads = -2\n", "st.toml:18: study.threads: -2 must be >= 0");
  ExpectError("trace_window_deg = 0\n", "st.toml:18: study.trace_window_deg: 0 must be in (0, 360]");
  ExpectError("trace_window_deg = 400\n", "st.toml:18: study.trace_window_deg: 400 must be in (0, 360]");
  try {
    Read("speed = [1000]\n");
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), 18);
    EXPECT_EQ(e.key(), "study.speed");
  }
}

TEST(RingModelStudySection, ElasticOnThe1DFilmNamesTheModel) {
  try {
    Read("models = [\"rigid\", \"elastic\"]\nspeeds_rpm = [1000]\n", kMinimal);
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_EQ(e.line(), 16) << what;  // kMinimal + [study] at 15: models at 16
    EXPECT_EQ(e.key(), "study.models[1]") << what;
    EXPECT_NE(what.find("the elastic run at 1000 rpm does not build"), std::string::npos) << what;
    EXPECT_NE(what.find("conjunction = \"2d\""), std::string::npos) << what;
  }
}

TEST(RingModelStudySection, MissingSection) {
  try {
    ReadRingModelStudySection(ProblemDocument::FromText(k2D, "st.toml", ""));
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), "st.toml: study: the problem has no [study] section (docs/formats.md)");
  }
}

}  // namespace
}  // namespace ringsim::io
