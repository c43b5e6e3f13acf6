// Issue 3 target: a 1D JFO cycle costs at most 2× the 1D Swift–Stieber
// cycle (seed engine, 0.5°, 200 nodes). Both run here so that the ratio
// comes from one run on one machine.
#include <benchmark/benchmark.h>

#include "cycle_timing.hpp"
#include "ringsim/io/problem_loader.hpp"

namespace {

void RunCycle(benchmark::State& state, ringsim::reynolds::Cavitation cavitation) {
  ringsim::cycle::Problem p =
      ringsim::io::LoadProblem(RINGSIM_PROBLEMS_DIR "/seed_engine_1500rpm_jfo.toml");
  p.reynolds.cavitation = cavitation;
  p.cycle.crank_step_deg = 0.5;
  p.reynolds.nodes = static_cast<int>(state.range(0));
  ringsim::bench::TimeCycles(state, p);
}

void BM_CycleSwiftStieber(benchmark::State& state) {
  RunCycle(state, ringsim::reynolds::Cavitation::kSwiftStieber);
}
void BM_CycleJfo(benchmark::State& state) { RunCycle(state, ringsim::reynolds::Cavitation::kJfo); }

BENCHMARK(BM_CycleSwiftStieber)->Arg(200)->Arg(800)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_CycleJfo)->Arg(200)->Arg(800)->Unit(benchmark::kMillisecond);

}  // namespace
