#pragma once
// Floating-point traps (issue 9, part 4): in a debug build an invalid
// operation (0/0, ∞ − ∞, √−1, an ordered comparison with NaN) or a division
// by zero stops the program with SIGFPE where it happens, instead of a NaN
// that surfaces crank steps later. Called once at the start of main (the
// CLI, the test programs, the robustness sweep).

namespace ringsim {

/// Traps FE_INVALID and FE_DIVBYZERO when the build has no NDEBUG (Debug),
/// or in any build when the environment sets RINGSIM_FP_EXCEPTIONS=1;
/// RINGSIM_FP_EXCEPTIONS=0 turns them off in a Debug build. Returns whether
/// the traps are on. A no-op (false) where the C library cannot trap (not glibc).
bool EnableFloatingPointExceptions();

/// Whether this build traps by default (no NDEBUG).
bool FloatingPointExceptionsByDefault();

}  // namespace ringsim
