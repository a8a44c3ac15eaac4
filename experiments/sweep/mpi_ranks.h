#pragma once
/// The ranks of an Open MPI run, behind the sweep runner. MPI is initialised only when
/// the program was started by mpirun (Open MPI sets OMPI_COMM_WORLD_SIZE in every rank's
/// environment): an ordinary run never touches MPI, so it needs no MPI environment (no
/// orted, no hostfile, no --allow-run-as-root) and behaves as one rank of one. Only the
/// calling (main) thread talks to MPI (MPI_THREAD_FUNNELED); worker threads never do.
#include <string>
#include <vector>

namespace camstick::experiments {

class MpiRanks {
 public:
  /// Joins the MPI job when launched by mpirun, else a single rank 0 of 1.
  MpiRanks();
  ~MpiRanks();  ///< MPI_Finalize when this object initialised MPI
  MpiRanks(const MpiRanks&) = delete;
  MpiRanks& operator=(const MpiRanks&) = delete;

  int rank() const { return rank_; }
  int size() const { return size_; }
  bool root() const { return rank_ == 0; }
  bool launched_by_mpirun() const { return active_; }

  /// Every rank's `mine`, in rank order, on rank 0 (an empty vector on the others).
  std::vector<std::string> gather_to_root(const std::string& mine) const;
  /// Rank 0's `value` on every rank.
  int broadcast_from_root(int value) const;
  /// The largest `value` over all ranks, on every rank (a failure flag, say).
  int max_over_ranks(int value) const;

 private:
  int rank_ = 0, size_ = 1;
  bool active_ = false;
  bool initialised_here_ = false;
};

}  // namespace camstick::experiments
