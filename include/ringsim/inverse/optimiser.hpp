#pragma once
// The NLopt wrapper (DESIGN.md: design optimisation is a thin layer over the
// forward model). It minimises f(x) subject to g_i(x) ≤ 0 inside a finite
// box, for any NLopt algorithm chosen by name, with finite-difference
// gradients for the gradient-based ones, a global stage followed by a local
// polish, and multi-start from seeded Latin-hypercube points.
//
// The wrapper never sees the ring: a ModelFunction returns the objective and
// the constraints at a point; a failed evaluation (solver divergence) is
// reported as such and treated as infeasible (penalised objective, violated
// constraints), never a crash. NLopt works in box-scaled coordinates
// u = (x − lower)/(upper − lower) ∈ [0, 1]ⁿ so that one tolerance and one
// finite-difference step fit every variable.
#include <any>
#include <functional>
#include <string>
#include <vector>

namespace ringsim::inverse {

/// What the model says at one point.
struct ModelValues {
  double objective = 0.0;
  std::vector<double> constraints;  ///< g_i; feasible when every g_i ≤ 0
  bool failed = false;              ///< the model could not be evaluated here
  std::string failure;              ///< why (the SolverError message)
  /// Anything the model wants its observer to see (e.g. the full outputs);
  /// the wrapper passes it through to the EvaluationRecord untouched.
  std::any payload;
};

/// Called from one thread at a time unless OptimiserOptions::fd_threads
/// ≠ 1, when the finite-difference neighbours of one gradient are evaluated
/// concurrently (the model must then be reentrant); it may parallelise
/// internally.
using ModelFunction = std::function<ModelValues(const std::vector<double>& x)>;

/// Finite-difference gradients of the gradient-based algorithms, in u.
enum class FiniteDifference {
  kForward,  ///< (f(u + h e_j) − f(u))/h: n evaluations, error O(h + noise/h)
  kCentral,  ///< (f(u + h e_j) − f(u − h e_j))/2h: 2n evaluations, O(h² + noise/h)
};
const char* ToString(FiniteDifference d);

struct OptimiserOptions {
  /// NLopt algorithm name ("LN_COBYLA", "LD_SLSQP", "LD_MMA", "GN_ISRES",
  /// "GN_DIRECT_L", "AUGLAG", "LN_AUGLAG", …). Global ("G…") algorithms are
  /// followed by a polish with `local_algorithm`; AUGLAG variants use it as
  /// their subsidiary; an algorithm without inequality-constraint support
  /// runs inside AUGLAG when the problem has constraints.
  std::string algorithm = "LN_COBYLA";
  /// Local algorithm for the polish and for AUGLAG ("LN_COBYLA", "LD_SLSQP", …).
  std::string local_algorithm = "LN_COBYLA";
  /// Model evaluations per NLopt run (each start, and each of global and
  /// polish stages), finite-difference evaluations included; ≥ 1.
  int max_evaluations = 200;
  /// Model evaluations of the whole minimisation (every start and stage
  /// together); 0 = no cap beyond max_evaluations per run; ≥ 0.
  int max_total_evaluations = 0;
  /// Wall-time limit of the whole minimisation [s]; 0 = none.
  double max_time_s = 0.0;
  /// Stop when a step changes every u by less than this (u ∈ [0, 1]) [-]; ≥ 0.
  double xtol = 1e-4;
  /// Stop when a step changes f by less than ftol_rel·|f| [-]; ≥ 0.
  double ftol_rel = 1e-6;
  /// Constraint tolerance NLopt works to (units of g) [-]; ≥ 0. The reported
  /// best point is always one with every g_i ≤ 0 when any was found.
  double constraint_tolerance = 1e-8;
  /// Starting points: the given start, then starts − 1 Latin-hypercube points; ≥ 1.
  int starts = 1;
  /// Seed of the Latin hypercube and of NLopt's stochastic algorithms.
  unsigned long seed = 1;
  /// Finite-difference step in u for gradient algorithms [-]; in (0, 0.5).
  /// A fraction of each variable's range; large enough that the model's
  /// discretisation noise (≈ 1e-5 of the objective on the ring problem)
  /// divided by the step stays well below the gradient (docs/theory.md,
  /// "Gradients").
  double fd_step = 1e-2;
  /// Forward or central differences; one-sided (inward) at a bound.
  FiniteDifference fd_scheme = FiniteDifference::kCentral;
  /// Threads evaluating the neighbours of one gradient concurrently; 1 =
  /// serial, 0 = the hardware's thread count; ≥ 0.
  int fd_threads = 1;
  /// Objective returned for a failed evaluation (constraints get +1) [units of f].
  double failure_objective = 1e3;

  /// Rules: algorithm names NLopt knows; limits ≥ their minimum; fd_step in
  /// (0, 0.5); fd_threads ≥ 0.
  bool IsValid(std::string* why) const;
};

enum class OptimiserTermination {
  kConverged,       ///< xtol or ftol reached (NLopt SUCCESS/XTOL/FTOL)
  kMaxEvaluations,  ///< max_evaluations (or max_total_evaluations) reached
  kMaxTime,         ///< max_time_s reached
  kRoundoffLimited, ///< NLopt: roundoff errors limited progress (best point kept)
  kForcedStop,      ///< stopped by the caller or by a model failure at every point
  kFailure,         ///< NLopt failed (invalid arguments, out of memory)
};
const char* ToString(OptimiserTermination t);

/// One model evaluation, as the history records it.
struct EvaluationRecord {
  int index = 0;           ///< 1-based, in call order
  int start = 0;           ///< 1-based start number
  std::string stage;       ///< "global", "local" or "polish"
  bool gradient = false;   ///< a finite-difference neighbour, not an NLopt point
  std::vector<double> x;
  ModelValues values;
  double worst_constraint = 0.0;  ///< max g_i (−inf without constraints)
  bool feasible = false;          ///< !failed and every g_i ≤ 0
  double seconds = 0.0;           ///< wall time of this evaluation [s] (as recorded, when replayed)
  bool replayed = false;          ///< served by BoxProblem::recorded; the model was not called
};
using EvaluationObserver = std::function<void(const EvaluationRecord&)>;

struct BoxProblem {
  std::vector<double> lower, upper;  ///< finite, lower < upper
  std::vector<double> start;         ///< inside the box
  std::size_t constraints = 0;       ///< number of g_i the model returns
  ModelFunction model;
  /// Optional (a resumed run's journal): asked before evaluation `index`
  /// (1-based, call order) at `x`, on the minimising thread and in call
  /// order; fills *values (as the model returned them) and *seconds and
  /// returns true when the outcome is known, and the model is not called.
  /// The minimisation is deterministic (no clock in its path unless
  /// max_time_s > 0), so replayed outcomes lead it along the same path.
  std::function<bool(int index, const std::vector<double>& x, ModelValues* values, double* seconds)> recorded;
  /// Optional: polled before each model call (or batch of finite-difference
  /// neighbours) that has to run; true stops the minimisation and Minimise
  /// throws ringsim::Interrupted, every evaluation before it recorded.
  std::function<bool()> stop_requested;
};

struct OptimiserSummary {
  OptimiserTermination termination = OptimiserTermination::kConverged;
  std::string message;  ///< per run: algorithm, NLopt result, evaluations
  int evaluations = 0;         ///< all model calls, finite differences included
  int failed_evaluations = 0;  ///< model calls that failed (treated as infeasible)
  int runs = 0;                ///< NLopt runs (starts × stages)
  double wall_time_s = 0.0;
  double model_time_s = 0.0;   ///< wall time inside the model function [s] (a parallel
                               ///< batch of neighbours counts its wall time once)
  std::vector<double> best_x;  ///< best feasible point; least infeasible if none
  ModelValues best;
  bool best_feasible = false;
  int best_index = 0;          ///< its EvaluationRecord::index
};

/// Minimises; throws InputError-free std::invalid_argument for an invalid
/// box or options (callers validate first), ringsim::Interrupted when
/// BoxProblem::stop_requested stopped it. NLopt exceptions become the
/// termination and message, never escape.
OptimiserSummary Minimise(const BoxProblem& problem, const OptimiserOptions& options,
                          const EvaluationObserver& observer = {});

/// Seeded Latin-hypercube sample of `points` points in [0, 1]^dims: one point
/// per stratum of each axis, strata permuted independently (McKay et al. 1979).
std::vector<std::vector<double>> LatinHypercube(std::size_t points, std::size_t dims,
                                                unsigned long seed);

/// Whether an NLopt algorithm name is gradient-based ("LD_…", "GD_…").
bool IsGradientAlgorithm(const std::string& name);
/// Whether NLopt knows the name (as nlopt_algorithm_to_string writes it).
bool IsKnownAlgorithm(const std::string& name);

}  // namespace ringsim::inverse
