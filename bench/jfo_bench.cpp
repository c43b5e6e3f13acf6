// Issue 3 target: a 1D JFO cycle costs at most 2× the 1D Swift–Stieber
// cycle (seed engine, 0.5°, 200 nodes). Both run here so that the ratio
// comes from one run on one machine.
#include <benchmark/benchmark.h>

#include <cmath>

#include "ringsim/cycle/simulator.hpp"
#include "ringsim/io/problem_loader.hpp"

namespace {

void RunCycle(benchmark::State& state, ringsim::reynolds::Cavitation cavitation) {
  ringsim::cycle::Problem p =
      ringsim::io::LoadProblem(RINGSIM_PROBLEMS_DIR "/seed_engine_1500rpm_jfo.toml");
  p.reynolds.cavitation = cavitation;
  p.cycle.crank_step_deg = 0.5;
  p.reynolds.nodes = static_cast<int>(state.range(0));
  const double steps_per_cycle = std::round(720.0 / p.cycle.crank_step_deg);
  double cycles = 0.0, solves = 0.0, runs = 0.0;
  for (auto _ : state) {
    const auto r = ringsim::cycle::SimulateCycle(p);
    // Cycles simulated, counted in crank steps (as BM_RigidCycle).
    const double steps = std::round(r.summary.total_reynolds_solves / r.summary.mean_reynolds_solves);
    cycles += steps / steps_per_cycle;
    solves += r.summary.mean_reynolds_solves;
    runs += 1.0;
    benchmark::DoNotOptimize(r.summary.fmep_Pa);
  }
  state.counters["cycles_per_run"] = cycles / runs;
  state.counters["s_per_cycle"] =
      benchmark::Counter(cycles, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  state.counters["solves_per_step"] = solves / runs;
}

void BM_CycleSwiftStieber(benchmark::State& state) {
  RunCycle(state, ringsim::reynolds::Cavitation::kSwiftStieber);
}
void BM_CycleJfo(benchmark::State& state) { RunCycle(state, ringsim::reynolds::Cavitation::kJfo); }

BENCHMARK(BM_CycleSwiftStieber)->Arg(200)->Arg(800)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_CycleJfo)->Arg(200)->Arg(800)->Unit(benchmark::kMillisecond);

}  // namespace
