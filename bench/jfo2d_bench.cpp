// Issue 3 part 1 in 2D: one steady JFO (p–θ) complementarity solve on the
// 2D conjunction, 200 × 180 nodes (target ≤ 20 ms), cold and warm, with the
// SparseLU and the x-line BiCGSTAB steps; the growth of the solve time with
// the node count (target close to linear); active-set iterations.
#include <benchmark/benchmark.h>

#include <vector>

#include "ringsim/reynolds/jfo2d.hpp"

namespace {

using namespace ringsim::reynolds;

/// The conjunction of bench/reynolds2d_bench.cpp: 1.15 mm face, 5 µm
/// parabolic crown, 1.5 µm minimum film with an order-2 bore distortion of
/// 0.3 µm, 44 mm bore radius, 0.2 mm ring gap at φ = 0, 5 m/s, 5 bar above
/// / 1 bar below, p_cav = 1 bar.
struct Case {
  Case(int nx, int nphi, bool piezoviscous) : grid(1.15e-3, nx, 44e-3, nphi, Gap()), oil(Oil(piezoviscous)) {
    std::vector<double> profile;
    for (double x : grid.x.x_m) profile.push_back(5e-6 * (2.0 * x / 1.15e-3) * (2.0 * x / 1.15e-3));
    h = ComposeFilm(grid, profile, 1.5e-6, FourierShape({0.0, 0.0, 0.3e-6}, {}));
    in.film.h_node_m = h;
    in.film.entrainment_m_s = 5.0;
    in.film.sliding_m_s = 10.0;
    in.film.p_combustion_Pa = 5e5;
    in.film.p_crankcase_Pa = 1e5;
    in.film.temperature_K = 373.15;
    options.cavitation_pressure_Pa = 1e5;
    options.tolerance = 1e-7;  // the stopping level of the 2D Swift–Stieber benchmark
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
  Jfo2DInput in;
  Reynolds2DOptions options;
};

/// range(0) = nx, range(1) = n_phi, range(2) = 1 for the piezoviscous oil.
/// `warm`: each solve starts from the previous solution at a 0.5 % different
/// film (as in a crank loop); otherwise cold (1D JFO per column first).
void Solve(benchmark::State& state, bool warm, LinearSolver2D linear) {
  Case c(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)), state.range(2) != 0);
  c.options.linear_solver = linear;
  Reynolds2DWorkspace ws;
  Jfo2DWorkspace jws;
  std::vector<double> h_alt = c.h;
  for (double& v : h_alt) v *= 1.005;
  SolveJfo2D(c.grid, c.oil, c.options, c.in, ws, jws);  // pattern analysis outside the timing
  double iterations = 0.0, krylov = 0.0, slices = 0.0, n = 0.0, fraction = 0.0;
  int k = 0;
  for (auto _ : state) {
    if (!warm) jws.warm = false;
    c.in.film.h_node_m = warm && (k++ % 2) ? std::span<const double>(h_alt) : std::span<const double>(c.h);
    const auto s = SolveJfo2D(c.grid, c.oil, c.options, c.in, ws, jws);
    if (!s.converged) state.SkipWithError("not converged");
    iterations += s.iterations;
    krylov += s.krylov_iterations;
    slices += warm ? 0 : jws.slice_iterations;
    fraction = s.cavitated_fraction();
    n += 1.0;
  }
  c.in.film.h_node_m = c.h;
  jws.warm = false;
  SolveJfo2D(c.grid, c.oil, c.options, c.in, ws, jws);
  state.counters["iterations"] = iterations / n;
  state.counters["krylov_its"] = krylov / n;
  state.counters["slice_its"] = slices / n;
  state.counters["load_N"] = TotalLoad(c.grid, ws, c.options.cavitation_pressure_Pa);
  state.counters["cavitated_fraction"] = fraction;
  state.counters["nodes"] = static_cast<double>(c.grid.size());
}

void BM_Jfo2DLineBicgstabCold(benchmark::State& s) { Solve(s, false, LinearSolver2D::kLineBicgstab); }
void BM_Jfo2DLineBicgstabWarm(benchmark::State& s) { Solve(s, true, LinearSolver2D::kLineBicgstab); }
void BM_Jfo2DSparseLuCold(benchmark::State& s) { Solve(s, false, LinearSolver2D::kDirect); }
void BM_Jfo2DSparseLuWarm(benchmark::State& s) { Solve(s, true, LinearSolver2D::kDirect); }

// The target grid, isoviscous and piezoviscous.
BENCHMARK(BM_Jfo2DLineBicgstabCold)->Args({200, 180, 0})->Args({200, 180, 1})->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Jfo2DLineBicgstabWarm)->Args({200, 180, 0})->Args({200, 180, 1})->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Jfo2DSparseLuCold)->Args({200, 180, 0})->Args({200, 180, 1})->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Jfo2DSparseLuWarm)->Args({200, 180, 0})->Args({200, 180, 1})->Unit(benchmark::kMillisecond);
// Growth with the node count: both directions refined together.
BENCHMARK(BM_Jfo2DLineBicgstabCold)
    ->Args({50, 45, 0})->Args({100, 90, 0})->Args({141, 127, 0})->Args({283, 254, 0})->Args({400, 360, 0})
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Jfo2DLineBicgstabWarm)
    ->Args({50, 45, 0})->Args({100, 90, 0})->Args({141, 127, 0})->Args({283, 254, 0})->Args({400, 360, 0})
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Jfo2DSparseLuCold)->Args({50, 45, 0})->Args({100, 90, 0})->Args({141, 127, 0})->Unit(benchmark::kMillisecond);

}  // namespace
