#pragma once

// An experiment run by the processes of one MPI job (`mpirun -np P hdrl experiment ...`) on a
// shared file system: rank 0 plans and hands out the trials one at a time, every rank runs the
// ones it is handed, and rank 0 alone aggregates. Only a build with MPI can join a job; a build
// without it refuses to run under mpirun rather than run the whole experiment P times over.

#include <cstddef>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace hdrl::cli {

class MpiJob {
 public:
  // The job this process was started in (mpirun, or srun with PMIx), joined until this object
  // is destroyed; nullptr when it was started alone. Throws hdrl::Error under a job launcher in
  // a build without MPI.
  static std::unique_ptr<MpiJob> join();
  virtual ~MpiJob() = default;

  virtual int rank() const = 0;
  virtual int size() const = 0;
  bool is_root() const { return rank() == 0; }

  // Rank 0's plan, the trials' indices to run, made by `plan` on rank 0 alone, reaches every
  // rank. If it throws hdrl::Error there, every rank throws it.
  virtual std::vector<std::size_t> share_plan(
      const std::function<std::vector<std::size_t>()>& plan) = 0;

  // Runs `run_one` on every index of the plan, each on whichever rank asks for work next, and
  // returns, on rank 0, the failures every rank's `run_one` reported (empty elsewhere).
  virtual std::vector<std::string> run_shared(
      const std::vector<std::size_t>& plan,
      const std::function<std::vector<std::string>(std::size_t index)>& run_one) = 0;
};

}  // namespace hdrl::cli
