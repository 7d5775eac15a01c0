#pragma once

// Whether a job launcher started this process as one of several: Open MPI's mpirun, a PMIx
// launcher (srun --mpi=pmix) or a PMI one (MPICH's, Slurm's PMI2) leaves its rank here.

#include <cstdlib>

namespace hdrl::cli {

inline bool started_by_job_launcher() {
  for (const char* rank : {"OMPI_COMM_WORLD_RANK", "PMIX_RANK", "PMI_RANK"}) {
    if (std::getenv(rank) != nullptr) return true;
  }
  return false;
}

}  // namespace hdrl::cli
