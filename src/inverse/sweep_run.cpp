// Sweep execution: one cycle simulation per point on a thread pool (see header).
#include <algorithm>
#include <cmath>
#include <mutex>

#include "parallel_for.hpp"
#include "ringsim/common/input_error.hpp"
#include "ringsim/cycle/simulator.hpp"
#include "ringsim/inverse/sweep.hpp"

namespace ringsim::inverse {

namespace {

SweepOutcome Summarise(const cycle::CycleResult& r) {
  SweepOutcome o;
  o.ok = true;
  o.cycle_mean_power_W = r.summary.cycle_mean_power_W;
  o.fmep_Pa = r.summary.fmep_Pa;
  for (std::size_t s = 0; s < r.strokes.size(); ++s) {
    o.h_min_um[s] = r.strokes[s].h_min_m * 1e6;
    o.oil_flow_max_g_s = std::max(o.oil_flow_max_g_s, r.strokes[s].oil_flow_max_kg_s * 1e3);
  }
  for (const auto& step : r.steps) o.asperity_load_max_N = std::max(o.asperity_load_max_N, step.asperity_load_N);
  return o;
}

SweepOutcome Failed(const std::string& why) {
  SweepOutcome o;
  o.message = why;
  return o;
}

}  // namespace

SweepOutcome EvaluateSweepPoint(const io::ProblemDocument& document, const ParameterSet& parameters,
                                const std::vector<double>& values) {
  // Every failure becomes the point's outcome: the pool's body must not throw,
  // and a sweep's purpose includes finding where the model stops working.
  try {
    return Summarise(cycle::SimulateCycle(parameters.Apply(document, values).Build()));
  } catch (const InputError& e) {
    return Failed(std::string("input error: ") + e.what());
  } catch (const SolverError& e) {
    return Failed(std::string("solver error: ") + e.what());
  } catch (const std::exception& e) {
    return Failed(std::string("error: ") + e.what());
  }
}

std::vector<SweepOutcome> RunSweep(const io::ProblemDocument& document, const SweepStudy& study,
                                   const std::vector<int>& todo, const SweepDone& done) {
  std::vector<FreeParameter> freed;
  // Unbounded: a sweep only sets values, it searches nothing.
  for (const auto& path : study.paths) {
    FreeParameter p;
    p.path = path;
    freed.push_back(p);
  }
  const ParameterSet parameters(std::move(freed), document);
  std::vector<SweepOutcome> out(study.points.size());
  std::mutex mutex;
  detail::ParallelFor(static_cast<int>(todo.size()), study.options.threads, [&](int t) {
    const int k = todo[static_cast<std::size_t>(t)];
    SweepOutcome o = EvaluateSweepPoint(document, parameters, study.points[static_cast<std::size_t>(k)]);
    const std::lock_guard<std::mutex> lock(mutex);
    out[static_cast<std::size_t>(k)] = o;
    if (done) done(k, o);
  });
  return out;
}

}  // namespace ringsim::inverse
