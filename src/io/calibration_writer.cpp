// Writers of the calibration outputs (see header).
#include "ringsim/io/calibration_writer.hpp"

#include <cmath>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "ringsim/io/atomic_file.hpp"
#include "ringsim/io/design_enum_names.hpp"
#include "ringsim/io/optimisation_writer.hpp"
#include "toml_section.hpp"

namespace ringsim::io {
namespace {

using detail::FormatNumber;

// NaN and ±inf (an unbounded side, an unidentifiable error) become null.
nlohmann::json Num(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

nlohmann::json Matrix(const Eigen::MatrixXd& m) {
  nlohmann::json rows = nlohmann::json::array();
  for (Eigen::Index i = 0; i < m.rows(); ++i) {
    nlohmann::json row = nlohmann::json::array();
    for (Eigen::Index j = 0; j < m.cols(); ++j) row.push_back(Num(m(i, j)));
    rows.push_back(row);
  }
  return rows;
}

}  // namespace

std::string CalibrationJson(const CalibrationSetup& setup, const inverse::CalibrationResult& r) {
  nlohmann::json j;
  nlohmann::json params = nlohmann::json::object();
  nlohmann::json order = nlohmann::json::array();
  for (const auto& e : r.parameters) {
    params[e.name] = {{"initial", e.initial},     {"value", e.value},
                      {"std_error", Num(e.std_error)}, {"lower", Num(e.lower)},
                      {"upper", Num(e.upper)},     {"at_bound", e.at_bound},
                      {"identifiable", e.identifiable}, {"nuisance", e.nuisance}};
    order.push_back(e.name);
  }
  j["parameters"] = params;
  j["parameter_order"] = order;
  j["correlation"] = Matrix(r.correlation);
  j["covariance"] = Matrix(r.covariance);
  j["covariance_scaled"] = r.covariance_scaled;
  j["residual_variance"] = Num(r.residual_variance);
  j["singular_values"] = r.singular_values;
  j["warnings"] = r.warnings;
  j["rms_residual_N"] = r.rms_residual_N;
  j["samples"] = r.residuals;
  nlohmann::json traces = nlohmann::json::object();
  for (std::size_t t = 0; t < r.fits.size(); ++t)
    traces[r.fits[t].name] = {{"file", setup.traces[t].measured.source_file},
                              {"samples", r.fits[t].crank_deg.size()},
                              {"rms_residual_N", r.fits[t].rms_residual_N}};
  j["traces"] = traces;
  const auto& s = r.summary;
  j["cost_initial"] = s.cost_initial;
  j["cost_final"] = s.cost_final;
  j["termination"] = s.termination;
  j["message"] = s.message;
  j["usable"] = s.usable;
  j["iterations"] = s.iterations;
  j["model_evaluations"] = s.model_evaluations;
  j["failed_evaluations"] = s.failed_evaluations;
  j["wall_time_s"] = s.wall_time_s;
  j["model_time_s"] = s.model_time_s;
  j["threads"] = s.threads;
  j["loss"] = std::string(ToString(setup.options.loss));
  nlohmann::json log = nlohmann::json::array();
  for (const auto& it : r.log)
    log.push_back({{"iteration", it.iteration},
                   {"cost", it.cost},
                   {"gradient_max_norm", it.gradient_max_norm},
                   {"step_norm", it.step_norm},
                   {"trust_region_radius", it.trust_region_radius},
                   {"step_accepted", it.step_accepted},
                   {"model_evaluations", it.model_evaluations},
                   {"wall_time_s", it.wall_time_s}});
  j["iteration_log"] = log;
  return j.dump(2) + "\n";
}

std::string FitCsv(const inverse::TraceFit& fit) {
  std::ostringstream out;
  out << "crank_deg,measured_N,model_N,residual_N,sigma_N\n";
  for (std::size_t i = 0; i < fit.crank_deg.size(); ++i)
    out << FormatNumber(fit.crank_deg[i]) << ',' << FormatNumber(fit.measured_N[i]) << ','
        << FormatNumber(fit.model_N[i]) << ',' << FormatNumber(fit.residual_N[i]) << ','
        << FormatNumber(fit.sigma_N[i]) << '\n';
  return out.str();
}

void WriteCalibrationOutputs(const std::string& dir, const ProblemDocument& document,
                             const CalibrationSetup& setup, const inverse::CalibrationResult& result) {
  // Render everything first: a failure leaves no partial set of files.
  std::map<std::string, std::string> files;
  files[dir + "/calibration.json"] = CalibrationJson(setup, result);
  for (const auto& fit : result.fits) files[dir + "/fit_" + PointFileStem(fit.name) + ".csv"] = FitCsv(fit);
  // Relative data and measurement paths rewritten for DIR (TextFor), so the
  // file runs from there as it did from its own folder.
  files[dir + "/calibrated.toml"] = setup.parameters.Apply(document, result.fitted_values).TextFor(dir);
  for (const auto& [path, contents] : files) WriteFileAtomically(path, contents);
}

}  // namespace ringsim::io
