#pragma once
// Shared by the cycle benchmarks: runs SimulateCycle on `p` and reports
// cycles_per_run, s_per_cycle and solves_per_step.
#include <benchmark/benchmark.h>

#include <cmath>
#include <exception>

#include "ringsim/cycle/simulator.hpp"

namespace ringsim::bench {

/// `each` (optional) sees every run's result, for a benchmark's own counters.
template <typename Each = void (*)(const cycle::CycleResult&)>
inline void TimeCycles(benchmark::State& state, const cycle::Problem& p, Each each = [](const cycle::CycleResult&) {}) {
  const double steps_per_cycle = std::round(720.0 / p.cycle.crank_step_deg);
  double cycles = 0.0, solves = 0.0, runs = 0.0, fmep = 0.0;
  for (auto _ : state) {
    cycle::CycleResult r;
    try {
      r = cycle::SimulateCycle(p);
    } catch (const std::exception& e) {  // a solver error is a result to report, not a crash
      state.SkipWithError(e.what());
      break;
    }
    // Cycles simulated, counted in crank steps: the cycles until periodic
    // plus the one step of the next cycle that proves it (counting that
    // step as a whole cycle would flatter the time per cycle by ~1.5×).
    const double steps = std::round(r.summary.total_reynolds_solves / r.summary.mean_reynolds_solves);
    cycles += steps / steps_per_cycle;
    solves += r.summary.mean_reynolds_solves;
    runs += 1.0;
    // A const copy: with the non-const DoNotOptimize ("+m,r") GCC 12 wrote
    // the register holding mean_reynolds_solves back into
    // r.summary.fmep_Pa, which `each` and the counter would then read.
    const double fmep_Pa = r.summary.fmep_Pa;
    benchmark::DoNotOptimize(fmep_Pa);
    fmep += fmep_Pa;
    each(r);
  }
  state.counters["cycles_per_run"] = cycles / runs;
  // Seconds per simulated cycle (kIsRate|kInvert divides elapsed time by the count).
  state.counters["s_per_cycle"] =
      benchmark::Counter(cycles, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  state.counters["solves_per_step"] = solves / runs;
  state.counters["fmep_Pa"] = fmep / runs;  // the answer timed, to compare runs
}

}  // namespace ringsim::bench
