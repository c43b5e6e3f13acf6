// Outputs of the rigid-vs-elastic study from a hand-made result: study.json's
// keys and numbers, the tables' headers, rows and percentage differences,
// the TDC traces, and the all-or-nothing writing.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "ringsim/io/ring_model_study_writer.hpp"

namespace ringsim::io {
namespace {

using inverse::RingModelRun;
using inverse::RingModelStudy;
using inverse::RingModelStudyResult;

// Rigid and elastic at 1000 and 1500 rpm; the elastic ring's figures are
// the rigid ring's × (1 + rpm/10000) for the film, × 0.5 for the power
// and + 1 g/s for the oil flow, so every difference is known.
RingModelStudyResult MakeResult(const RingModelStudy& study) {
  RingModelStudyResult r;
  for (auto m : study.models)
    for (double rpm : study.speeds_rpm) {
      RingModelRun run;
      run.model = m;
      run.speed_rpm = rpm;
      run.ok = true;
      const bool elastic = m == ring::RingModel::kElastic;
      for (int k = 0; k < 4; ++k) {
        auto& f = run.strokes[k];
        f.h_min_um = (k + 1) * (elastic ? 1.0 + rpm / 10000.0 : 1.0);
        f.h_max_um = 10.0 * (k + 1);
        f.power_max_W = 100.0 * (k + 1) * (elastic ? 0.5 : 1.0);
        f.oil_flow_max_g_s = 0.25 * (k + 1) + (elastic ? 1.0 : 0.0);
      }
      for (double theta : {358.0, 360.0, 362.0}) {
        cycle::CrankStepResult s;
        s.crank_deg = theta;
        s.friction_N = elastic ? 2.0 : 1.0;
        s.friction_viscous_N = 0.5;
        s.friction_boundary_N = s.friction_N - 0.5;
        s.power_W = 3.0;
        s.h_min_m = 0.25e-6;
        s.asperity_load_N = 7.0;
        run.tdc_steps.push_back(s);
      }
      run.summary.cycles_to_periodic = 2;
      run.summary.message = "periodic after 2 cycles";
      r.runs.push_back(run);
    }
  return r;
}

RingModelStudy Study() {
  RingModelStudy s;
  s.speeds_rpm = {1000.0, 1500.0};
  return s;
}

std::vector<std::string> Lines(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream in(text);
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}

TEST(RingModelStudyWriter, JsonHasTheIssueKeysAndDifferences) {
  const RingModelStudy study = Study();
  const auto j = nlohmann::json::parse(RingModelStudyJson("demo", study, MakeResult(study)));
  EXPECT_EQ(j["problem"], "demo");
  EXPECT_EQ(j["speeds_rpm"], nlohmann::json({1000.0, 1500.0}));
  EXPECT_EQ(j["models"], nlohmann::json({"rigid", "elastic"}));
  EXPECT_EQ(j["strokes"], nlohmann::json({"intake", "compression", "power", "exhaust"}));
  for (const char* model : {"rigid", "elastic"})
    for (const char* rpm : {"1000", "1500"})
      for (const char* stroke : {"intake", "compression", "power", "exhaust"}) {
        const auto& f = j["results"][model][rpm][stroke];
        for (const char* key : {"h_min_um", "h_max_um", "power_max_W", "oil_flow_max_g_s"})
          EXPECT_TRUE(f.contains(key) && f[key].is_number()) << model << " " << rpm << " " << stroke << " " << key;
      }
  EXPECT_DOUBLE_EQ(j["results"]["rigid"]["1000"]["power"]["h_min_um"].get<double>(), 3.0);
  EXPECT_DOUBLE_EQ(j["results"]["elastic"]["1500"]["power"]["h_min_um"].get<double>(), 3.0 * 1.15);
  EXPECT_DOUBLE_EQ(j["results"]["elastic"]["1000"]["exhaust"]["oil_flow_max_g_s"].get<double>(), 2.0);
  // (elastic − rigid)/rigid in percent.
  const auto& d = j["differences_pct"];
  EXPECT_NEAR(d["1000"]["intake"]["h_min_um"].get<double>(), 10.0, 1e-9);
  EXPECT_NEAR(d["1500"]["exhaust"]["h_min_um"].get<double>(), 15.0, 1e-9);
  EXPECT_NEAR(d["1500"]["power"]["power_max_W"].get<double>(), -50.0, 1e-12);
  EXPECT_NEAR(d["1000"]["intake"]["oil_flow_max_g_s"].get<double>(), 400.0, 1e-9);  // 0.25 → 1.25
  EXPECT_NEAR(d["1000"]["intake"]["h_max_um"].get<double>(), 0.0, 1e-12);
  ASSERT_EQ(j["runs"].size(), 4u);
  EXPECT_EQ(j["runs"][0]["model"], "rigid");
  EXPECT_EQ(j["runs"][3]["speed_rpm"], 1500.0);
  EXPECT_EQ(j["runs"][3]["cycles_to_periodic"], 2);
  EXPECT_EQ(j["runs"][0]["termination"], "periodic");
  EXPECT_FALSE(j.contains("wall_time_s"));  // no timings: reruns compare byte for byte
}

TEST(RingModelStudyWriter, OneModelHasNoDifferences) {
  RingModelStudy study = Study();
  study.models = {ring::RingModel::kElastic};
  const auto result = MakeResult(study);
  const auto j = nlohmann::json::parse(RingModelStudyJson("demo", study, result));
  EXPECT_FALSE(j.contains("differences_pct"));
  EXPECT_FALSE(j["results"].contains("rigid"));
  EXPECT_EQ(Lines(StudyTableCsv(study, result, StudyQuantity::kFilm))[0],
            "stroke,elastic_1000rpm_um,elastic_1500rpm_um");
}

TEST(RingModelStudyWriter, TablesAreTheSeedsLayout) {
  const RingModelStudy study = Study();
  const auto result = MakeResult(study);
  const auto film = Lines(StudyTableCsv(study, result, StudyQuantity::kFilm));
  ASSERT_EQ(film.size(), 5u);
  EXPECT_EQ(film[0],
            "stroke,rigid_1000rpm_um,elastic_1000rpm_um,difference_1000rpm_pct,rigid_1500rpm_um,"
            "elastic_1500rpm_um,difference_1500rpm_pct");
  EXPECT_EQ(film[1], "intake,1,1.1,10.000000000000009,1,1.15,14.999999999999991");
  EXPECT_EQ(film[4].substr(0, 8), "exhaust,");
  const auto power = Lines(StudyTableCsv(study, result, StudyQuantity::kFrictionPower));
  EXPECT_EQ(power[0].substr(0, 33), "stroke,rigid_1000rpm_W,elastic_10");
  EXPECT_EQ(power[3], "power,300,150,-50,300,150,-50");
  const auto flow = Lines(StudyTableCsv(study, result, StudyQuantity::kOilFlow));
  EXPECT_EQ(flow[0].substr(0, 29), "stroke,rigid_1000rpm_g_s,elas");
  EXPECT_EQ(flow[2], "compression,0.5,1.5,200,0.5,1.5,200");

  const std::string md = StudyTablesMarkdown("demo", study, result);
  EXPECT_NE(md.find("## Table 4: minimum film h_m [µm]"), std::string::npos) << md;
  EXPECT_NE(md.find("## Table 5: maximum friction power [W]"), std::string::npos) << md;
  EXPECT_NE(md.find("## Table 6: maximum oil flow |ṁ| [g/s]"), std::string::npos) << md;
  EXPECT_NE(md.find("| stroke | 1000 rpm rigid | 1000 rpm elastic | 1000 rpm Δ | 1500 rpm rigid |"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("| power | 300.0 | 150.0 | -50.0 % | 300.0 | 150.0 | -50.0 % |"), std::string::npos) << md;
  EXPECT_NE(md.find("| intake | 1.000 | 1.100 | +10.0 % |"), std::string::npos) << md;
}

TEST(RingModelStudyWriter, TdcTracesRunByRun) {
  const RingModelStudy study = Study();
  const auto lines = Lines(StudyTdcTracesCsv(study, MakeResult(study)));
  ASSERT_EQ(lines.size(), 1u + 4u * 3u);
  EXPECT_EQ(lines[0],
            "model,speed_rpm,crank_deg,friction_N,friction_viscous_N,friction_boundary_N,power_W,h_min_um,"
            "asperity_load_N");
  EXPECT_EQ(lines[1], "rigid,1000,358,1,0.5,0.5,3,0.25,7");
  EXPECT_EQ(lines[12], "elastic,1500,362,2,0.5,1.5,3,0.25,7");
}

TEST(RingModelStudyWriter, WritesEveryFileOrNone) {
  const RingModelStudy study = Study();
  auto result = MakeResult(study);
  const auto dir = std::filesystem::temp_directory_path() / ("ringsim_study_writer" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  const auto paths = WriteRingModelStudy(dir.string(), "demo", study, result);
  ASSERT_EQ(paths.size(), 6u);
  EXPECT_EQ(std::filesystem::path(paths.back()).filename(), "study.json");
  for (const char* f : {"study.json", "tables.md", "table4_film.csv", "table5_friction_power.csv",
                        "table6_oil_flow.csv", "friction_tdc.csv"})
    EXPECT_TRUE(std::filesystem::exists(dir / f)) << f;
  // A study with a run that did not finish is refused before any file.
  result.runs[1].ok = false;
  const auto other = dir / "again";
  EXPECT_THROW(WriteRingModelStudy(other.string(), "demo", study, result), std::logic_error);
  EXPECT_FALSE(std::filesystem::exists(other));
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace ringsim::io
