// Issue 2 targets: the complementarity (active-set) solver against the seed's
// SOR at equal grid and tolerance (≥ 100× faster, loads within 0.1 %), and
// the growth of the solve time with the node count.
#include <benchmark/benchmark.h>

#include "ringsim/cycle/conjunction.hpp"
#include "ringsim/io/problem_loader.hpp"

namespace {

using ringsim::cycle::ConjunctionCondition;
using ringsim::cycle::ConjunctionModel;
using ringsim::cycle::ConjunctionWorkspace;

ringsim::cycle::Problem SeedProblem(int nodes, ringsim::reynolds::Method method) {
  ringsim::cycle::Problem p =
      ringsim::io::LoadProblem(RINGSIM_PROBLEMS_DIR "/seed_engine_1500rpm.toml");
  p.reynolds.nodes = nodes;
  p.reynolds.method = method;
  // Equal stopping rule for both: the Eq. 20 relative change.
  p.reynolds.tolerance = 1e-7;
  p.reynolds.sor_tolerance = 1e-7;
  p.reynolds.sor_relaxation = 1.9;
  return p;
}

/// Mid-stroke conjunction of the seed engine: 2 µm film, 10 m/s. `warm`:
/// each solve starts from the solution at a film 0.5 % different, as in the
/// crank loop; otherwise every solve starts cold (linear pressure guess).
void Solve(benchmark::State& state, ringsim::reynolds::Method method, bool warm) {
  const auto p = SeedProblem(static_cast<int>(state.range(0)), method);
  const ConjunctionModel model(p);
  ConjunctionCondition c;
  c.sliding_m_s = -10.0;
  c.p_combustion_Pa = 3e5;
  c.p_crankcase_Pa = 1.5e5;
  c.temperature_K = 373.15;
  ConjunctionWorkspace ws;
  double load = 0.0, iterations = 0.0, n = 0.0;
  int k = 0;
  for (auto _ : state) {
    if (!warm) ws.reynolds.warm = false;
    const double h = warm ? 2e-6 * (1.0 + 0.005 * (k++ % 2)) : 2e-6;
    const auto loads = ringsim::cycle::SolveConjunctionLoads(model, c, h, false, ws);
    if (!loads.reynolds.converged) state.SkipWithError("not converged");
    load = loads.film_gauge_N_per_m;
    iterations += loads.reynolds.iterations;
    n += 1.0;
  }
  state.counters["load_N_per_m"] = load;
  state.counters["iterations"] = iterations / n;
}

void BM_ReynoldsLcpCold(benchmark::State& s) { Solve(s, ringsim::reynolds::Method::kLcp, false); }
void BM_ReynoldsSorCold(benchmark::State& s) { Solve(s, ringsim::reynolds::Method::kSor, false); }
void BM_ReynoldsLcpWarm(benchmark::State& s) { Solve(s, ringsim::reynolds::Method::kLcp, true); }
void BM_ReynoldsSorWarm(benchmark::State& s) { Solve(s, ringsim::reynolds::Method::kSor, true); }
BENCHMARK(BM_ReynoldsLcpCold)->Arg(200)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_ReynoldsSorCold)->Arg(200)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_ReynoldsLcpWarm)->Arg(200)->RangeMultiplier(2)->Range(50, 3200)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_ReynoldsSorWarm)->Arg(200)->Unit(benchmark::kMicrosecond);

}  // namespace
