// Issue 2 targets: a full rigid 1D cycle at 0.5° and 200 nodes ≤ 50 ms per
// cycle; Reynolds solves per crank step ≤ 4 on average.
#include <benchmark/benchmark.h>

#include "cycle_timing.hpp"
#include "ringsim/io/problem_loader.hpp"

namespace {

void BM_RigidCycle(benchmark::State& state) {
  ringsim::cycle::Problem p =
      ringsim::io::LoadProblem(RINGSIM_PROBLEMS_DIR "/seed_engine_1500rpm.toml");
  p.cycle.crank_step_deg = 0.5;
  p.reynolds.nodes = static_cast<int>(state.range(0));
  ringsim::bench::TimeCycles(state, p);
}
// 200 nodes is the target; 50..800 show how the time grows with the grid.
BENCHMARK(BM_RigidCycle)->Arg(200)->Arg(50)->Arg(100)->Arg(400)->Arg(800)->Unit(benchmark::kMillisecond);

}  // namespace
