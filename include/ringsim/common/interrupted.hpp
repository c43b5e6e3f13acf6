#pragma once
// A long run stopped on request (SIGINT/SIGTERM, see src/cli/interrupt.hpp)
// after finishing the evaluations under way: not a failure of the model and
// not an input problem. The finished work is in the run's checkpoint, and
// the same command with --resume continues from it (docs/reliability.md).
#include <stdexcept>
#include <string>
#include <utility>

namespace ringsim {

class Interrupted : public std::runtime_error {
 public:
  /// `evaluations`: the evaluations finished (served from a journal or run)
  /// when the run stopped; `checkpoint`: the file that keeps them ("" when
  /// the thrower does not know it; the command adds it).
  explicit Interrupted(long evaluations, std::string checkpoint = "")
      : std::runtime_error("interrupted at evaluation " + std::to_string(evaluations)),
        evaluations_(evaluations),
        checkpoint_(std::move(checkpoint)) {}

  long evaluations() const { return evaluations_; }
  const std::string& checkpoint() const { return checkpoint_; }

 private:
  long evaluations_;
  std::string checkpoint_;
};

}  // namespace ringsim
