#pragma once
// The [calibration] section of a problem file (docs/formats.md): the freed
// parameters, the measured traces with their operating points, and the fit
// settings. The problem loader skips the section; this reads it, loading
// every measurement file, with each rejection an InputError
// `file:line: calibration.key: reason`.
#include <vector>

#include "ringsim/inverse/calibration.hpp"
#include "ringsim/io/problem_document.hpp"

namespace ringsim::io {

struct CalibrationSetup {
  inverse::ParameterSet parameters;
  std::vector<inverse::CalibrationTrace> traces;
  inverse::CalibrationOptions options;
};

/// Reads and checks the section of `document`; measurement and problem
/// files it names are relative to the document's folder.
CalibrationSetup ReadCalibrationSection(const ProblemDocument& document);

}  // namespace ringsim::io
