#pragma once
#include <cstdio>
#include <exception>

#include "interrupt.hpp"
#include "ringsim/common/input_error.hpp"
#include "ringsim/common/interrupted.hpp"

namespace ringsim::cli {

/// Runs `body`, mapping ringsim's exception types to messages and exit codes
/// (commands.hpp; Interrupted → 130 for SIGINT, 143 for SIGTERM).
template <class F>
int Guarded(F&& body) {
  try {
    return body();
  } catch (const Interrupted& e) {
    // A stop on SIGINT/SIGTERM (interrupt.hpp): the checkpoint is written.
    std::fprintf(stderr, "%s%s%s; rerun with --resume to continue\n", e.what(),
                 e.checkpoint().empty() ? "" : "; the finished work is kept in ", e.checkpoint().c_str());
    return InterruptExitCode();
  } catch (const InputError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 2;
  } catch (const SolverError& e) {
    std::fprintf(stderr, "solver error: %s\n", e.what());
    return 3;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 4;
  }
}

}  // namespace ringsim::cli
