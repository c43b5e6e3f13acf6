#pragma once
// Private to the reynolds module: an iterative alternative for the Newton
// step of the 2D active-set solver (reynolds2d.hpp, LinearSolver2D::
// kLineBicgstab). The ring film is strongly anisotropic — the φ-conductance
// per control volume is ~(dx/dy)² of the x one — so the x-lines (one
// tridiagonal block per column, solved by Thomas) are an excellent
// preconditioner and right-preconditioned BiCGSTAB (van der Vorst 1992)
// converges in a few iterations at O(nodes) cost each.
#include "assembly2d.hpp"

namespace ringsim::reynolds::detail {

/// Solves the step system of FillStep (s.rhs → s.step) with the row values
/// j_* and cavitated rows pinned, to ‖r‖ ≤ rel_tol ‖rhs‖. Returns false
/// when it does not get there in max_iterations (the caller falls back to
/// the direct solve). *iterations receives the count.
bool SolveStepLineBicgstab(const Reynolds2DWorkspace& ws, Reynolds2DWorkspace::Impl& s, double rel_tol,
                           int max_iterations, int* iterations);

}  // namespace ringsim::reynolds::detail
