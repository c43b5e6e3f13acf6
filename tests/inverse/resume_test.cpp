// Resumable runs in process (docs/reliability.md, "Checkpoints, signals and
// resume"): a minimisation or a fit stopped by its stop hook throws
// Interrupted, and one whose evaluations are served from what an earlier run
// recorded (a journal, whole or cut short) takes the same path and ends with
// the same result, bit for bit, running only what was not recorded.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <unistd.h>
#include <vector>

#include "calibration_test_util.hpp"
#include "ringsim/common/interrupted.hpp"
#include "ringsim/inverse/calibration.hpp"
#include "ringsim/inverse/design_run.hpp"
#include "ringsim/inverse/optimiser.hpp"
#include "ringsim/io/evaluation_journal.hpp"
#include "ringsim/io/optimisation_section.hpp"
#include "ringsim/io/optimisation_writer.hpp"

namespace ringsim::inverse {
namespace {

namespace fs = std::filesystem;

// ---- the NLopt wrapper, on an analytic model (fast) ----

// A smooth bowl with a linear constraint through it: SLSQP with central
// differences, so gradients come as batches of neighbours on two threads.
BoxProblem Bowl(std::atomic<int>* calls) {
  BoxProblem b;
  b.lower = {-1.0, -1.0};
  b.upper = {1.0, 1.0};
  b.start = {0.9, -0.7};
  b.constraints = 1;
  b.model = [calls](const std::vector<double>& x) {
    ++*calls;
    ModelValues v;
    v.objective = (x[0] - 0.3) * (x[0] - 0.3) + 3.0 * (x[1] + 0.2) * (x[1] + 0.2) + 0.1 * std::sin(5.0 * x[0]);
    v.constraints = {0.4 - x[0] - x[1]};  // x0 + x1 ≥ 0.4
    return v;
  };
  return b;
}

OptimiserOptions BowlOptions() {
  OptimiserOptions o;
  o.algorithm = "LD_SLSQP";
  o.max_evaluations = 60;
  o.starts = 2;
  o.fd_threads = 2;
  o.xtol = 1e-8;
  o.ftol_rel = 1e-10;
  return o;
}

struct Recorded {
  std::vector<double> x;
  ModelValues values;
  double seconds = 0.0;
};

void ExpectSameSummary(const OptimiserSummary& a, const OptimiserSummary& b) {
  EXPECT_EQ(a.best_x, b.best_x);
  EXPECT_EQ(a.best.objective, b.best.objective);
  EXPECT_EQ(a.best.constraints, b.best.constraints);
  EXPECT_EQ(a.best_index, b.best_index);
  EXPECT_EQ(a.best_feasible, b.best_feasible);
  EXPECT_EQ(a.evaluations, b.evaluations);
  EXPECT_EQ(a.failed_evaluations, b.failed_evaluations);
  EXPECT_EQ(a.runs, b.runs);
  EXPECT_EQ(a.termination, b.termination);
  EXPECT_EQ(a.message, b.message);
}

TEST(ResumeMinimise, AStoppedRunResumedFromItsRecordGivesTheUninterruptedResult) {
  std::atomic<int> calls{0};
  std::vector<Recorded> all;
  const OptimiserSummary whole = Minimise(Bowl(&calls), BowlOptions(), [&](const EvaluationRecord& r) {
    all.push_back({r.x, r.values, r.seconds});
  });
  ASSERT_GT(whole.evaluations, 30);
  ASSERT_EQ(calls, whole.evaluations);

  // Stopped once 17 evaluations are done: the batch under way finishes.
  std::atomic<int> stopped_calls{0};
  BoxProblem stopped = Bowl(&stopped_calls);
  std::vector<Recorded> journal;
  stopped.stop_requested = [&] { return journal.size() >= 17; };
  long at = 0;
  try {
    Minimise(stopped, BowlOptions(), [&](const EvaluationRecord& r) {
      EXPECT_FALSE(r.replayed);
      journal.push_back({r.x, r.values, r.seconds});
    });
    ADD_FAILURE() << "not interrupted";
  } catch (const Interrupted& e) {
    at = e.evaluations();
  }
  EXPECT_EQ(at, static_cast<long>(journal.size()));
  EXPECT_GE(journal.size(), 17u);
  EXPECT_LT(journal.size(), all.size());

  // Resumed: the recorded evaluations are served, in call order, at exactly
  // the points the first run asked for; only the rest reach the model.
  std::atomic<int> resumed_calls{0};
  BoxProblem resumed = Bowl(&resumed_calls);
  std::size_t cursor = 0;
  resumed.recorded = [&](int index, const std::vector<double>& x, ModelValues* v, double* s) {
    if (cursor >= journal.size()) return false;
    EXPECT_EQ(index, static_cast<int>(cursor) + 1);
    EXPECT_EQ(x, journal[cursor].x) << "evaluation " << index;
    *v = journal[cursor].values;
    *s = journal[cursor].seconds;
    ++cursor;
    return true;
  };
  std::vector<Recorded> replayed_run;
  int replayed = 0;
  const OptimiserSummary again = Minimise(resumed, BowlOptions(), [&](const EvaluationRecord& r) {
    replayed += r.replayed ? 1 : 0;
    replayed_run.push_back({r.x, r.values, r.seconds});
  });
  EXPECT_EQ(cursor, journal.size());
  EXPECT_EQ(replayed, static_cast<int>(journal.size()));
  EXPECT_EQ(resumed_calls, whole.evaluations - static_cast<int>(journal.size()));
  ExpectSameSummary(whole, again);
  ASSERT_EQ(replayed_run.size(), all.size());
  for (std::size_t i = 0; i < all.size(); ++i) {
    EXPECT_EQ(replayed_run[i].x, all[i].x) << i;
    EXPECT_EQ(replayed_run[i].values.objective, all[i].values.objective) << i;
  }
}

// ---- the calibration, on the fast twin problem, through a journal file ----

std::vector<CalibrationTrace> Traces() {
  io::ProblemDocument doc = testing::TwinDocument();
  doc.SetNumber("solver.crank_step_deg", 6.0);
  return {testing::TwinTrace(doc, 0.2, 5, 12.0)};
}

ParameterSet Parameters(const std::vector<CalibrationTrace>& traces) {
  return ParameterSet({testing::Free("ring.tangential_tension_N", 8.0, 2.0, 40.0)}, traces[0].problem);
}

CalibrationOptions Options() {
  CalibrationOptions o;
  o.max_iterations = 6;
  o.threads = 2;
  return o;
}

const io::JournalIdentity kIdentity{"calibrate", "0000000000000001", "0000000000000002"};

struct JournaledFit {
  CalibrationResult result;
  long simulated = 0;  // simulations run (not served)
  bool interrupted = false;
};

// What `ringsim calibrate [--resume]` does with its journal.
JournaledFit Fit(const std::string& journal_path, bool resume, long stop_after = -1) {
  const auto traces = Traces();
  const ParameterSet parameters = Parameters(traces);
  io::EvaluationJournal journal(journal_path, kIdentity, resume);
  JournaledFit out;
  CalibrationCallbacks cb;
  cb.recorded = [&](std::size_t trace, const std::vector<double>& x, CalibrationSimulation* s) {
    std::string outcome;
    if (!journal.Next(io::CalibrationJournalKey(trace, x), &outcome)) return false;
    EXPECT_TRUE(io::DecodeCalibrationOutcome(outcome, s));
    return true;
  };
  cb.on_simulated = [&](const std::vector<CalibrationSimulation>& batch) {
    for (const auto& s : batch) journal.Append(io::CalibrationJournalKey(s.trace, s.x), io::CalibrationJournalOutcome(s));
    out.simulated += static_cast<long>(batch.size());
  };
  if (stop_after >= 0) cb.stop_requested = [&] { return out.simulated >= stop_after; };
  try {
    out.result = Calibrate(parameters, traces, Options(), cb);
  } catch (const Interrupted&) {
    out.interrupted = true;
  }
  return out;
}

std::vector<std::string> Lines(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::vector<std::string> out;
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}

// The keys of a journal's lines (what was evaluated; the outcomes' timings differ).
std::vector<std::string> Keys(const std::vector<std::string>& lines) {
  std::vector<std::string> out;
  for (const std::string& l : lines) out.push_back(l.substr(0, l.find('\t')));
  return out;
}

void ExpectSameFit(const CalibrationResult& a, const CalibrationResult& b) {
  EXPECT_EQ(a.fitted_values, b.fitted_values);
  ASSERT_EQ(a.parameters.size(), b.parameters.size());
  for (std::size_t i = 0; i < a.parameters.size(); ++i) {
    EXPECT_EQ(a.parameters[i].value, b.parameters[i].value);
    EXPECT_EQ(a.parameters[i].std_error, b.parameters[i].std_error);
  }
  EXPECT_TRUE(a.covariance == b.covariance);
  EXPECT_EQ(a.singular_values, b.singular_values);
  EXPECT_EQ(a.rms_residual_N, b.rms_residual_N);
  EXPECT_EQ(a.warnings, b.warnings);
  ASSERT_EQ(a.fits.size(), b.fits.size());
  for (std::size_t t = 0; t < a.fits.size(); ++t) EXPECT_EQ(a.fits[t].model_N, b.fits[t].model_N);
  ASSERT_EQ(a.log.size(), b.log.size());
  for (std::size_t i = 0; i < a.log.size(); ++i) {
    EXPECT_EQ(a.log[i].cost, b.log[i].cost) << i;
    EXPECT_EQ(a.log[i].step_norm, b.log[i].step_norm) << i;
    EXPECT_EQ(a.log[i].model_evaluations, b.log[i].model_evaluations) << i;
  }
  EXPECT_EQ(a.summary.termination, b.summary.termination);
  EXPECT_EQ(a.summary.message, b.summary.message);
  EXPECT_EQ(a.summary.iterations, b.summary.iterations);
  EXPECT_EQ(a.summary.model_evaluations, b.summary.model_evaluations);
  EXPECT_EQ(a.summary.failed_evaluations, b.summary.failed_evaluations);
  EXPECT_EQ(a.summary.cost_initial, b.summary.cost_initial);
  EXPECT_EQ(a.summary.cost_final, b.summary.cost_final);
}

TEST(ResumeCalibrate, ATruncatedOrInterruptedJournalReproducesTheUninterruptedFit) {
  const fs::path dir = fs::temp_directory_path() / ("ringsim_resume_fit" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string path = (dir / "calibrate.journal").string();

  const JournaledFit whole = Fit(path, false);
  ASSERT_FALSE(whole.interrupted);
  const std::vector<std::string> lines = Lines(path);
  const long n = static_cast<long>(lines.size()) - 4;  // 4 header lines
  ASSERT_EQ(n, whole.simulated);
  ASSERT_GE(n, 6);

  // The journal cut after k lines, the last of them torn by the kill.
  const long k = n / 2;
  {
    std::ofstream cut(path, std::ios::binary | std::ios::trunc);
    for (long i = 0; i < 4 + k; ++i) cut << lines[static_cast<std::size_t>(i)] << '\n';
    cut << lines[static_cast<std::size_t>(4 + k)].substr(0, 40);
  }
  const JournaledFit resumed = Fit(path, true);
  ASSERT_FALSE(resumed.interrupted);
  EXPECT_EQ(resumed.simulated, n - k);
  ExpectSameFit(whole.result, resumed.result);
  const auto keys = Keys(lines);
  EXPECT_TRUE(Keys(Lines(path)) == keys);  // the journal is whole again, line for line

  // Stopped after 3 simulations, then resumed: the same fit again.
  const JournaledFit stopped = Fit(path, false, 3);
  EXPECT_TRUE(stopped.interrupted);
  EXPECT_GE(stopped.simulated, 3);
  EXPECT_LT(stopped.simulated, n);
  const JournaledFit finished = Fit(path, true);
  EXPECT_EQ(finished.simulated, n - stopped.simulated);
  ExpectSameFit(whole.result, finished.result);
  fs::remove_all(dir);
}

// ---- a design study, through a journal file ----

struct JournaledStudy {
  DesignResult result;
  int simulated = 0;
  int replayed = 0;
};

// What `ringsim optimise [--resume]` does with its journal.
JournaledStudy Study(const DesignProblem& problem, const std::string& journal_path, bool resume) {
  io::EvaluationJournal journal(journal_path, io::OptimisationJournalIdentity(problem), resume);
  JournaledStudy out;
  DesignRunHooks hooks;
  hooks.recorded = [&](int, const std::vector<double>& x, DesignEvaluation* e, double* seconds) {
    std::string outcome;
    if (!journal.Next(io::DesignJournalKey(x), &outcome)) return false;
    EXPECT_TRUE(io::DecodeDesignOutcome(outcome, e, seconds));
    return true;
  };
  hooks.on_computed = [&](const DesignHistoryRow& row) {
    journal.Append(io::DesignJournalKey(row.record.x), io::DesignJournalOutcome(row.evaluation, row.record.seconds));
    ++out.simulated;
  };
  hooks.progress = [&](const DesignHistoryRow& row) { out.replayed += row.record.replayed ? 1 : 0; };
  out.result = RunDesignStudy(problem, hooks);
  return out;
}

TEST(ResumeDesignStudy, ATruncatedJournalReproducesTheUninterruptedStudy) {
  // two_variable with at most 12 evaluations: ~0.5 s.
  std::string text = io::ProblemDocument::Load(std::string(RINGSIM_TEST_DATA_DIR) + "/optimisation/two_variable.toml").text();
  const std::string from = "max_evaluations = 80";
  ASSERT_NE(text.find(from), std::string::npos);
  text.replace(text.find(from), from.size(), "max_evaluations = 12");
  const io::ProblemDocument doc =
      io::ProblemDocument::FromText(text, "two_variable.toml", std::string(RINGSIM_TEST_DATA_DIR) + "/optimisation");
  const DesignProblem problem(doc, io::ReadOptimisationSection(doc));
  const fs::path dir = fs::temp_directory_path() / ("ringsim_resume_study" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string path = (dir / "optimise.journal").string();

  const JournaledStudy whole = Study(problem, path, false);
  const auto lines = Lines(path);
  const int n = static_cast<int>(lines.size()) - 4;
  ASSERT_EQ(n, whole.simulated);
  ASSERT_EQ(n, whole.result.summary.evaluations);
  ASSERT_GE(n, 6);
  const int k = n / 2;
  {
    std::ofstream cut(path, std::ios::binary | std::ios::trunc);
    for (int i = 0; i < 4 + k; ++i) cut << lines[static_cast<std::size_t>(i)] << '\n';
  }
  const JournaledStudy resumed = Study(problem, path, true);
  EXPECT_EQ(resumed.replayed, k);
  EXPECT_EQ(resumed.simulated, n - k);
  ExpectSameSummary(whole.result.summary, resumed.result.summary);
  // Every output but the timings: history (with the journaled seconds), JSON, optimum.
  auto history = [](const std::string& csv) {
    std::stringstream in(csv);
    std::string out;
    for (std::string l; std::getline(in, l);) out += l.substr(0, l.rfind(',')) + "\n";
    return out;
  };
  EXPECT_EQ(history(io::HistoryCsv(problem, resumed.result)), history(io::HistoryCsv(problem, whole.result)));
  for (int i = 0; i < k; ++i)  // the replayed rows keep the seconds of the run that did them
    EXPECT_EQ(resumed.result.history[static_cast<std::size_t>(i)].record.seconds,
              whole.result.history[static_cast<std::size_t>(i)].record.seconds);
  EXPECT_EQ(resumed.result.optimum.design, whole.result.optimum.design);
  EXPECT_EQ(resumed.result.optimum.objective, whole.result.optimum.objective);
  EXPECT_EQ(resumed.result.optimum.g, whole.result.optimum.g);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace ringsim::inverse
