// Fit statistics of a calibration (see header). The covariance is
// (JᵀJ)⁻¹ at the solution, J the Jacobian of the σ-normalised residuals:
// exact for a linear model with Gaussian errors of the given σ, the usual
// first-order estimate otherwise. Without σ the residuals are in N and the
// covariance is scaled by s² = Σr²/(m − p), the residual variance.
#include "fit_statistics.hpp"

#include <Eigen/SVD>

#include <algorithm>
#include <cmath>
#include <sstream>

namespace ringsim::inverse::detail {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::string Short(double v) {
  std::ostringstream s;
  s.precision(3);
  s << v;
  return s.str();
}

bool AtBound(double value, double bound) {
  return std::isfinite(bound) && std::abs(value - bound) <= 1e-6 * std::max(1.0, std::abs(bound));
}

// The dense Jacobian of every residual (loss applied) in `blocks` order.
Eigen::MatrixXd DenseJacobian(ceres::Problem* problem, const std::vector<double*>& blocks) {
  ceres::Problem::EvaluateOptions eval;
  eval.parameter_blocks = blocks;
  eval.apply_loss_function = true;
  eval.num_threads = 1;
  ceres::CRSMatrix crs;
  double cost = 0.0;
  if (!problem->Evaluate(eval, &cost, nullptr, nullptr, &crs)) return {};
  Eigen::MatrixXd j = Eigen::MatrixXd::Zero(crs.num_rows, crs.num_cols);
  for (int r = 0; r < crs.num_rows; ++r)
    for (int i = crs.rows[r]; i < crs.rows[r + 1]; ++i) j(r, crs.cols[i]) = crs.values[i];
  return j;
}

}  // namespace

void FitStatistics(const ParameterSet& parameters, const std::vector<CalibrationTrace>& traces,
                   const CalibrationOptions& options, ceres::Problem* problem,
                   const std::vector<double*>& blocks, FrictionModel* model,
                   const std::vector<double>& x, const std::vector<std::vector<double>>& nuisance,
                   CalibrationResult* result) {
  const std::size_t n = parameters.size();
  if (!model->Ensure(x.data(), true))
    result->warnings.push_back("the model failed at the solution: " + model->last_failure());

  // Estimates: the free parameters, then each trace's nuisances.
  for (std::size_t k = 0; k < n; ++k) {
    ParameterEstimate e;
    e.name = parameters[k].path;
    e.initial = parameters[k].initial;
    e.value = parameters.FromInternal(k, x[k]);
    e.lower = parameters[k].lower;
    e.upper = parameters[k].upper;
    e.at_bound = AtBound(e.value, e.lower) || AtBound(e.value, e.upper);
    result->parameters.push_back(e);
    result->fitted_values.push_back(e.value);
  }
  std::vector<double> value_per_internal;
  for (std::size_t k = 0; k < n; ++k) value_per_internal.push_back(parameters.ValuePerInternal(k, x[k]));
  for (std::size_t t = 0; t < traces.size(); ++t) {
    std::size_t i = 0;
    if (traces[t].fit_phase) {
      ParameterEstimate e;
      e.name = traces[t].name + ".phase_deg";
      e.initial = 0.0;
      e.value = nuisance[t][i++];
      e.lower = -traces[t].phase_limit_deg;
      e.upper = traces[t].phase_limit_deg;
      e.at_bound = AtBound(e.value, e.lower) || AtBound(e.value, e.upper);
      e.nuisance = true;
      result->parameters.push_back(e);
      value_per_internal.push_back(1.0);
    }
    if (traces[t].fit_offset) {
      ParameterEstimate e;
      e.name = traces[t].name + ".friction_offset_N";
      e.initial = 0.0;
      e.value = nuisance[t][i++];
      e.nuisance = true;
      result->parameters.push_back(e);
      value_per_internal.push_back(1.0);
    }
  }
  const std::size_t p = result->parameters.size();

  // Fits: model (with the trace's phase and offset) against the measurement.
  double sum_r2_N = 0.0, sum_normalised = 0.0;
  bool unweighted = false;
  int m = 0;
  for (std::size_t t = 0; t < traces.size(); ++t) {
    const CalibrationTrace& trace = traces[t];
    const double phase = trace.fit_phase ? nuisance[t][0] : 0.0;
    const double offset = trace.fit_offset ? nuisance[t].back() : 0.0;
    unweighted = unweighted || trace.unweighted();
    TraceFit fit;
    fit.name = trace.name;
    double trace_r2 = 0.0;
    for (std::size_t j = 0; j < trace.measured.crank_deg.size(); ++j) {
      const double angle = trace.measured.crank_deg[j];
      const double model_N = model->friction(t).At(angle + phase) + offset;
      const double sigma = trace.SigmaOf(j);
      const double r = model_N - trace.measured.friction_N[j];
      fit.crank_deg.push_back(angle);
      fit.measured_N.push_back(trace.measured.friction_N[j]);
      fit.model_N.push_back(model_N);
      fit.sigma_N.push_back(sigma);
      fit.residual_N.push_back(r);
      trace_r2 += r * r;
      sum_normalised += (r / sigma) * (r / sigma);
      ++m;
    }
    sum_r2_N += trace_r2;
    fit.rms_residual_N = std::sqrt(trace_r2 / static_cast<double>(fit.crank_deg.size()));
    result->fits.push_back(std::move(fit));
  }
  result->residuals = m;
  result->rms_residual_N = std::sqrt(sum_r2_N / m);
  const int dof = m - static_cast<int>(p);
  result->residual_variance = dof > 0 ? sum_normalised / dof : kNaN;
  result->covariance_scaled = unweighted;
  if (dof <= 0)
    result->warnings.push_back("only " + std::to_string(m) + " samples for " + std::to_string(p) +
                               " parameters: no residual degrees of freedom, no standard errors");

  // Identifiability: singular values of the column-normalised Jacobian. A
  // tiny one means a direction of parameter space the data do not see.
  const Eigen::MatrixXd jac = DenseJacobian(problem, blocks);
  std::vector<bool> identifiable(p, true);
  if (jac.cols() == static_cast<Eigen::Index>(p) && jac.rows() > 0) {
    Eigen::MatrixXd scaled = jac;
    for (Eigen::Index c = 0; c < scaled.cols(); ++c) {
      const double norm = scaled.col(c).norm();
      if (norm > 0.0) scaled.col(c) /= norm;
    }
    Eigen::JacobiSVD<Eigen::MatrixXd> svd(scaled, Eigen::ComputeThinV);
    const Eigen::VectorXd s = svd.singularValues();
    for (Eigen::Index i = 0; i < s.size(); ++i) result->singular_values.push_back(s(i));
    const double s_max = s.size() > 0 ? s(0) : 0.0;
    for (Eigen::Index c = 0; c < scaled.cols(); ++c)
      if (!(jac.col(c).norm() > 0.0)) {
        identifiable[c] = false;
        result->warnings.push_back(result->parameters[c].name +
                                   " does not change the model at all: it cannot be fitted from these traces");
      }
    for (Eigen::Index i = 0; i < s.size(); ++i) {
      if (s(i) >= options.identifiability_threshold * s_max) continue;
      std::string names;
      for (Eigen::Index c = 0; c < svd.matrixV().rows(); ++c)
        if (std::abs(svd.matrixV()(c, i)) > 0.2) {
          identifiable[c] = false;
          names += (names.empty() ? "" : ", ") + result->parameters[c].name;
        }
      result->warnings.push_back("not identifiable from these traces: " + names +
                                 " move together without changing the fit (singular value " +
                                 Short(s(i) / s_max) + " of the largest); fix one, add a prior, or add "
                                 "traces that separate them");
    }
  }

  // Covariance from Ceres (pseudo-inverse through the SVD of JᵀJ).
  result->covariance = Eigen::MatrixXd::Constant(p, p, kNaN);
  result->correlation = Eigen::MatrixXd::Constant(p, p, kNaN);
  ceres::Covariance::Options cov_options;
  cov_options.algorithm_type = ceres::DENSE_SVD;
  cov_options.null_space_rank = -1;
  cov_options.apply_loss_function = true;
  ceres::Covariance covariance(cov_options);
  std::vector<const double*> const_blocks(blocks.begin(), blocks.end());
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> internal(p, p);
  if (dof > 0 && covariance.Compute(const_blocks, problem) &&
      covariance.GetCovarianceMatrix(const_blocks, internal.data())) {
    const double scale = unweighted ? result->residual_variance : 1.0;
    for (std::size_t a = 0; a < p; ++a)
      for (std::size_t b = 0; b < p; ++b)
        result->covariance(a, b) = scale * internal(a, b) * value_per_internal[a] * value_per_internal[b];
    // Poorly determined: a 1-σ band wider than max_relative_std_error of the
    // value (free parameters only; a nuisance offset may well be near 0).
    std::string loose;
    for (std::size_t a = 0; a < n; ++a) {
      const double se = std::sqrt(result->covariance(a, a));
      const double v = std::abs(result->parameters[a].value);
      if (identifiable[a] && v > 0.0 && se > options.max_relative_std_error * v) {
        identifiable[a] = false;
        loose += (loose.empty() ? "" : ", ") + result->parameters[a].name + " (±" +
                 Short(100.0 * se / v) + " %)";
      }
    }
    if (!loose.empty())
      result->warnings.push_back("not identifiable from these traces: " + loose +
                                 ": the data do not pin them down; fix them, add priors, or add "
                                 "traces that constrain them");
    for (std::size_t a = 0; a < p; ++a) {
      if (!identifiable[a]) continue;
      result->parameters[a].std_error = std::sqrt(result->covariance(a, a));
      for (std::size_t b = 0; b < p; ++b)
        if (identifiable[b])
          result->correlation(a, b) =
              result->covariance(a, b) / std::sqrt(result->covariance(a, a) * result->covariance(b, b));
    }
  } else if (dof > 0) {
    result->warnings.push_back("ceres::Covariance could not compute the covariance at the solution");
  }
  for (std::size_t a = 0; a < p; ++a) {
    result->parameters[a].identifiable = identifiable[a];
    if (result->parameters[a].at_bound)
      result->warnings.push_back(result->parameters[a].name + " ended at a bound (" +
                                 Short(result->parameters[a].value) +
                                 "): its standard error assumes the bound is not active");
    for (std::size_t b = a + 1; b < p; ++b)
      if (std::abs(result->correlation(a, b)) > options.correlation_warning)
        result->warnings.push_back(result->parameters[a].name + " and " + result->parameters[b].name +
                                   " are strongly correlated (" + Short(result->correlation(a, b)) +
                                   "): the data pin down a combination better than each");
  }
}

}  // namespace ringsim::inverse::detail
