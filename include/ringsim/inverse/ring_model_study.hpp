#pragma once
// The seed's rigid-vs-elastic study (issue 4, part 6; seed §3, Tables 4–6,
// Figures 5–9): the problem simulated with each ring model at each engine
// speed, everything else as written, and the per-stroke figures of the
// seed's tables taken from each periodic cycle. Unlike a sweep, a study is
// complete or nothing: a run that fails stops the others, and the caller
// reports that run (model, speed, crank angle) instead of writing tables
// with holes.
#include <array>
#include <functional>
#include <string>
#include <vector>

#include "ringsim/cycle/cycle_result.hpp"
#include "ringsim/io/problem_document.hpp"
#include "ringsim/ring/structure_spec.hpp"

namespace ringsim::inverse {

struct RingModelStudyOptions {
  int threads = 0;                 ///< threads over the runs; 0 → all cores
  /// Half-width of the friction traces' window around firing TDC, 360° ± this
  /// (seed Figures 6 and 7) [deg]; in (0, 360].
  double trace_window_deg = 40.0;
  bool IsValid(std::string* why) const;
};

/// What [study] describes: every model at every speed.
struct RingModelStudy {
  std::vector<ring::RingModel> models{ring::RingModel::kRigid, ring::RingModel::kElastic};
  std::vector<double> speeds_rpm{1000.0, 1500.0, 2000.0};  ///< engine speeds [rpm], each > 0, distinct
  RingModelStudyOptions options;
  bool IsValid(std::string* why) const;
};

/// The seed's per-stroke figures (Tables 4–6) in the units of study.json.
struct StrokeFigures {
  double h_min_um = 0.0;          ///< minimum of h_m over the stroke [µm] (Table 4, Figure 5)
  double h_max_um = 0.0;          ///< maximum of h_m over the stroke [µm]
  double power_max_W = 0.0;       ///< maximum friction power |f U_p| [W] (Table 5, Figure 8)
  double oil_flow_max_g_s = 0.0;  ///< maximum |ṁ| through the conjunction [g/s] (Table 6, Figure 9)
};

/// The figures of each stroke (cycle::kStrokeNames order) of a cycle trace.
std::array<StrokeFigures, 4> StrokeTableFigures(const std::vector<cycle::CrankStepResult>& steps);

/// 100·(elastic − rigid)/rigid, the seed's "percentage difference" [%];
/// NaN when rigid is 0 or either value is not finite.
double PercentDifference(double rigid, double elastic);

struct RingModelRun {
  ring::RingModel model = ring::RingModel::kRigid;
  double speed_rpm = 0.0;
  bool ok = false;
  bool cancelled = false;  ///< stopped (or never started) because another run failed
  /// When !ok and !cancelled: why. A solver failure's own message ("crank
  /// angle θ deg (cycle n): …"); other errors prefixed "input error: " or "error: ".
  std::string message;
  std::array<StrokeFigures, 4> strokes{};
  /// The steps of the periodic cycle within trace_window_deg of 360°.
  std::vector<cycle::CrankStepResult> tdc_steps;
  /// Over the periodic cycle: the largest |w| of the elastic ring's radial
  /// deflection (0 for the rigid ring) and the largest variation of the
  /// film's reference around the ring, Δ_max − Δ_min (CrankStepResult) [µm].
  double ring_deflection_max_um = 0.0;
  double film_variation_max_um = 0.0;
  cycle::CycleSummary summary;
};

struct RingModelStudyResult {
  /// Model-major: runs[m · speeds + s] is models[m] at speeds_rpm[s].
  std::vector<RingModelRun> runs;
  double wall_time_s = 0.0;
  /// Whether every run finished.
  bool ok() const;
  /// The first run that failed (not a cancelled one), or null.
  const RingModelRun* FirstFailure() const;
};

/// The document of one run: `document` with ring.model and engine.speed_rpm set.
io::ProblemDocument StudyRunDocument(const io::ProblemDocument& document, ring::RingModel model,
                                     double speed_rpm);

/// Called (serialised) as each run ends, ok or not; `finished` counts them.
using RingModelRunDone = std::function<void(const RingModelRun& run, int finished, int total)>;

/// Runs every (model, speed) of `study` on options.threads threads, the
/// elastic runs (the slow ones) first. A run that fails stops those still
/// running at their next progress report, and those not started are not
/// run: both come back `cancelled`.
RingModelStudyResult RunRingModelStudy(const io::ProblemDocument& document, const RingModelStudy& study,
                                       const RingModelRunDone& done = {});

}  // namespace ringsim::inverse
