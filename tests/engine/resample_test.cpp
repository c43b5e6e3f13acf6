// Resampling between the simulator's crank grid and measured angles
// (common/resample.hpp): exact on linear data, periodic across 720°/0°,
// phase offset, and a round trip on a smooth periodic function.
#include "ringsim/common/resample.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "tolerance.hpp"

namespace ringsim {
namespace {

constexpr double kPi = std::numbers::pi;

std::vector<double> Grid(double first, double last, double step) {
  std::vector<double> out;
  for (int i = 0; first + i * step <= last + 1e-9; ++i) out.push_back(first + i * step);
  return out;
}

// A trace of f on the angles `deg`.
template <class F>
CrankTrace TraceOf(const std::vector<double>& deg, F f) {
  std::vector<double> v;
  for (const double d : deg) v.push_back(f(d));
  return CrankTrace(deg, v);
}

TEST(Resample, ModelAtMeasuredAnglesIsExactForALinearTrace) {
  const auto line = [](double deg) { return 2.0 - 0.03 * deg; };
  const CrankTrace model = TraceOf(Grid(0.0, 720.0, 10.0), line);
  const std::vector<double> measured = {0.0, 3.7, 10.0, 123.456, 359.99, 600.5, 719.0};
  const auto v = SampleTrace(model, measured);
  ASSERT_EQ(v.size(), measured.size());
  for (std::size_t i = 0; i < v.size(); ++i) EXPECT_TOL_NEAR(v[i], line(measured[i]), 1e-13, 1e-13) << measured[i];
}

TEST(Resample, MeasurementOntoGridIsExactForALinearFunction) {
  const auto line = [](double deg) { return -5.0 + 0.02 * deg; };
  const std::vector<double> samples = {0.0, 1.3, 7.0, 50.2, 333.3, 500.0, 719.9};
  std::vector<double> values;
  for (const double d : samples) values.push_back(line(d));
  const std::vector<double> grid = Grid(0.0, 719.5, 0.5);
  const auto v = ResampleOntoGrid(samples, values, grid);
  ASSERT_EQ(v.size(), grid.size());
  for (std::size_t i = 0; i < v.size(); ++i) EXPECT_TOL_NEAR(v[i], line(grid[i]), 1e-13, 1e-13) << grid[i];
}

TEST(Resample, MeasurementOntoGridWrapsAcross720) {
  // Samples 10° … 710°: grid points before 10° and after 710° are interpolated
  // between the last sample and the first one + 720°.
  const std::vector<double> samples = {10.0, 360.0, 710.0};
  const std::vector<double> values = {4.0, 0.0, 2.0};
  const auto v = ResampleOntoGrid(samples, values, {0.0, 5.0, 10.0, 710.0, 715.0, 720.0});
  EXPECT_REL_NEAR(v[0], 3.0, 1e-15);   // halfway 710 → 730
  EXPECT_REL_NEAR(v[1], 3.5, 1e-15);
  EXPECT_REL_NEAR(v[2], 4.0, 1e-15);
  EXPECT_REL_NEAR(v[3], 2.0, 1e-15);
  EXPECT_REL_NEAR(v[4], 2.5, 1e-15);
  EXPECT_REL_NEAR(v[5], 3.0, 1e-15);   // 720° = 0°
}

TEST(Resample, PhaseOffsetShiftsTheModelAndWraps) {
  // The simulator's grid: 0 ≤ θ < 720 at a fixed step.
  const auto saw = [](double deg) { return deg; };
  const CrankTrace model = TraceOf(Grid(0.0, 715.0, 5.0), saw);
  const auto shifted = SampleTrace(model, {100.0, 200.0}, 30.0);
  EXPECT_REL_NEAR(shifted[0], 130.0, 1e-14);
  EXPECT_REL_NEAR(shifted[1], 230.0, 1e-14);
  // θ + offset past 720° and below 0° wraps.
  const auto wrapped = SampleTrace(model, {700.0, 5.0}, 20.0);
  EXPECT_TOL_NEAR(wrapped[0], 0.0, 0.0, 1e-14);  // 720° = 0°
  EXPECT_REL_NEAR(wrapped[1], 25.0, 1e-14);
  EXPECT_REL_NEAR(SampleTrace(model, {5.0}, -10.0)[0], 715.0, 1e-14);
  // A whole cycle of offset is no offset.
  EXPECT_REL_NEAR(SampleTrace(model, {123.0}, 720.0)[0], SampleTrace(model, {123.0})[0], 1e-14);
  EXPECT_REL_NEAR(SampleTrace(model, {123.0}, -1440.0)[0], 123.0, 1e-14);
}

TEST(Resample, RoundTripGridToAnglesToGridOnASmoothPeriodicFunction) {
  // f has period 720°. Linear interpolation errs by at most h²/8·max|f''|
  // per step: f'' ≤ (2π/720)²·(1 + 9·0.5) ≈ 4.2e-4 per deg², so the model
  // grid (h = 0.5°) contributes 1.3e-5 and the measured angles (h ≤ 2.5°,
  // wrap gap included, checked below) 3.3e-4. The round trip is held to
  // 3.5e-4, against an amplitude of about 1.5.
  const auto f = [](double deg) {
    const double w = 2.0 * kPi * deg / 720.0;
    return std::sin(w) + 0.5 * std::cos(3.0 * w + 0.3);
  };
  const std::vector<double> grid = Grid(0.0, 719.5, 0.5);
  const CrankTrace model = TraceOf(grid, f);
  // Uneven measured angles, 0.9°–2.1° apart, not starting at 0°.
  std::vector<double> measured;
  for (double a = 0.4, k = 0; a < 720.0; a += 1.5 + 0.6 * std::sin(k++)) measured.push_back(a);
  double widest = measured.front() + 720.0 - measured.back();
  for (std::size_t i = 1; i < measured.size(); ++i) widest = std::max(widest, measured[i] - measured[i - 1]);
  ASSERT_LE(widest, 2.5);
  const auto at_measured = SampleTrace(model, measured);
  const auto back = ResampleOntoGrid(measured, at_measured, grid);
  double worst = 0.0;
  for (std::size_t i = 0; i < grid.size(); ++i) worst = std::max(worst, std::abs(back[i] - f(grid[i])));
  EXPECT_LT(worst, 3.5e-4);
  EXPECT_GT(worst, 0.0);  // it is interpolation, not a copy
}

}  // namespace
}  // namespace ringsim
