#include "ancat/campaign/mpi/mpi_session.hpp"

#include <cstdlib>
#include <stdexcept>

#ifdef ANCAT_HAVE_MPI
#define OMPI_SKIP_MPICXX 1  // the C API only: no C++ bindings to link
#define MPICH_SKIP_MPICXX 1
#include <mpi.h>
#endif

namespace ancat::campaign::mpi {

bool launched_by_mpirun() {
  return std::getenv("OMPI_COMM_WORLD_SIZE") != nullptr || std::getenv("PMI_SIZE") != nullptr ||
         std::getenv("PMIX_RANK") != nullptr;
}

bool available() {
#ifdef ANCAT_HAVE_MPI
  return true;
#else
  return false;
#endif
}

Session::Session() {
#ifdef ANCAT_HAVE_MPI
  MPI_Init(nullptr, nullptr);
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
#else
  throw std::runtime_error("ancat was built without MPI (install libopenmpi-dev and rebuild)");
#endif
}

Session::~Session() {
#ifdef ANCAT_HAVE_MPI
  MPI_Finalize();
#endif
}

void Session::barrier() const {
#ifdef ANCAT_HAVE_MPI
  MPI_Barrier(MPI_COMM_WORLD);
#endif
}

bool Session::all(bool mine) const {
#ifdef ANCAT_HAVE_MPI
  int in = mine ? 1 : 0, out = 0;
  MPI_Allreduce(&in, &out, 1, MPI_INT, MPI_MIN, MPI_COMM_WORLD);
  return out == 1;
#else
  return mine;
#endif
}

}  // namespace ancat::campaign::mpi
