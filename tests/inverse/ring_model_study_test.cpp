// The rigid-vs-elastic study's per-stroke figures (seed Tables 4–6) from a
// hand-built cycle trace: stroke boundaries, extrema, |ṁ|, units; the
// percentage difference; and the options' rules.
#include <gtest/gtest.h>

#include <cmath>

#include "ringsim/cycle/cycle_result.hpp"
#include "ringsim/inverse/ring_model_study.hpp"

namespace ringsim::inverse {
namespace {

cycle::CrankStepResult Step(double theta, double h_um, double power_W, double flow_kg_s) {
  cycle::CrankStepResult r;
  r.crank_deg = theta;
  r.h_min_m = h_um * 1e-6;
  r.power_W = power_W;
  r.oil_flow_kg_s = flow_kg_s;
  return r;
}

TEST(RingModelStudy, StrokeOfFollowsSpecConventions) {
  // SPEC §1: intake 0–180, compression 180–360, power 360–540, exhaust 540–720.
  EXPECT_EQ(cycle::StrokeOf(0.0), 0);
  EXPECT_EQ(cycle::StrokeOf(179.999), 0);
  EXPECT_EQ(cycle::StrokeOf(180.0), 1);
  EXPECT_EQ(cycle::StrokeOf(359.5), 1);
  EXPECT_EQ(cycle::StrokeOf(360.0), 2);  // firing TDC opens the power stroke
  EXPECT_EQ(cycle::StrokeOf(540.0), 3);
  EXPECT_EQ(cycle::StrokeOf(719.9), 3);
  EXPECT_EQ(cycle::StrokeOf(720.0), 0);
  EXPECT_EQ(cycle::StrokeOf(-90.0), 3);
}

TEST(RingModelStudy, StrokeFiguresOfAHandBuiltTrace) {
  // Two steps per stroke and one on each boundary; the numbers are chosen so
  // that a step counted in the wrong stroke changes that stroke's extrema.
  const std::vector<cycle::CrankStepResult> steps = {
      Step(0.0, 3.0, 10.0, 2e-3),     Step(90.0, 5.0, 40.0, -4e-3),  // intake
      Step(180.0, 2.0, 5.0, 1e-3),    Step(270.0, 6.0, 30.0, 3e-3),  // compression (180 is its first step)
      Step(360.0, 0.5, 80.0, -0.5e-3), Step(450.0, 4.0, 60.0, 6e-3),  // power
      Step(540.0, 1.5, 7.0, -7e-3),   Step(630.0, 5.5, 35.0, 2e-3),  // exhaust
  };
  const auto f = StrokeTableFigures(steps);
  // intake
  EXPECT_DOUBLE_EQ(f[0].h_min_um, 3.0);
  EXPECT_DOUBLE_EQ(f[0].h_max_um, 5.0);
  EXPECT_DOUBLE_EQ(f[0].power_max_W, 40.0);
  EXPECT_DOUBLE_EQ(f[0].oil_flow_max_g_s, 4.0);  // |ṁ|, kg/s → g/s
  // compression
  EXPECT_DOUBLE_EQ(f[1].h_min_um, 2.0);
  EXPECT_DOUBLE_EQ(f[1].h_max_um, 6.0);
  EXPECT_DOUBLE_EQ(f[1].power_max_W, 30.0);
  EXPECT_DOUBLE_EQ(f[1].oil_flow_max_g_s, 3.0);
  // power
  EXPECT_DOUBLE_EQ(f[2].h_min_um, 0.5);
  EXPECT_DOUBLE_EQ(f[2].h_max_um, 4.0);
  EXPECT_DOUBLE_EQ(f[2].power_max_W, 80.0);
  EXPECT_DOUBLE_EQ(f[2].oil_flow_max_g_s, 6.0);
  // exhaust
  EXPECT_DOUBLE_EQ(f[3].h_min_um, 1.5);
  EXPECT_DOUBLE_EQ(f[3].h_max_um, 5.5);
  EXPECT_DOUBLE_EQ(f[3].power_max_W, 35.0);
  EXPECT_DOUBLE_EQ(f[3].oil_flow_max_g_s, 7.0);

  // The cycle's own summary is the same extraction.
  const auto s = cycle::SummariseStrokes(steps);
  for (int k = 0; k < 4; ++k) {
    EXPECT_EQ(s[k].name, cycle::kStrokeNames[k]);
    EXPECT_DOUBLE_EQ(s[k].h_min_m * 1e6, f[k].h_min_um);
  }
}

TEST(RingModelStudy, AStrokeWithoutStepsHasNoFilm) {
  const auto f = StrokeTableFigures({Step(10.0, 1.0, 1.0, 1e-3)});
  EXPECT_TRUE(std::isinf(f[2].h_min_um) && f[2].h_min_um > 0.0);
  EXPECT_TRUE(std::isinf(f[2].h_max_um) && f[2].h_max_um < 0.0);
  EXPECT_EQ(f[2].power_max_W, 0.0);
}

TEST(RingModelStudy, PercentDifferenceIsElasticAgainstRigid) {
  // seed Table 4, 1000 rpm power stroke: 2.2 → 3.3 µm is +50 % (SPEC §10).
  EXPECT_NEAR(PercentDifference(2.2, 3.3), 50.0, 1e-12);
  EXPECT_NEAR(PercentDifference(340.0, 280.0), -17.647058823529413, 1e-12);
  EXPECT_TRUE(std::isnan(PercentDifference(0.0, 1.0)));
  EXPECT_TRUE(std::isnan(PercentDifference(INFINITY, 1.0)));
}

TEST(RingModelStudy, OptionsRules) {
  RingModelStudy s;
  std::string why;
  EXPECT_TRUE(s.IsValid(&why)) << why;
  s.speeds_rpm = {};
  EXPECT_FALSE(s.IsValid(&why));
  EXPECT_EQ(why, "speeds_rpm must list at least one speed");
  s.speeds_rpm = {1000.0, -5.0};
  EXPECT_FALSE(s.IsValid(&why));
  s.speeds_rpm = {1000.0};
  s.models = {ring::RingModel::kRigid, ring::RingModel::kRigid};
  EXPECT_FALSE(s.IsValid(&why));
  EXPECT_EQ(why, "models lists a model twice");
  s.models = {ring::RingModel::kRigid};
  s.options.trace_window_deg = 0.0;
  EXPECT_FALSE(s.IsValid(&why));
  s.options.trace_window_deg = 10.0;
  s.options.threads = -1;
  EXPECT_FALSE(s.IsValid(&why));
}

}  // namespace
}  // namespace ringsim::inverse
