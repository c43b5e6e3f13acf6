#pragma once
// Outputs of `ringsim optimise` (docs/formats.md, "Optimisation outputs"):
//  - optimum.toml: the user's problem file with the optimum design values
//    (ProblemDocument edits; relative data-file paths rebased onto the
//    output folder, ProblemDocument::TextFor), ready for `ringsim simulate`;
//  - history.csv: every evaluation (design values, objective, constraints,
//    feasible);
//  - optimisation.json: design, baseline, constraints, termination, counts;
//  - baseline_<point>.csv / optimum_<point>.csv: the cycles (cycle.csv
//    columns) at each operating point, for tools/plot_optimisation.py.
#include <string>

#include "ringsim/inverse/design_problem.hpp"
#include "ringsim/inverse/design_run.hpp"

namespace ringsim::io {

std::string HistoryCsv(const inverse::DesignProblem& problem, const inverse::DesignResult& result);
std::string OptimisationJson(const inverse::DesignProblem& problem,
                             const inverse::DesignResult& result);
/// A file-name-safe form of an operating-point name.
std::string PointFileStem(const std::string& name);
/// Renders every file, then writes each atomically into `dir`.
void WriteOptimisationOutputs(const std::string& dir, const inverse::DesignProblem& problem,
                              const inverse::DesignResult& result);

}  // namespace ringsim::io
