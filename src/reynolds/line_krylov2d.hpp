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

/// The outer iteration's own stop for a Newton step (inexact Newton): the
/// step is good enough once max_r weight[r]·|residual_r| ≤ abs_tol, i.e.
/// once the residual it leaves is below the outer tolerance in the outer
/// test's units (rows of F over their diagonal, pinned rows in pressure).
/// Empty weight: only the relative stop.
/// The fraction of the outer stopping level a Newton step's residual is
/// left at (the next natural-residual test then passes on the same set).
inline constexpr double kOuterStopFraction = 0.1;

struct OuterStop {
  const double* weight = nullptr;
  double abs_tol = 0.0;
};

/// Solves op · x = rhs to ‖r‖ ≤ rel_tol ‖rhs‖ (or the outer stop) from
/// x = 0. Returns false when it does not get there in max_iterations or
/// breaks down (the caller then falls back to a direct solve).
/// *iterations receives the count. `same_operator`: op is the one of the
/// last call on this scratch, whose line factors are reused (a second
/// right-hand side).
bool SolveLineBicgstab(const LineOperator2D& op, const Eigen::VectorXd& rhs, Eigen::VectorXd& x,
                       LineKrylovScratch& scratch, double rel_tol, int max_iterations, int* iterations,
                       OuterStop outer = {}, bool same_operator = false);

/// The Swift–Stieber step of reynolds2d.cpp: the system of FillStep
/// (s.rhs → s.step) with the row values j_* and cavitated rows pinned.
/// outer_tol > 0: also stop once every free row's |F|/A_ii and every
/// pinned row's gap error would be ≤ outer_tol [Pa] after the step.
bool SolveStepLineBicgstab(const Reynolds2DWorkspace& ws, Reynolds2DWorkspace::Impl& s, double rel_tol,
                           int max_iterations, int* iterations, double outer_tol = 0.0);

}  // namespace ringsim::reynolds::detail
