#pragma once
// Runs a design study: the baseline, the NLopt minimisation of the
// normalised objective under the normalised constraints, the optimum
// re-simulated, and the history of every evaluation.
#include <functional>
#include <string>
#include <vector>

#include "ringsim/inverse/design_problem.hpp"
#include "ringsim/inverse/optimiser.hpp"

namespace ringsim::inverse {

struct DesignHistoryRow {
  EvaluationRecord record;      ///< x in the optimiser's (internal) coordinates
  DesignEvaluation evaluation;  ///< design in file units, physical outputs
};

struct DesignResult {
  OptimiserSummary summary;
  DesignEvaluation baseline;  ///< the problem's own values, cycles kept
  DesignEvaluation optimum;   ///< the best point re-simulated, cycles kept
  std::vector<DesignHistoryRow> history;
  double objective_scale = 1.0;  ///< the baseline objective NLopt's f is divided by
  std::string algorithm;         ///< as given ("GN_ISRES", …), with the local one when used
};

/// Called after each evaluation (for progress output).
using DesignProgress = std::function<void(const DesignHistoryRow&)>;

/// What a resumable run hooks into the minimisation (cli `optimise --resume`).
struct DesignRunHooks {
  DesignProgress progress;  ///< after each evaluation, replayed ones included
  /// Asked before evaluation `index` (1-based, call order) at internal
  /// coordinates `x`: fills *evaluation and *seconds and returns true when
  /// its outcome is known (a resumed run's journal); it is then not simulated.
  std::function<bool(int index, const std::vector<double>& x, DesignEvaluation* evaluation, double* seconds)>
      recorded;
  /// After each evaluation that was simulated (not replayed), in call order,
  /// on the calling thread: what a journal appends.
  DesignProgress on_computed;
  /// Polled before each evaluation that has to run; true stops the study and
  /// RunDesignStudy throws ringsim::Interrupted.
  std::function<bool()> stop_requested;
};

/// Throws SolverError when the baseline itself cannot be simulated.
DesignResult RunDesignStudy(const DesignProblem& problem, const DesignProgress& progress = {});
/// The same with journal and stop hooks. The baseline and the re-simulated
/// optimum keep their cycles and are always simulated.
DesignResult RunDesignStudy(const DesignProblem& problem, const DesignRunHooks& hooks);

}  // namespace ringsim::inverse
