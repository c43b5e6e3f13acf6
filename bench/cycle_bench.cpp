// Issue 2 targets: a full rigid 1D cycle at 0.5° and 200 nodes ≤ 50 ms per
// cycle; Reynolds solves per crank step ≤ 4 on average.
#include <benchmark/benchmark.h>

#include <cmath>

#include "ringsim/cycle/simulator.hpp"
#include "ringsim/io/problem_loader.hpp"

namespace {

void BM_RigidCycle(benchmark::State& state) {
  ringsim::cycle::Problem p =
      ringsim::io::LoadProblem(RINGSIM_PROBLEMS_DIR "/seed_engine_1500rpm.toml");
  p.cycle.crank_step_deg = 0.5;
  p.reynolds.nodes = static_cast<int>(state.range(0));
  const double steps_per_cycle = std::round(720.0 / p.cycle.crank_step_deg);
  double cycles = 0.0, solves = 0.0, runs = 0.0;
  for (auto _ : state) {
    const auto r = ringsim::cycle::SimulateCycle(p);
    // Cycles simulated, counted in crank steps: the cycles until periodic
    // plus the one step of the next cycle that proves it (counting that
    // step as a whole cycle would flatter the time per cycle by ~1.5×).
    const double steps = std::round(r.summary.total_reynolds_solves / r.summary.mean_reynolds_solves);
    cycles += steps / steps_per_cycle;
    solves += r.summary.mean_reynolds_solves;
    runs += 1.0;
    benchmark::DoNotOptimize(r.summary.fmep_Pa);
  }
  state.counters["cycles_per_run"] = cycles / runs;
  // Seconds per simulated cycle (kIsRate|kInvert divides elapsed time by the count).
  state.counters["s_per_cycle"] =
      benchmark::Counter(cycles, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  state.counters["solves_per_step"] = solves / runs;
}
// 200 nodes is the target; 50..800 show how the time grows with the grid.
BENCHMARK(BM_RigidCycle)->Arg(200)->Arg(50)->Arg(100)->Arg(400)->Arg(800)->Unit(benchmark::kMillisecond);

}  // namespace
