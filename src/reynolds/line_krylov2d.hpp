#pragma once
// Private to the reynolds module: an iterative alternative for the Newton
// step of the 2D active-set solvers (reynolds2d.hpp, LinearSolver2D::
// kLineBicgstab; jfo2d.hpp). The ring film is strongly anisotropic — the
// φ-conductance per control volume is ~(dx/dy)² of the x one — so the
// x-lines (one tridiagonal block per column, solved by Thomas) are an
// excellent preconditioner and right-preconditioned BiCGSTAB (van der Vorst
// 1992) converges in a few iterations at O(nodes) cost each.
#include "assembly2d.hpp"
#include "line_operator2d.hpp"

namespace ringsim::reynolds::detail {

/// Solves op · x = rhs to ‖r‖ ≤ rel_tol ‖rhs‖ from x = 0. Returns false
/// when it does not get there in max_iterations or breaks down (the caller
/// then falls back to a direct solve). *iterations receives the count.
bool SolveLineBicgstab(const LineOperator2D& op, const Eigen::VectorXd& rhs, Eigen::VectorXd& x,
                       LineKrylovScratch& scratch, double rel_tol, int max_iterations, int* iterations);

/// The Swift–Stieber step of reynolds2d.cpp: the system of FillStep
/// (s.rhs → s.step) with the row values j_* and cavitated rows pinned.
bool SolveStepLineBicgstab(const Reynolds2DWorkspace& ws, Reynolds2DWorkspace::Impl& s, double rel_tol,
                           int max_iterations, int* iterations);

}  // namespace ringsim::reynolds::detail
