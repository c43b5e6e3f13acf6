#pragma once
// Parameter sweeps (issue 8, part 1): the problem simulated at each point of
// a full-factorial grid or of a list, over ParameterSet paths. Points are
// independent simulations, run on a thread pool; a point that cannot be
// built or solved is an outcome with its reason, not an exception, so one
// bad corner never loses the rest of the sweep.
#include <array>
#include <functional>
#include <string>
#include <vector>

#include "ringsim/inverse/parameter_set.hpp"
#include "ringsim/io/problem_document.hpp"

namespace ringsim::inverse {

struct SweepOptions {
  int threads = 0;  ///< 0 → all cores
  bool IsValid(std::string* why) const;
};

/// What [sweep] describes, expanded: one value per path for every point.
struct SweepStudy {
  std::vector<std::string> paths;           ///< the CSV input columns, in file order
  std::vector<std::vector<double>> points;  ///< points[k][j]: value of paths[j] [file units]
  SweepOptions options;
};

/// `count` values evenly spaced from lower to upper (both included; count 1 → lower).
std::vector<double> Linspace(double lower, double upper, int count);
/// `count` values evenly spaced in log from lower to upper (lower > 0).
std::vector<double> Logspace(double lower, double upper, int count);
/// Every combination of the axes; the last axis varies fastest.
std::vector<std::vector<double>> FullFactorial(const std::vector<std::vector<double>>& axes);

struct SweepOutcome {
  bool ok = false;
  std::string message;  ///< the reason when !ok
  double cycle_mean_power_W = 0.0;
  double fmep_Pa = 0.0;
  std::array<double, 4> h_min_um{};  ///< per stroke, cycle::kStrokeNames order
  double asperity_load_max_N = 0.0;
  double oil_flow_max_g_s = 0.0;     ///< max |ṁ| over the cycle
  /// The periodic cycle's traces (empty when !ok), for the bands of a UQ study.
  std::vector<double> crank_deg;
  std::vector<double> friction_N;
  std::vector<double> h_min_trace_um;
};

/// The scalar outputs of an outcome, named with their units as in sweep.csv:
/// cycle_mean_power_W, fmep_Pa, h_min_<stroke>_um, asperity_load_max_N, oil_flow_max_g_s.
const std::vector<std::string>& SweepOutputNames();
/// Their values, in SweepOutputNames() order.
std::vector<double> SweepOutputValues(const SweepOutcome& outcome);

/// Simulates `document` with `parameters` set to `values`.
SweepOutcome EvaluateSweepPoint(const io::ProblemDocument& document, const ParameterSet& parameters,
                                const std::vector<double>& values);

/// Called (serialised) when point `index` is done.
using SweepDone = std::function<void(int index, const SweepOutcome&)>;

/// Polled before each point starts; true: the point is not run.
using SweepStop = std::function<bool()>;

/// Runs the points whose indices are in `todo` on study.options.threads
/// threads; results indexed like study.points (entries not in `todo` stay
/// default). Once `stop` says true no further point starts (those under way
/// finish and are reported to `done`); the points skipped get no `done` call.
std::vector<SweepOutcome> RunSweep(const io::ProblemDocument& document, const SweepStudy& study,
                                   const std::vector<int>& todo, const SweepDone& done = {},
                                   const SweepStop& stop = {});

}  // namespace ringsim::inverse
