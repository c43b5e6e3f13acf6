// [ring] model and [ring.structure]: values reach ring::RingStructureSpec in
// SI units, and bad values are file:line: key: reason.
#include <gtest/gtest.h>

#include <cmath>

#include "io_test_util.hpp"
#include "ringsim/io/problem_loader.hpp"

namespace ringsim::io {
namespace {

using testing::ExpectInputError;
using testing::kDataDir;
using testing::kMinimal;
using testing::Replace;

// kMinimal with `model` in [ring] and a [ring.structure] table appended
// (its header on line 15, its keys from line 16).
std::string WithStructure(const std::string& keys, const std::string& model = "") {
  std::string text = model.empty() ? kMinimal : Replace(kMinimal, "tangential_tension_N = 12\n",
                                                        "tangential_tension_N = 12\nmodel = " + model + "\n");
  // The elastic ring needs the 2D film (SPEC §6; a [solver] table after the keys).
  const std::string solver = model == "\"elastic\"" ? "[solver]\nconjunction = \"2d\"\n" : "";
  return text + "[ring.structure]\n" + keys + solver;
}

void ExpectRejected(const std::string& text, int line, std::initializer_list<std::string> parts) {
  ExpectInputError([&] { ParseProblem(text, "bad.toml", kDataDir); }, line, parts);
}

TEST(RingStructureSection, DefaultsAreTheStructDefaults) {
  const auto p = ParseProblem(kMinimal, "ok.toml", kDataDir);
  const ring::RingStructureSpec d;
  EXPECT_EQ(p.ring.structure.model, ring::RingModel::kRigid);
  EXPECT_EQ(p.ring.structure.elements, d.elements);
  EXPECT_EQ(p.ring.gap_width_m, 0.15e-3);  // the gap is [ring] gap_width_mm, shared with the 2D film
}

TEST(RingStructureSection, ReadsEveryKeyInSi) {
  const auto p = ParseProblem(WithStructure("elements = 96\nin_plane_modes = 12\nout_of_plane_modes = 8\n"
                                            "damping_ratio = 0.05\n"
                                            "integrator = \"quasi_static\"\n"
                                            "coupling_tolerance_nm = 2.5\nmax_coupling_iterations = 7\n"
                                            "coupling_relaxation = 0.5\ntwist_tolerance_urad = 3\n",
                                            "\"elastic\""),
                              "ok.toml", kDataDir);
  const auto& s = p.ring.structure;
  EXPECT_EQ(s.model, ring::RingModel::kElastic);
  EXPECT_EQ(s.elements, 96);
  EXPECT_EQ(s.in_plane_modes, 12);
  EXPECT_EQ(s.out_of_plane_modes, 8);
  EXPECT_EQ(s.damping_ratio, 0.05);
  EXPECT_EQ(s.integrator, ring::RingIntegrator::kQuasiStatic);
  EXPECT_DOUBLE_EQ(s.coupling_tolerance_m, 2.5e-9);
  EXPECT_EQ(s.max_coupling_iterations, 7);
  EXPECT_EQ(s.coupling_relaxation, 0.5);
  EXPECT_DOUBLE_EQ(s.twist_tolerance_rad, 3e-6);
}

TEST(RingStructureSection, WrittenBackTheSame) {
  const auto a = ParseProblem(WithStructure("elements = 48\ndamping_ratio = 0.01\ntwist_tolerance_urad = 2\n",
                                            "\"elastic\""),
                              "ok.toml", kDataDir);
  const auto b = ParseProblem(ToToml(a), "back.toml", kDataDir);
  EXPECT_EQ(b.ring.structure.model, ring::RingModel::kElastic);
  EXPECT_EQ(b.ring.structure.elements, 48);
  EXPECT_EQ(b.ring.structure.damping_ratio, 0.01);
  EXPECT_DOUBLE_EQ(b.ring.structure.twist_tolerance_rad, 2e-6);
}

TEST(RingStructureSection, BadValuesNameFileLineAndKey) {
  ExpectRejected(Replace(kMinimal, "tangential_tension_N = 12\n", "tangential_tension_N = 12\nmodel = \"floppy\"\n"),
                 10, {"bad.toml:10: ring.model: unknown value \"floppy\"; allowed values are \"rigid\", \"elastic\""});
  ExpectRejected(WithStructure("elements = 8\n"), 16, {"bad.toml:16: ring.structure.elements", ">= 12"});
  ExpectRejected(WithStructure("elements = 72.5\n"), 16, {"bad.toml:16: ring.structure.elements"});
  ExpectRejected(WithStructure("damping_ratio = 1\n"), 16, {"bad.toml:16: ring.structure.damping_ratio", "[0, 1)"});
  ExpectRejected(WithStructure("twist_tolerance_urad = 0\n"), 16, {"bad.toml:16: ring.structure.twist_tolerance_urad"});
  ExpectRejected(WithStructure("gap_at_bore_mm = 0\n"), 16, {"bad.toml:16: ring.structure.gap_at_bore_mm"});
  ExpectRejected(WithStructure("integrator = \"euler\"\n"), 16,
                 {"bad.toml:16: ring.structure.integrator: unknown value \"euler\"; allowed values are \"newmark\", "
                  "\"quasi_static\""});
  ExpectRejected(WithStructure("bore_cos_um = [1, 2]\n"), 16,
                 {"bad.toml:16: ring.structure.bore_cos_um: unknown key"});  // the bore is [bore]
  ExpectRejected(WithStructure("in_plane_modes = 100\nelements = 72\n"), 16,
                 {"bad.toml:16: ring.structure.in_plane_modes", "100 must be <= elements = 72"});
  ExpectRejected(WithStructure("modes = 3\n"), 16, {"bad.toml:16: ring.structure.modes: unknown key"});
}

TEST(RingStructureSection, ProblemIsValidChecksTheGapAndTheBoreOrders) {
  cycle::Problem p = ParseProblem(kMinimal, "ok.toml", kDataDir);
  std::string why;
  ASSERT_TRUE(p.IsValid(&why)) << why;
  p.ring.structure.model = ring::RingModel::kElastic;
  p.engine.bore_m = 0.02;
  p.ring.gap_width_m = 0.02;  // a quarter of the circumference is 15.7 mm
  EXPECT_FALSE(p.IsValid(&why));
  EXPECT_NE(why.find("ring: gap_width_m = 0.02 must be less than a quarter of the bore circumference"),
            std::string::npos)
      << why;
  p.ring.gap_width_m = 1e-4;
  p.ring.structure.elements = 3;
  EXPECT_FALSE(p.IsValid(&why));
  EXPECT_NE(why.find("ring.structure: elements = 3"), std::string::npos) << why;
  // 8 elements per wave of the highest [bore] order.
  p = ParseProblem(kMinimal + "[bore]\ndistortion_orders = [7]\ndistortion_cos_um = [1]\n", "ok.toml", kDataDir);
  p.ring.structure.model = ring::RingModel::kElastic;
  p.ring.structure.elements = 40;
  EXPECT_FALSE(p.IsValid(&why));
  EXPECT_NE(why.find("elements = 40"), std::string::npos) << why;
  EXPECT_NE(why.find("must be >= 56 (8 per wave of bore order 7)"), std::string::npos) << why;
}

}  // namespace
}  // namespace ringsim::io
