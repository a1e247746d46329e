#pragma once
/// \file
/// The only place that knows MPI (architecture §2: campaign/mpi is its own target, nothing else
/// includes <mpi.h>). A campaign started by mpirun spreads its runs over the ranks: rank r takes
/// runs r, r + K, r + 2K, … of the campaign's fixed task list; each run is a pure function of its
/// index, so the results are the same for any rank count.

#include <string>

namespace ancat::campaign::mpi {

/// True when this process was started by mpirun/mpiexec (Open MPI or a PMI launcher).
bool launched_by_mpirun();

/// True when ancat was built with MPI.
bool available();

/// MPI_Init on construction, MPI_Finalize on destruction (one per process).
class Session {
 public:
  /// Initialises MPI; throws std::runtime_error if ancat was built without MPI.
  Session();
  ~Session();
  Session(const Session&) = delete;
  Session& operator=(const Session&) = delete;
  /// This process's rank.
  int rank() const { return rank_; }
  /// Number of ranks.
  int size() const { return size_; }
  /// Waits for every rank.
  void barrier() const;
  /// True on every rank when `mine` is true on every rank (a collective: every rank calls it).
  bool all(bool mine) const;

 private:
  int rank_ = 0;
  int size_ = 1;
};

}  // namespace ancat::campaign::mpi
