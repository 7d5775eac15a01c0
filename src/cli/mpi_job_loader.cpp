// MpiJob::join in a build with MPI. The job's code (mpi_job.cpp) is the MPI plugin, loaded only
// under a job launcher, so that a process started alone maps none of Open MPI's libraries: they
// cost about 1 MB of resident memory in every run.

#include "hdrl/plugin.hpp"
#include "mpi_job.hpp"
#include "mpi_launcher.hpp"

namespace hdrl::cli {

std::unique_ptr<MpiJob> MpiJob::join() {
  if (!started_by_job_launcher()) return nullptr;
  using Join = MpiJob* (*)();
  const auto join_job =
      reinterpret_cast<Join>(load_plugin_entry({.what = "MPI support",
                                                .file_name = HDRL_MPI_PLUGIN_NAME,
                                                .path_variable = "HDRL_MPI_PLUGIN"},
                                               "hdrl_join_mpi_job"));
  return std::unique_ptr<MpiJob>(join_job());
}

}  // namespace hdrl::cli
