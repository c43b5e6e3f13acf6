#pragma once
// Private to src/cli: the error rules of a minimisation that records its
// evaluations in an io::EvaluationJournal (`calibrate`, `optimise`;
// docs/reliability.md, "Checkpoints, signals and resume").
#include <filesystem>
#include <string>
#include <system_error>

#include "ringsim/common/input_error.hpp"
#include "ringsim/common/interrupted.hpp"
#include "ringsim/io/evaluation_journal.hpp"

namespace ringsim::cli {

/// A run that ends in an input or solver error has nothing worth resuming:
/// its journal goes, and so does the output folder when the run made it
/// (an input error writes nothing).
inline void DiscardJournal(io::EvaluationJournal& journal, const std::string& dir, bool had_dir) {
  journal.Retire();
  std::error_code ec;
  if (!had_dir && std::filesystem::is_empty(dir, ec)) std::filesystem::remove(dir, ec);
}

/// Returns run(): an interruption is rethrown naming `journal_path` (the
/// journal is kept for --resume); an input error discards the journal
/// unless the journal itself could not be read (`journal_unreadable`: the
/// user must see it); a solver error discards it.
template <class Run>
auto RunJournaled(io::EvaluationJournal& journal, const std::string& journal_path, bool journal_unreadable,
                  const std::string& dir, bool had_dir, Run&& run) -> decltype(run()) {
  try {
    return run();
  } catch (const Interrupted& e) {
    throw Interrupted(e.evaluations(), journal_path);
  } catch (const InputError&) {
    if (!journal_unreadable) DiscardJournal(journal, dir, had_dir);
    throw;
  } catch (const SolverError&) {
    DiscardJournal(journal, dir, had_dir);
    throw;
  }
}

}  // namespace ringsim::cli
