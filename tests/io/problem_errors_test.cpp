// Bad input: every error class names file, line, key, the value as written
// and the rule (DESIGN.md: tests assert on the message text).
#include <gtest/gtest.h>

#include "io_test_util.hpp"
#include "ringsim/io/problem_loader.hpp"

namespace ringsim::io {
namespace {

using testing::ExpectInputError;
using testing::kDataDir;
using testing::kMinimal;
using testing::Replace;

void ExpectRejected(const std::string& text, int line, std::initializer_list<std::string> parts) {
  ExpectInputError([&] { ParseProblem(text, "bad.toml", kDataDir); }, line, parts);
}

TEST(ProblemErrors, MinimalTextIsValid) { EXPECT_NO_THROW(ParseProblem(kMinimal, "ok.toml", kDataDir)); }

TEST(ProblemErrors, SyntaxError) {
  ExpectRejected(Replace(kMinimal, "bore_mm = 89.04", "bore_mm = = 89.04"), 3,
                 {"bad.toml:3: TOML syntax error"});
  ExpectRejected(Replace(kMinimal, "stroke_mm = 88.9", "bore_mm = 88.9"), 4,
                 {"bad.toml:4: TOML syntax error", "bore_mm"});
}

TEST(ProblemErrors, UnknownKey) {
  ExpectRejected(Replace(kMinimal, "bore_mm = 89.04", "bore_in = 3.5"), 3,
                 {"bad.toml:3: engine.bore_in: unknown key in [engine]; allowed keys are bore_mm, "
                  "stroke_mm, conrod_mm, speed_rpm"});
  ExpectRejected(Replace(kMinimal, "format = 1\n", "format = 1\nspeed = 3\n"), 2,
                 {"bad.toml:2: speed: unknown key at the top level; allowed keys are format, name"});
}

TEST(ProblemErrors, UnknownSection) {
  ExpectRejected(kMinimal + "[engin]\nbore_mm = 1\n", 15,
                 {"bad.toml:15: engin: unknown section [engin]; allowed sections are engine, "
                  "cylinder_pressure, below_ring, ring, liner, contact, oil, bore, solver"});
  ExpectRejected(kMinimal + "[ring.coating]\nthickness_um = 1\n", 15,
                 {"bad.toml:15: ring.coating: unknown section [ring.coating]; allowed sub-sections of [ring] are profile"});
  ExpectRejected(kMinimal + "[engine.valves]\n", 15,
                 {"engine.valves: unknown section [engine.valves]; [engine] has no sub-sections"});
}

TEST(ProblemErrors, WrongType) {
  ExpectRejected(Replace(kMinimal, "bore_mm = 89.04", "bore_mm = \"89.04\""), 3,
                 {"bad.toml:3: engine.bore_mm: expected a number, got a string (\"89.04\")"});
  ExpectRejected(kMinimal + "[solver]\nnodes = 200.5\n", 16,
                 {"bad.toml:16: solver.nodes: expected an integer, got a floating-point number (200.5)"});
  ExpectRejected(Replace(kMinimal, "[oil]\n", "[oil]\nshear_thinning = 1\n"), 13,
                 {"oil.shear_thinning: expected a boolean (true or false), got an integer (1)"});
  ExpectRejected(Replace(kMinimal, "format = 1\n", "format = 1\nliner = 5\n"), 2,
                 {"bad.toml:2: liner: expected a table (a [section]), got an integer (5)"});
  ExpectRejected(kMinimal + "[solver]\nmethod = 1\n", 16, {"solver.method: expected a string, got an integer (1)"});
}

TEST(ProblemErrors, MissingRequiredKey) {
  ExpectRejected(Replace(kMinimal, "stroke_mm = 88.9\n", ""), 2,
                 {"bad.toml:2: engine.stroke_mm: missing required key"});
  ExpectRejected(Replace(kMinimal, "tangential_tension_N = 12\n", ""), 7,
                 {"bad.toml:7: ring.tangential_tension_N: missing required key"});
  ExpectRejected(kMinimal.substr(0, kMinimal.find("[oil]")), 0,
                 {"bad.toml: oil.kinematic_viscosity_40C_cSt: missing required key (the file has no [oil] section)"});
  ExpectRejected(kMinimal + "[cylinder_pressure]\nmodel = \"trace\"\n", 15,
                 {"bad.toml:15: cylinder_pressure.file: missing required key"});
}

TEST(ProblemErrors, BadEnum) {
  ExpectRejected(kMinimal + "[solver]\nmethod = \"newton\"\n", 16,
                 {"bad.toml:16: solver.method: unknown value \"newton\"; allowed values are \"lcp\", \"sor\""});
  ExpectRejected(Replace(kMinimal, "crown_height_um = 10", "type = \"barrel\""), 11,
                 {"ring.profile.type: unknown value \"barrel\"; allowed values are \"parabolic\", "
                  "\"asymmetric\", \"table\""});
}

TEST(ProblemErrors, KeyOfAnotherModel) {
  ExpectRejected(kMinimal + "[cylinder_pressure]\nfile = \"p.csv\"\n", 16,
                 {"bad.toml:16: cylinder_pressure.file: key 'file' is only used when model = \"trace\" "
                  "(here model = \"wiebe\")"});
  ExpectRejected(kMinimal + "[below_ring]\nmodel = \"constant\"\npressure_bar = 1\nfraction = 0.3\n", 18,
                 {"below_ring.fraction: key 'fraction' is only used when model = \"fraction\""});
  ExpectRejected(Replace(kMinimal, "[oil]\n", "[oil]\ndynamic_viscosity_mPa_s = 10\n"), 13,
                 {"oil.dynamic_viscosity_mPa_s: key 'dynamic_viscosity_mPa_s' is only used when "
                  "viscosity_model = \"isoviscous\" (here viscosity_model = \"houpert\")"});
}

TEST(ProblemErrors, NegativeFaceWidth) {
  ExpectRejected(Replace(kMinimal, "face_width_mm = 1.2", "face_width_mm = -1.2"), 8,
                 {"bad.toml:8: ring.face_width_mm: -1.2 must be in [0.05, 50]"});
}

TEST(ProblemErrors, NegativeCrownHeight) {
  ExpectRejected(Replace(kMinimal, "crown_height_um = 10", "crown_height_um = -10"), 11,
                 {"bad.toml:11: ring.profile.crown_height_um: -10 must be in [0, 1000]"});
}

TEST(ProblemErrors, PoissonRatioAtOneHalf) {
  // The value is quoted as written ("0.50", not "0.5").
  ExpectRejected(Replace(kMinimal, "[ring]\n", "[ring]\npoisson_ratio = 0.50\n"), 8,
                 {"bad.toml:8: ring.poisson_ratio: 0.50 must be in [0, 0.5)"});
  ExpectRejected(kMinimal + "[liner]\npoisson_ratio = 0.7\n", 16,
                 {"liner.poisson_ratio: 0.7 must be in [0, 0.5)"});
}

TEST(ProblemErrors, ConrodShorterThanCrankRadius) {
  ExpectRejected(Replace(kMinimal, "conrod_mm = 145.5", "conrod_mm = 40"), 5,
                 {"bad.toml:5: engine.conrod_mm: 40 must exceed the crank radius 44.45 mm"});
}

TEST(ProblemErrors, GasTraceNotCoveringTheCycle) {
  ExpectRejected(kMinimal + "[cylinder_pressure]\nmodel = \"trace\"\nfile = \"trace_short.csv\"\n", 17,
                 {"bad.toml:17: cylinder_pressure.file: ", "trace_short.csv: trace ends at 360",
                  "must cover the cycle up to 720"});
}

TEST(ProblemErrors, GasTraceCsvProblemsNameTheCsv) {
  ExpectRejected(kMinimal + "[cylinder_pressure]\nmodel = \"trace\"\nfile = \"trace_bad_cell.csv\"\n", 5,
                 {"trace_bad_cell.csv:5: pressure_bar: 'abc' is not a number"});
  ExpectRejected(kMinimal + "[below_ring]\nmodel = \"trace\"\nfile = \"trace_not_increasing.csv\"\n", 4,
                 {"trace_not_increasing.csv:4: crank_deg: 180 does not exceed the previous row's 180"});
  ExpectRejected(kMinimal + "[cylinder_pressure]\nmodel = \"trace\"\nfile = \"profile_table.csv\"\n", 3,
                 {"profile_table.csv:3: missing column 'crank_deg'"});
  ExpectRejected(kMinimal + "[cylinder_pressure]\nmodel = \"trace\"\nfile = \"missing.csv\"\n", 0,
                 {"missing.csv: cannot open file"});
}

TEST(ProblemErrors, CrankStepNotDividing720) {
  ExpectRejected(kMinimal + "[solver]\ncrank_step_deg = 0.7\n", 16,
                 {"bad.toml:16: solver.crank_step_deg: 0.7 must divide 720"});
  EXPECT_NO_THROW(ParseProblem(kMinimal + "[solver]\ncrank_step_deg = 0.25\n", "ok.toml", kDataDir));
}

TEST(ProblemErrors, FormatMissingOrNotOne) {
  ExpectRejected(Replace(kMinimal, "format = 1", "format = 2"), 1,
                 {"bad.toml:1: format: 2 is not supported; this version reads format = 1"});
  ExpectRejected(Replace(kMinimal, "format = 1\n", ""), 0,
                 {"bad.toml: format: missing required key; this version reads format = 1"});
  ExpectRejected(Replace(kMinimal, "format = 1", "format = \"1\""), 1,
                 {"format: expected an integer, got a string"});
}

TEST(ProblemErrors, CrossFieldRules) {
  ExpectRejected(Replace(kMinimal, "kinematic_viscosity_100C_cSt = 9.598", "kinematic_viscosity_100C_cSt = 70"),
                 14, {"oil.kinematic_viscosity_100C_cSt: 70 must be below kinematic_viscosity_40C_cSt = 59.99"});
  ExpectRejected(Replace(kMinimal, "crown_height_um = 10\n", "crown_height_um = 10\noffset_um = 600\n"), 12,
                 {"ring.profile.offset_um: 600 must satisfy |offset_um| < 600"});
  ExpectRejected(kMinimal + "[contact]\nliner_ra_um = 0.2\nliner_rq_um = 0.25\n", 17,
                 {"contact.liner_rq_um: give either liner_ra_um or liner_rq_um, not both"});
  ExpectRejected(Replace(kMinimal, "crown_height_um = 10\n", "type = \"table\"\nfile = \"profile_short.csv\"\n"),
                 12, {"ring.profile.file: ", "profile_short.csv: the table spans x = -0.5 .. 0.6 mm but must "
                      "cover the face [-0.6, 0.6] mm"});
}

TEST(ProblemErrors, QuasiStaticWithoutContact) {
  // At a dead centre nothing but the asperities could carry the ring.
  ExpectRejected(kMinimal + "[contact]\nmodel = \"none\"\n[solver]\nmode = \"quasi_static\"\n", 18,
                 {"bad.toml:18: solver.mode: mode = \"quasi_static\" needs asperity contact",
                  "no radial balance exists"});
  EXPECT_NO_THROW(ParseProblem(kMinimal + "[contact]\nmodel = \"none\"\n", "ok.toml", kDataDir));
  EXPECT_NO_THROW(ParseProblem(kMinimal + "[solver]\nmode = \"quasi_static\"\n", "ok.toml", kDataDir));
}

TEST(ProblemErrors, OtherRanges) {
  ExpectRejected(kMinimal + "[solver]\nsor_relaxation = 2\n", 16, {"solver.sor_relaxation: 2 must be in (0, 2)"});
  ExpectRejected(kMinimal + "[solver]\nnodes = 3\n", 16, {"solver.nodes: 3 must be in [5, 100000]"});
  ExpectRejected(kMinimal + "[below_ring]\nfraction = 1.2\n", 16, {"below_ring.fraction: 1.2 must be in [0, 1]"});
  ExpectRejected(kMinimal + "[liner]\ntemperature_tdc_C = -300\n", 16,
                 {"liner.temperature_tdc_C: -300 must be in [-40, 350]"});
  ExpectRejected(kMinimal + "[cylinder_pressure]\ncombustion_start_deg = 600\n", 16,
                 {"cylinder_pressure.combustion_start_deg: 600 must be in [180, 540)"});
  ExpectRejected(Replace(kMinimal, "speed_rpm = 1500", "speed_rpm = nan"), 6, {"engine.speed_rpm: nan must be finite"});
  ExpectRejected(kMinimal + "[solver]\ninitial_film_um = 2000\n", 16,
                 {"solver.initial_film_um: 2000 must be in [0.001, 1000]"});
}

TEST(ProblemErrors, LoadProblemMissingFile) {
  ExpectInputError([] { LoadProblem(kDataDir + "/no_such_problem.toml"); }, 0,
                   {"no_such_problem.toml: cannot open problem file"});
  ExpectInputError([] { LoadProblem(kDataDir); }, 0, {"is a folder, not a problem file"});
}

}  // namespace
}  // namespace ringsim::io
