// MPI for `ringsim uq`, or one rank without it (see uq_ranks.hpp).
#include "uq_ranks.hpp"

#include <cstdlib>

#ifdef RINGSIM_HAVE_MPI
#include <mpi.h>
#endif

namespace ringsim::cli {

UqRanks::UqRanks() {
#ifdef RINGSIM_HAVE_MPI
  // OpenMPI's mpirun sets OMPI_COMM_WORLD_SIZE, Hydra/Slurm PMI_SIZE: a
  // plain `ringsim uq` stays off MPI (no singleton start-up cost or noise).
  if (!std::getenv("OMPI_COMM_WORLD_SIZE") && !std::getenv("PMI_SIZE")) return;
  int initialised = 0;
  MPI_Initialized(&initialised);
  if (!initialised) MPI_Init(nullptr, nullptr);
  mpi_ = true;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
#endif
}

UqRanks::~UqRanks() {
#ifdef RINGSIM_HAVE_MPI
  if (mpi_) MPI_Finalize();
#endif
}

std::vector<int> UqRanks::Broadcast(const std::vector<int>& values) const {
  if (!mpi_) return values;
#ifdef RINGSIM_HAVE_MPI
  int n = static_cast<int>(values.size());
  MPI_Bcast(&n, 1, MPI_INT, 0, MPI_COMM_WORLD);
  std::vector<int> out = rank_ == 0 ? values : std::vector<int>(static_cast<std::size_t>(n));
  if (n > 0) MPI_Bcast(out.data(), n, MPI_INT, 0, MPI_COMM_WORLD);
  return out;
#else
  return values;
#endif
}

std::string UqRanks::Gather(const std::string& text) const {
  if (!mpi_) return text;
#ifdef RINGSIM_HAVE_MPI
  int mine = static_cast<int>(text.size());
  std::vector<int> sizes(static_cast<std::size_t>(size_));
  MPI_Gather(&mine, 1, MPI_INT, sizes.data(), 1, MPI_INT, 0, MPI_COMM_WORLD);
  std::vector<int> offsets(static_cast<std::size_t>(size_), 0);
  int total = 0;
  for (int r = 0; r < size_; ++r) {
    offsets[static_cast<std::size_t>(r)] = total;
    total += sizes[static_cast<std::size_t>(r)];
  }
  std::string all(rank_ == 0 ? static_cast<std::size_t>(total) : 0u, '\0');
  MPI_Gatherv(text.data(), mine, MPI_CHAR, all.data(), sizes.data(), offsets.data(), MPI_CHAR, 0, MPI_COMM_WORLD);
  return all;
#else
  return text;
#endif
}

void UqRanks::Abort(int code) const {
#ifdef RINGSIM_HAVE_MPI
  if (mpi_ && size_ > 1) MPI_Abort(MPI_COMM_WORLD, code);
#else
  (void)code;
#endif
}

}  // namespace ringsim::cli
