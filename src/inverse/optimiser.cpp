// The NLopt wrapper (see header): box scaling, finite-difference gradients,
// stages (global → polish, AUGLAG), multi-start, best-point bookkeeping and
// the mapping of NLopt's exceptions to a termination and a message.
#include "ringsim/inverse/optimiser.hpp"

#include <nlopt.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <exception>
#include <limits>
#include <random>
#include <stdexcept>

#include "parallel_for.hpp"
#include "ringsim/common/interrupted.hpp"
#include "ringsim/common/validation.hpp"

namespace ringsim::inverse {
namespace {

using Clock = std::chrono::steady_clock;
using validation::FormatNumber;
using validation::Reject;
using validation::RejectField;

double Seconds(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double>(b - a).count();
}

bool StartsWith(const std::string& s, const char* prefix) { return s.rfind(prefix, 0) == 0; }

bool IsAuglag(const std::string& name) { return name.find("AUGLAG") != std::string::npos; }
bool NeedsLocal(const std::string& name) {
  return IsAuglag(name) || name.find("MLSL") != std::string::npos;
}

// NLopt's algorithms that take nonlinear inequality constraints themselves
// (NLopt manual, "Nonlinear constraints").
bool TakesInequalities(const std::string& name) {
  static const char* const kNames[] = {"LN_COBYLA", "LD_MMA", "LD_CCSAQ", "LD_SLSQP",
                                       "GN_ISRES", "GN_ORIG_DIRECT", "GN_ORIG_DIRECT_L",
                                       "GN_AGS"};
  for (const char* n : kNames)
    if (name == n) return true;
  return IsAuglag(name);
}

bool IsGlobal(const std::string& name) { return StartsWith(name, "G"); }

// What one NLopt run stops for when the wrapper itself stops it.
enum class OwnStop { kNone, kEvaluations, kTime };

struct Cached {
  std::vector<double> u;
  ModelValues values;
  bool has_gradient = false;
  std::vector<double> objective_gradient;   // df/du
  std::vector<double> constraint_gradient;  // dg_i/du_j, row-major m × n
};

// State shared by the NLopt callbacks of one Minimise call.
struct Context {
  const BoxProblem* problem = nullptr;
  const OptimiserOptions* options = nullptr;
  const EvaluationObserver* observer = nullptr;
  OptimiserSummary* summary = nullptr;
  Clock::time_point started;
  int start = 0;
  std::string stage;
  int run_evaluations = 0;
  OwnStop stop = OwnStop::kNone;
  bool total_cap_reached = false;  // max_total_evaluations: no further run starts
  bool interrupted = false;        // BoxProblem::stop_requested said stop
  std::exception_ptr error;  // an exception of the model, rethrown after the run
  Cached cache;
  // Best point of the current run (for the polish that follows a global stage).
  std::vector<double> run_best_u;
  int best_run = -1;
  int run = 0;
  std::vector<OptimiserTermination> run_terminations;

  std::vector<double> ToX(const double* u) const {
    const std::size_t n = problem->lower.size();
    std::vector<double> x(n);
    for (std::size_t j = 0; j < n; ++j) {
      const double uj = std::clamp(u[j], 0.0, 1.0);
      x[j] = problem->lower[j] + uj * (problem->upper[j] - problem->lower[j]);
    }
    return x;
  }

  // Feasible beats infeasible; then smaller objective (feasible) or smaller
  // worst violation (infeasible). Failed points never beat successful ones.
  struct Rank {
    bool failed = true;
    bool feasible = false;
    double key = std::numeric_limits<double>::infinity();
    bool BetterThan(const Rank& o) const {
      if (failed != o.failed) return !failed;
      if (feasible != o.feasible) return feasible;
      return key < o.key;
    }
  };
  Rank best_rank;
  Rank run_best_rank;

  // Stops the run (NLopt forced_stop) when `count` more evaluations would
  // pass a limit or the time is up.
  void CheckLimits(std::size_t count) {
    const int c = static_cast<int>(count);
    if (options->max_total_evaluations > 0 && summary->evaluations + c > options->max_total_evaluations)
      total_cap_reached = true;
    if (run_evaluations + c > options->max_evaluations || total_cap_reached) {
      stop = OwnStop::kEvaluations;
      throw nlopt::forced_stop();
    }
    if (options->max_time_s > 0.0 && Seconds(started, Clock::now()) >= options->max_time_s) {
      stop = OwnStop::kTime;
      throw nlopt::forced_stop();
    }
  }

  // One model call, safe to run on several threads at once (it touches no
  // shared state); an exception is kept for Record to rethrow.
  struct Call {
    std::vector<double> x;
    ModelValues values;
    double seconds = 0.0;
    std::exception_ptr error;
    bool replayed = false;
  };

  // Evaluation `index` from BoxProblem::recorded, when it knows it.
  // An exception of the hook (a damaged journal) must not vanish into
  // NLopt's FAILURE: it is kept and rethrown after the run, like the model's.
  bool Replay(int index, const double* u, Call* call) {
    if (!problem->recorded) return false;
    std::vector<double> x = ToX(u);
    try {
      if (!problem->recorded(index, x, &call->values, &call->seconds)) return false;
    } catch (...) {
      error = std::current_exception();
      throw nlopt::forced_stop();
    }
    call->x = std::move(x);
    call->replayed = true;
    return true;
  }

  // Before model calls that have to run: a stop request ends the run (and
  // RunOnce turns it into Interrupted).
  void CheckStop() {
    if (problem->stop_requested && problem->stop_requested()) {
      interrupted = true;
      throw nlopt::forced_stop();
    }
  }
  Call Compute(const double* u) const {
    Call c;
    c.x = ToX(u);
    const auto t0 = Clock::now();
    try {
      c.values = problem->model(c.x);
    } catch (...) {
      c.error = std::current_exception();
    }
    c.seconds = Seconds(t0, Clock::now());
    return c;
  }

  // The bookkeeping of one call, in call order: counts, failure handling,
  // best points, the observer.
  ModelValues Record(const double* u, Call call, bool gradient_neighbour) {
    if (call.error) {
      error = call.error;
      throw nlopt::forced_stop();
    }
    const std::size_t n = problem->lower.size();
    EvaluationRecord rec;
    rec.index = summary->evaluations + 1;
    rec.start = start;
    rec.stage = stage;
    rec.gradient = gradient_neighbour;
    rec.x = std::move(call.x);
    rec.values = std::move(call.values);
    rec.seconds = call.seconds;
    rec.replayed = call.replayed;
    ++summary->evaluations;
    ++run_evaluations;
    ModelValues& v = rec.values;
    if (!v.failed && v.constraints.size() != problem->constraints)
      throw std::logic_error("ModelFunction returned a wrong number of constraints");
    if (v.failed || !std::isfinite(v.objective)) {
      if (!v.failed) v.failure = "the objective is not finite";
      v.failed = true;
      ++summary->failed_evaluations;
      v.objective = options->failure_objective;
      v.constraints.assign(problem->constraints, 1.0);
    }
    rec.worst_constraint = -std::numeric_limits<double>::infinity();
    for (double& g : v.constraints) {
      if (!std::isfinite(g)) g = 1.0;
      rec.worst_constraint = std::max(rec.worst_constraint, g);
    }
    rec.feasible = !v.failed && !(rec.worst_constraint > 0.0);
    const Rank rank{v.failed, rec.feasible, rec.feasible ? v.objective : rec.worst_constraint};
    if (summary->best_index == 0 || rank.BetterThan(best_rank)) {
      best_rank = rank;
      summary->best_x = rec.x;
      summary->best = v;
      summary->best_feasible = rec.feasible;
      summary->best_index = rec.index;
      best_run = run;
    }
    if (run_best_u.empty() || rank.BetterThan(run_best_rank)) {
      run_best_rank = rank;
      run_best_u.assign(u, u + n);
    }
    if (*observer) {
      try {  // e.g. a journal that cannot be written: rethrown after the run
        (*observer)(rec);
      } catch (...) {
        error = std::current_exception();
        throw nlopt::forced_stop();
      }
    }
    return std::move(rec.values);
  }

  ModelValues Evaluate(const double* u) {
    CheckLimits(1);
    Call call;
    if (!Replay(summary->evaluations + 1, u, &call)) {
      CheckStop();
      call = Compute(u);
    }
    summary->model_time_s += call.seconds;
    return Record(u, std::move(call), false);
  }

  // The finite-difference neighbours of one gradient: evaluated on
  // fd_threads threads (independent model calls), recorded in order.
  std::vector<ModelValues> EvaluateNeighbours(const std::vector<std::vector<double>>& us) {
    CheckLimits(us.size());
    std::vector<Call> calls(us.size());
    // Replayed first, in call order; the others run concurrently.
    std::vector<int> pending;
    for (std::size_t i = 0; i < us.size(); ++i)
      if (!Replay(summary->evaluations + 1 + static_cast<int>(i), us[i].data(), &calls[i]))
        pending.push_back(static_cast<int>(i));
    if (!pending.empty()) CheckStop();
    const auto t0 = Clock::now();
    detail::ParallelFor(static_cast<int>(pending.size()), options->fd_threads, [&](int p) {
      const int i = pending[static_cast<std::size_t>(p)];
      calls[i] = Compute(us[i].data());
    });
    summary->model_time_s += Seconds(t0, Clock::now());  // wall time, not the sum over threads
    std::vector<ModelValues> out;
    out.reserve(us.size());
    for (std::size_t i = 0; i < us.size(); ++i)
      out.push_back(Record(us[i].data(), std::move(calls[i]), true));
    return out;
  }

  // Values (and, when asked, finite-difference gradients in u) at u.
  const Cached& At(const double* u, bool need_gradient) {
    const std::size_t n = problem->lower.size();
    const bool same = cache.u.size() == n && std::equal(cache.u.begin(), cache.u.end(), u);
    if (!same) {
      cache.u.assign(u, u + n);
      cache.has_gradient = false;
      cache.values = Evaluate(u);
    }
    if (need_gradient && !cache.has_gradient) Differentiate();
    return cache;
  }

  // Gradients at cache.u from neighbours u ± h e_j: central where both fit
  // in the box, else one-sided inward; forward (backward at the upper
  // bound) when asked for.
  void Differentiate() {
    const std::size_t n = problem->lower.size(), m = problem->constraints;
    const double h = options->fd_step;
    const bool central = options->fd_scheme == FiniteDifference::kCentral;
    std::vector<std::vector<double>> us;
    struct Pair {
      int plus = -1, minus = -1;  // indices into us; −1 = the centre point
      double step = 0.0;          // u_plus − u_minus
    };
    std::vector<Pair> pairs(n);
    for (std::size_t j = 0; j < n; ++j) {
      const double uj = cache.u[j];
      const bool up = uj + h <= 1.0, down = uj - h >= 0.0;
      Pair& p = pairs[j];
      if (up) {
        us.push_back(cache.u);
        us.back()[j] = uj + h;
        p.plus = static_cast<int>(us.size()) - 1;
      }
      if (down && (central || !up)) {
        us.push_back(cache.u);
        us.back()[j] = uj - h;
        p.minus = static_cast<int>(us.size()) - 1;
      }
      p.step = (p.plus >= 0 ? h : 0.0) + (p.minus >= 0 ? h : 0.0);
    }
    const std::vector<ModelValues> d = EvaluateNeighbours(us);
    auto at = [&](int k) -> const ModelValues& { return k < 0 ? cache.values : d[k]; };
    cache.objective_gradient.assign(n, 0.0);
    cache.constraint_gradient.assign(m * n, 0.0);
    for (std::size_t j = 0; j < n; ++j) {
      const ModelValues& a = at(pairs[j].plus);
      const ModelValues& b = at(pairs[j].minus);
      cache.objective_gradient[j] = (a.objective - b.objective) / pairs[j].step;
      for (std::size_t i = 0; i < m; ++i)
        cache.constraint_gradient[i * n + j] = (a.constraints[i] - b.constraints[i]) / pairs[j].step;
    }
    cache.has_gradient = true;
  }
};

double ObjectiveCallback(unsigned n, const double* u, double* grad, void* data) {
  auto* ctx = static_cast<Context*>(data);
  const Cached& c = ctx->At(u, grad != nullptr);
  if (grad) std::copy(c.objective_gradient.begin(), c.objective_gradient.begin() + n, grad);
  return c.values.objective;
}

void ConstraintCallback(unsigned m, double* result, unsigned n, const double* u, double* grad,
                        void* data) {
  auto* ctx = static_cast<Context*>(data);
  const Cached& c = ctx->At(u, grad != nullptr);
  std::copy(c.values.constraints.begin(), c.values.constraints.begin() + m, result);
  if (grad) std::copy(c.constraint_gradient.begin(), c.constraint_gradient.begin() + m * n, grad);
}

nlopt::algorithm Algorithm(const std::string& name) {
  const int a = nlopt_algorithm_from_string(name.c_str());
  if (a < 0) throw std::invalid_argument("unknown NLopt algorithm \"" + name + "\"");
  return static_cast<nlopt::algorithm>(a);
}

OptimiserTermination FromResult(nlopt::result r) {
  switch (r) {
    case nlopt::MAXEVAL_REACHED: return OptimiserTermination::kMaxEvaluations;
    case nlopt::MAXTIME_REACHED: return OptimiserTermination::kMaxTime;
    case nlopt::ROUNDOFF_LIMITED: return OptimiserTermination::kRoundoffLimited;
    case nlopt::FORCED_STOP: return OptimiserTermination::kForcedStop;
    case nlopt::FAILURE:
    case nlopt::INVALID_ARGS:
    case nlopt::OUT_OF_MEMORY: return OptimiserTermination::kFailure;
    default: return OptimiserTermination::kConverged;
  }
}

// One NLopt run of `name` from u0; returns what it stopped for and a line
// for the message.
OptimiserTermination RunOnce(Context& ctx, const std::string& name, std::vector<double> u0,
                             std::string* line) {
  const OptimiserOptions& o = *ctx.options;
  const std::size_t n = u0.size(), m = ctx.problem->constraints;
  // An algorithm without inequality constraints runs inside AUGLAG (its
  // penalty carries the constraints), which NLopt documents as the way to
  // use such algorithms on constrained problems.
  const bool wrap = m > 0 && !TakesInequalities(name);
  const std::string outer = wrap ? "AUGLAG" : name;
  const std::string inner = wrap ? name : o.local_algorithm;
  std::string label = wrap ? "AUGLAG(" + name + ")" : name;
  if (!wrap && NeedsLocal(name)) label += "(" + o.local_algorithm + ")";

  ctx.run_evaluations = 0;
  ctx.stop = OwnStop::kNone;
  ctx.cache = Cached{};
  ctx.run_best_u.clear();
  ctx.run_best_rank = Context::Rank{};
  ++ctx.run;
  ++ctx.summary->runs;
  nlopt::srand(o.seed + static_cast<unsigned long>(ctx.run));

  OptimiserTermination t = OptimiserTermination::kConverged;
  std::string result_text;
  try {
    nlopt::opt opt(Algorithm(outer), static_cast<unsigned>(n));
    opt.set_lower_bounds(std::vector<double>(n, 0.0));
    opt.set_upper_bounds(std::vector<double>(n, 1.0));
    opt.set_min_objective(ObjectiveCallback, &ctx);
    if (m > 0)
      opt.add_inequality_mconstraint(ConstraintCallback, &ctx,
                                     std::vector<double>(m, o.constraint_tolerance));
    opt.set_maxeval(o.max_evaluations);
    opt.set_xtol_abs(o.xtol);
    opt.set_ftol_rel(o.ftol_rel);
    if (o.max_time_s > 0.0)
      opt.set_maxtime(std::max(1e-3, o.max_time_s - Seconds(ctx.started, Clock::now())));
    if (!IsGlobal(outer)) opt.set_initial_step(std::vector<double>(n, 0.1));
    if (wrap || NeedsLocal(outer)) {
      nlopt::opt local(Algorithm(inner), static_cast<unsigned>(n));
      local.set_xtol_abs(o.xtol);
      local.set_ftol_rel(o.ftol_rel);
      local.set_maxeval(o.max_evaluations);
      if (!IsGlobal(inner)) local.set_initial_step(std::vector<double>(n, 0.1));
      opt.set_local_optimizer(local);
    }
    double f = 0.0;
    const nlopt::result r = opt.optimize(u0, f);
    t = FromResult(r);
    result_text = nlopt_result_to_string(static_cast<nlopt_result>(r));
  } catch (const nlopt::roundoff_limited&) {
    t = OptimiserTermination::kRoundoffLimited;
    result_text = "roundoff errors limited progress (the best point found is kept)";
  } catch (const nlopt::forced_stop&) {
    if (ctx.error) std::rethrow_exception(ctx.error);
    if (ctx.stop == OwnStop::kEvaluations) {
      t = OptimiserTermination::kMaxEvaluations;
      result_text = "MAXEVAL_REACHED";
    } else if (ctx.stop == OwnStop::kTime) {
      t = OptimiserTermination::kMaxTime;
      result_text = "MAXTIME_REACHED";
    } else {
      t = OptimiserTermination::kForcedStop;
      result_text = "forced stop";
    }
  } catch (const std::invalid_argument& e) {
    t = OptimiserTermination::kFailure;
    result_text = std::string("NLopt rejected the arguments (") + e.what() + ")";
  } catch (const std::bad_alloc&) {
    t = OptimiserTermination::kFailure;
    result_text = "NLopt ran out of memory";
  } catch (const std::runtime_error& e) {
    if (ctx.error) std::rethrow_exception(ctx.error);
    t = OptimiserTermination::kFailure;
    result_text = std::string("NLopt failure (") + e.what() + ")";
  }
  // A stop request is not an end of the minimisation: nothing of it is
  // returned, the caller's journal keeps the evaluations.
  if (ctx.interrupted) throw Interrupted(ctx.summary->evaluations);
  ctx.run_terminations.push_back(t);
  *line = "start " + std::to_string(ctx.start) + " " + ctx.stage + " " + label + ": " +
          result_text + " after " + std::to_string(ctx.run_evaluations) + " evaluations";
  return t;
}

}  // namespace

const char* ToString(OptimiserTermination t) {
  switch (t) {
    case OptimiserTermination::kConverged: return "converged";
    case OptimiserTermination::kMaxEvaluations: return "max_evaluations";
    case OptimiserTermination::kMaxTime: return "max_time";
    case OptimiserTermination::kRoundoffLimited: return "roundoff_limited";
    case OptimiserTermination::kForcedStop: return "forced_stop";
    case OptimiserTermination::kFailure: return "failure";
  }
  return "?";
}

const char* ToString(FiniteDifference d) {
  return d == FiniteDifference::kCentral ? "central" : "forward";
}

bool IsKnownAlgorithm(const std::string& name) {
  return nlopt_algorithm_from_string(name.c_str()) >= 0;
}

bool IsGradientAlgorithm(const std::string& name) {
  return StartsWith(name, "LD_") || StartsWith(name, "GD_");
}

bool OptimiserOptions::IsValid(std::string* why) const {
  if (!IsKnownAlgorithm(algorithm))
    return Reject(why, "algorithm = \"" + algorithm + "\": not an NLopt algorithm name");
  if (!IsKnownAlgorithm(local_algorithm))
    return Reject(why, "local_algorithm = \"" + local_algorithm + "\": not an NLopt algorithm name");
  if (IsGlobal(local_algorithm))
    return Reject(why, "local_algorithm = \"" + local_algorithm +
                           "\": must be a local algorithm (LN_… or LD_…)");
  if (max_evaluations < 1) return RejectField(why, "max_evaluations", max_evaluations, "must be >= 1");
  if (max_total_evaluations < 0)
    return RejectField(why, "max_total_evaluations", max_total_evaluations, "must be >= 0 (0 = no cap)");
  if (!(max_time_s >= 0.0) || !std::isfinite(max_time_s))
    return RejectField(why, "max_time_s", max_time_s, "must be >= 0 (0 = no limit)");
  if (!(xtol >= 0.0) || !std::isfinite(xtol)) return RejectField(why, "xtol", xtol, "must be >= 0");
  if (!(ftol_rel >= 0.0) || !std::isfinite(ftol_rel))
    return RejectField(why, "ftol_rel", ftol_rel, "must be >= 0");
  if (!(constraint_tolerance >= 0.0) || !std::isfinite(constraint_tolerance))
    return RejectField(why, "constraint_tolerance", constraint_tolerance, "must be >= 0");
  if (starts < 1) return RejectField(why, "starts", starts, "must be >= 1");
  if (!(fd_step > 0.0 && fd_step < 0.5)) return RejectField(why, "fd_step", fd_step, "must be in (0, 0.5)");
  if (fd_threads < 0) return RejectField(why, "fd_threads", fd_threads, "must be >= 0 (0 = hardware threads)");
  if (!std::isfinite(failure_objective))
    return RejectField(why, "failure_objective", failure_objective, "must be finite");
  return true;
}

std::vector<std::vector<double>> LatinHypercube(std::size_t points, std::size_t dims,
                                                unsigned long seed) {
  // The engine is specified by the standard, and the draws below use only
  // its raw output, so a seed gives the same points on every platform.
  std::mt19937_64 rng(seed);
  auto uniform = [&rng] { return static_cast<double>(rng() >> 11) * 0x1.0p-53; };
  std::vector<std::vector<double>> out(points, std::vector<double>(dims));
  std::vector<std::size_t> strata(points);
  for (std::size_t d = 0; d < dims; ++d) {
    for (std::size_t k = 0; k < points; ++k) strata[k] = k;
    for (std::size_t k = points; k > 1; --k) std::swap(strata[k - 1], strata[rng() % k]);
    for (std::size_t k = 0; k < points; ++k)
      out[k][d] = (static_cast<double>(strata[k]) + uniform()) / static_cast<double>(points);
  }
  return out;
}

OptimiserSummary Minimise(const BoxProblem& problem, const OptimiserOptions& options,
                          const EvaluationObserver& observer) {
  std::string why;
  if (!options.IsValid(&why)) throw std::invalid_argument(why);
  const std::size_t n = problem.lower.size();
  if (n == 0 || problem.upper.size() != n || problem.start.size() != n || !problem.model)
    throw std::invalid_argument("Minimise: box, start and model must be given, of one size");
  for (std::size_t j = 0; j < n; ++j) {
    if (!(std::isfinite(problem.lower[j]) && std::isfinite(problem.upper[j]) &&
          problem.lower[j] < problem.upper[j]))
      throw std::invalid_argument("Minimise: bounds of variable " + std::to_string(j + 1) +
                                  " must be finite with lower < upper");
    if (!(problem.start[j] >= problem.lower[j] && problem.start[j] <= problem.upper[j]))
      throw std::invalid_argument("Minimise: start of variable " + std::to_string(j + 1) +
                                  " = " + FormatNumber(problem.start[j]) + " is outside the box");
  }

  OptimiserSummary summary;
  Context ctx;
  ctx.problem = &problem;
  ctx.options = &options;
  ctx.observer = &observer;
  ctx.summary = &summary;
  ctx.started = Clock::now();

  std::vector<std::vector<double>> starts;
  std::vector<double> u0(n);
  for (std::size_t j = 0; j < n; ++j)
    u0[j] = (problem.start[j] - problem.lower[j]) / (problem.upper[j] - problem.lower[j]);
  starts.push_back(u0);
  if (options.starts > 1) {
    auto lhs = LatinHypercube(static_cast<std::size_t>(options.starts - 1), n, options.seed);
    starts.insert(starts.end(), lhs.begin(), lhs.end());
  }

  std::string message;
  auto add_line = [&message](const std::string& line) {
    message += (message.empty() ? "" : "; ") + line;
  };
  // The study-wide cap ends the minimisation, not just the run.
  auto total_spent = [&] { return ctx.total_cap_reached; };
  for (std::size_t s = 0; s < starts.size() && !total_spent(); ++s) {
    ctx.start = static_cast<int>(s) + 1;
    std::string line;
    if (IsGlobal(options.algorithm)) {
      ctx.stage = "global";
      RunOnce(ctx, options.algorithm, starts[s], &line);
      add_line(line);
      const std::vector<double> polish_from = ctx.run_best_u.empty() ? starts[s] : ctx.run_best_u;
      if (options.max_time_s > 0.0 && Seconds(ctx.started, Clock::now()) >= options.max_time_s) break;
      if (total_spent()) break;
      ctx.stage = "polish";
      RunOnce(ctx, options.local_algorithm, polish_from, &line);
      add_line(line);
    } else {
      ctx.stage = "local";
      RunOnce(ctx, options.algorithm, starts[s], &line);
      add_line(line);
    }
    if (options.max_time_s > 0.0 && Seconds(ctx.started, Clock::now()) >= options.max_time_s) break;
  }
  summary.wall_time_s = Seconds(ctx.started, Clock::now());
  // The run that found the best point says how the minimisation ended.
  if (ctx.best_run >= 1 && ctx.best_run <= static_cast<int>(ctx.run_terminations.size()))
    summary.termination = ctx.run_terminations[ctx.best_run - 1];
  else if (!ctx.run_terminations.empty())
    summary.termination = ctx.run_terminations.back();
  if (summary.evaluations > 0 && summary.failed_evaluations == summary.evaluations)
    summary.termination = OptimiserTermination::kForcedStop, message += "; every evaluation failed";
  summary.message = message;
  return summary;
}

}  // namespace ringsim::inverse
