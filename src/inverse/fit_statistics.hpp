#pragma once
// Private to src/inverse: what a finished calibration reports besides the
// fitted numbers — fits per trace, standard errors and correlations from
// ceres::Covariance, the singular values of the column-normalised Jacobian
// and the identifiability warnings (docs/theory.md, "Calibration").
#include <ceres/ceres.h>

#include <vector>

#include "friction_model.hpp"
#include "ringsim/inverse/calibration.hpp"

namespace ringsim::inverse::detail {

/// Fills result->{parameters, fitted_values, covariance, correlation,
/// singular_values, covariance_scaled, residual_variance, residuals,
/// rms_residual_N, warnings, fits} at the solution (x, nuisance).
void FitStatistics(const ParameterSet& parameters, const std::vector<CalibrationTrace>& traces,
                   const CalibrationOptions& options, ceres::Problem* problem,
                   const std::vector<double*>& blocks, FrictionModel* model,
                   const std::vector<double>& x, const std::vector<std::vector<double>>& nuisance,
                   CalibrationResult* result);

}  // namespace ringsim::inverse::detail
