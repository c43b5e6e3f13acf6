// `ringsim calibrate PROBLEM`: the [calibration] fit of a problem file.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "commands.hpp"
#include "guarded.hpp"
#include "interrupt.hpp"
#include "journaled_run.hpp"
#include "ringsim/common/interrupted.hpp"
#include "ringsim/io/calibration_section.hpp"
#include "ringsim/io/calibration_writer.hpp"
#include "ringsim/io/design_enum_names.hpp"
#include "ringsim/io/evaluation_journal.hpp"

namespace ringsim::cli {
namespace {

void PrintIteration(const inverse::CalibrationIteration& it) {
  if (it.iteration == 0)
    std::fprintf(stderr, "%4s %14s %11s %11s %11s %4s %7s %8s\n", "iter", "cost", "|gradient|", "|step|",
                 "tr_radius", "ok", "models", "time_s");
  std::fprintf(stderr, "%4d %14.6e %11.3e %11.3e %11.3e %4s %7ld %8.2f\n", it.iteration, it.cost,
               it.gradient_max_norm, it.step_norm, it.trust_region_radius, it.step_accepted ? "yes" : "no",
               it.model_evaluations, it.wall_time_s);
}

void PrintResult(const io::CalibrationSetup& setup, const inverse::CalibrationResult& r) {
  std::printf("%-42s %12s %12s %12s %12s %12s\n", "parameter", "initial", "fitted", "std_error", "lower",
              "upper");
  for (const auto& e : r.parameters) {
    char se[32];
    if (e.identifiable && std::isfinite(e.std_error)) std::snprintf(se, sizeof se, "%12.4g", e.std_error);
    else std::snprintf(se, sizeof se, "%12s", "n/ident.");
    std::printf("%-42s %12.6g %12.6g %s %12.4g %12.4g%s\n", e.name.c_str(), e.initial, e.value, se, e.lower,
                e.upper, e.at_bound ? "  AT BOUND" : "");
  }
  std::printf("\ncorrelation (parameter order above; - = not identifiable)\n");
  for (Eigen::Index i = 0; i < r.correlation.rows(); ++i) {
    for (Eigen::Index j = 0; j < r.correlation.cols(); ++j) {
      const double c = r.correlation(i, j);
      if (std::isfinite(c)) std::printf(" %7.3f", c);
      else std::printf(" %7s", "-");
    }
    std::printf("\n");
  }
  std::printf("\nsingular values of the column-normalised Jacobian:");
  for (double s : r.singular_values) std::printf(" %.3g", s);
  std::printf("\n");
  for (const auto& f : r.fits) std::printf("trace %-20s rms residual %.4g N\n", f.name.c_str(), f.rms_residual_N);
  const auto& s = r.summary;
  std::printf("rms residual %.4g N over %d samples; cost %.6g -> %.6g; s^2 = %.4g%s\n", r.rms_residual_N,
              r.residuals, s.cost_initial, s.cost_final, r.residual_variance,
              r.covariance_scaled ? " (covariance scaled by s^2: no sigma given)" : "");
  std::printf("%s after %d iterations: %s\n", s.termination.c_str(), s.iterations, s.message.c_str());
  std::printf("%ld simulations (%ld failed) in %.2f s on %d threads (%.1f simulation-s: %.2fx parallel), "
              "loss %s\n",
              s.model_evaluations, s.failed_evaluations, s.wall_time_s, s.threads, s.model_time_s,
              s.wall_time_s > 0.0 ? s.model_time_s / s.wall_time_s : 0.0,
              std::string(io::ToString(setup.options.loss)).c_str());
  for (const auto& w : r.warnings) std::printf("warning: %s\n", w.c_str());
}


}  // namespace

int RunCalibrate(const CalibrateArgs& args) {
  const InterruptScope interrupts;
  return Guarded([&] {
    const io::ProblemDocument document = io::ProblemDocument::Load(args.problem);
    const io::CalibrationSetup setup = io::ReadCalibrationSection(document);
    const std::string dir =
        args.out_dir.empty() ? "out/" + document.Build().name + "_calibration" : args.out_dir;

    // Every simulation of the fit goes to the journal as it finishes; a
    // resumed fit is served from it and takes the same path (evaluation_journal.hpp).
    const std::string journal_path = dir + "/calibrate.journal";
    if (!args.resume && !args.quiet && std::filesystem::exists(journal_path))
      std::fprintf(stderr, "note: replacing the journal of an unfinished run (%s); --resume continues one\n",
                   journal_path.c_str());
    const bool had_dir = std::filesystem::exists(dir);
    bool unreadable = false;  // a journal line that cannot be decoded: the journal is kept
    io::EvaluationJournal journal(journal_path, io::CalibrationJournalIdentity(document, setup), args.resume);
    if (!args.quiet && args.resume)
      std::fprintf(stderr, "resuming: %zu simulations journaled in %s\n", journal.recorded(), journal_path.c_str());

    inverse::CalibrationCallbacks callbacks;
    if (!args.quiet) callbacks.on_iteration = PrintIteration;
    callbacks.recorded = [&](std::size_t trace, const std::vector<double>& x, inverse::CalibrationSimulation* s) {
      std::string outcome;
      if (!journal.Next(io::CalibrationJournalKey(trace, x), &outcome)) return false;
      if (!io::DecodeCalibrationOutcome(outcome, s)) {
        unreadable = true;
        throw InputError(journal_path, 0, "", "line " + std::to_string(journal.served()) +
                                                  " cannot be read; run without --resume to start afresh");
      }
      return true;
    };
    callbacks.on_simulated = [&](const std::vector<inverse::CalibrationSimulation>& batch) {
      for (const auto& s : batch)
        journal.Append(io::CalibrationJournalKey(s.trace, s.x), io::CalibrationJournalOutcome(s));
    };
    callbacks.stop_requested = InterruptRequested;
    const inverse::CalibrationResult result =
        RunJournaled(journal, journal_path, unreadable, dir, had_dir, [&] { return inverse::Calibrate(setup.parameters, setup.traces, setup.options, callbacks); });
    if (journal.diverged())
      std::fprintf(stderr, "warning: the fit left the journal's path after %zu of its %zu simulations; the rest "
                           "were simulated again\n", journal.served(), journal.recorded());
    io::WriteCalibrationOutputs(dir, document, setup, result);
    // The result is complete: a later --resume must start afresh, not reuse it.
    journal.Retire();
    if (args.json) {
      std::fputs(io::CalibrationJson(setup, result).c_str(), stdout);
    } else {
      std::printf("%s -> %s/calibration.json, %s/fit_<trace>.csv, %s/calibrated.toml\n\n", args.problem.c_str(),
                  dir.c_str(), dir.c_str(), dir.c_str());
      PrintResult(setup, result);
    }
    return result.summary.usable ? 0 : 3;
  });
}

}  // namespace ringsim::cli
