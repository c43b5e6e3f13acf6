#pragma once
// SIGINT/SIGTERM for the long-running commands (calibrate, optimise, sweep,
// uq): the handler only sets a flag; the command polls it between
// evaluations, finishes those under way, keeps its checkpoint, and exits
// with InterruptExitCode() (docs/reliability.md, "Checkpoints, signals and
// resume"). A second signal ends the process at once (default action).
namespace ringsim::cli {

/// Installs the handlers for the lifetime of the object (the previous
/// dispositions come back in the destructor). One at a time.
class InterruptScope {
 public:
  InterruptScope();
  ~InterruptScope();
  InterruptScope(const InterruptScope&) = delete;
  InterruptScope& operator=(const InterruptScope&) = delete;
};

/// Whether SIGINT or SIGTERM has arrived since the scope was opened.
bool InterruptRequested();
/// The signal that arrived (SIGINT, SIGTERM), 0 when none.
int InterruptSignal();
/// 128 + the signal: 130 for SIGINT, 143 for SIGTERM (130 when none arrived).
int InterruptExitCode();

}  // namespace ringsim::cli
