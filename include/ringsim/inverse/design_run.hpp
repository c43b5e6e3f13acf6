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

/// Throws SolverError when the baseline itself cannot be simulated.
DesignResult RunDesignStudy(const DesignProblem& problem, const DesignProgress& progress = {});

}  // namespace ringsim::inverse
