#pragma once
// Private to src/section: the sparse symmetric positive definite solve of
// the section stiffness (CHOLMOD supernodal when the build has it, else
// Eigen's SimplicialLDLT with AMD ordering).
#include <Eigen/Sparse>
#include <cstddef>
#include <vector>

namespace ringsim::section::detail {

/// A buffer of `T` from CHOLMOD's allocator (cholmod_setup.hpp: blocks of
/// 2 MB and more on huge pages), so that the matrix handed to the solver
/// costs no more page faults than CHOLMOD's own copies; plain memory
/// without CHOLMOD. Not initialised.
template <typename T>
class SolverBuffer {
 public:
  explicit SolverBuffer(std::size_t n);
  ~SolverBuffer();
  SolverBuffer(const SolverBuffer&) = delete;
  SolverBuffer& operator=(const SolverBuffer&) = delete;
  T* data() { return data_; }
  const T* data() const { return data_; }
  T& operator[](std::size_t i) { return data_[i]; }

 private:
  T* data_;
};
extern template class SolverBuffer<int>;
extern template class SolverBuffer<double>;

/// The lower triangle of a symmetric matrix in compressed columns (rows
/// sorted within each column).
struct LowerCsc {
  LowerCsc(int n, std::size_t capacity) : n(n), outer(static_cast<std::size_t>(n) + 1, 0), inner(capacity), values(capacity) {}
  int n;
  std::vector<int> outer;      ///< n + 1 column starts
  SolverBuffer<int> inner;     ///< row of each entry
  SolverBuffer<double> values; ///< value of each entry
};

/// Solves A x = b for A given by its lower triangle; throws
/// ringsim::SolverError when the factorisation fails (A singular: a
/// mechanism the supports leave free).
Eigen::VectorXd SolveSpd(const LowerCsc& lower, const Eigen::VectorXd& b);

/// "cholmod" or "eigen_simplicial_ldlt".
const char* SpdSolverName();

}  // namespace ringsim::section::detail
