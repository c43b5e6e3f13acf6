// Writers of the UQ outputs (see header).
#include "ringsim/io/uq_writer.hpp"

#include <cmath>
#include <map>
#include <nlohmann/json.hpp>

#include "ringsim/io/atomic_file.hpp"
#include "ringsim/io/design_enum_names.hpp"
#include "ringsim/io/sweep_csv.hpp"
#include "toml_section.hpp"

namespace ringsim::io {
namespace {

using detail::FormatNumber;

// NaN (no ok sample, a constant output) becomes null.
nlohmann::json Num(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }
// A CSV field with its leading comma, built by appending (GCC 12 warns
// -Wrestrict on "lit" + string&&).
void AddCell(std::string* csv, double v) {
  *csv += ',';
  if (std::isfinite(v)) *csv += FormatNumber(v);
}

nlohmann::json Statistic(const inverse::UqStatistic& s) {
  return {{"count", s.count}, {"mean", Num(s.mean)}, {"std", Num(s.std)},
          {"p05", Num(s.p05)},  {"p50", Num(s.p50)},   {"p95", Num(s.p95)}};
}

nlohmann::json Input(const inverse::UqInput& in) {
  const auto& d = in.distribution;
  nlohmann::json j = {{"path", in.path}, {"distribution", std::string(ToString(d.kind))}};
  switch (d.kind) {
    case inverse::DistributionKind::kNormal:
    case inverse::DistributionKind::kLognormal:
      j["mean"] = d.a;
      j["std"] = d.b;
      break;
    case inverse::DistributionKind::kUniform:
      j["lower"] = d.a;
      j["upper"] = d.b;
      break;
    case inverse::DistributionKind::kTriangular:
      j["lower"] = d.a;
      j["mode"] = d.b;
      j["upper"] = d.c;
      break;
  }
  return j;
}

}  // namespace

std::string UqJson(const inverse::UqStudy& study, const inverse::UqDesign& design, const inverse::UqResult& r) {
  nlohmann::json j;
  j["samples"] = design.base_samples;
  j["runs"] = design.runs.size();
  j["failed"] = r.failed;
  j["sampler"] = std::string(ToString(study.options.sampler));
  j["seed"] = study.options.seed;
  j["paths"] = design.paths;
  nlohmann::json inputs = nlohmann::json::array();
  const auto& cal = study.calibrated;
  for (std::size_t i = 0; i < cal.paths.size(); ++i)
    inputs.push_back({{"path", cal.paths[i]},
                      {"distribution", "from_calibration"},
                      {"mean", cal.mean(static_cast<Eigen::Index>(i))},
                      {"std", std::sqrt(cal.covariance(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(i)))}});
  for (const auto& in : study.inputs) inputs.push_back(Input(in));
  j["inputs"] = inputs;
  if (!cal.paths.empty()) j["from_calibration"] = cal.source;
  nlohmann::json outputs = nlohmann::json::object();
  for (std::size_t o = 0; o < r.output_names.size(); ++o) outputs[r.output_names[o]] = Statistic(r.outputs[o]);
  j["outputs"] = outputs;
  if (!r.sobol.empty()) {
    nlohmann::json sobol = nlohmann::json::object();
    for (std::size_t o = 0; o < r.output_names.size(); ++o) {
      nlohmann::json per = nlohmann::json::object();
      for (std::size_t i = 0; i < design.paths.size(); ++i) {
        const auto& s = r.sobol[o][i];
        per[design.paths[i]] = {{"first", Num(s.first)},
                                {"total", Num(s.total)},
                                {"first_ci", {Num(s.first_lo), Num(s.first_hi)}},
                                {"total_ci", {Num(s.total_lo), Num(s.total_hi)}},
                                {"rows", s.used}};
      }
      sobol[r.output_names[o]] = per;
    }
    j["sobol"] = sobol;
    j["bootstrap"] = study.options.bootstrap;
    j["confidence"] = study.options.confidence;
  }
  return j.dump(2) + "\n";
}

std::string UqSamplesCsv(const inverse::UqDesign& design, const std::vector<inverse::SweepOutcome>& outcomes) {
  inverse::SweepStudy rows;
  rows.paths = design.paths;
  rows.points = design.runs;
  std::string csv = SweepCsvHeader(rows);
  for (std::size_t k = 0; k < outcomes.size(); ++k) csv += SweepCsvRow(rows, static_cast<int>(k), outcomes[k]);
  return csv;
}

std::string UqBandsCsv(const inverse::UqResult& r) {
  std::string csv = "crank_deg,friction_p05_N,friction_p50_N,friction_p95_N,h_min_p05_um,h_min_p50_um,h_min_p95_um\n";
  const auto& b = r.bands;
  for (std::size_t s = 0; s < b.crank_deg.size(); ++s) {
    csv += FormatNumber(b.crank_deg[s]);
    for (double v : b.friction_N[s]) AddCell(&csv, v);
    for (double v : b.h_min_um[s]) AddCell(&csv, v);
    csv += "\n";
  }
  return csv;
}

std::string UqConvergenceCsv(const inverse::UqResult& r) {
  std::string csv = "samples,output,count,mean,std,p05,p50,p95\n";
  for (const auto& row : r.convergence)
    for (std::size_t o = 0; o < r.output_names.size(); ++o) {
      const auto& s = row.outputs[o];
      csv += std::to_string(row.samples);
      csv += ',';
      csv += r.output_names[o];
      csv += ',';
      csv += std::to_string(s.count);
      for (double v : {s.mean, s.std, s.p05, s.p50, s.p95}) AddCell(&csv, v);
      csv += "\n";
    }
  return csv;
}

void WriteUqOutputs(const std::string& dir, const inverse::UqStudy& study, const inverse::UqDesign& design,
                    const std::vector<inverse::SweepOutcome>& outcomes, const inverse::UqResult& result) {
  // Render everything first: a failure leaves no partial set of files.
  std::map<std::string, std::string> files;
  files[dir + "/samples.csv"] = UqSamplesCsv(design, outcomes);
  files[dir + "/bands.csv"] = UqBandsCsv(result);
  files[dir + "/convergence.csv"] = UqConvergenceCsv(result);
  files[dir + "/uq.json"] = UqJson(study, design, result);
  for (const auto& [path, contents] : files) WriteFileAtomically(path, contents);
}

}  // namespace ringsim::io
