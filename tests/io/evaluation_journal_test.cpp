// The evaluation journal of calibrate / optimise (io/evaluation_journal.hpp):
// exact number and text round trips, the outcome codecs, and what a resumed
// journal keeps: served in order, a torn or damaged tail dropped, a
// divergence cut off, another run's journal refused with a clear message.
#include "ringsim/io/evaluation_journal.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <random>
#include <sstream>
#include <string>
#include <unistd.h>

#include "ringsim/common/input_error.hpp"

namespace ringsim::io {
namespace {

namespace fs = std::filesystem;

std::uint64_t Bits(double v) {
  std::uint64_t b;
  std::memcpy(&b, &v, sizeof b);
  return b;
}

std::string Slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

fs::path Fresh(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("ringsim_journal_" + name + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

const JournalIdentity kId{"calibrate", "0123456789abcdef", "fedcba9876543210"};

TEST(EvaluationJournal, DoublesRoundTripToTheSameBits) {
  std::vector<double> values = {0.0,
                                -0.0,
                                1.0,
                                0.1,
                                -2.5e-300,
                                M_PI,
                                std::numeric_limits<double>::max(),
                                std::numeric_limits<double>::min(),
                                std::numeric_limits<double>::denorm_min(),
                                -std::numeric_limits<double>::denorm_min() * 12345,
                                std::numeric_limits<double>::infinity(),
                                -std::numeric_limits<double>::infinity(),
                                std::nextafter(1.0, 2.0)};
  std::mt19937_64 rng(7);
  for (int i = 0; i < 2000; ++i) {
    const std::uint64_t b = rng();
    double v;
    std::memcpy(&v, &b, sizeof v);
    // NaN told by its bits: a comparison would raise FE_INVALID on a
    // signalling NaN, which the test programs trap when NDEBUG is off.
    const bool nan_bits = (b & 0x7ff0000000000000ull) == 0x7ff0000000000000ull && (b & 0x000fffffffffffffull) != 0;
    if (!nan_bits) values.push_back(v);
  }
  for (double v : values) {
    const std::string token = EncodeDouble(v);
    EXPECT_EQ(token.find(' '), std::string::npos) << token;
    double back = 1.0;
    ASSERT_TRUE(DecodeDouble(token, &back)) << token;
    EXPECT_EQ(Bits(back), Bits(v)) << token;
  }
  double nan = 0.0;
  ASSERT_TRUE(DecodeDouble(EncodeDouble(std::nan("")), &nan));
  EXPECT_TRUE(std::isnan(nan));
  double unused;
  EXPECT_FALSE(DecodeDouble("", &unused));
  EXPECT_FALSE(DecodeDouble("0x1p+1junk", &unused));
  EXPECT_FALSE(DecodeDouble("abc", &unused));
}

TEST(EvaluationJournal, TextRoundTripsAsOneToken) {
  for (const std::string& s : {std::string(""), std::string("plain"), std::string("two words\tand\na line"),
                              std::string("100 % sure %41"), std::string("µm ≥ 0.08"), std::string(1, '\0')}) {
    const std::string token = EncodeText(s);
    EXPECT_FALSE(token.empty());
    for (char c : token) EXPECT_GT(static_cast<unsigned char>(c), ' ') << token;
    EXPECT_EQ(DecodeText(token), s) << token;
  }
}

TEST(EvaluationJournal, CalibrationOutcomeRoundTripsExactly) {
  inverse::CalibrationSimulation s;
  s.seconds = 0.123456789;
  s.crank_deg = {0.0, 3.0, 717.0};
  s.friction_N = {1.0 / 3.0, -2.0e-7, 45.25};
  inverse::CalibrationSimulation back;
  ASSERT_TRUE(DecodeCalibrationOutcome(CalibrationJournalOutcome(s), &back));
  EXPECT_FALSE(back.failed);
  EXPECT_EQ(Bits(back.seconds), Bits(s.seconds));
  ASSERT_EQ(back.friction_N.size(), 3u);
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(Bits(back.crank_deg[i]), Bits(s.crank_deg[i]));
    EXPECT_EQ(Bits(back.friction_N[i]), Bits(s.friction_N[i]));
  }
  inverse::CalibrationSimulation failed;
  failed.failed = true;
  failed.failure = "1500rpm: solver error: no balance at 363 deg, iteration 60, residual 0.2";
  ASSERT_TRUE(DecodeCalibrationOutcome(CalibrationJournalOutcome(failed), &back));
  EXPECT_TRUE(back.failed);
  EXPECT_EQ(back.failure, failed.failure);
  EXPECT_TRUE(back.friction_N.empty());
  EXPECT_FALSE(DecodeCalibrationOutcome("0x1p+0 ok 2 0x0p+0", &back));  // cut short
  EXPECT_FALSE(DecodeCalibrationOutcome("0x1p+0 maybe", &back));
  // The key names the trace and every coordinate exactly.
  EXPECT_NE(CalibrationJournalKey(0, {1.0}), CalibrationJournalKey(1, {1.0}));
  EXPECT_NE(CalibrationJournalKey(0, {1.0}), CalibrationJournalKey(0, {std::nextafter(1.0, 2.0)}));
}

TEST(EvaluationJournal, DesignOutcomeRoundTripsExactly) {
  inverse::DesignEvaluation e;
  e.design = {10.0, 12.345678901234567};
  e.objective = 101.01;
  e.weighted_power_W = 99.5;
  e.constraint_values = {0.0812, std::nan("")};
  e.g = {-0.015, 1.0};
  e.feasible = false;
  e.failed = true;
  e.failure = "2500rpm: solver error: x";
  inverse::PointMetrics m;
  m.mean_power_W = 50.25;
  m.fmep_Pa = 1234.5;
  m.h_min_um = 0.0812;
  m.asperity_load_max_N = 3.5;
  m.oil_flow_max_g_s = 0.01;
  m.oil_flow_mean_g_s = 0.003;
  m.tangential_tension_N = 12.0;
  m.seconds = 0.5;
  m.film_um = {0.5, 0.25, 0.0812};
  e.points = {m, m};
  e.points[1].failed = true;
  e.points[1].failure = "solver error: x";
  inverse::DesignEvaluation back;
  double seconds = 0.0;
  ASSERT_TRUE(DecodeDesignOutcome(DesignJournalOutcome(e, 1.75), &back, &seconds));
  EXPECT_EQ(seconds, 1.75);
  EXPECT_EQ(back.failed, e.failed);
  EXPECT_EQ(back.failure, e.failure);
  EXPECT_EQ(Bits(back.objective), Bits(e.objective));
  EXPECT_EQ(back.design, e.design);
  EXPECT_EQ(back.g, e.g);
  ASSERT_EQ(back.constraint_values.size(), 2u);
  EXPECT_EQ(back.constraint_values[0], e.constraint_values[0]);
  EXPECT_TRUE(std::isnan(back.constraint_values[1]));
  ASSERT_EQ(back.points.size(), 2u);
  EXPECT_EQ(back.points[0].film_um, m.film_um);
  EXPECT_EQ(back.points[0].fmep_Pa, m.fmep_Pa);
  EXPECT_EQ(back.points[1].failure, "solver error: x");
  EXPECT_TRUE(back.points[1].failed);
  EXPECT_FALSE(DecodeDesignOutcome(DesignJournalOutcome(e, 1.0) + " 0x1p+0", &back, &seconds));
}

TEST(EvaluationJournal, AResumedJournalServesItsLinesInOrder) {
  const fs::path dir = Fresh("serve");
  const std::string path = (dir / "calibrate.journal").string();
  {
    EvaluationJournal j(path, kId, false);
    EXPECT_EQ(j.recorded(), 0u);
    j.Append("k1", "o1");
    j.Append("k2", "o 2");
    j.Append("k3", "o3");
  }
  EvaluationJournal j(path, kId, true);
  EXPECT_EQ(j.recorded(), 3u);
  std::string o;
  ASSERT_TRUE(j.Next("k1", &o));
  EXPECT_EQ(o, "o1");
  ASSERT_TRUE(j.Next("k2", &o));
  EXPECT_EQ(o, "o 2");
  ASSERT_TRUE(j.Next("k3", &o));
  EXPECT_FALSE(j.Next("k4", &o));
  EXPECT_FALSE(j.diverged());
  j.Append("k4", "o4");
  EvaluationJournal again(path, kId, true);
  EXPECT_EQ(again.recorded(), 4u);
  j.Retire();
  EXPECT_FALSE(fs::exists(path));
}

TEST(EvaluationJournal, ATornOrDamagedTailIsDroppedAndOverwritten) {
  const fs::path dir = Fresh("torn");
  const std::string path = (dir / "j").string();
  {
    EvaluationJournal j(path, kId, false);
    j.Append("k1", "o1");
    j.Append("k2", "o2");
  }
  const std::string whole = Slurp(path);
  // A kill in the middle of writing line 3: no line break at its end.
  std::ofstream(path, std::ios::binary | std::ios::app) << "k3\to3\t0123";
  {
    EvaluationJournal j(path, kId, true);
    EXPECT_EQ(j.recorded(), 2u);
    EXPECT_EQ(Slurp(path), whole);  // the torn line is gone before anything is appended
    std::string o;
    EXPECT_TRUE(j.Next("k1", &o));
    EXPECT_TRUE(j.Next("k2", &o));
    j.Append("k3", "o3");
  }
  EXPECT_EQ(EvaluationJournal(path, kId, true).recorded(), 3u);
  // A line whose check sum fails ends the usable part.
  std::string text = Slurp(path);
  const std::size_t at = text.find("k2\to2");
  ASSERT_NE(at, std::string::npos);
  text[at + 4] = '9';
  std::ofstream(path, std::ios::binary | std::ios::trunc) << text;
  EXPECT_EQ(EvaluationJournal(path, kId, true).recorded(), 1u);
}

TEST(EvaluationJournal, ADivergingRunCutsTheRestOff) {
  const fs::path dir = Fresh("diverge");
  const std::string path = (dir / "j").string();
  {
    EvaluationJournal j(path, kId, false);
    for (int i = 1; i <= 4; ++i) j.Append("k" + std::to_string(i), "o");
  }
  {
    EvaluationJournal j(path, kId, true);
    std::string o;
    EXPECT_TRUE(j.Next("k1", &o));
    EXPECT_FALSE(j.Next("other", &o));
    EXPECT_TRUE(j.diverged());
    EXPECT_FALSE(j.Next("k3", &o));  // nothing after a divergence is served
    j.Append("other", "o");
  }
  EvaluationJournal j(path, kId, true);
  EXPECT_EQ(j.recorded(), 2u);
  std::string o;
  EXPECT_TRUE(j.Next("k1", &o));
  EXPECT_TRUE(j.Next("other", &o));
}

TEST(EvaluationJournal, AnotherRunsJournalIsAnInputErrorSayingRunWithoutResume) {
  const fs::path dir = Fresh("identity");
  const std::string path = (dir / "j").string();
  { EvaluationJournal j(path, kId, false); }
  auto message = [&](JournalIdentity id) {
    try {
      EvaluationJournal j(path, id, true);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  JournalIdentity other = kId;
  other.problem = "1111111111111111";
  EXPECT_EQ(message(other), path + ":3: problem: the journal was written for another problem (the model inputs, "
                                   "their data files or the measured traces differ); run without --resume to "
                                   "start afresh");
  other = kId;
  other.options = "1111111111111111";
  EXPECT_EQ(message(other), path + ":4: options: the journal was written with other settings of the "
                                   "[calibration] section; run without --resume to start afresh");
  other = kId;
  other.kind = "optimise";
  EXPECT_NE(message(other).find(":2: kind: the journal is of another command"), std::string::npos);
  std::ofstream(path, std::ios::trunc) << "index,x\n";
  EXPECT_EQ(message(kId), path + ":1: not a ringsim evaluation journal; run without --resume to start afresh");
  // No journal (or an empty one) to resume: a new one.
  fs::remove(path);
  EXPECT_EQ(EvaluationJournal(path, kId, true).recorded(), 0u);
  EXPECT_TRUE(fs::exists(path));
}

}  // namespace
}  // namespace ringsim::io
