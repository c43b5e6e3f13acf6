#pragma once
// Private to src/section: the sparse symmetric positive definite solve of
// the section stiffness (CHOLMOD supernodal when the build has it, else
// Eigen's SimplicialLDLT with AMD ordering).
#include <Eigen/Sparse>

namespace ringsim::section::detail {

/// Solves A x = b for A given by its lower triangle; throws
/// ringsim::SolverError when the factorisation fails (A singular: a
/// mechanism the supports leave free).
Eigen::VectorXd SolveSpd(const Eigen::SparseMatrix<double>& lower, const Eigen::VectorXd& b);

/// "cholmod" or "eigen_simplicial_ldlt".
const char* SpdSolverName();

}  // namespace ringsim::section::detail
