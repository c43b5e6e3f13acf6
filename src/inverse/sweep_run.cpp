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
  for (const auto& step : r.steps) {
    o.asperity_load_max_N = std::max(o.asperity_load_max_N, step.asperity_load_N);
    o.crank_deg.push_back(step.crank_deg);
    o.friction_N.push_back(step.friction_N);
    o.h_min_trace_um.push_back(step.h_min_m * 1e6);
  }
  return o;
}

SweepOutcome Failed(const std::string& why) {
  SweepOutcome o;
  o.message = why;
  return o;
}

}  // namespace

const std::vector<std::string>& SweepOutputNames() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n = {"cycle_mean_power_W", "fmep_Pa"};
    for (const char* s : cycle::kStrokeNames) n.push_back(std::string("h_min_") + s + "_um");
    n.push_back("asperity_load_max_N");
    n.push_back("oil_flow_max_g_s");
    return n;
  }();
  return names;
}

std::vector<double> SweepOutputValues(const SweepOutcome& o) {
  std::vector<double> v = {o.cycle_mean_power_W, o.fmep_Pa};
  v.insert(v.end(), o.h_min_um.begin(), o.h_min_um.end());
  v.push_back(o.asperity_load_max_N);
  v.push_back(o.oil_flow_max_g_s);
  return v;
}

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
                                   const std::vector<int>& todo, const SweepDone& done, const SweepStop& stop) {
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
    if (stop && stop()) return;
    const int k = todo[static_cast<std::size_t>(t)];
    SweepOutcome o = EvaluateSweepPoint(document, parameters, study.points[static_cast<std::size_t>(k)]);
    const std::lock_guard<std::mutex> lock(mutex);
    out[static_cast<std::size_t>(k)] = o;
    if (done) done(k, o);
  });
  return out;
}

}  // namespace ringsim::inverse
