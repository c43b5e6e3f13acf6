// Issue 3 target: a full 2D JFO cycle at 0.5° (200 × 180 film nodes) in
// ≤ 10 s on this machine. problems/bore_distortion_2d.toml (0.2 mm gap) with
// a milder bore, 1 µm order 2 and 0.5 µm order 4: the shipped 2 + 1 µm has
// no radial balance at firing TDC for a rigid ring with JFO (the load sits
// on two short arcs). At the target's grid and step (Args {200, 180}) and
// at coarser grids for the growth with the node count; Swift–Stieber 2D
// beside it.
#include <benchmark/benchmark.h>

#include "cycle_timing.hpp"
#include "ringsim/io/problem_loader.hpp"

namespace {

void RunCycle2D(benchmark::State& state, ringsim::reynolds::Cavitation cavitation) {
  ringsim::cycle::Problem p = ringsim::io::LoadProblem(RINGSIM_PROBLEMS_DIR "/bore_distortion_2d.toml");
  p.reynolds.cavitation = cavitation;
  p.bore.cos_m = {1e-6, 0.5e-6};
  p.bore.sin_m = {0.0, 0.0};
  p.cycle.crank_step_deg = 0.5;
  p.reynolds.nodes = static_cast<int>(state.range(0));
  p.film.phi_nodes = static_cast<int>(state.range(1));
  ringsim::bench::TimeCycles(state, p);
}

void BM_Cycle2DJfo(benchmark::State& state) { RunCycle2D(state, ringsim::reynolds::Cavitation::kJfo); }
void BM_Cycle2DSwiftStieber(benchmark::State& state) {
  RunCycle2D(state, ringsim::reynolds::Cavitation::kSwiftStieber);
}

BENCHMARK(BM_Cycle2DJfo)->Args({50, 45})->Args({100, 90})->Args({200, 180})->Iterations(1)->Unit(benchmark::kSecond);
BENCHMARK(BM_Cycle2DSwiftStieber)->Args({50, 45})->Args({100, 90})->Iterations(1)->Unit(benchmark::kSecond);

}  // namespace
