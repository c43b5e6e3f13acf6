// Outputs of the rigid-vs-elastic study (see header; layouts in docs/formats.md).
#include "ringsim/io/ring_model_study_writer.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "ringsim/io/atomic_file.hpp"
#include "ringsim/io/enum_names.hpp"
#include "toml_section.hpp"

namespace ringsim::io {
namespace {

using inverse::RingModelRun;
using inverse::RingModelStudy;
using inverse::RingModelStudyResult;

constexpr StudyQuantityInfo kInfo[] = {
    {4, "table4_film.csv", "h_min_um", "um", "minimum film h_m [µm]"},
    {5, "table5_friction_power.csv", "power_max_W", "W", "maximum friction power [W]"},
    {6, "table6_oil_flow.csv", "oil_flow_max_g_s", "g_s", "maximum oil flow |ṁ| [g/s]"},
};

std::string Model(ring::RingModel m) { return std::string(ToString(m)); }
std::string Rpm(double rpm) { return detail::FormatNumber(rpm); }

nlohmann::ordered_json Num(double v) {
  return std::isfinite(v) ? nlohmann::ordered_json(v) : nlohmann::ordered_json(nullptr);
}

const RingModelRun& RunOf(const RingModelStudy& study, const RingModelStudyResult& result, std::size_t m,
                          std::size_t s) {
  const RingModelRun& r = result.runs.at(m * study.speeds_rpm.size() + s);
  if (!r.ok) throw std::logic_error("ring-model study outputs need every run; " + Model(r.model) + " at " +
                                    Rpm(r.speed_rpm) + " rpm did not finish");
  return r;
}

/// Indices of the rigid and elastic models in study.models; both or neither.
bool Pair(const RingModelStudy& study, std::size_t* rigid, std::size_t* elastic) {
  const auto r = std::find(study.models.begin(), study.models.end(), ring::RingModel::kRigid);
  const auto e = std::find(study.models.begin(), study.models.end(), ring::RingModel::kElastic);
  if (r == study.models.end() || e == study.models.end()) return false;
  *rigid = static_cast<std::size_t>(r - study.models.begin());
  *elastic = static_cast<std::size_t>(e - study.models.begin());
  return true;
}

nlohmann::ordered_json Figures(const inverse::StrokeFigures& f) {
  nlohmann::ordered_json j;
  j["h_min_um"] = Num(f.h_min_um);
  j["h_max_um"] = Num(f.h_max_um);
  j["power_max_W"] = Num(f.power_max_W);
  j["oil_flow_max_g_s"] = Num(f.oil_flow_max_g_s);
  return j;
}

std::string Fixed(double v, int digits) {
  if (!std::isfinite(v)) return "–";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

std::string Percent(double v) {
  if (!std::isfinite(v)) return "–";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%+.1f %%", v);
  return buf;
}

}  // namespace

const StudyQuantityInfo& Info(StudyQuantity q) { return kInfo[static_cast<int>(q)]; }

double StrokeValue(const inverse::StrokeFigures& f, StudyQuantity q) {
  switch (q) {
    case StudyQuantity::kFilm: return f.h_min_um;
    case StudyQuantity::kFrictionPower: return f.power_max_W;
    case StudyQuantity::kOilFlow: return f.oil_flow_max_g_s;
  }
  return NAN;
}

std::string RingModelStudyJson(const std::string& problem_name, const RingModelStudy& study,
                               const RingModelStudyResult& result) {
  nlohmann::ordered_json j;
  j["problem"] = problem_name;
  j["models"] = nlohmann::ordered_json::array();
  for (auto m : study.models) j["models"].push_back(Model(m));
  j["speeds_rpm"] = study.speeds_rpm;
  j["strokes"] = nlohmann::ordered_json::array();
  for (const char* s : cycle::kStrokeNames) j["strokes"].push_back(s);
  j["trace_window_deg"] = study.options.trace_window_deg;
  nlohmann::ordered_json results = nlohmann::ordered_json::object();
  for (std::size_t m = 0; m < study.models.size(); ++m) {
    nlohmann::ordered_json by_speed = nlohmann::ordered_json::object();
    for (std::size_t s = 0; s < study.speeds_rpm.size(); ++s) {
      const RingModelRun& r = RunOf(study, result, m, s);
      nlohmann::ordered_json strokes = nlohmann::ordered_json::object();
      for (std::size_t k = 0; k < r.strokes.size(); ++k) strokes[cycle::kStrokeNames[k]] = Figures(r.strokes[k]);
      by_speed[Rpm(study.speeds_rpm[s])] = strokes;
    }
    results[Model(study.models[m])] = by_speed;
  }
  j["results"] = results;
  std::size_t ri = 0, ei = 0;
  if (Pair(study, &ri, &ei)) {
    nlohmann::ordered_json diff = nlohmann::ordered_json::object();
    for (std::size_t s = 0; s < study.speeds_rpm.size(); ++s) {
      const RingModelRun &a = RunOf(study, result, ri, s), &b = RunOf(study, result, ei, s);
      nlohmann::ordered_json strokes = nlohmann::ordered_json::object();
      for (std::size_t k = 0; k < a.strokes.size(); ++k) {
        const auto &x = a.strokes[k], &y = b.strokes[k];
        nlohmann::ordered_json d;
        d["h_min_um"] = Num(inverse::PercentDifference(x.h_min_um, y.h_min_um));
        d["h_max_um"] = Num(inverse::PercentDifference(x.h_max_um, y.h_max_um));
        d["power_max_W"] = Num(inverse::PercentDifference(x.power_max_W, y.power_max_W));
        d["oil_flow_max_g_s"] = Num(inverse::PercentDifference(x.oil_flow_max_g_s, y.oil_flow_max_g_s));
        strokes[cycle::kStrokeNames[k]] = d;
      }
      diff[Rpm(study.speeds_rpm[s])] = strokes;
    }
    j["differences_pct"] = diff;
  }
  nlohmann::ordered_json runs = nlohmann::ordered_json::array();
  for (std::size_t m = 0; m < study.models.size(); ++m)
    for (std::size_t s = 0; s < study.speeds_rpm.size(); ++s) {
      const RingModelRun& r = RunOf(study, result, m, s);
      const auto& sum = r.summary;
      nlohmann::ordered_json o;
      o["model"] = Model(r.model);
      o["speed_rpm"] = r.speed_rpm;
      o["termination"] = sum.termination == cycle::CycleTermination::kPeriodic      ? "periodic"
                         : sum.termination == cycle::CycleTermination::kQuasiStatic ? "quasi_static"
                                                                                    : "not_periodic";
      o["message"] = sum.message;
      o["cycles_to_periodic"] = sum.cycles_to_periodic;
      o["cycle_mean_power_W"] = Num(sum.cycle_mean_power_W);
      o["fmep_Pa"] = Num(sum.fmep_Pa);
      o["max_balance_residual"] = Num(sum.max_balance_residual);
      o["mean_coupling_iterations"] = Num(sum.mean_coupling_iterations);
      o["max_coupling_iterations"] = sum.max_coupling_iterations;
      o["ring_deflection_max_um"] = Num(r.ring_deflection_max_um);
      o["film_variation_max_um"] = Num(r.film_variation_max_um);
      runs.push_back(o);
    }
  j["runs"] = runs;
  return j.dump(2) + "\n";
}

std::string StudyTableCsv(const RingModelStudy& study, const RingModelStudyResult& result, StudyQuantity q) {
  const StudyQuantityInfo& info = Info(q);
  std::size_t ri = 0, ei = 0;
  const bool pair = Pair(study, &ri, &ei);
  std::string out = "stroke";
  for (std::size_t s = 0; s < study.speeds_rpm.size(); ++s) {
    const std::string rpm = Rpm(study.speeds_rpm[s]) + "rpm";
    for (auto m : study.models) ((((out += ',') += Model(m)) += '_') += rpm) += std::string("_") + info.unit;
    if (pair) ((out += ",difference_") += rpm) += "_pct";
  }
  out += "\n";
  for (std::size_t k = 0; k < cycle::kStrokeNames.size(); ++k) {
    out += cycle::kStrokeNames[k];
    for (std::size_t s = 0; s < study.speeds_rpm.size(); ++s) {
      for (std::size_t m = 0; m < study.models.size(); ++m)
        (out += ',') += detail::FormatNumber(StrokeValue(RunOf(study, result, m, s).strokes[k], q));
      if (pair) {
        const double d = inverse::PercentDifference(StrokeValue(RunOf(study, result, ri, s).strokes[k], q),
                                                    StrokeValue(RunOf(study, result, ei, s).strokes[k], q));
        out += ",";
        if (std::isfinite(d)) out += detail::FormatNumber(d);
      }
    }
    out += "\n";
  }
  return out;
}

std::string StudyTablesMarkdown(const std::string& problem_name, const RingModelStudy& study,
                                const RingModelStudyResult& result) {
  std::size_t ri = 0, ei = 0;
  const bool pair = Pair(study, &ri, &ei);
  std::string out = "# Ring-model study of " + problem_name + "\n\n";
  out += "Per stroke, as the seed's Tables 4–6";
  out += pair ? "; Δ = (elastic − rigid)/rigid.\n" : ".\n";
  for (StudyQuantity q : kStudyQuantities) {
    const StudyQuantityInfo& info = Info(q);
    const int digits = q == StudyQuantity::kFilm ? 3 : q == StudyQuantity::kFrictionPower ? 1 : 3;
    ((((out += "\n## Table ") += std::to_string(info.seed_table)) += ": ") += info.title) += "\n\n| stroke |";
    std::string rule = "|---|";
    for (double rpm : study.speeds_rpm) {
      for (auto m : study.models) {
        (((out += ' ') += Rpm(rpm)) += " rpm ") += Model(m) + " |";
        rule += "---:|";
      }
      if (pair) {
        ((out += ' ') += Rpm(rpm)) += " rpm Δ |";
        rule += "---:|";
      }
    }
    ((out += '\n') += rule) += '\n';
    for (std::size_t k = 0; k < cycle::kStrokeNames.size(); ++k) {
      out += std::string("| ") + cycle::kStrokeNames[k] + " |";
      for (std::size_t s = 0; s < study.speeds_rpm.size(); ++s) {
        for (std::size_t m = 0; m < study.models.size(); ++m)
          ((out += ' ') += Fixed(StrokeValue(RunOf(study, result, m, s).strokes[k], q), digits)) += " |";
        if (pair) {
          const double d = inverse::PercentDifference(StrokeValue(RunOf(study, result, ri, s).strokes[k], q),
                                                      StrokeValue(RunOf(study, result, ei, s).strokes[k], q));
          ((out += ' ') += Percent(d)) += " |";
        }
      }
      out += "\n";
    }
  }
  return out;
}

std::string StudyTdcTracesCsv(const RingModelStudy& study, const RingModelStudyResult& result) {
  std::string out =
      "model,speed_rpm,crank_deg,friction_N,friction_viscous_N,friction_boundary_N,power_W,h_min_um,"
      "asperity_load_N\n";
  for (std::size_t m = 0; m < study.models.size(); ++m)
    for (std::size_t s = 0; s < study.speeds_rpm.size(); ++s) {
      const RingModelRun& r = RunOf(study, result, m, s);
      const std::string head = Model(r.model) + "," + Rpm(r.speed_rpm) + ",";
      for (const auto& step : r.tdc_steps) {
        out += head + detail::FormatNumber(step.crank_deg);
        for (double v : {step.friction_N, step.friction_viscous_N, step.friction_boundary_N, step.power_W,
                         step.h_min_m * 1e6, step.asperity_load_N})
          (out += ',') += detail::FormatNumber(v);
        out += "\n";
      }
    }
  return out;
}

std::vector<std::string> WriteRingModelStudy(const std::string& dir, const std::string& problem_name,
                                             const RingModelStudy& study, const RingModelStudyResult& result) {
  if (!result.ok()) throw std::logic_error("WriteRingModelStudy: the study has runs that did not finish");
  // Everything is formatted before the first file is written: a study
  // either writes all its files or none.
  std::vector<std::pair<std::string, std::string>> files;
  for (StudyQuantity q : kStudyQuantities)
    files.emplace_back(dir + "/" + Info(q).file, StudyTableCsv(study, result, q));
  files.emplace_back(dir + "/tables.md", StudyTablesMarkdown(problem_name, study, result));
  files.emplace_back(dir + "/friction_tdc.csv", StudyTdcTracesCsv(study, result));
  // study.json last: its presence says the folder holds a complete study.
  files.emplace_back(dir + "/study.json", RingModelStudyJson(problem_name, study, result));
  // An earlier study's study.json must not stand beside half-replaced tables.
  std::error_code ec;
  std::filesystem::remove(dir + "/study.json", ec);
  std::vector<std::string> paths;
  for (const auto& [path, text] : files) {
    WriteFileAtomically(path, text);
    paths.push_back(path);
  }
  return paths;
}

}  // namespace ringsim::io
