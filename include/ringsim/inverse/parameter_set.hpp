#pragma once
// ParameterSet (DESIGN.md): named numbers of a problem, addressed by their
// problem-file key ("contact.boundary_shear_coefficient",
// "ring.tangential_tension_N", "ring.profile.crown_height_um", …), freed for
// calibration, design or sampling. One mechanism for the three inverse tools.
//
// Values are in the key's file unit (the unit in its name). The solvers see
// internal coordinates: the value itself, or its natural log when the
// parameter is log-scaled (for positive quantities spanning decades).
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "ringsim/io/problem_document.hpp"

namespace ringsim::inverse {

struct GaussianPrior {
  double mean = 0.0;   ///< file units
  double sigma = 0.0;  ///< file units, > 0
};

struct FreeParameter {
  std::string path;  ///< problem-file key, e.g. "oil.cross_k"
  /// Starting value [file units]; NaN → the problem's own value.
  double initial = std::numeric_limits<double>::quiet_NaN();
  double lower = -std::numeric_limits<double>::infinity();  ///< [file units]
  double upper = std::numeric_limits<double>::infinity();   ///< [file units]
  std::optional<GaussianPrior> prior;
  bool log_scale = false;  ///< internal coordinate ln(value); needs lower > 0 or none (then > 0)
  /// Rules: a path; lower < upper; initial (when given) within the bounds;
  /// log_scale only with lower ≥ 0 and a positive initial; prior σ > 0.
  bool IsValid(std::string* why) const;
};

class ParameterSet {
 public:
  ParameterSet() = default;
  /// Checks each path against `reference` (a real-valued key of its models)
  /// and resolves NaN initial values from it. Throws InputError naming the
  /// path and the rule.
  ParameterSet(std::vector<FreeParameter> parameters, const io::ProblemDocument& reference);

  std::size_t size() const { return parameters_.size(); }
  const FreeParameter& operator[](std::size_t i) const { return parameters_[i]; }
  const std::vector<FreeParameter>& parameters() const { return parameters_; }
  std::vector<std::string> names() const;
  std::vector<double> initial_values() const;

  double ToInternal(std::size_t i, double value) const;
  double FromInternal(std::size_t i, double internal) const;
  /// d value / d internal at `internal` (1, or the value for log scale).
  double ValuePerInternal(std::size_t i, double internal) const;
  std::vector<double> ToInternal(const std::vector<double>& values) const;
  std::vector<double> FromInternal(const std::vector<double>& internal) const;
  double InternalLower(std::size_t i) const;
  double InternalUpper(std::size_t i) const;

  /// `document` with the parameters set to `values` (file units).
  io::ProblemDocument Apply(const io::ProblemDocument& document,
                            const std::vector<double>& values) const;

 private:
  std::vector<FreeParameter> parameters_;
};

}  // namespace ringsim::inverse
