// Issue 6 targets: evaluations to converge and wall time per NLopt
// algorithm on problems/optimise_profile.toml, and the share of the wall
// time spent in the forward model (target ≥ 95 %: the wrapper costs nothing).
#include <benchmark/benchmark.h>

#include "ringsim/inverse/design_run.hpp"
#include "ringsim/io/optimisation_section.hpp"
#include "ringsim/io/problem_document.hpp"

namespace {

const char* const kAlgorithms[] = {"LN_COBYLA", "LD_SLSQP", "LD_MMA", "GN_ISRES", "GN_DIRECT_L", "AUGLAG"};

void BM_Optimise(benchmark::State& state) {
  const char* algorithm = kAlgorithms[state.range(0)];
  state.SetLabel(algorithm);
  const auto doc = ringsim::io::ProblemDocument::Load(RINGSIM_PROBLEMS_DIR "/optimise_profile.toml");
  ringsim::inverse::DesignStudy study = ringsim::io::ReadOptimisationSection(doc);
  study.options.optimiser.algorithm = algorithm;
  const ringsim::inverse::DesignProblem problem(doc, study);
  double evals = 0, wall = 0, model = 0, objective = 0, feasible = 0, runs = 0;
  for (auto _ : state) {
    const auto r = ringsim::inverse::RunDesignStudy(problem);
    evals += r.summary.evaluations;
    wall += r.summary.wall_time_s;
    model += r.summary.model_time_s;
    objective += r.optimum.objective;
    feasible += r.optimum.feasible ? 1 : 0;
    runs += 1;
  }
  state.counters["evaluations"] = evals / runs;
  state.counters["wall_s"] = wall / runs;
  state.counters["model_share_pct"] = 100.0 * model / wall;
  state.counters["objective_W"] = objective / runs;
  state.counters["feasible"] = feasible / runs;
}
BENCHMARK(BM_Optimise)->DenseRange(0, 5)->Iterations(1)->Unit(benchmark::kSecond);

}  // namespace
