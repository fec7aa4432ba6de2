// The MPI path of `dyadsim batch` (build option DYADSIM_MPI, OpenMPI from Debian). Under
// `mpirun -np P`, rank k runs the replications r with r % P == k, and rank 0 gathers their
// summaries and reduces them in replication order, so the aggregate is byte-identical to a
// single process's. Without mpirun, a run is a world of one and MPI is never initialised.
#pragma once

#include <memory>
#include <string>
#include <vector>

namespace dyadsim::apps {

class MpiWorld {
 public:
  // A world of more than one process when launched by mpirun/srun, else nullptr. Throws
  // std::runtime_error when launched so but built without MPI.
  static std::unique_ptr<MpiWorld> join();
  ~MpiWorld();
  int rank() const { return rank_; }
  int size() const { return size_; }
  void barrier() const;
  // Every rank's `mine`, at rank 0 in rank order (empty elsewhere).
  std::vector<std::string> gather(const std::string& mine) const;
  // Ends every rank after an error on one, with this exit code.
  [[noreturn]] void abort(int code) const;

 private:
  MpiWorld(int rank, int size) : rank_(rank), size_(size) {}
  int rank_ = 0, size_ = 1;
};

// Processes of this job on this machine (mpirun's local size), 1 outside MPI: the
// default --jobs of a rank shares the cores among them.
int local_ranks();

}  // namespace dyadsim::apps
