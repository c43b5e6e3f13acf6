#pragma once
// Moving a crank-angle quantity between the simulator's crank grid and the
// angles of a measured trace, to compare or fit one against the other. Both
// directions are periodic linear interpolation over the 720° cycle
// (CrankTrace::At, SPEC §1): linear because measured traces are dense and
// noisy, so a higher-order interpolant would only add overshoot, and because
// it is exact for piecewise-linear data (tests check it).
#include <vector>

#include "ringsim/common/crank_trace.hpp"

namespace ringsim {

/// Model → measurement: the values of `model` (a trace on the simulator's
/// crank grid, e.g. friction_N of a cycle result) at each of `crank_deg`,
/// read at θ + phase_offset_deg and wrapped into [0, 720). A positive offset
/// δ pairs the measured sample at θ with the model at θ + δ: it corrects a
/// measured angle scale that reads δ too low (features appear δ early).
/// `model` must satisfy CrankTrace::IsValid; offset in crank degrees, finite.
std::vector<double> SampleTrace(const CrankTrace& model, const std::vector<double>& crank_deg,
                                double phase_offset_deg = 0.0);

/// Measurement → model grid: the samples (sample_deg strictly increasing,
/// within [0, 720], ≥ 2 of them, as io::LoadFrictionTrace guarantees) linearly
/// interpolated at each angle of `grid_deg`. Angles before the first sample or
/// after the last are interpolated across the wrap, between the last sample
/// and the first + 720°. No coverage is required: a gap in the samples is
/// bridged by a straight line, so check CrankTrace::IsValid on the samples when
/// the result must stand for the whole cycle.
std::vector<double> ResampleOntoGrid(const std::vector<double>& sample_deg,
                                     const std::vector<double>& sample_values,
                                     const std::vector<double>& grid_deg);

}  // namespace ringsim
