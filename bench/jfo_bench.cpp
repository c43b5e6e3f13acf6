// Issue 3 target: a 1D JFO cycle costs at most 2× the 1D Swift–Stieber
// cycle (seed engine, 0.5°, 200 nodes). Both run here so that the ratio
// comes from one run on one machine.
//
// Measured (CPU time, median of --benchmark_repetitions=3, Release, the 2
// shared cores, load average 3.7–4.1, three runs at 21:14–21:17 UTC,
// 2026-12-14; the 800-node case in the first two):
//   200 nodes: Swift–Stieber 75.2 / 101 / 93.9 ms, JFO 107 / 121 / 124 ms:
//              1.42 / 1.20 / 1.32×
//   800 nodes: Swift–Stieber 349 / 354 ms, JFO 607 / 560 ms: 1.74 / 1.58×
// Both models now solve film and h_m in one bordered Newton iteration
// (docs/theory.md, "Film and load in one Newton iteration"); JFO makes 2.80
// film evaluations per crank step against Swift–Stieber's 2.36. Before
// (JFO solved to convergence at each h_m of the radial balance, 2.08
// solves of ≈ 2.6 evaluations plus a load-slope solve per step) the ratio
// was 2.24–2.34.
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
