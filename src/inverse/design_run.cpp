// A design study end to end (see header).
#include "ringsim/inverse/design_run.hpp"

#include <any>
#include <cmath>
#include <memory>

#include "ringsim/common/input_error.hpp"

namespace ringsim::inverse {

DesignResult RunDesignStudy(const DesignProblem& problem, const DesignProgress& progress) {
  DesignRunHooks hooks;
  hooks.progress = progress;
  return RunDesignStudy(problem, hooks);
}

DesignResult RunDesignStudy(const DesignProblem& problem, const DesignRunHooks& hooks) {
  const ParameterSet& params = problem.parameters();
  const OptimiserOptions& options = problem.study().options.optimiser;
  DesignResult out;
  out.algorithm = options.algorithm;
  if (options.algorithm.rfind("G", 0) == 0 || options.algorithm.find("AUGLAG") != std::string::npos)
    out.algorithm += " + " + options.local_algorithm;

  out.baseline = problem.Evaluate(params.initial_values(), true);
  if (out.baseline.failed)
    throw SolverError("the baseline design cannot be simulated: " + out.baseline.failure);
  // NLopt sees f / f_baseline: order 1, so ftol and COBYLA's merit function
  // weigh objective and normalised constraints alike.
  out.objective_scale = std::abs(out.baseline.objective) > 0.0 ? std::abs(out.baseline.objective) : 1.0;

  BoxProblem box;
  for (std::size_t i = 0; i < params.size(); ++i) {
    box.lower.push_back(params.InternalLower(i));
    box.upper.push_back(params.InternalUpper(i));
  }
  box.start = params.ToInternal(params.initial_values());
  box.constraints = problem.constraints().size();
  // Each call returns its evaluation as the payload (no shared state: the
  // finite-difference neighbours may be evaluated on several threads).
  using Shared = std::shared_ptr<const DesignEvaluation>;
  // The model's values of an evaluation, computed or replayed alike.
  auto values_of = [&](std::shared_ptr<const DesignEvaluation> e) {
    ModelValues v;
    v.failed = e->failed;
    v.failure = e->failure;
    v.objective = e->objective / out.objective_scale;
    v.constraints = e->g;
    v.payload = Shared(std::move(e));
    return v;
  };
  box.model = [&](const std::vector<double>& x) {
    return values_of(std::make_shared<const DesignEvaluation>(problem.Evaluate(params.FromInternal(x))));
  };
  if (hooks.recorded)
    box.recorded = [&](int index, const std::vector<double>& x, ModelValues* v, double* seconds) {
      auto e = std::make_shared<DesignEvaluation>();
      if (!hooks.recorded(index, x, e.get(), seconds)) return false;
      *v = values_of(std::move(e));
      return true;
    };
  box.stop_requested = hooks.stop_requested;
  out.summary = Minimise(box, options, [&](const EvaluationRecord& r) {
    out.history.push_back(DesignHistoryRow{r, *std::any_cast<const Shared&>(r.values.payload)});
    out.history.back().record.values.payload.reset();
    if (!r.replayed && hooks.on_computed) hooks.on_computed(out.history.back());
    if (hooks.progress) hooks.progress(out.history.back());
  });
  out.optimum = problem.Evaluate(params.FromInternal(out.summary.best_x), true);
  return out;
}

}  // namespace ringsim::inverse
