// Issue 5 target: the 5-parameter joint fit of three 1D rigid traces
// (problems/calibrate_seed_engine.toml: ς, tension, ν40, ν100, β_c, plus a
// phase and an offset per trace) in ≤ 30 s wall. Reported per run: model
// evaluations (cycle simulations), Ceres iterations, wall time per
// iteration, and — comparing threads = 1 with threads = 0 (all cores) in
// the same run — the speed-up from evaluating traces × stencil in parallel.
#include <benchmark/benchmark.h>

#include "ringsim/io/calibration_section.hpp"
#include "ringsim/io/problem_document.hpp"

namespace {

void BM_CalibrateSeedEngine(benchmark::State& state) {
  const auto doc = ringsim::io::ProblemDocument::Load(RINGSIM_PROBLEMS_DIR "/calibrate_seed_engine.toml");
  ringsim::io::CalibrationSetup setup = ringsim::io::ReadCalibrationSection(doc);
  setup.options.threads = static_cast<int>(state.range(0));
  state.SetLabel(state.range(0) == 0 ? "threads=all cores" : "threads=1");
  double evals = 0, iterations = 0, wall = 0, model = 0, cost = 0, runs = 0;
  for (auto _ : state) {
    const auto r = ringsim::inverse::Calibrate(setup.parameters, setup.traces, setup.options);
    evals += r.summary.model_evaluations;
    iterations += r.summary.iterations;
    wall += r.summary.wall_time_s;
    model += r.summary.model_time_s;
    cost += r.summary.cost_final;
    runs += 1;
  }
  state.counters["model_evaluations"] = evals / runs;
  state.counters["iterations"] = iterations / runs;
  state.counters["wall_s"] = wall / runs;
  state.counters["wall_per_iteration_s"] = iterations > 0 ? wall / iterations : 0.0;
  state.counters["simulation_s_per_wall_s"] = model / wall;  // the parallel speed-up
  state.counters["cost_final"] = cost / runs;
}
BENCHMARK(BM_CalibrateSeedEngine)->Arg(1)->Arg(0)->Iterations(1)->Unit(benchmark::kSecond)->UseRealTime();

}  // namespace
