#pragma once
// The MPI side of `ringsim uq` (issue 8, part 4): which rank this process
// is, the todo list sent from rank 0, and the other ranks' finished runs
// gathered on rank 0 as checkpoint text. Built with MPI only when CMake
// finds it (RINGSIM_HAVE_MPI), and used only under mpirun (the launcher's
// environment says so); otherwise one rank, and MPI is never touched.
#include <string>
#include <vector>

namespace ringsim::cli {

class UqRanks {
 public:
  UqRanks();  ///< MPI_Init when launched by mpirun (and built with MPI)
  ~UqRanks();
  UqRanks(const UqRanks&) = delete;
  UqRanks& operator=(const UqRanks&) = delete;

  int rank() const { return rank_; }
  int size() const { return size_; }
  /// Rank 0's `values` on every rank.
  std::vector<int> Broadcast(const std::vector<int>& values) const;
  /// Every rank's `text`, concatenated in rank order, on rank 0 ("" elsewhere).
  std::string Gather(const std::string& text) const;
  /// Ends every rank (MPI_Abort): one rank's failure after the todo list
  /// went out would leave the others waiting in Gather. No-op with one rank.
  void Abort(int code) const;

 private:
  int rank_ = 0;
  int size_ = 1;
  bool mpi_ = false;
};

}  // namespace ringsim::cli
