// MpiJob in a build without MPI (no libopenmpi-dev when it was configured): alone it runs as
// always; under mpirun each process would run the whole experiment into the same directory, so
// it refuses.

#include "hdrl/error.hpp"
#include "mpi_job.hpp"
#include "mpi_launcher.hpp"

namespace hdrl::cli {

std::unique_ptr<MpiJob> MpiJob::join() {
  if (started_by_job_launcher()) {
    throw Error(
        "this process was started by an MPI launcher, but this build of hdrl has no MPI: install "
        "Open MPI (Debian: openmpi-bin, libopenmpi-dev) and reconfigure, or run hdrl experiment "
        "as one process");
  }
  return nullptr;
}

}  // namespace hdrl::cli
