#pragma once
// Reads back the estimate of a calibration result (calibration.json written
// by `ringsim calibrate`, docs/formats.md "Calibration outputs") as the
// multivariate normal of its fitted parameters: `value`s and the block of
// `covariance` over the non-nuisance entries of `parameter_order` (the
// marginal of the full normal; a trace's phase and offset are rig errors,
// not properties of the engine).
#include <string>

#include "ringsim/inverse/uq.hpp"

namespace ringsim::io {

/// InputError(path, 0, key, reason) when the file cannot be read, is not a
/// calibration result, or a parameter has no covariance (not identifiable)
/// or the block is not positive definite.
inverse::CorrelatedNormal ReadCalibrationNormal(const std::string& path);

}  // namespace ringsim::io
