#pragma once
// Private to src/inverse: the simulated friction traces of every calibration
// trace at one point of parameter space, and their derivatives by central
// differences, computed as one parallel batch (traces × stencil points) and
// kept for the residual blocks that ask next. Ceres evaluates every sample's
// residual block at the same point, so one batch serves them all.
#include <string>
#include <vector>

#include "ringsim/common/crank_trace.hpp"
#include "ringsim/inverse/calibration.hpp"

namespace ringsim::inverse::detail {

class FrictionModel {
 public:
  /// `callbacks` (may be null) serve journaled simulations and see each
  /// batch (calibration.hpp); they must outlive the model.
  FrictionModel(const ParameterSet& parameters, const std::vector<CalibrationTrace>& traces,
                const CalibrationOptions& options, const CalibrationCallbacks* callbacks = nullptr);

  /// Makes friction(t) (and derivative(t, k) when `derivatives`) hold the
  /// values at internal coordinates x[0..n). False when a simulation failed
  /// (last_failure() says why).
  bool Ensure(const double* x, bool derivatives);

  const CrankTrace& friction(std::size_t trace) const { return entries_[current_].friction[trace]; }
  /// d friction / d internal coordinate k [N per internal unit].
  const CrankTrace& derivative(std::size_t trace, std::size_t k) const {
    return entries_[current_].derivative[trace][k];
  }
  /// The internal step used for parameter k at the current point.
  double step(std::size_t k) const { return entries_[current_].steps[k]; }

  /// One simulated friction trace of `trace` at internal coordinates x
  /// (no caching); throws what the simulator throws.
  CrankTrace Simulate(std::size_t trace, const std::vector<double>& x) const;

  long evaluations() const { return evaluations_; }
  long failures() const { return failures_; }
  double model_time_s() const { return model_time_s_; }
  const std::string& last_failure() const { return last_failure_; }
  int threads() const { return threads_; }

 private:
  const ParameterSet& parameters_;
  const std::vector<CalibrationTrace>& traces_;
  CalibrationOptions options_;
  const CalibrationCallbacks* callbacks_ = nullptr;
  int threads_ = 1;

  // The two latest points: LM evaluates a trial point, and when it is
  // rejected (or ends the fit) asks again for the point before it.
  struct Entry {
    std::vector<double> x;
    bool valid = false;
    bool has_derivatives = false;
    std::vector<CrankTrace> friction;
    std::vector<std::vector<CrankTrace>> derivative;
    std::vector<double> steps;
  };
  Entry entries_[2];
  int current_ = 0;  // the entry friction()/derivative() read

  long evaluations_ = 0;
  long failures_ = 0;
  double model_time_s_ = 0.0;
  std::string last_failure_;
};

}  // namespace ringsim::inverse::detail
