#include "apps/mpi_world.h"

#include <cstdlib>
#include <stdexcept>

#ifdef DYADSIM_WITH_MPI
#include <mpi.h>
#endif

namespace dyadsim::apps {

namespace {

// Set by OpenMPI's mpirun, by PMI/PMIx launchers (srun, MPICH's hydra).
bool launched_by_mpi() {
  for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_RANK"})
    if (std::getenv(v)) return true;
  return false;
}

}  // namespace

int local_ranks() {
  const char* v = std::getenv("OMPI_COMM_WORLD_LOCAL_SIZE");
  const int n = v ? std::atoi(v) : 1;
  return n > 0 ? n : 1;
}

#ifdef DYADSIM_WITH_MPI

std::unique_ptr<MpiWorld> MpiWorld::join() {
  if (!launched_by_mpi()) return nullptr;
  MPI_Init(nullptr, nullptr);
  int rank = 0, size = 1;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  return std::unique_ptr<MpiWorld>(new MpiWorld(rank, size));
}

MpiWorld::~MpiWorld() { MPI_Finalize(); }

void MpiWorld::barrier() const { MPI_Barrier(MPI_COMM_WORLD); }

std::vector<std::string> MpiWorld::gather(const std::string& mine) const {
  const int n = static_cast<int>(mine.size());
  std::vector<int> sizes(rank_ == 0 ? size_ : 0), offsets;
  MPI_Gather(&n, 1, MPI_INT, sizes.data(), 1, MPI_INT, 0, MPI_COMM_WORLD);
  std::string all;
  if (rank_ == 0) {
    long total = 0;
    for (int s : sizes) offsets.push_back(static_cast<int>(total)), total += s;
    if (total > 0x7fffffff) throw std::runtime_error("MPI gather: more than 2 GiB of summaries");
    all.resize(static_cast<size_t>(total));
  }
  MPI_Gatherv(mine.data(), n, MPI_CHAR, all.data(), sizes.data(), offsets.data(), MPI_CHAR, 0, MPI_COMM_WORLD);
  std::vector<std::string> out;
  for (int r = 0; r < static_cast<int>(sizes.size()); ++r) out.push_back(all.substr(offsets[r], sizes[r]));
  return out;
}

void MpiWorld::abort(int code) const {
  MPI_Abort(MPI_COMM_WORLD, code);
  std::exit(code);
}

#else  // built without MPI

std::unique_ptr<MpiWorld> MpiWorld::join() {
  if (launched_by_mpi())
    throw std::runtime_error("launched by mpirun, but this dyadsim was built without MPI: "
                             "reconfigure with -DDYADSIM_MPI=ON (needs libopenmpi-dev)");
  return nullptr;
}
MpiWorld::~MpiWorld() = default;
void MpiWorld::barrier() const {}
std::vector<std::string> MpiWorld::gather(const std::string& mine) const { return {mine}; }
void MpiWorld::abort(int code) const { std::exit(code); }

#endif

}  // namespace dyadsim::apps
