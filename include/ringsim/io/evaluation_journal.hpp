#pragma once
// The evaluation journal of `ringsim calibrate` and `ringsim optimise`
// (docs/formats.md, "Evaluation journal"; docs/reliability.md). Every
// evaluation the minimiser asked for is appended, and flushed, as one line
// as soon as it is done: its key (which evaluation: the parameter vector,
// exactly) and its outcome, every double as a C99 hex float, so it reads
// back to the same bits. A resumed run starts the minimiser from the start
// again; an evaluation whose key equals the journal's next line is served
// from it instead of simulated, so the minimiser takes the same path and
// ends with the same result, recomputing nothing that finished.
//
// A journal names the run it belongs to by two hashes: of the model inputs
// (the problems as the loader reads them, their data files, the measured
// traces) and of the settings of the [calibration] / [optimisation] section
// (thread counts left out: they do not change any result). Resuming under
// another problem or other settings is an InputError.
#include <cstdint>
#include <fstream>
#include <string>
#include <string_view>
#include <vector>

#include "ringsim/inverse/calibration.hpp"
#include "ringsim/inverse/design_problem.hpp"
#include "ringsim/io/calibration_section.hpp"
#include "ringsim/io/problem_document.hpp"

namespace ringsim::io {

/// The run a journal belongs to.
struct JournalIdentity {
  std::string kind;     ///< "calibrate" or "optimise"
  std::string problem;  ///< 16 hex digits: hash of the model inputs
  std::string options;  ///< 16 hex digits: hash of the study's settings
};

/// `[calibration]` run: the document, every trace's problem and measurement.
JournalIdentity CalibrationJournalIdentity(const ProblemDocument& document, const CalibrationSetup& setup);
/// `[optimisation]` run: every operating point's problem at the start design.
JournalIdentity OptimisationJournalIdentity(const inverse::DesignProblem& problem);

/// FNV-1a, 64 bit (the identity hashes; a line's check sum).
std::uint64_t Fnv1a(std::string_view bytes, std::uint64_t seed = 0xcbf29ce484222325ULL);

/// A double as a token that reads back to the same bits: a C99 hex float
/// ("0x1.8p+1"), "inf", "-inf" or "nan".
std::string EncodeDouble(double v);
/// The inverse of EncodeDouble (any strtod form); false when `token` is not
/// one whole number.
bool DecodeDouble(std::string_view token, double* v);
/// Text as one token without spaces or line breaks (bytes ≤ ' ', '%' and
/// DEL percent-encoded; "" is "%"), and back.
std::string EncodeText(std::string_view text);
std::string DecodeText(std::string_view token);

/// Keys and outcomes of the two commands (the formats of the lines).
std::string CalibrationJournalKey(std::size_t trace, const std::vector<double>& x);
std::string CalibrationJournalOutcome(const inverse::CalibrationSimulation& s);
/// Fills *s (trace and x stay as they are); false when `outcome` is malformed.
bool DecodeCalibrationOutcome(std::string_view outcome, inverse::CalibrationSimulation* s);
std::string DesignJournalKey(const std::vector<double>& x);
std::string DesignJournalOutcome(const inverse::DesignEvaluation& e, double seconds);
bool DecodeDesignOutcome(std::string_view outcome, inverse::DesignEvaluation* e, double* seconds);

class EvaluationJournal {
 public:
  /// resume = false: a new journal at `path` (one there is replaced).
  /// resume = true: the lines of the journal at `path` are kept to be served
  /// (none there: a new one); a journal of another kind, problem or settings
  /// is an InputError (path:line) that says to run without --resume. A last
  /// line cut short by a kill, or any line whose check sum fails, ends the
  /// usable part: it and everything after it are dropped.
  EvaluationJournal(std::string path, JournalIdentity identity, bool resume);
  EvaluationJournal(const EvaluationJournal&) = delete;
  EvaluationJournal& operator=(const EvaluationJournal&) = delete;

  const std::string& path() const { return path_; }
  /// Lines read from an earlier run (0 for a new journal).
  std::size_t recorded() const { return recorded_; }
  /// Lines served so far.
  std::size_t served() const { return cursor_; }
  /// The resumed run asked for something else than the next line: the lines
  /// from there on were dropped (the run no longer follows the journal).
  bool diverged() const { return diverged_; }

  /// The outcome of the next line when its key is `key` (and advances);
  /// false when the journal has no more lines or the key differs (then the
  /// rest of it is dropped, diverged() becomes true).
  bool Next(std::string_view key, std::string* outcome);
  /// Appends one line and flushes it. Throws std::runtime_error naming the
  /// path when it cannot be written.
  void Append(std::string_view key, std::string_view outcome);
  /// The run is complete: the journal is removed (a later --resume starts afresh).
  void Retire();

 private:
  void DropFrom(std::size_t line);  // truncates the file before lines_[line]
  void OpenForAppend();

  struct Line {
    std::string key, outcome;
    std::uintmax_t offset = 0;  // byte offset of the line in the file
  };
  std::string path_;
  std::vector<Line> lines_;
  std::size_t recorded_ = 0;
  std::size_t cursor_ = 0;
  bool diverged_ = false;
  std::ofstream out_;
};

}  // namespace ringsim::io
