// `ringsim optimise PROBLEM`: the [optimisation] study of a problem file.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "commands.hpp"
#include "guarded.hpp"
#include "interrupt.hpp"
#include "journaled_run.hpp"
#include "ringsim/common/interrupted.hpp"
#include "ringsim/inverse/design_run.hpp"
#include "ringsim/io/evaluation_journal.hpp"
#include "ringsim/io/optimisation_section.hpp"
#include "ringsim/io/optimisation_writer.hpp"
#include "ringsim/io/problem_document.hpp"

namespace ringsim::cli {

namespace {

void PrintComparison(const inverse::DesignProblem& problem, const inverse::DesignResult& r) {
  const auto& study = problem.study();
  std::printf("%-34s %14s %14s\n", "", "baseline", "optimum");
  for (std::size_t i = 0; i < problem.parameters().size(); ++i)
    std::printf("%-34s %14.6g %14.6g\n", problem.parameters()[i].path.c_str(), r.baseline.design[i],
                r.optimum.design[i]);
  std::printf("%-34s %14.6g %14.6g\n",
              (std::string("objective ") + inverse::ToString(study.options.objective)).c_str(),
              r.baseline.objective, r.optimum.objective);
  for (std::size_t k = 0; k < study.points.size(); ++k) {
    const auto& b = r.baseline.points[k];
    const auto& o = r.optimum.points[k];
    const std::string at = " @" + study.points[k].name;
    std::printf("%-34s %14.4f %14.4f\n", ("mean_power_W" + at).c_str(), b.mean_power_W, o.mean_power_W);
    std::printf("%-34s %14.4f %14.4f\n", ("h_min_um" + at).c_str(), b.h_min_um, o.h_min_um);
  }
  for (std::size_t i = 0; i < problem.constraints().size(); ++i) {
    const auto& c = problem.constraints()[i];
    const double v = r.optimum.constraint_values[i];
    const bool ok = c.bound == inverse::BoundKind::kMin ? v >= c.limit : v <= c.limit;
    std::printf("%-34s %14.6g %14.6g  %s\n", c.name.c_str(), r.baseline.constraint_values[i], v,
                ok ? "satisfied" : "VIOLATED");
  }
  const auto& s = r.summary;
  const double change = r.baseline.objective != 0.0
                            ? 100.0 * (r.optimum.objective - r.baseline.objective) / r.baseline.objective
                            : 0.0;
  std::printf("objective %+.2f %%; %s: %s\n", change, inverse::ToString(s.termination), s.message.c_str());
  std::printf("%d evaluations (%d failed) in %.2f s, %.1f %% in the forward model\n", s.evaluations,
              s.failed_evaluations, s.wall_time_s,
              s.wall_time_s > 0 ? 100.0 * s.model_time_s / s.wall_time_s : 0.0);
}


}  // namespace

int RunOptimise(const OptimiseArgs& args) {
  const InterruptScope interrupts;
  return Guarded([&] {
    const io::ProblemDocument document = io::ProblemDocument::Load(args.problem);
    const inverse::DesignProblem problem(document, io::ReadOptimisationSection(document));
    const std::string dir =
        args.out_dir.empty() ? "out/" + problem.document().Build().name + "_optimisation" : args.out_dir;

    // Every evaluation of the minimisation goes to the journal as it
    // finishes; a resumed run is served from it and takes the same path.
    const std::string journal_path = dir + "/optimise.journal";
    if (!args.resume && !args.quiet && std::filesystem::exists(journal_path))
      std::fprintf(stderr, "note: replacing the journal of an unfinished run (%s); --resume continues one\n",
                   journal_path.c_str());
    const bool had_dir = std::filesystem::exists(dir);
    bool unreadable = false;  // a journal line that cannot be decoded: the journal is kept
    io::EvaluationJournal journal(journal_path, io::OptimisationJournalIdentity(problem), args.resume);
    if (!args.quiet && args.resume)
      std::fprintf(stderr, "resuming: %zu evaluations journaled in %s\n", journal.recorded(), journal_path.c_str());

    inverse::DesignRunHooks hooks;
    hooks.recorded = [&](int index, const std::vector<double>& x, inverse::DesignEvaluation* e, double* seconds) {
      std::string outcome;
      if (!journal.Next(io::DesignJournalKey(x), &outcome)) return false;
      if (!io::DecodeDesignOutcome(outcome, e, seconds)) {
        unreadable = true;
        throw InputError(journal_path, 0, "", "the line of evaluation " + std::to_string(index) +
                                                  " cannot be read; run without --resume to start afresh");
      }
      return true;
    };
    hooks.on_computed = [&](const inverse::DesignHistoryRow& row) {
      journal.Append(io::DesignJournalKey(row.record.x), io::DesignJournalOutcome(row.evaluation, row.record.seconds));
    };
    hooks.stop_requested = InterruptRequested;
    inverse::DesignProgress& progress = hooks.progress;
    if (!args.quiet) {
      progress = [](const inverse::DesignHistoryRow& row) {
        const auto& r = row.record;
        if (row.evaluation.failed)
          std::fprintf(stderr, "eval %4d  start %d %-6s  FAILED: %s%s\n", r.index, r.start, r.stage.c_str(),
                       row.evaluation.failure.c_str(), r.replayed ? "  (journal)" : "");
        else
          std::fprintf(stderr, "eval %4d  start %d %-6s%s objective %12.6g  worst constraint %+10.3e%s%s\n",
                       r.index, r.start, r.stage.c_str(), r.gradient ? " fd" : "   ",
                       row.evaluation.objective, r.worst_constraint, r.feasible ? "" : "  infeasible",
                       r.replayed ? "  (journal)" : "");
      };
    }
    const inverse::DesignResult result =
        RunJournaled(journal, journal_path, unreadable, dir, had_dir, [&] { return inverse::RunDesignStudy(problem, hooks); });
    if (journal.diverged())
      std::fprintf(stderr, "warning: the minimisation left the journal's path after %zu of its %zu evaluations; "
                           "the rest were simulated again\n", journal.served(), journal.recorded());
    io::WriteOptimisationOutputs(dir, problem, result);
    // The result is complete: a later --resume must start afresh, not reuse it.
    journal.Retire();
    if (args.json) {
      std::fputs(io::OptimisationJson(problem, result).c_str(), stdout);
    } else {
      std::printf("%s -> %s/optimum.toml, %s/history.csv, %s/optimisation.json\n", args.problem.c_str(),
                  dir.c_str(), dir.c_str(), dir.c_str());
      PrintComparison(problem, result);
    }
    if (!result.optimum.feasible) {
      std::fprintf(stderr, "no feasible design found: the best point violates a constraint\n");
      return 3;
    }
    return 0;
  });
}

}  // namespace ringsim::cli
