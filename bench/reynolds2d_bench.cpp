// Issue 3 part 2 targets: one 2D complementarity solve on 200 × 180 nodes
// (≤ 20 ms), the growth of the solve time with the node count (close to
// linear), and the seed's projected SOR (Eqs. 19–20) in 2D on the same grid
// and tolerance (ratio ≥ 100×).
#include <benchmark/benchmark.h>

#include <vector>

#include "ringsim/reynolds/reynolds2d.hpp"

namespace {

using namespace ringsim::reynolds;

/// Seed-like conjunction: 1.15 mm face, 5 µm parabolic crown, 1.5 µm
/// minimum film with an order-2 bore distortion of 0.3 µm, 44 mm bore
/// radius, 0.2 mm ring gap at φ = 0, 5 m/s, 5 bar above / 1 bar below.
struct Case {
  Case(int nx, int nphi, bool piezoviscous)
      : grid(1.15e-3, nx, 44e-3, nphi, Gap()), oil(Oil(piezoviscous)) {
    std::vector<double> profile;
    for (double x : grid.x.x_m) profile.push_back(5e-6 * (2.0 * x / 1.15e-3) * (2.0 * x / 1.15e-3));
    h = ComposeFilm(grid, profile, 1.5e-6, FourierShape({0.0, 0.0, 0.3e-6}, {}));
    in.h_node_m = h;
    in.entrainment_m_s = 5.0;
    in.sliding_m_s = 10.0;
    in.p_combustion_Pa = 5e5;
    in.p_crankcase_Pa = 1e5;
    in.temperature_K = 373.15;
    options.cavitation_pressure_Pa = 1e5;
    // Equal stopping level for both methods, as the 1D benchmark.
    options.tolerance = 1e-7;
    options.sor_tolerance = 1e-7;
    options.sor_relaxation = 1.9;
  }
  static RingGap Gap() {
    RingGap g;
    g.width_m = 0.2e-3;
    return g;
  }
  static ringsim::lubricant::Lubricant Oil(bool piezoviscous) {
    ringsim::lubricant::OilSpec s;
    if (!piezoviscous) {
      s.viscosity_model = ringsim::lubricant::ViscosityModel::kIsoviscous;
      s.density_model = ringsim::lubricant::DensityModel::kConstant;
    }
    return ringsim::lubricant::Lubricant(s);
  }
  Grid2D grid;
  ringsim::lubricant::Lubricant oil;
  std::vector<double> h;
  Reynolds2DInput in;
  Reynolds2DOptions options;
};

/// range(0) = nx, range(1) = n_phi, range(2) = 1 for the piezoviscous oil.
/// `warm`: each solve starts from the previous solution at a 0.5 % different
/// film (as in a crank loop); otherwise from the cold linear guess.
void Solve(benchmark::State& state, Method2D method, bool warm,
           LinearSolver2D linear = LinearSolver2D::kDirect) {
  Case c(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)), state.range(2) != 0);
  c.options.method = method;
  c.options.linear_solver = linear;
  Reynolds2DWorkspace ws;
  std::vector<double> h_alt = c.h;
  for (double& v : h_alt) v *= 1.005;
  SolveReynolds2D(c.grid, c.oil, c.options, c.in, ws);  // pattern analysis outside the timing
  double iterations = 0.0, krylov = 0.0, n = 0.0, load = 0.0, fraction = 0.0;
  int k = 0;
  for (auto _ : state) {
    if (!warm) ws.warm = false;
    c.in.h_node_m = warm && (k++ % 2) ? std::span<const double>(h_alt) : std::span<const double>(c.h);
    const auto s = SolveReynolds2D(c.grid, c.oil, c.options, c.in, ws);
    if (!s.converged) state.SkipWithError("not converged");
    iterations += s.iterations;
    krylov += s.krylov_iterations;
    fraction = s.cavitated_fraction();
    n += 1.0;
  }
  c.in.h_node_m = c.h;
  ws.warm = false;
  SolveReynolds2D(c.grid, c.oil, c.options, c.in, ws);
  load = TotalLoad(c.grid, ws, c.options.cavitation_pressure_Pa);
  state.counters["iterations"] = iterations / n;
  state.counters["krylov_per_solve"] = krylov / n;
  state.counters["load_N"] = load;
  state.counters["cavitated_fraction"] = fraction;
  state.counters["nodes"] = static_cast<double>(c.grid.size());
}

void BM_Reynolds2DActiveSetCold(benchmark::State& s) { Solve(s, Method2D::kActiveSet, false); }
void BM_Reynolds2DActiveSetWarm(benchmark::State& s) { Solve(s, Method2D::kActiveSet, true); }
void BM_Reynolds2DLineBicgstabCold(benchmark::State& s) {
  Solve(s, Method2D::kActiveSet, false, LinearSolver2D::kLineBicgstab);
}
void BM_Reynolds2DLineBicgstabWarm(benchmark::State& s) {
  Solve(s, Method2D::kActiveSet, true, LinearSolver2D::kLineBicgstab);
}
void BM_Reynolds2DSorCold(benchmark::State& s) { Solve(s, Method2D::kSor, false); }

// The target grid, isoviscous (symmetric: LDLT) and piezoviscous (LU).
BENCHMARK(BM_Reynolds2DActiveSetCold)->Args({200, 180, 0})->Args({200, 180, 1})->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Reynolds2DActiveSetWarm)->Args({200, 180, 0})->Args({200, 180, 1})->Unit(benchmark::kMillisecond);
// Growth with the node count: both directions refined together.
BENCHMARK(BM_Reynolds2DActiveSetCold)
    ->Args({50, 45, 0})->Args({100, 90, 0})->Args({141, 127, 0})->Args({283, 254, 0})->Args({400, 360, 0})
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Reynolds2DActiveSetWarm)
    ->Args({50, 45, 0})->Args({100, 90, 0})->Args({141, 127, 0})->Args({283, 254, 0})->Args({400, 360, 0})
    ->Unit(benchmark::kMillisecond);
// The same with the x-line preconditioned BiCGSTAB step.
BENCHMARK(BM_Reynolds2DLineBicgstabCold)->Args({200, 180, 0})->Args({200, 180, 1})->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Reynolds2DLineBicgstabWarm)->Args({200, 180, 0})->Args({200, 180, 1})->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Reynolds2DLineBicgstabCold)
    ->Args({50, 45, 0})->Args({100, 90, 0})->Args({141, 127, 0})->Args({283, 254, 0})->Args({400, 360, 0})
    ->Unit(benchmark::kMillisecond);
// The baseline on the same grid and stopping level (few repetitions: slow).
BENCHMARK(BM_Reynolds2DSorCold)->Args({200, 180, 0})->Args({200, 180, 1})->Iterations(1)->Unit(benchmark::kMillisecond);

}  // namespace
