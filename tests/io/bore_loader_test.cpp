// [bore] and the 2D [solver] keys: values land in SI, bad input names
// file, line, key, value and rule (SPEC §6, docs/formats.md).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "io_test_util.hpp"
#include "ringsim/io/problem_loader.hpp"

namespace ringsim::io {
namespace {

using testing::ExpectInputError;
using testing::kDataDir;
using testing::kMinimal;
using testing::Replace;

constexpr double kPi = std::numbers::pi;

void ExpectRejected(const std::string& text, int line, std::initializer_list<std::string> parts) {
  ExpectInputError([&] { ParseProblem(text, "bad.toml", kDataDir); }, line, parts);
}

TEST(BoreLoader, FourierTermsInSiAndTheirSum) {
  const auto p = ParseProblem(kMinimal + "[bore]\ndistortion_orders = [2, 4]\ndistortion_cos_um = [3, 1]\n"
                                         "distortion_sin_um = [0, 0.5]\n",
                              "ok.toml", kDataDir);
  ASSERT_EQ(p.bore.orders, (std::vector<int>{2, 4}));
  EXPECT_DOUBLE_EQ(p.bore.cos_m[0], 3e-6);
  EXPECT_DOUBLE_EQ(p.bore.sin_m[1], 0.5e-6);
  for (double phi : {0.0, 0.3, 1.7, 4.0}) {
    const double expected = 3e-6 * std::cos(2 * phi) + 1e-6 * std::cos(4 * phi) + 0.5e-6 * std::sin(4 * phi);
    EXPECT_NEAR(p.bore.Deviation_m(phi), expected, 1e-18) << phi;
  }
  EXPECT_TRUE(ParseProblem(kMinimal, "ok.toml", kDataDir).bore.round());
}

TEST(BoreLoader, TableIsInterpolatedPeriodically) {
  const auto p = ParseProblem(kMinimal + "[bore]\nfile = \"bore_table.csv\"\n", "ok.toml", kDataDir);
  ASSERT_EQ(p.bore.table_phi_rad.size(), 8u);
  EXPECT_NEAR(p.bore.Deviation_m(0.0), 2e-6, 1e-18);
  EXPECT_NEAR(p.bore.Deviation_m(kPi / 8), 1e-6, 1e-15);       // halfway 0° → 45°
  EXPECT_NEAR(p.bore.Deviation_m(2 * kPi - kPi / 8), 1e-6, 1e-15);  // across 315° → 360° = 0°
  EXPECT_NEAR(p.bore.Deviation_m(-kPi / 2), -2e-6, 1e-15);     // −90° = 270°
}

TEST(BoreLoader, BadDistortionsAreRejected) {
  ExpectRejected(kMinimal + "[bore]\ndistortion_orders = [1]\ndistortion_cos_um = [2]\n", 16,
                 {"bad.toml:16: bore.distortion_orders:", "1 must be a whole number in 2..8", "offset"});
  ExpectRejected(kMinimal + "[bore]\ndistortion_orders = [2, 2]\ndistortion_cos_um = [2, 1]\n", 16,
                 {"bore.distortion_orders:", "order 2 is given twice"});
  ExpectRejected(kMinimal + "[bore]\ndistortion_orders = [2.5]\ndistortion_cos_um = [2]\n", 16,
                 {"bore.distortion_orders:", "2.5 must be a whole number"});
  ExpectRejected(kMinimal + "[bore]\ndistortion_orders = [2, 4]\ndistortion_cos_um = [2]\n", 17,
                 {"bore.distortion_cos_um:", "has 1 values but distortion_orders has 2"});
  ExpectRejected(kMinimal + "[bore]\ndistortion_cos_um = [2]\n", 16,
                 {"bore.distortion_cos_um:", "needs distortion_orders"});
  ExpectRejected(kMinimal + "[bore]\nradius_um = 2\n", 16, {"bore.radius_um: unknown key"});
}

TEST(BoreLoader, SolverKeysOf2D) {
  const auto p = ParseProblem(kMinimal + "[solver]\nconjunction = \"2d\"\nphi_nodes = 36\n"
                                         "linear_solver_2d = \"direct\"\n",
                              "ok.toml", kDataDir);
  EXPECT_EQ(p.film.dimension, cycle::FilmDimension::k2D);
  EXPECT_EQ(p.film.phi_nodes, 36);
  EXPECT_EQ(p.film.linear_solver, reynolds::LinearSolver2D::kDirect);
  ExpectRejected(kMinimal + "[solver]\nphi_nodes = 36\n", 16,
                 {"bad.toml:16: solver.phi_nodes:", "conjunction = \"2d\""});
  ExpectRejected(kMinimal + "[solver]\nconjunction = \"2d\"\nphi_nodes = 4\n", 17,
                 {"solver.phi_nodes:", "4 must be in [8, 10000]"});
  ExpectRejected(kMinimal + "[solver]\nconjunction = \"3d\"\n", 16,
                 {"solver.conjunction: unknown value \"3d\"", "\"1d\", \"2d\""});
  ExpectRejected(Replace(kMinimal, "tangential_tension_N = 12\n", "tangential_tension_N = 12\ngap_width_mm = -1\n"),
                 10, {"ring.gap_width_mm:", "-1", ">= 0"});
}

}  // namespace
}  // namespace ringsim::io
