// Issue 3 target: a full 2D JFO cycle at 0.5° (200 × 180 film nodes) in
// ≤ 10 s on this machine. problems/bore_distortion_2d.toml (0.2 mm gap) with
// a bore of 0.2 µm order 2 and 0.1 µm order 4: a rigid ring in the shipped
// 1 + 0.5 µm bore rides on two short arcs at firing TDC, where its film
// falls to 11–14 nm and the pressure to 4–5 GPa on this grid (the balance
// then fails or the Houpert viscosity runs away; docs/theory.md, "JFO in 2D
// and the radial balance in one iteration"), which times nothing useful.
// At the target's grid and step (Args {200, 180}) and at coarser grids for
// the growth with the node count; Swift–Stieber 2D beside it.
#include <benchmark/benchmark.h>

#include <algorithm>

#include "cycle_timing.hpp"
#include "ringsim/io/problem_loader.hpp"

namespace {

void RunCycle2D(benchmark::State& state, ringsim::reynolds::Cavitation cavitation) {
  ringsim::cycle::Problem p = ringsim::io::LoadProblem(RINGSIM_PROBLEMS_DIR "/bore_distortion_2d.toml");
  p.reynolds.cavitation = cavitation;
  p.bore.cos_m = {0.2e-6, 0.1e-6};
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

// Issue 4 target: the elastic ring coupled to the 2D film, a cycle at 0.5°
// on 200 × 180 film nodes with ≥ 20 ring modes in ≤ 30 s.
// problems/bore_distortion_2d_elastic.toml (fired, 2 + 1 µm bore, 48
// elements, relaxation ½) with the step, film grid and in-plane modes of the
// Args {nodes, phi_nodes, modes} (elements at least 4 per mode);
// coupling_iterations_per_step beside the time.
// On 180 columns (2° each, about the face width) the ring's first column
// beside the gap is resolved, and with 12 or 20 in-plane modes the truncated
// ring is too stiff at its free ends to relieve it: that column carries
// twice the mean load (9.0 against 4.4 kN/m at 359°, 1° steps), and below
// h_m ≈ 19 nm its piezoviscous pressure runs away (above 10 GPa) with the
// film load still short of the gas load: /200/180/12 stopped at 357° and
// /200/180/20 at 361° with "radial balance not converged". The balance now
// holds the film at that limit with mean-plane interference, and at 0.5°
// the coupling gets from there to a state with finite pressures:
// /200/180/20 runs (FMEP 2389.7 Pa, h_m 16.5 nm, peak 482 MPa at 362°;
// at 1° steps it still stops at 360°, "the film pressure diverges").
// /200/180/32 (128 elements) bends the ends enough to stay well off it
// (h_m 23.4 nm, peak 153 MPa; docs/theory.md, "Elastic ring in the cycle",
// ring ends on a fine film grid).
void BM_CycleElastic2D(benchmark::State& state) {
  ringsim::cycle::Problem p = ringsim::io::LoadProblem(RINGSIM_PROBLEMS_DIR "/bore_distortion_2d_elastic.toml");
  p.cycle.crank_step_deg = 0.5;
  p.reynolds.nodes = static_cast<int>(state.range(0));
  p.film.phi_nodes = static_cast<int>(state.range(1));
  p.ring.structure.in_plane_modes = static_cast<int>(state.range(2));
  p.ring.structure.elements = std::max(p.ring.structure.elements, 4 * static_cast<int>(state.range(2)));
  double iterations = 0.0, runs = 0.0;
  ringsim::bench::TimeCycles(state, p, [&](const ringsim::cycle::CycleResult& r) {
    iterations += r.summary.mean_coupling_iterations;
    runs += 1.0;
  });
  state.counters["coupling_iterations_per_step"] = iterations / runs;
}

BENCHMARK(BM_CycleElastic2D)
    ->Args({40, 48, 12})
    ->Args({40, 48, 20})
    ->Args({100, 90, 12})
    ->Args({100, 90, 20})
    ->Args({200, 180, 12})
    ->Args({200, 180, 20})
    ->Args({200, 180, 32})
    ->Iterations(1)
    ->Unit(benchmark::kSecond);

BENCHMARK(BM_Cycle2DJfo)->Args({50, 45})->Args({100, 90})->Args({200, 180})->Iterations(1)->Unit(benchmark::kSecond);
BENCHMARK(BM_Cycle2DSwiftStieber)->Args({50, 45})->Args({100, 90})->Iterations(1)->Unit(benchmark::kSecond);

}  // namespace
