#pragma once
// Shared pieces of the calibration tests: the fast twin problem, synthetic
// traces made from it, and a free-parameter shorthand.
#include <string>
#include <vector>

#include "ringsim/inverse/calibration.hpp"
#include "ringsim/inverse/synthetic_trace.hpp"

namespace ringsim::inverse::testing {

inline const std::string kTwinProblem = std::string(RINGSIM_TEST_DATA_DIR) + "/inverse/twin_fast.toml";

inline FreeParameter Free(std::string path, double initial, double lower, double upper,
                          bool log_scale = false) {
  FreeParameter p;
  p.path = std::move(path);
  p.initial = initial;
  p.lower = lower;
  p.upper = upper;
  p.log_scale = log_scale;
  return p;
}

/// The twin problem at `speed_rpm`, as a document.
inline io::ProblemDocument TwinDocument(double speed_rpm = 1500.0) {
  io::ProblemDocument doc = io::ProblemDocument::Load(kTwinProblem);
  doc.SetNumber("engine.speed_rpm", speed_rpm);
  return doc;
}

/// A calibration trace whose "measurement" is the model at `doc` plus noise.
inline CalibrationTrace TwinTrace(const io::ProblemDocument& doc, double noise_N, std::uint64_t seed,
                                  double every_deg = 6.0) {
  SyntheticTraceOptions o;
  o.every_deg = every_deg;
  o.noise_N = noise_N;
  o.seed = seed;
  const cycle::Problem p = doc.Build();
  return CalibrationTrace{"rpm" + std::to_string(static_cast<int>(p.engine.speed_rpm)), doc,
                          SyntheticTrace(p, o)};
}

}  // namespace ringsim::inverse::testing
