// FrictionModel: simulated friction traces and their finite-difference
// derivatives for the calibration (see header).
#include "friction_model.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <exception>
#include <mutex>

#include "parallel_for.hpp"
#include "ringsim/common/input_error.hpp"
#include "ringsim/cycle/simulator.hpp"

namespace ringsim::inverse::detail {
namespace {

// Where the stencil of parameter k lies: centred when the bounds allow, else
// second-order one-sided (3 points) so the derivative keeps its O(h²) error.
enum class Stencil { kCentral, kForward, kBackward };

struct Point {
  std::size_t trace;
  int slot;  // 0 = centre, 1 + 2k (+h or first one-sided point), 2 + 2k
};

}  // namespace

FrictionModel::FrictionModel(const ParameterSet& parameters,
                             const std::vector<CalibrationTrace>& traces,
                             const CalibrationOptions& options, const CalibrationCallbacks* callbacks)
    : parameters_(parameters),
      traces_(traces),
      options_(options),
      callbacks_(callbacks),
      threads_(ResolveThreads(options.threads)) {
  for (Entry& e : entries_) {
    e.friction.resize(traces.size());
    e.derivative.assign(traces.size(), std::vector<CrankTrace>(parameters.size()));
    e.steps.assign(parameters.size(), 0.0);
  }
}

CrankTrace FrictionModel::Simulate(std::size_t trace, const std::vector<double>& x) const {
  cycle::Problem problem = parameters_.Apply(traces_[trace].problem, parameters_.FromInternal(x)).Build();
  problem.cycle.load_tolerance = std::min(problem.cycle.load_tolerance, options_.inner_load_tolerance);
  const cycle::CycleResult result = cycle::SimulateCycle(problem);
  std::vector<double> angle, friction;
  angle.reserve(result.steps.size());
  friction.reserve(result.steps.size());
  for (const auto& s : result.steps) {
    angle.push_back(s.crank_deg);
    friction.push_back(s.friction_N);
  }
  return CrankTrace(std::move(angle), std::move(friction));
}

bool FrictionModel::Ensure(const double* x, bool derivatives) {
  const std::size_t n = parameters_.size();
  const std::vector<double> point(x, x + n);
  // A cached point: make it current. Otherwise overwrite the older entry.
  for (int e = 0; e < 2; ++e)
    if (entries_[e].valid && entries_[e].x == point && (!derivatives || entries_[e].has_derivatives)) {
      current_ = e;
      return true;
    }
  int slot = 1 - current_;
  for (int e = 0; e < 2; ++e)
    if (entries_[e].valid && entries_[e].x == point) slot = e;  // values there, derivatives missing
  Entry& entry = entries_[slot];
  const bool same = entry.valid && entry.x == point;

  // The stencil of each parameter at this point.
  std::vector<Stencil> stencil(n, Stencil::kCentral);
  std::vector<double> h(n, 0.0);
  for (std::size_t k = 0; k < n; ++k) {
    const FreeParameter& p = parameters_[k];
    double scale = 1.0;  // log-scaled: the step is relative in the value
    if (!p.log_scale) {
      scale = std::abs(point[k]);
      if (!(scale > 0.0)) scale = std::abs(p.initial);
      if (!(scale > 0.0))
        scale = std::isfinite(p.upper - p.lower) ? 0.01 * (p.upper - p.lower) : 1.0;
    }
    h[k] = options_.difference_step * scale;
    const double lo = parameters_.InternalLower(k), hi = parameters_.InternalUpper(k);
    if (point[k] - h[k] < lo) stencil[k] = Stencil::kForward;
    else if (point[k] + h[k] > hi) stencil[k] = Stencil::kBackward;
  }

  // Jobs: the centre unless cached, and two stencil points per parameter.
  std::vector<Point> jobs;
  for (std::size_t t = 0; t < traces_.size(); ++t) {
    if (!same) jobs.push_back({t, 0});
    if (derivatives)
      for (std::size_t k = 0; k < n; ++k) {
        jobs.push_back({t, static_cast<int>(1 + 2 * k)});
        jobs.push_back({t, static_cast<int>(2 + 2 * k)});
      }
  }
  auto coordinates = [&](int slot) {
    std::vector<double> xs = point;
    if (slot == 0) return xs;
    const std::size_t k = static_cast<std::size_t>(slot - 1) / 2;
    const bool first = (slot - 1) % 2 == 0;
    switch (stencil[k]) {
      case Stencil::kCentral: xs[k] += first ? h[k] : -h[k]; break;
      case Stencil::kForward: xs[k] += first ? h[k] : 2.0 * h[k]; break;
      case Stencil::kBackward: xs[k] -= first ? h[k] : 2.0 * h[k]; break;
    }
    return xs;
  };

  std::vector<CrankTrace> out(jobs.size());
  std::vector<std::string> errors(jobs.size());
  std::vector<double> seconds(jobs.size(), 0.0);
  // Outcomes a resumed run's journal knows are served in job order (the
  // order does not depend on the threads); the rest are simulated.
  std::vector<int> pending;
  for (std::size_t j = 0; j < jobs.size(); ++j) {
    CalibrationSimulation known;
    if (callbacks_ && callbacks_->recorded &&
        callbacks_->recorded(jobs[j].trace, coordinates(jobs[j].slot), &known)) {
      if (known.failed) errors[j] = known.failure;
      else out[j] = CrankTrace(std::move(known.crank_deg), std::move(known.friction_N));
      seconds[j] = known.seconds;
    } else {
      pending.push_back(static_cast<int>(j));
    }
  }
  ParallelFor(static_cast<int>(pending.size()), threads_, [&](int p) {
    const int j = pending[static_cast<std::size_t>(p)];
    const auto start = std::chrono::steady_clock::now();
    try {
      out[j] = Simulate(jobs[j].trace, coordinates(jobs[j].slot));
    } catch (const std::exception& e) {
      errors[j] = traces_[jobs[j].trace].name + ": " + e.what();
    }
    seconds[j] = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  });
  if (callbacks_ && callbacks_->on_simulated && !pending.empty()) {
    std::vector<CalibrationSimulation> batch;
    batch.reserve(pending.size());
    for (int j : pending) {
      CalibrationSimulation s;
      s.trace = jobs[j].trace;
      s.x = coordinates(jobs[j].slot);
      s.failed = !errors[j].empty();
      s.failure = errors[j];
      if (!s.failed) {
        s.crank_deg = out[j].crank_deg();
        s.friction_N = out[j].values();
      }
      s.seconds = seconds[j];
      batch.push_back(std::move(s));
    }
    callbacks_->on_simulated(batch);
  }
  evaluations_ += static_cast<long>(jobs.size());
  for (double s : seconds) model_time_s_ += s;
  bool failed = false;
  for (const std::string& e : errors)
    if (!e.empty()) {
      ++failures_;
      last_failure_ = e;
      failed = true;
    }
  if (failed) {
    entry.valid = false;
    return false;
  }

  // Centre values, then the derivative of each trace per parameter.
  std::vector<std::vector<const CrankTrace*>> at(traces_.size(),
                                                 std::vector<const CrankTrace*>(1 + 2 * n, nullptr));
  for (std::size_t j = 0; j < jobs.size(); ++j) at[jobs[j].trace][jobs[j].slot] = &out[j];
  for (std::size_t t = 0; t < traces_.size(); ++t) {
    if (!same) entry.friction[t] = *at[t][0];
    if (!derivatives) continue;
    const std::vector<double>& f0 = entry.friction[t].values();
    for (std::size_t k = 0; k < n; ++k) {
      const std::vector<double>& a = at[t][1 + 2 * k]->values();
      const std::vector<double>& b = at[t][2 + 2 * k]->values();
      std::vector<double> d(f0.size());
      for (std::size_t i = 0; i < f0.size(); ++i) {
        switch (stencil[k]) {
          case Stencil::kCentral: d[i] = (a[i] - b[i]) / (2.0 * h[k]); break;
          case Stencil::kForward: d[i] = (-3.0 * f0[i] + 4.0 * a[i] - b[i]) / (2.0 * h[k]); break;
          case Stencil::kBackward: d[i] = (3.0 * f0[i] - 4.0 * a[i] + b[i]) / (2.0 * h[k]); break;
        }
      }
      entry.derivative[t][k] = CrankTrace(entry.friction[t].crank_deg(), std::move(d));
    }
  }
  entry.x = point;
  entry.valid = true;
  entry.has_derivatives = derivatives;
  entry.steps = h;
  current_ = slot;
  return true;
}

}  // namespace ringsim::inverse::detail
