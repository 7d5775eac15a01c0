// MpiJob on MPI, the MPI plugin's code. Rank 0 hands out the plan's indices from a thread of its
// own while its main thread runs trials like every other rank; no other thread calls MPI meanwhile,
// which is all that MPI_THREAD_SERIALIZED asks.

#include "mpi_job.hpp"

#include <fmt/format.h>
#include <mpi.h>

#include <atomic>
#include <thread>

#include "hdrl/error.hpp"

namespace hdrl::cli {
namespace {

constexpr int kAskForWork = 1;
constexpr int kWork = 2;
constexpr long long kNoMoreWork = -1;

class OpenMpiJob final : public MpiJob {
 public:
  OpenMpiJob() {
    int provided = 0;
    MPI_Init_thread(nullptr, nullptr, MPI_THREAD_SERIALIZED, &provided);
    if (provided < MPI_THREAD_SERIALIZED) {
      MPI_Finalize();
      throw Error(
          "this MPI library cannot serve a thread besides the main one "
          "(MPI_THREAD_SERIALIZED), which hdrl's rank 0 needs to hand out trials");
    }
    MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
    MPI_Comm_size(MPI_COMM_WORLD, &size_);
  }
  ~OpenMpiJob() override { MPI_Finalize(); }
  OpenMpiJob(const OpenMpiJob&) = delete;
  OpenMpiJob& operator=(const OpenMpiJob&) = delete;

  int rank() const override { return rank_; }
  int size() const override { return size_; }

  std::vector<std::size_t> share_plan(
      const std::function<std::vector<std::size_t>()>& plan) override {
    std::vector<unsigned long long> indices;
    std::string error;
    if (is_root()) {
      try {
        for (const std::size_t index : plan()) indices.push_back(index);
      } catch (const Error& planning) {
        error = planning.what();
      }
    }
    error = broadcast(error);
    if (!error.empty()) {
      throw Error(is_root() ? error : fmt::format("(rank {}) {}", rank_, error));
    }
    unsigned long long count = indices.size();
    MPI_Bcast(&count, 1, MPI_UNSIGNED_LONG_LONG, 0, MPI_COMM_WORLD);
    indices.resize(count);
    MPI_Bcast(indices.data(), static_cast<int>(count), MPI_UNSIGNED_LONG_LONG, 0, MPI_COMM_WORLD);
    return {indices.begin(), indices.end()};
  }

  std::vector<std::string> run_shared(
      const std::vector<std::size_t>& plan,
      const std::function<std::vector<std::string>(std::size_t)>& run_one) override {
    std::vector<std::string> failures;
    auto run = [&](std::size_t index) {
      for (std::string& failure : run_one(index)) failures.push_back(std::move(failure));
    };
    if (is_root()) {
      std::atomic<std::size_t> next{0};
      std::thread dealer([&] { deal(plan, next); });
      for (std::size_t i = next++; i < plan.size(); i = next++) run(plan[i]);
      dealer.join();
    } else {
      for (long long index = ask_for_work(); index != kNoMoreWork; index = ask_for_work()) {
        run(static_cast<std::size_t>(index));
      }
    }
    return gather(failures);
  }

 private:
  // Answers every other rank's requests until each has been told there is no more work.
  void deal(const std::vector<std::size_t>& plan, std::atomic<std::size_t>& next) const {
    for (int working = size_ - 1; working > 0;) {
      int request = 0;
      MPI_Status status;
      MPI_Recv(&request, 1, MPI_INT, MPI_ANY_SOURCE, kAskForWork, MPI_COMM_WORLD, &status);
      const std::size_t i = next++;
      const long long work = i < plan.size() ? static_cast<long long>(plan[i]) : kNoMoreWork;
      if (work == kNoMoreWork) --working;
      MPI_Send(&work, 1, MPI_LONG_LONG, status.MPI_SOURCE, kWork, MPI_COMM_WORLD);
    }
  }

  static long long ask_for_work() {
    const int request = 0;
    MPI_Send(&request, 1, MPI_INT, 0, kAskForWork, MPI_COMM_WORLD);
    long long work = kNoMoreWork;
    MPI_Recv(&work, 1, MPI_LONG_LONG, 0, kWork, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
    return work;
  }

  std::string broadcast(std::string text) const {
    unsigned long long length = text.size();
    MPI_Bcast(&length, 1, MPI_UNSIGNED_LONG_LONG, 0, MPI_COMM_WORLD);
    text.resize(length);
    MPI_Bcast(text.data(), static_cast<int>(length), MPI_CHAR, 0, MPI_COMM_WORLD);
    return text;
  }

  // Every rank's lines, on rank 0.
  std::vector<std::string> gather(const std::vector<std::string>& lines) const {
    std::string joined;
    for (const std::string& line : lines) joined += line + '\n';
    int length = static_cast<int>(joined.size());
    std::vector<int> lengths(static_cast<std::size_t>(size_));
    MPI_Gather(&length, 1, MPI_INT, lengths.data(), 1, MPI_INT, 0, MPI_COMM_WORLD);
    std::vector<int> offsets(lengths.size());
    int total = 0;
    for (std::size_t r = 0; r < lengths.size(); ++r) {
      offsets[r] = total;
      total += lengths[r];
    }
    std::string all(is_root() ? static_cast<std::size_t>(total) : 0, '\0');
    MPI_Gatherv(joined.data(), length, MPI_CHAR, all.data(), lengths.data(), offsets.data(),
                MPI_CHAR, 0, MPI_COMM_WORLD);
    std::vector<std::string> gathered;
    for (std::size_t start = 0, end = 0; (end = all.find('\n', start)) != std::string::npos;
         start = end + 1) {
      gathered.push_back(all.substr(start, end - start));
    }
    return gathered;
  }

  int rank_ = 0;
  int size_ = 1;
};

}  // namespace

}  // namespace hdrl::cli

// The MPI plugin's entry point (mpi_job_loader.cpp): joins the job this process was started in.
extern "C" hdrl::cli::MpiJob* hdrl_join_mpi_job() { return new hdrl::cli::OpenMpiJob(); }
