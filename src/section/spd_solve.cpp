// Sparse SPD solve (see header).
#include "spd_solve.hpp"

#include "cholmod_setup.hpp"

#include "ringsim/common/input_error.hpp"

#ifdef RINGSIM_HAVE_CHOLMOD
#include <Eigen/CholmodSupport>
#else
#include <Eigen/SparseCholesky>
#endif

namespace ringsim::section::detail {

Eigen::VectorXd SolveSpd(const Eigen::SparseMatrix<double>& lower, const Eigen::VectorXd& b) {
#ifdef RINGSIM_HAVE_CHOLMOD
  ConfigureCholmod();
  Eigen::CholmodDecomposition<Eigen::SparseMatrix<double>, Eigen::Lower> f;
  f.setMode(Eigen::CholmodAuto);
  // AMD only: on the section meshes it gives the fill of METIS/NESDIS at a
  // fraction of the ordering time.
  f.cholmod().nmethods = 1;
  f.cholmod().method[0].ordering = CHOLMOD_AMD;
  f.cholmod().postorder = 1;
  f.compute(lower);
#else
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>, Eigen::Lower> f(lower);
#endif
  if (f.info() != Eigen::Success)
    throw SolverError("section: the stiffness factorisation failed (the supports leave a rigid-body motion free?)");
  return f.solve(b);
}

const char* SpdSolverName() {
#ifdef RINGSIM_HAVE_CHOLMOD
  return "cholmod";
#else
  return "eigen_simplicial_ldlt";
#endif
}

}  // namespace ringsim::section::detail
