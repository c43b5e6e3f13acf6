// Writers of the optimisation outputs (see header).
#include "ringsim/io/optimisation_writer.hpp"

#include <cctype>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "ringsim/io/atomic_file.hpp"
#include "ringsim/io/result_writer.hpp"
#include "toml_section.hpp"

namespace ringsim::io {
namespace {

using detail::FormatNumber;
using inverse::DesignEvaluation;

nlohmann::json Design(const inverse::DesignProblem& p, const std::vector<double>& values) {
  nlohmann::json j = nlohmann::json::object();
  for (std::size_t i = 0; i < p.parameters().size(); ++i) j[p.parameters()[i].path] = values[i];
  return j;
}

nlohmann::json Metrics(const inverse::PointMetrics& m) {
  return {{"mean_power_W", m.mean_power_W},
          {"fmep_Pa", m.fmep_Pa},
          {"h_min_um", m.h_min_um},
          {"asperity_load_max_N", m.asperity_load_max_N},
          {"oil_flow_max_g_s", m.oil_flow_max_g_s},
          {"oil_flow_mean_g_s", m.oil_flow_mean_g_s},
          {"tangential_tension_N", m.tangential_tension_N}};
}

}  // namespace

std::string PointFileStem(const std::string& name) {
  std::string out;
  for (char c : name)
    out += (std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_') ? c : '_';
  return out;
}

std::string HistoryCsv(const inverse::DesignProblem& problem, const inverse::DesignResult& result) {
  std::ostringstream out;
  out << "evaluation,start,stage,gradient";
  for (const auto& name : problem.parameters().names()) out << ',' << name;
  out << ",objective_" << inverse::Unit(problem.study().options.objective);
  for (const auto& c : problem.constraints()) out << ',' << c.name;
  out << ",worst_constraint,feasible,failed,seconds\n";
  for (const auto& row : result.history) {
    const auto& r = row.record;
    const DesignEvaluation& e = row.evaluation;
    out << r.index << ',' << r.start << ',' << r.stage << ',' << (r.gradient ? 1 : 0);
    for (double v : e.design) out << ',' << FormatNumber(v);
    out << ',' << (e.failed ? "nan" : FormatNumber(e.objective));
    for (double v : e.constraint_values) out << ',' << FormatNumber(v);
    out << ',' << FormatNumber(r.worst_constraint) << ',' << (r.feasible ? 1 : 0) << ','
        << (e.failed ? 1 : 0) << ',' << FormatNumber(r.seconds) << '\n';
  }
  return out.str();
}

std::string OptimisationJson(const inverse::DesignProblem& problem,
                             const inverse::DesignResult& result) {
  const auto& study = problem.study();
  const DesignEvaluation& b = result.baseline;
  const DesignEvaluation& o = result.optimum;
  nlohmann::json j;
  j["problem"] = problem.document().file_label();
  j["algorithm"] = result.algorithm;
  j["objective"] = inverse::ToString(study.options.objective);
  j["design"] = Design(problem, o.design);
  j["baseline_design"] = Design(problem, b.design);
  j["objective_W"] = o.weighted_power_W;
  j["baseline_objective_W"] = b.weighted_power_W;
  j["objective_value"] = o.objective;
  j["baseline_objective_value"] = b.objective;
  j["improvement_percent"] = b.objective != 0.0 ? 100.0 * (b.objective - o.objective) / b.objective : 0.0;
  j["feasible"] = o.feasible;
  j["baseline_feasible"] = b.feasible;
  nlohmann::json cons = nlohmann::json::object();
  for (std::size_t i = 0; i < problem.constraints().size(); ++i) {
    const auto& c = problem.constraints()[i];
    const double v = o.constraint_values[i];
    cons[c.name] = {{"quantity", inverse::ToString(c.quantity)},
                    {"bound", c.bound == inverse::BoundKind::kMin ? "min" : "max"},
                    {"value", v},
                    {"limit", c.limit},
                    {"satisfied", c.bound == inverse::BoundKind::kMin ? v >= c.limit : v <= c.limit},
                    {"baseline_value", b.constraint_values[i]}};
  }
  j["constraints"] = cons;
  nlohmann::json points = nlohmann::json::object();
  for (std::size_t k = 0; k < study.points.size(); ++k)
    points[study.points[k].name] = {{"weight", study.points[k].weight},
                                    {"baseline", Metrics(b.points[k])},
                                    {"optimum", Metrics(o.points[k])},
                                    {"baseline_cycle", "baseline_" + PointFileStem(study.points[k].name) + ".csv"},
                                    {"optimum_cycle", "optimum_" + PointFileStem(study.points[k].name) + ".csv"}};
  j["operating_points"] = points;
  const auto& s = result.summary;
  j["termination"] = inverse::ToString(s.termination);
  j["message"] = s.message;
  j["evaluations"] = s.evaluations;
  j["failed_evaluations"] = s.failed_evaluations;
  j["runs"] = s.runs;
  j["best_evaluation"] = s.best_index;
  j["wall_time_s"] = s.wall_time_s;
  j["model_time_s"] = s.model_time_s;
  j["film_aggregate"] = problem.uses_ks() ? "ks" : "min";
  return j.dump(2) + "\n";
}

void WriteOptimisationOutputs(const std::string& dir, const inverse::DesignProblem& problem,
                              const inverse::DesignResult& result) {
  // Render everything before writing anything (a failure leaves no partial set).
  std::map<std::string, std::string> files;
  // Relative CSV paths rebased onto dir: `ringsim simulate DIR/optimum.toml`
  // reads the same data files from any output folder.
  files["optimum.toml"] = problem.DesignDocument(result.optimum.design).TextFor(dir);
  files["history.csv"] = HistoryCsv(problem, result);
  files["optimisation.json"] = OptimisationJson(problem, result);
  const auto& points = problem.study().points;
  for (std::size_t k = 0; k < points.size(); ++k) {
    const std::string stem = PointFileStem(points[k].name);
    files["baseline_" + stem + ".csv"] = CycleCsv(result.baseline.points[k].result);
    files["optimum_" + stem + ".csv"] = CycleCsv(result.optimum.points[k].result);
  }
  for (const auto& [name, text] : files) WriteFileAtomically(dir + "/" + name, text);
}

}  // namespace ringsim::io
