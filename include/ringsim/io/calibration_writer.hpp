#pragma once
// Outputs of `ringsim calibrate` (docs/formats.md, "Calibration outputs"):
//  - calibration.json: parameters (initial, value, std_error, bounds),
//    correlation, singular values, warnings, fit statistics, iteration log;
//  - fit_<trace>.csv: crank_deg, measured_N, model_N, residual_N, sigma_N;
//  - calibrated.toml: the user's problem file with the fitted values
//    (ProblemDocument edits), ready for `ringsim simulate`.
#include <string>

#include "ringsim/inverse/calibration.hpp"
#include "ringsim/io/calibration_section.hpp"

namespace ringsim::io {

std::string CalibrationJson(const CalibrationSetup& setup, const inverse::CalibrationResult& result);
std::string FitCsv(const inverse::TraceFit& fit);
/// Renders every file, then writes each atomically into `dir`.
void WriteCalibrationOutputs(const std::string& dir, const ProblemDocument& document,
                             const CalibrationSetup& setup, const inverse::CalibrationResult& result);

}  // namespace ringsim::io
