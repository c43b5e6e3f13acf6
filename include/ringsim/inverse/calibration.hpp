#pragma once
// Calibration (issue 5): the free parameters of a ParameterSet fitted to
// measured friction traces, jointly over several operating points, by
// Ceres' Levenberg–Marquardt, with standard errors, correlations and an
// identifiability check. docs/theory.md "Calibration" gives the model.
//
// Residual of sample j of trace t (σ-normalised, SPEC units N):
//   r_tj = (f_t(θ_j + φ_t; p) + c_t − y_tj) / σ_tj
// with f_t the simulated friction force (cycle.csv friction_N), φ_t an
// optional crank-angle phase offset and c_t an optional constant friction
// offset (the rig's nuisances), p the shared free parameters.
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "ringsim/inverse/parameter_set.hpp"
#include "ringsim/io/measurement.hpp"
#include "ringsim/io/problem_document.hpp"

namespace ringsim::inverse {

enum class RobustLoss { kNone, kHuber, kCauchy, kSoftL1 };
/// Ceres' trust-region strategy.
enum class TrustRegion { kLevenbergMarquardt, kDogleg };

struct CalibrationOptions {
  TrustRegion trust_region = TrustRegion::kLevenbergMarquardt;
  RobustLoss loss = RobustLoss::kNone;
  /// Residual size (in σ) beyond which a robust loss discounts a sample [-].
  double loss_scale = 3.0;
  int max_iterations = 50;            ///< Levenberg–Marquardt iterations [-]
  double function_tolerance = 1e-6;   ///< Ceres: relative cost change to stop [-]
  double gradient_tolerance = 1e-10;  ///< Ceres: max-norm of the projected gradient to stop [-]
  double parameter_tolerance = 1e-8;  ///< Ceres: relative step size to stop [-]
  /// Central-difference step in internal coordinates, relative to the
  /// parameter's magnitude (absolute in ln(value) for log-scaled ones) [-].
  /// 1 % keeps the O(h²) error near 1e-4 while stepping over the tiny jumps
  /// of the discretised model (a grid node changing cavitation state).
  double difference_step = 1e-2;
  /// Model evaluations run at once (traces × difference stencil); 0 = all cores.
  int threads = 0;
  /// Radial-balance tolerance of the simulations while fitting: far below the
  /// difference step's effect on friction, so the Jacobian is smooth [-].
  double inner_load_tolerance = 1e-10;
  /// A direction of parameter space is not identifiable when its singular
  /// value of the column-normalised Jacobian is below this fraction of the
  /// largest [-].
  double identifiability_threshold = 1e-3;
  /// A parameter whose 1-σ standard error exceeds this fraction of its value
  /// is reported as not identifiable: the data do not pin it down [-].
  double max_relative_std_error = 0.5;
  /// |correlation| above which two parameters are flagged as poorly separated [-].
  double correlation_warning = 0.99;
  bool IsValid(std::string* why) const;
};

/// One measured trace and the operating point it was measured at.
struct CalibrationTrace {
  std::string name;              ///< label for outputs (fit_<name>.csv)
  io::ProblemDocument problem;   ///< the operating point (overrides applied)
  io::FrictionTrace measured;
  /// σ of every sample when the file has no sigma_N column [N]; 0 → 1 N and
  /// the covariance is scaled by the residual variance.
  double sigma_N = 0.0;
  bool fit_phase = false;             ///< free φ_t
  double phase_limit_deg = 5.0;       ///< |φ_t| ≤ this [°]
  bool fit_offset = false;            ///< free c_t
  /// σ of sample j [N]: the file's sigma_N, else sigma_N above, else 1 N.
  double SigmaOf(std::size_t j) const {
    if (!measured.sigma_N.empty()) return measured.sigma_N[j];
    return sigma_N > 0.0 ? sigma_N : 1.0;
  }
  /// No σ given at all: residuals in N, covariance scaled by s².
  bool unweighted() const { return measured.sigma_N.empty() && !(sigma_N > 0.0); }
};

struct ParameterEstimate {
  std::string name;  ///< problem path, or "<trace>.phase_deg" / "<trace>.friction_offset_N"
  double initial = 0.0;
  double value = 0.0;
  /// 1-σ standard error [file units]; NaN when not identifiable.
  double std_error = std::numeric_limits<double>::quiet_NaN();
  double lower = -std::numeric_limits<double>::infinity();
  double upper = std::numeric_limits<double>::infinity();
  bool at_bound = false;
  bool identifiable = true;
  bool nuisance = false;
};

struct TraceFit {
  std::string name;
  std::vector<double> crank_deg, measured_N, model_N, sigma_N;
  std::vector<double> residual_N;  ///< model (with offset) − measured [N]
  double rms_residual_N = 0.0;
};

struct CalibrationIteration {
  int iteration = 0;
  double cost = 0.0;           ///< ½ Σ ρ(r²) [-]
  double cost_change = 0.0;
  double gradient_max_norm = 0.0;
  double step_norm = 0.0;
  double trust_region_radius = 0.0;
  bool step_accepted = true;
  long model_evaluations = 0;  ///< cycle simulations so far
  double wall_time_s = 0.0;    ///< since the start
};

struct CalibrationSummary {
  std::string termination;  ///< Ceres' termination type (CONVERGENCE, NO_CONVERGENCE, …)
  std::string message;      ///< Ceres' message
  bool usable = false;      ///< Ceres: the solution is usable
  int iterations = 0;
  long model_evaluations = 0;   ///< cycle simulations
  long failed_evaluations = 0;  ///< simulations that threw (the step was rejected)
  double cost_initial = 0.0;
  double cost_final = 0.0;
  double wall_time_s = 0.0;
  double model_time_s = 0.0;    ///< summed over threads
  int threads = 1;
};

struct CalibrationResult {
  /// Free parameters first (ParameterSet order), then each trace's nuisances.
  std::vector<ParameterEstimate> parameters;
  std::vector<double> fitted_values;      ///< the free parameters only [file units]
  Eigen::MatrixXd covariance;             ///< [file units], parameters order
  Eigen::MatrixXd correlation;            ///< [-]; NaN rows for unidentifiable ones
  std::vector<double> singular_values;    ///< of the column-normalised Jacobian, descending
  bool covariance_scaled = false;         ///< scaled by the residual variance s²
  double residual_variance = 1.0;         ///< s² = Σ r² / (m − p) [-]
  int residuals = 0;                      ///< data samples m
  double rms_residual_N = 0.0;            ///< over all samples [N]
  std::vector<std::string> warnings;      ///< identifiability, bounds, failures
  std::vector<TraceFit> fits;
  std::vector<CalibrationIteration> log;
  CalibrationSummary summary;
};

/// One cycle simulation of a fit: what a resumable run's journal keeps
/// (io/evaluation_journal.hpp), enough to serve it again bit for bit.
struct CalibrationSimulation {
  std::size_t trace = 0;        ///< index into the traces
  std::vector<double> x;        ///< internal coordinates of the free parameters
  bool failed = false;          ///< the simulation threw
  std::string failure;          ///< "<trace>: <what>" when failed
  std::vector<double> crank_deg;   ///< [°] the simulated cycle's steps
  std::vector<double> friction_N;  ///< [N] friction at those steps
  double seconds = 0.0;         ///< wall time of the simulation [s]
};

struct CalibrationCallbacks {
  std::function<void(const CalibrationIteration&)> on_iteration;
  /// Asked before each simulation, in the fit's own order (batch by batch;
  /// within a batch trace by trace, centre then stencil points), which does
  /// not depend on the threads: fills *out and returns true when its outcome
  /// is known already (a resumed run's journal); it is then not simulated.
  std::function<bool(std::size_t trace, const std::vector<double>& x, CalibrationSimulation* out)> recorded;
  /// After each batch: the simulations it ran (not those `recorded` served),
  /// in the same order; called on the calling thread.
  std::function<void(const std::vector<CalibrationSimulation>&)> on_simulated;
  /// Polled after each iteration of the minimiser (at most a trial point
  /// and one derivative batch); true stops the fit, and Calibrate throws
  /// ringsim::Interrupted.
  std::function<bool()> stop_requested;
};

/// Fits `parameters` to every trace jointly. Throws InputError for a bad
/// setup (no traces, bad options) and SolverError when the model cannot be
/// evaluated at the starting point; ringsim::Interrupted when
/// callbacks.stop_requested stopped it. With the same inputs and the same
/// `recorded` outcomes the fit takes the same path and ends bit for bit the
/// same, on any number of threads.
CalibrationResult Calibrate(const ParameterSet& parameters, const std::vector<CalibrationTrace>& traces,
                            const CalibrationOptions& options, const CalibrationCallbacks& callbacks = {});

}  // namespace ringsim::inverse
