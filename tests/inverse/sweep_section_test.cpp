// [sweep] section and sweep grids: values, linspace, logspace, full-factorial
// order, a list of points, and bad sections → file:line: key: reason.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "minimal_problem.hpp"
#include "ringsim/common/input_error.hpp"
#include "ringsim/inverse/sweep.hpp"
#include "ringsim/io/problem_document.hpp"
#include "ringsim/io/sweep_section.hpp"

namespace ringsim::io {
namespace {

// Line numbers are part of the tests: the [sweep] section starts at line 15.
const std::string kProblem =
    ringsim::testing::kMinimalProblem +  // lines 1–14
    "[sweep]\n";                            // 15

inverse::SweepStudy Read(const std::string& sweep) {
  return ReadSweepSection(ProblemDocument::FromText(kProblem + sweep, "s.toml", ""));
}

void ExpectError(const std::string& sweep, const std::string& message) {
  try {
    Read(sweep);
    ADD_FAILURE() << "no error, expected: " << message;
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), message);
  }
}

TEST(SweepGrid, LinspaceKeepsTheEnds) {
  EXPECT_EQ(inverse::Linspace(5, 20, 4), (std::vector<double>{5, 10, 15, 20}));
  EXPECT_EQ(inverse::Linspace(5, 20, 1), (std::vector<double>{5}));
}

TEST(SweepGrid, LogspaceIsGeometric) {
  const auto v = inverse::Logspace(1e-3, 1e-1, 3);
  ASSERT_EQ(v.size(), 3u);
  EXPECT_EQ(v[0], 1e-3);
  EXPECT_NEAR(v[1], 1e-2, 1e-15);
  EXPECT_EQ(v[2], 1e-1);
}

TEST(SweepGrid, FullFactorialLastAxisFastest) {
  const auto p = inverse::FullFactorial({{1, 2}, {10, 20, 30}});
  ASSERT_EQ(p.size(), 6u);
  EXPECT_EQ(p[0], (std::vector<double>{1, 10}));
  EXPECT_EQ(p[1], (std::vector<double>{1, 20}));
  EXPECT_EQ(p[3], (std::vector<double>{2, 10}));
  EXPECT_EQ(p[5], (std::vector<double>{2, 30}));
}

TEST(SweepSection, GridOfValuesLinspaceAndLogspace) {
  const auto s = Read(
      "threads = 2\n"
      "[[sweep.axis]]\npath = \"ring.tangential_tension_N\"\nvalues = [8, 12]\n"
      "[[sweep.axis]]\npath = \"ring.profile.crown_height_um\"\nlower = 5\nupper = 15\ncount = 3\n"
      "[[sweep.axis]]\npath = \"contact.boundary_shear_coefficient\"\nlower = 0.01\nupper = 1\n"
      "count = 3\nlog_scale = true\n");
  EXPECT_EQ(s.options.threads, 2);
  EXPECT_EQ(s.paths, (std::vector<std::string>{"ring.tangential_tension_N", "ring.profile.crown_height_um",
                                               "contact.boundary_shear_coefficient"}));
  ASSERT_EQ(s.points.size(), 18u);
  EXPECT_EQ(s.points[0], (std::vector<double>{8, 5, 0.01}));
  EXPECT_NEAR(s.points[1][2], 0.1, 1e-15);
  EXPECT_EQ(s.points[5], (std::vector<double>{8, 10, 1}));
  EXPECT_EQ(s.points[17], (std::vector<double>{12, 15, 1}));
}

TEST(SweepSection, ListOfPointsFillsUnsetPathsFromTheProblem) {
  const auto s = Read(
      "[[sweep.point]]\nset = { \"ring.tangential_tension_N\" = 9 }\n"
      "[[sweep.point]]\nset = { \"ring.profile.crown_height_um\" = 7.5, \"ring.tangential_tension_N\" = 14 }\n");
  EXPECT_EQ(s.paths, (std::vector<std::string>{"ring.tangential_tension_N", "ring.profile.crown_height_um"}));
  ASSERT_EQ(s.points.size(), 2u);
  EXPECT_EQ(s.points[0], (std::vector<double>{9, 10}));
  EXPECT_EQ(s.points[1], (std::vector<double>{14, 7.5}));
}

TEST(SweepSection, BadSections) {
  ExpectError("", "s.toml:15: sweep.axis: needs [[sweep.axis]] blocks (a grid) or [[sweep.point]] blocks (a list)");
  ExpectError("[[sweep.axis]]\npath = \"ring.no_such_key\"\nvalues = [1]\n",
              "s.toml:17: sweep.axis[1].path: \"ring.no_such_key\" is not a key of this problem (format 1 keys "
              "of the selected models: docs/formats.md)");
  ExpectError("[[sweep.axis]]\npath = \"ring.tangential_tension_N\"\nlower = 5\nupper = 9\ncount = 0\n",
              "s.toml:20: sweep.axis[1].count: 0 must be >= 1");
  ExpectError("[[sweep.axis]]\npath = \"ring.tangential_tension_N\"\nlower = 9\nupper = 9\ncount = 2\n",
              "s.toml:18: sweep.axis[1].lower: 9 must be below upper = 9");
  ExpectError("[[sweep.axis]]\npath = \"ring.tangential_tension_N\"\nvalues = [1]\nlower = 0\n",
              "s.toml:18: sweep.axis[1].values: give values = […] or lower, upper, count (and log_scale), not both");
  ExpectError("[[sweep.axis]]\npath = \"ring.tangential_tension_N\"\nlower = 0\nupper = 1\ncount = 2\n"
              "log_scale = true\n",
              "s.toml:21: sweep.axis[1].log_scale: needs lower > 0, but lower = 0");
  ExpectError("[[sweep.point]]\nset = { \"ring.no_such_key\" = 1 }\n",
              "s.toml:17: sweep.point[1].set.ring.no_such_key: 1: unknown key in [ring]; allowed keys are "
              "face_width_mm, radial_width_mm, youngs_modulus_GPa, poisson_ratio, density_kg_m3, "
              "tangential_tension_N, gap_width_mm, model (and the sections profile, structure)");
}

}  // namespace
}  // namespace ringsim::io
