// Sparse SPD solve (see header).
#include "spd_solve.hpp"

#include <algorithm>
#include <cstdlib>
#include <new>

#include "cholmod_setup.hpp"
#include "ringsim/common/input_error.hpp"

#ifdef RINGSIM_HAVE_CHOLMOD
#include <SuiteSparse_config.h>
#include <cholmod.h>
#else
#include <Eigen/SparseCholesky>
#endif

namespace ringsim::section::detail {

template <typename T>
SolverBuffer<T>::SolverBuffer(std::size_t n) {
  const std::size_t bytes = std::max<std::size_t>(n, 1) * sizeof(T);
#ifdef RINGSIM_HAVE_CHOLMOD
  ConfigureCholmod();
  data_ = static_cast<T*>(SuiteSparse_config.malloc_func(bytes));
#else
  data_ = static_cast<T*>(std::malloc(bytes));
#endif
  if (data_ == nullptr) throw std::bad_alloc();
}

template <typename T>
SolverBuffer<T>::~SolverBuffer() {
#ifdef RINGSIM_HAVE_CHOLMOD
  SuiteSparse_config.free_func(data_);
#else
  std::free(data_);
#endif
}

template class SolverBuffer<int>;
template class SolverBuffer<double>;

Eigen::VectorXd SolveSpd(const LowerCsc& a, const Eigen::VectorXd& b) {
  const int n = a.n;
#ifdef RINGSIM_HAVE_CHOLMOD
  ConfigureCholmod();
  // CHOLMOD reads the caller's arrays in place (no copy of the matrix).
  cholmod_common c;
  cholmod_start(&c);
  // AMD only: on the section meshes it gives the fill of METIS/NESDIS at a
  // fraction of the ordering time.
  c.nmethods = 1;
  c.method[0].ordering = CHOLMOD_AMD;
  c.postorder = 1;
  c.supernodal = CHOLMOD_AUTO;
  c.final_asis = 1;
  cholmod_sparse A{};
  A.nrow = A.ncol = static_cast<std::size_t>(n);
  A.nzmax = static_cast<std::size_t>(a.outer[static_cast<std::size_t>(n)]);
  A.p = const_cast<int*>(a.outer.data());
  A.i = const_cast<int*>(a.inner.data());
  A.x = const_cast<double*>(a.values.data());
  A.stype = -1;  // the lower triangle holds the matrix
  A.itype = CHOLMOD_INT;
  A.xtype = CHOLMOD_REAL;
  A.dtype = CHOLMOD_DOUBLE;
  A.sorted = 1;
  A.packed = 1;
  cholmod_factor* L = cholmod_analyze(&A, &c);
  const bool factored = L != nullptr && cholmod_factorize(&A, L, &c) && c.status == CHOLMOD_OK &&
                        L->minor == L->n;
  Eigen::VectorXd x;
  if (factored) {
    cholmod_dense B{};
    B.nrow = B.d = B.nzmax = static_cast<std::size_t>(n);
    B.ncol = 1;
    B.x = const_cast<double*>(b.data());
    B.xtype = CHOLMOD_REAL;
    B.dtype = CHOLMOD_DOUBLE;
    if (cholmod_dense* X = cholmod_solve(CHOLMOD_A, L, &B, &c)) {
      x = Eigen::Map<const Eigen::VectorXd>(static_cast<const double*>(X->x), n);
      cholmod_free_dense(&X, &c);
    }
  }
  cholmod_free_factor(&L, &c);
  cholmod_finish(&c);
  if (!factored || x.size() != n)
    throw SolverError("section: the stiffness factorisation failed (the supports leave a rigid-body motion free?)");
  return x;
#else
  const auto nnz = static_cast<Eigen::Index>(a.outer[static_cast<std::size_t>(n)]);
  const Eigen::SparseMatrix<double> lower = Eigen::Map<const Eigen::SparseMatrix<double>>(
      n, n, nnz, a.outer.data(), a.inner.data(), a.values.data());
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>, Eigen::Lower> f(lower);
  if (f.info() != Eigen::Success)
    throw SolverError("section: the stiffness factorisation failed (the supports leave a rigid-body motion free?)");
  return f.solve(b);
#endif
}

const char* SpdSolverName() {
#ifdef RINGSIM_HAVE_CHOLMOD
  return "cholmod";
#else
  return "eigen_simplicial_ldlt";
#endif
}

}  // namespace ringsim::section::detail
