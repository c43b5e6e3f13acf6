// Calibrate: the Ceres problem of the calibration (calibration.hpp), its
// solution, and the fit statistics (fit_statistics.hpp).
#include "ringsim/inverse/calibration.hpp"

#include <ceres/ceres.h>

#include <chrono>
#include <cmath>
#include <memory>

#include "fit_statistics.hpp"
#include "friction_model.hpp"
#include "ringsim/common/input_error.hpp"
#include "ringsim/common/interrupted.hpp"
#include "ringsim/common/validation.hpp"

namespace ringsim::inverse {
namespace {

using detail::FrictionModel;

// Indices of a trace's nuisances in its parameter block (−1 = not fitted).
struct Nuisance {
  int phase = -1;
  int offset = -1;
  int size() const { return (phase >= 0) + (offset >= 0); }
};

Nuisance NuisanceOf(const CalibrationTrace& t) {
  Nuisance n;
  if (t.fit_phase) n.phase = 0;
  if (t.fit_offset) n.offset = t.fit_phase ? 1 : 0;
  return n;
}

// The slope of a piecewise-linear trace at θ, as the secant over one crank
// step: continuous in θ, so Ceres sees a smooth phase derivative.
double Slope(const CrankTrace& f, double crank_deg) {
  const auto& a = f.crank_deg();
  const double half = 0.5 * (a.size() > 1 ? a[1] - a[0] : 1.0);
  return (f.At(crank_deg + half) - f.At(crank_deg - half)) / (2.0 * half);
}

// One measured sample: r = (f(θ + φ) + c − y)/σ (calibration.hpp).
class SampleResidual final : public ceres::CostFunction {
 public:
  SampleResidual(FrictionModel* model, std::size_t trace, Nuisance nuisance, double crank_deg,
                 double measured_N, double sigma_N, int parameters)
      : model_(model), trace_(trace), nuisance_(nuisance), crank_deg_(crank_deg),
        measured_N_(measured_N), sigma_N_(sigma_N), n_(parameters) {
    set_num_residuals(1);
    mutable_parameter_block_sizes()->push_back(parameters);
    if (nuisance.size() > 0) mutable_parameter_block_sizes()->push_back(nuisance.size());
  }

  bool Evaluate(double const* const* p, double* residuals, double** jacobians) const override {
    const bool want = jacobians != nullptr && jacobians[0] != nullptr;
    if (!model_->Ensure(p[0], want)) return false;
    const double phase = nuisance_.phase >= 0 ? p[1][nuisance_.phase] : 0.0;
    const double offset = nuisance_.offset >= 0 ? p[1][nuisance_.offset] : 0.0;
    const double angle = crank_deg_ + phase;
    const CrankTrace& f = model_->friction(trace_);
    residuals[0] = (f.At(angle) + offset - measured_N_) / sigma_N_;
    if (jacobians == nullptr) return true;
    if (jacobians[0] != nullptr)
      for (int k = 0; k < n_; ++k)
        jacobians[0][k] = model_->derivative(trace_, static_cast<std::size_t>(k)).At(angle) / sigma_N_;
    if (nuisance_.size() > 0 && jacobians[1] != nullptr) {
      if (nuisance_.phase >= 0) jacobians[1][nuisance_.phase] = Slope(f, angle) / sigma_N_;
      if (nuisance_.offset >= 0) jacobians[1][nuisance_.offset] = 1.0 / sigma_N_;
    }
    return std::isfinite(residuals[0]);
  }

 private:
  FrictionModel* model_;
  std::size_t trace_;
  Nuisance nuisance_;
  double crank_deg_, measured_N_, sigma_N_;
  int n_;
};

// A Gaussian prior on parameter k, in its file units: r = (v(x_k) − μ)/σ_p.
class PriorResidual final : public ceres::CostFunction {
 public:
  PriorResidual(const ParameterSet& set, std::size_t k) : set_(set), k_(k) {
    set_num_residuals(1);
    mutable_parameter_block_sizes()->push_back(static_cast<int>(set.size()));
  }
  bool Evaluate(double const* const* p, double* residuals, double** jacobians) const override {
    const GaussianPrior& prior = *set_[k_].prior;
    const double x = p[0][k_];
    residuals[0] = (set_.FromInternal(k_, x) - prior.mean) / prior.sigma;
    if (jacobians != nullptr && jacobians[0] != nullptr)
      for (std::size_t i = 0; i < set_.size(); ++i)
        jacobians[0][i] = i == k_ ? set_.ValuePerInternal(k_, x) / prior.sigma : 0.0;
    return true;
  }

 private:
  const ParameterSet& set_;
  std::size_t k_;
};

class LogCallback final : public ceres::IterationCallback {
 public:
  LogCallback(const FrictionModel& model, std::vector<CalibrationIteration>* log,
              const CalibrationCallbacks& callbacks)
      : model_(model), log_(log), callbacks_(callbacks) {}
  ceres::CallbackReturnType operator()(const ceres::IterationSummary& s) override {
    CalibrationIteration it;
    it.iteration = s.iteration;
    it.cost = s.cost;
    it.cost_change = s.cost_change;
    it.gradient_max_norm = s.gradient_max_norm;
    it.step_norm = s.step_norm;
    it.trust_region_radius = s.trust_region_radius;
    it.step_accepted = s.step_is_successful;
    it.model_evaluations = model_.evaluations();
    it.wall_time_s = s.cumulative_time_in_seconds;
    log_->push_back(it);
    if (callbacks_.on_iteration) callbacks_.on_iteration(it);
    // A stop request ends the fit between iterations: failing an evaluation
    // instead would make Ceres shrink its step and log an error.
    if (callbacks_.stop_requested && callbacks_.stop_requested()) {
      stopped_ = true;
      return ceres::SOLVER_ABORT;
    }
    return ceres::SOLVER_CONTINUE;
  }
  bool stopped() const { return stopped_; }

 private:
  const FrictionModel& model_;
  std::vector<CalibrationIteration>* log_;
  const CalibrationCallbacks& callbacks_;
  bool stopped_ = false;
};

std::unique_ptr<ceres::LossFunction> MakeLoss(const CalibrationOptions& o) {
  switch (o.loss) {
    case RobustLoss::kNone: return nullptr;
    case RobustLoss::kHuber: return std::make_unique<ceres::HuberLoss>(o.loss_scale);
    case RobustLoss::kCauchy: return std::make_unique<ceres::CauchyLoss>(o.loss_scale);
    case RobustLoss::kSoftL1: return std::make_unique<ceres::SoftLOneLoss>(o.loss_scale);
  }
  return nullptr;
}

}  // namespace

bool CalibrationOptions::IsValid(std::string* why) const {
  using validation::RejectField;
  if (!(loss_scale > 0.0)) return RejectField(why, "loss_scale", loss_scale, "must be > 0");
  if (max_iterations < 1) return RejectField(why, "max_iterations", max_iterations, "must be >= 1");
  if (!(function_tolerance > 0.0))
    return RejectField(why, "function_tolerance", function_tolerance, "must be > 0");
  if (!(gradient_tolerance > 0.0))
    return RejectField(why, "gradient_tolerance", gradient_tolerance, "must be > 0");
  if (!(parameter_tolerance > 0.0))
    return RejectField(why, "parameter_tolerance", parameter_tolerance, "must be > 0");
  if (!(difference_step > 0.0 && difference_step < 0.1))
    return RejectField(why, "difference_step", difference_step, "must be in (0, 0.1)");
  if (threads < 0) return RejectField(why, "threads", threads, "must be >= 0 (0 = all cores)");
  if (!(inner_load_tolerance > 0.0 && inner_load_tolerance < 1e-3))
    return RejectField(why, "inner_load_tolerance", inner_load_tolerance, "must be in (0, 1e-3)");
  if (!(identifiability_threshold > 0.0 && identifiability_threshold < 1.0))
    return RejectField(why, "identifiability_threshold", identifiability_threshold, "must be in (0, 1)");
  if (!(max_relative_std_error > 0.0))
    return RejectField(why, "max_relative_std_error", max_relative_std_error, "must be > 0");
  if (!(correlation_warning > 0.0 && correlation_warning < 1.0))
    return RejectField(why, "correlation_warning", correlation_warning, "must be in (0, 1)");
  return true;
}

CalibrationResult Calibrate(const ParameterSet& parameters, const std::vector<CalibrationTrace>& traces,
                            const CalibrationOptions& options, const CalibrationCallbacks& callbacks) {
  const auto start = std::chrono::steady_clock::now();
  std::string why;
  if (!options.IsValid(&why)) throw InputError("", 0, "calibration", why);
  if (traces.empty()) throw InputError("", 0, "calibration", "no traces to fit");
  if (parameters.size() == 0) throw InputError("", 0, "calibration", "no free parameters");

  FrictionModel model(parameters, traces, options, &callbacks);
  const int n = static_cast<int>(parameters.size());
  std::vector<double> x = parameters.ToInternal(parameters.initial_values());
  std::vector<std::vector<double>> nuisance(traces.size());
  for (std::size_t t = 0; t < traces.size(); ++t) nuisance[t].assign(NuisanceOf(traces[t]).size(), 0.0);

  ceres::Problem::Options problem_options;
  problem_options.loss_function_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
  ceres::Problem problem(problem_options);
  const std::unique_ptr<ceres::LossFunction> loss = MakeLoss(options);
  std::vector<double*> blocks{x.data()};
  for (std::size_t t = 0; t < traces.size(); ++t) {
    const CalibrationTrace& trace = traces[t];
    const Nuisance nu = NuisanceOf(trace);
    for (std::size_t j = 0; j < trace.measured.crank_deg.size(); ++j) {
      auto* cost = new SampleResidual(&model, t, nu, trace.measured.crank_deg[j],
                                      trace.measured.friction_N[j], trace.SigmaOf(j), n);
      if (nu.size() > 0)
        problem.AddResidualBlock(cost, loss.get(), x.data(), nuisance[t].data());
      else
        problem.AddResidualBlock(cost, loss.get(), x.data());
    }
    if (nu.size() > 0) {
      blocks.push_back(nuisance[t].data());
      if (nu.phase >= 0) {
        problem.SetParameterLowerBound(nuisance[t].data(), nu.phase, -trace.phase_limit_deg);
        problem.SetParameterUpperBound(nuisance[t].data(), nu.phase, trace.phase_limit_deg);
      }
    }
  }
  for (std::size_t k = 0; k < parameters.size(); ++k) {
    if (parameters[k].prior) problem.AddResidualBlock(new PriorResidual(parameters, k), nullptr, x.data());
    const double lo = parameters.InternalLower(k), hi = parameters.InternalUpper(k);
    if (std::isfinite(lo)) problem.SetParameterLowerBound(x.data(), static_cast<int>(k), lo);
    if (std::isfinite(hi)) problem.SetParameterUpperBound(x.data(), static_cast<int>(k), hi);
  }

  CalibrationResult result;
  LogCallback log(model, &result.log, callbacks);
  ceres::Solver::Options solver;
  solver.minimizer_type = ceres::TRUST_REGION;
  solver.trust_region_strategy_type = options.trust_region == TrustRegion::kDogleg
                                          ? ceres::DOGLEG
                                          : ceres::LEVENBERG_MARQUARDT;
  solver.linear_solver_type = ceres::DENSE_QR;
  solver.max_num_iterations = options.max_iterations;
  solver.function_tolerance = options.function_tolerance;
  solver.gradient_tolerance = options.gradient_tolerance;
  solver.parameter_tolerance = options.parameter_tolerance;
  solver.num_threads = 1;  // the model batches run in parallel instead (FrictionModel)
  // With bounds, Ceres polishes each step by a projected line search that
  // asks for gradients (a full finite-difference batch) at every trial
  // point; without it a rejected step costs one simulation per trace.
  solver.max_num_line_search_step_size_iterations = 0;
  solver.logging_type = ceres::SILENT;
  solver.callbacks.push_back(&log);
  ceres::Solver::Summary summary;
  ceres::Solve(solver, &problem, &summary);
  // A stop request: the batches run so far are with the caller (on_simulated);
  // nothing of this unfinished fit is returned. (A fit that ended anyway
  // goes on: its statistics need at most one more batch.)
  if (log.stopped()) throw Interrupted(model.evaluations());
  if (summary.termination_type == ceres::FAILURE && summary.iterations.empty())
    throw SolverError("calibration: the model cannot be evaluated at the starting point: " +
                      (model.last_failure().empty() ? summary.message : model.last_failure()));

  result.summary.termination = ceres::TerminationTypeToString(summary.termination_type);
  result.summary.message = summary.message;
  result.summary.usable = summary.IsSolutionUsable();
  result.summary.iterations = static_cast<int>(summary.iterations.size()) - 1;  // iteration 0 is the start
  result.summary.cost_initial = summary.initial_cost;
  result.summary.cost_final = summary.final_cost;

  detail::FitStatistics(parameters, traces, options, &problem, blocks, &model, x, nuisance, &result);

  result.summary.model_evaluations = model.evaluations();
  result.summary.failed_evaluations = model.failures();
  result.summary.model_time_s = model.model_time_s();
  result.summary.threads = model.threads();
  result.summary.wall_time_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

}  // namespace ringsim::inverse
