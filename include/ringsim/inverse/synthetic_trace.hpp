#pragma once
// Synthetic friction traces for twin experiments and the shipped
// measurements/: the simulator's friction at stated parameters, sampled at
// regular crank angles, plus seeded Gaussian noise (and optionally the rig
// nuisances the calibration can fit: a phase shift and a constant offset).
#include <cstdint>
#include <string>

#include "ringsim/cycle/problem.hpp"
#include "ringsim/io/measurement.hpp"

namespace ringsim::inverse {

struct SyntheticTraceOptions {
  double every_deg = 2.0;      ///< sample spacing, from 0° [°]; divides 720
  double noise_N = 0.0;        ///< σ of the added Gaussian noise [N]; ≥ 0
  std::uint64_t seed = 1;      ///< of the noise (mt19937_64 + Box–Muller: the same on every platform)
  double phase_deg = 0.0;      ///< sample at θ has the model's value at θ + phase [°]
  double offset_N = 0.0;       ///< added to every sample [N]
  bool write_sigma = true;     ///< fill sigma_N with noise_N (when > 0)
  bool IsValid(std::string* why) const;
};

/// Simulates `problem` and samples its friction trace. Metadata records the
/// options and the problem's name.
io::FrictionTrace SyntheticTrace(const cycle::Problem& problem, const SyntheticTraceOptions& options);

}  // namespace ringsim::inverse
