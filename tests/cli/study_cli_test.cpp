// `ringsim study` end to end on a tiny motored study (2D film 30 × 12, 6°
// steps, two speeds): study.json's keys, the rigid and elastic rings in a
// round bore under uniform loads agree (SPEC §6), --json prints study.json,
// the figures are drawn when matplotlib is there, and a run that fails names
// itself and its crank angle and writes nothing.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "cli_run.hpp"

namespace ringsim::testing {
namespace {

namespace fs = std::filesystem;

std::string Slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// Motored (1 bar), round bore, no gap: every column of the 2D film carries
// the same load, so the elastic ring stays round and is the rigid ring.
const std::string kTiny =
    "format = 1\nname = \"tiny_study\"\n"
    "[engine]\nbore_mm = 89.04\nstroke_mm = 88.9\nconrod_mm = 145.5\nspeed_rpm = 1500\n"
    "[cylinder_pressure]\nmodel = \"constant\"\npressure_bar = 1.0\n"
    "[ring]\nface_width_mm = 1.2\ntangential_tension_N = 12\nmodel = \"elastic\"\n"
    "[ring.profile]\ncrown_height_um = 10\n"
    "[ring.structure]\nelements = 24\nin_plane_modes = 6\nout_of_plane_modes = 0\n"
    "[oil]\nkinematic_viscosity_40C_cSt = 59.99\nkinematic_viscosity_100C_cSt = 9.598\n"
    "[solver]\nconjunction = \"2d\"\nnodes = 30\nphi_nodes = 12\ncrank_step_deg = 6.0\n"
    "[study]\nspeeds_rpm = [1000, 2000]\ntrace_window_deg = 30\n";

fs::path Write(const fs::path& dir, const std::string& name, const std::string& text) {
  fs::create_directories(dir);
  std::ofstream(dir / name) << text;
  return dir / name;
}

std::string Replace(std::string text, const std::string& from, const std::string& to) {
  const auto pos = text.find(from);
  EXPECT_NE(pos, std::string::npos) << from;
  if (pos != std::string::npos) text.replace(pos, from.size(), to);
  return text;
}

TEST(StudyCli, TinyStudyRigidEqualsElasticInARoundBore) {
  const fs::path dir = FreshTempDir("study_cli");
  const fs::path problem = Write(dir, "tiny.toml", kTiny);
  const fs::path out = dir / "out";
  const auto run = RunCli("study " + problem.string() + " -q --no-plots --threads 2 -o " + out.string());
  ASSERT_EQ(run.code, 0) << run.out;
  EXPECT_NE(run.out.find("4 runs"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("## Table 4: minimum film"), std::string::npos) << run.out;

  const auto j = nlohmann::json::parse(Slurp(out / "study.json"));
  EXPECT_EQ(j["speeds_rpm"], nlohmann::json({1000.0, 2000.0}));
  ASSERT_TRUE(j.contains("results"));
  for (const char* model : {"rigid", "elastic"})
    for (const char* rpm : {"1000", "2000"})
      for (const char* stroke : {"intake", "compression", "power", "exhaust"})
        for (const char* key : {"h_min_um", "h_max_um", "power_max_W", "oil_flow_max_g_s"}) {
          const auto& v = j["results"][model][rpm][stroke][key];
          ASSERT_TRUE(v.is_number()) << model << " " << rpm << " " << stroke << " " << key;
          EXPECT_GT(v.get<double>(), 0.0) << model << " " << rpm << " " << stroke << " " << key;
        }
  // SPEC §6: round bore, uniform loads — the elastic ring gives the rigid
  // ring's film, friction power and oil flow within 0.5 %.
  for (const char* rpm : {"1000", "2000"})
    for (const char* stroke : {"intake", "compression", "power", "exhaust"})
      for (const char* key : {"h_min_um", "h_max_um", "power_max_W", "oil_flow_max_g_s"}) {
        const double a = j["results"]["rigid"][rpm][stroke][key], b = j["results"]["elastic"][rpm][stroke][key];
        EXPECT_NEAR(b, a, 5e-3 * a) << rpm << " " << stroke << " " << key;
        EXPECT_LT(std::abs(j["differences_pct"][rpm][stroke][key].get<double>()), 0.5) << rpm << " " << stroke;
      }
  // The faster ring runs on a thicker film (more entrainment).
  EXPECT_GT(j["results"]["rigid"]["2000"]["intake"]["h_min_um"].get<double>(),
            j["results"]["rigid"]["1000"]["intake"]["h_min_um"].get<double>());
  ASSERT_EQ(j["runs"].size(), 4u);
  for (const auto& r : j["runs"]) EXPECT_EQ(r["termination"], "periodic") << r.dump();
  EXPECT_GE(j["runs"][2]["mean_coupling_iterations"].get<double>(), 1.0);  // elastic runs coupled

  // Tables 4–6 and the TDC traces beside it.
  const std::string film = Slurp(out / "table4_film.csv");
  EXPECT_EQ(film.substr(0, film.find('\n')),
            "stroke,rigid_1000rpm_um,elastic_1000rpm_um,difference_1000rpm_pct,rigid_2000rpm_um,"
            "elastic_2000rpm_um,difference_2000rpm_pct");
  EXPECT_TRUE(fs::exists(out / "table5_friction_power.csv"));
  EXPECT_TRUE(fs::exists(out / "table6_oil_flow.csv"));
  EXPECT_TRUE(fs::exists(out / "tables.md"));
  const std::string traces = Slurp(out / "friction_tdc.csv");
  // 330°–390° at 6° steps: 11 rows per run.
  EXPECT_EQ(std::count(traces.begin(), traces.end(), '\n'), 1 + 4 * 11) << traces;
  EXPECT_NE(traces.find("\nelastic,2000,390,"), std::string::npos);

  // --json prints study.json itself.
  const auto json = RunCli("study " + problem.string() + " -q --no-plots --json --threads 1 -o " + (dir / "o2").string());
  ASSERT_EQ(json.code, 0) << json.out;
  EXPECT_EQ(nlohmann::json::parse(json.out), j);  // threads do not change the results
  EXPECT_EQ(Slurp(dir / "o2" / "study.json"), Slurp(out / "study.json"));
  fs::remove_all(dir);
}

TEST(StudyCli, DrawsTheFiguresWhenMatplotlibIsThere) {
  const fs::path dir = FreshTempDir("study_cli_plots");
  const fs::path problem = Write(dir, "tiny.toml", Replace(kTiny, "speeds_rpm = [1000, 2000]", "speeds_rpm = [1500]"));
  const auto run = RunCli("study " + problem.string() + " -q -o " + (dir / "out").string());
  ASSERT_EQ(run.code, 0) << run.out;  // no matplotlib is not an error
  if (run.out.find("figures not drawn") != std::string::npos) {
    fs::remove_all(dir);
    GTEST_SKIP() << run.out;
  }
  for (const char* png : {"fig5_film.png", "fig6_7_friction_tdc.png", "fig8_friction_power.png", "fig9_oil_flow.png"})
    EXPECT_GT(fs::file_size(dir / "out" / png), 1000u) << png;
  fs::remove_all(dir);
}

TEST(StudyCli, AFailedRunNamesItselfAndWritesNothing) {
  // One coupling iteration at a 1 pm tolerance cannot converge with a gap:
  // every elastic run fails at its first crank step.
  const fs::path dir = FreshTempDir("study_cli_fail");
  std::string text = Replace(kTiny, "out_of_plane_modes = 0\n",
                             "out_of_plane_modes = 0\nmax_coupling_iterations = 1\ncoupling_tolerance_nm = 0.001\n");
  text = Replace(text, "model = \"elastic\"\n", "model = \"elastic\"\ngap_width_mm = 0.2\n");
  const fs::path problem = Write(dir, "fail.toml", text);
  const auto run = RunCli("study " + problem.string() + " -q --no-plots -o " + (dir / "out").string(), true);
  EXPECT_EQ(run.code, 3) << run.out;
  EXPECT_NE(run.out.find("solver error: study run elastic at 1000 rpm failed: crank angle 0 deg (cycle 1): "
                         "elastic coupling did not converge"),
            std::string::npos)
      << run.out;
  EXPECT_NE(run.out.find("no study outputs written"), std::string::npos) << run.out;
  EXPECT_FALSE(fs::exists(dir / "out")) << run.out;
  fs::remove_all(dir);
}

TEST(StudyCli, BadSectionIsAnInputErrorAndCheckValidatesIt) {
  const fs::path dir = FreshTempDir("study_cli_bad");
  const fs::path problem = Write(dir, "bad.toml", Replace(kTiny, "speeds_rpm = [1000, 2000]", "speeds_rpm = [1000, -2000]"));
  const auto run = RunCli("study " + problem.string() + " -q --no-plots -o " + (dir / "out").string(), true);
  EXPECT_EQ(run.code, 2) << run.out;
  EXPECT_NE(run.out.find("bad.toml:30: study.speeds_rpm[1]: -2000 must be > 0"), std::string::npos) << run.out;
  EXPECT_FALSE(fs::exists(dir / "out"));
  const auto check = RunCli("check " + problem.string(), true);
  EXPECT_EQ(check.code, 2) << check.out;
  const auto ok = RunCli("check " + Write(dir, "ok.toml", kTiny).string());
  EXPECT_EQ(ok.code, 0) << ok.out;
  EXPECT_NE(ok.out.find("[study]: 2 models × 2 speeds"), std::string::npos) << ok.out;
  fs::remove_all(dir);
}

}  // namespace
}  // namespace ringsim::testing
