// Issue 6 targets: evaluations to converge and wall time per NLopt
// algorithm on problems/optimise_profile.toml, the share of the wall time
// spent in the forward model (target ≥ 95 %: the wrapper costs nothing),
// the objective against LN_COBYLA's (gradient algorithms within 1 %), and
// the speed-up of evaluating the finite-difference neighbours in parallel.
#include <benchmark/benchmark.h>

#include <cmath>
#include <map>
#include <string>

#include "ringsim/inverse/design_run.hpp"
#include "ringsim/io/optimisation_section.hpp"
#include "ringsim/io/problem_document.hpp"

namespace {

using ringsim::inverse::DesignStudy;

const char* const kAlgorithms[] = {"LN_COBYLA", "LD_SLSQP", "LD_MMA", "GN_ISRES", "GN_DIRECT_L", "AUGLAG"};

const ringsim::io::ProblemDocument& Document() {
  static const auto doc =
      ringsim::io::ProblemDocument::Load(RINGSIM_PROBLEMS_DIR "/optimise_profile.toml");
  return doc;
}

// The shipped study with one algorithm (and its file's other options).
DesignStudy Study(const char* algorithm) {
  DesignStudy study = ringsim::io::ReadOptimisationSection(Document());
  study.options.optimiser.algorithm = algorithm;
  return study;
}

// The optimum objective of each algorithm, for the comparison with COBYLA
// (the benchmarks run in registration order, COBYLA first).
std::map<std::string, double>& Objectives() {
  static std::map<std::string, double> m;
  return m;
}

void Report(benchmark::State& state, const DesignStudy& study, const char* label) {
  const ringsim::inverse::DesignProblem problem(Document(), study);
  double evals = 0, gradient_evals = 0, wall = 0, model = 0, objective = 0, feasible = 0, runs = 0;
  for (auto _ : state) {
    const auto r = ringsim::inverse::RunDesignStudy(problem);
    evals += r.summary.evaluations;
    for (const auto& row : r.history) gradient_evals += row.record.gradient ? 1 : 0;
    wall += r.summary.wall_time_s;
    model += r.summary.model_time_s;
    objective += r.optimum.objective;
    feasible += r.optimum.feasible ? 1 : 0;
    runs += 1;
  }
  state.SetLabel(label);
  state.counters["evaluations"] = evals / runs;
  state.counters["fd_evaluations"] = gradient_evals / runs;
  state.counters["wall_s"] = wall / runs;
  state.counters["model_share_pct"] = 100.0 * model / wall;
  state.counters["objective_W"] = objective / runs;
  state.counters["feasible"] = feasible / runs;
  Objectives()[label] = objective / runs;
  if (auto c = Objectives().find("LN_COBYLA"); c != Objectives().end())
    state.counters["vs_cobyla_pct"] = 100.0 * (objective / runs - c->second) / c->second;
}

void BM_Optimise(benchmark::State& state) {
  const char* algorithm = kAlgorithms[state.range(0)];
  Report(state, Study(algorithm), algorithm);
}
BENCHMARK(BM_Optimise)->DenseRange(0, 5)->Iterations(1)->Unit(benchmark::kSecond);

// The finite-difference neighbours of one gradient in parallel (fd_threads)
// against serial, LD_SLSQP with central differences (2n = 6 neighbours per
// gradient), operating points serial (threads = 1) so that only the
// neighbours run concurrently: fd_threads = 1, 2, 0 (the hardware's).
void BM_OptimiseFdThreads(benchmark::State& state) {
  DesignStudy study = Study("LD_SLSQP");
  study.options.threads = 1;
  study.options.optimiser.fd_threads = static_cast<int>(state.range(0));
  const std::string label = "LD_SLSQP fd_threads=" + std::to_string(state.range(0));
  Report(state, study, label.c_str());
  static double serial_wall = 0.0;
  if (state.range(0) == 1) serial_wall = state.counters["wall_s"];
  if (serial_wall > 0.0) state.counters["speedup"] = serial_wall / state.counters["wall_s"];
}
BENCHMARK(BM_OptimiseFdThreads)->Arg(1)->Arg(2)->Arg(0)->Iterations(1)->Unit(benchmark::kSecond);

}  // namespace
