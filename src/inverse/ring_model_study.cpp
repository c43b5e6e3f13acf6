// The rigid-vs-elastic study: one cycle per (model, speed) on a thread pool (see header).
#include "ringsim/inverse/ring_model_study.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <mutex>
#include <set>

#include "parallel_for.hpp"
#include "ringsim/common/input_error.hpp"
#include "ringsim/cycle/simulator.hpp"
#include "ringsim/io/enum_names.hpp"

namespace ringsim::inverse {

namespace {

/// Thrown from the progress callback of a run that another run's failure
/// stops; it never leaves RunRingModelStudy.
struct Cancelled {};

std::string ModelName(ring::RingModel m) { return std::string(io::ToString(m)); }

}  // namespace

bool RingModelStudyOptions::IsValid(std::string* why) const {
  if (threads < 0) {
    if (why) *why = "threads must be ≥ 0 (0 = all cores)";
    return false;
  }
  if (!(trace_window_deg > 0.0 && trace_window_deg <= 360.0)) {
    if (why) *why = "trace_window_deg must be in (0, 360]";
    return false;
  }
  return true;
}

bool RingModelStudy::IsValid(std::string* why) const {
  if (models.empty()) {
    if (why) *why = "models must name at least one ring model";
    return false;
  }
  if (std::set<ring::RingModel>(models.begin(), models.end()).size() != models.size()) {
    if (why) *why = "models lists a model twice";
    return false;
  }
  if (speeds_rpm.empty()) {
    if (why) *why = "speeds_rpm must list at least one speed";
    return false;
  }
  for (double s : speeds_rpm)
    if (!(std::isfinite(s) && s > 0.0)) {
      if (why) *why = "every speed must be a finite number > 0 rpm";
      return false;
    }
  if (std::set<double>(speeds_rpm.begin(), speeds_rpm.end()).size() != speeds_rpm.size()) {
    if (why) *why = "speeds_rpm lists a speed twice";
    return false;
  }
  return options.IsValid(why);
}

std::array<StrokeFigures, 4> StrokeTableFigures(const std::vector<cycle::CrankStepResult>& steps) {
  const auto strokes = cycle::SummariseStrokes(steps);
  std::array<StrokeFigures, 4> out;
  for (std::size_t k = 0; k < strokes.size(); ++k) {
    out[k].h_min_um = strokes[k].h_min_m * 1e6;
    out[k].h_max_um = strokes[k].h_max_m * 1e6;
    out[k].power_max_W = strokes[k].power_max_W;
    out[k].oil_flow_max_g_s = strokes[k].oil_flow_max_kg_s * 1e3;
  }
  return out;
}

double PercentDifference(double rigid, double elastic) {
  if (!std::isfinite(rigid) || !std::isfinite(elastic) || rigid == 0.0) return NAN;
  return 100.0 * (elastic - rigid) / rigid;
}

bool RingModelStudyResult::ok() const {
  return std::all_of(runs.begin(), runs.end(), [](const RingModelRun& r) { return r.ok; });
}

const RingModelRun* RingModelStudyResult::FirstFailure() const {
  for (const auto& r : runs)
    if (!r.ok && !r.cancelled) return &r;
  return nullptr;
}

io::ProblemDocument StudyRunDocument(const io::ProblemDocument& document, ring::RingModel model,
                                     double speed_rpm) {
  io::ProblemDocument d = document;
  std::string literal = "\"";
  (literal += ModelName(model)) += '"';
  d.SetLiteral("ring.model", literal);
  d.SetNumber("engine.speed_rpm", speed_rpm);
  return d;
}

RingModelStudyResult RunRingModelStudy(const io::ProblemDocument& document, const RingModelStudy& study,
                                       const RingModelRunDone& done) {
  const auto t0 = std::chrono::steady_clock::now();
  const int speeds = static_cast<int>(study.speeds_rpm.size());
  const int total = static_cast<int>(study.models.size()) * speeds;
  RingModelStudyResult result;
  result.runs.resize(static_cast<std::size_t>(total));
  std::vector<int> order;
  for (int k = 0; k < total; ++k) {
    RingModelRun& r = result.runs[static_cast<std::size_t>(k)];
    r.model = study.models[static_cast<std::size_t>(k / speeds)];
    r.speed_rpm = study.speeds_rpm[static_cast<std::size_t>(k % speeds)];
    order.push_back(k);
  }
  // The elastic cycles cost several film solves per step: start them first
  // so that the cheap rigid runs fill the threads at the end.
  std::stable_partition(order.begin(), order.end(), [&](int k) {
    return result.runs[static_cast<std::size_t>(k)].model == ring::RingModel::kElastic;
  });

  std::atomic<bool> failed{false};
  std::mutex mutex;
  int finished = 0;
  const double lo = 360.0 - study.options.trace_window_deg, hi = 360.0 + study.options.trace_window_deg;
  detail::ParallelFor(total, study.options.threads, [&](int t) {
    RingModelRun& run = result.runs[static_cast<std::size_t>(order[static_cast<std::size_t>(t)])];
    if (failed) {
      run.cancelled = true;
    } else {
      // Every failure becomes the run's outcome: the pool's body must not throw.
      try {
        const cycle::Problem problem = StudyRunDocument(document, run.model, run.speed_rpm).Build();
        cycle::RunOptions options;
        options.progress = [&failed](int, double) {
          if (failed) throw Cancelled{};
        };
        const cycle::CycleResult r = cycle::SimulateCycle(problem, options);
        run.strokes = StrokeTableFigures(r.steps);
        for (const auto& step : r.steps) {
          if (step.crank_deg >= lo && step.crank_deg <= hi) run.tdc_steps.push_back(step);
          run.ring_deflection_max_um =
              std::max({run.ring_deflection_max_um, std::abs(step.ring_deflection_min_m) * 1e6,
                        std::abs(step.ring_deflection_max_m) * 1e6});
          run.film_variation_max_um =
              std::max(run.film_variation_max_um, (step.delta_max_m - step.delta_min_m) * 1e6);
        }
        run.summary = r.summary;
        run.ok = true;
      } catch (const Cancelled&) {
        run.cancelled = true;
      } catch (const InputError& e) {
        run.message = std::string("input error: ") + e.what();
      } catch (const SolverError& e) {
        run.message = e.what();  // names the crank angle, iteration and residual
      } catch (const std::exception& e) {
        run.message = std::string("error: ") + e.what();
      }
      if (!run.ok && !run.cancelled) failed = true;
    }
    const std::lock_guard<std::mutex> lock(mutex);
    ++finished;
    if (done) done(run, finished, total);
  });
  result.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return result;
}

}  // namespace ringsim::inverse
