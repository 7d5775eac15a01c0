#include "hdrl/experiment/run_progress.hpp"

#include <algorithm>
#include <numeric>

namespace hdrl {
namespace {

double seconds_between(RunProgress::Clock::time_point since, RunProgress::Clock::time_point now) {
  return std::chrono::duration<double>(now - since).count();
}

}  // namespace

void Forecast::add(const Trial& trial, double seconds) {
  by_key_[trial.algo + "/" + trial.env].push_back(seconds);
  by_key_[trial.algo].push_back(seconds);
  by_key_[""].push_back(seconds);
}

std::optional<double> Forecast::expected(const Trial& trial) const {
  for (const std::string& key : {trial.algo + "/" + trial.env, trial.algo, std::string()}) {
    if (const auto found = by_key_.find(key); found != by_key_.end()) {
      const auto& list = found->second;
      return std::accumulate(list.begin(), list.end(), 0.0) / static_cast<double>(list.size());
    }
  }
  return std::nullopt;
}

RunProgress::RunProgress(std::vector<Trial> pending, std::size_t finished_before, int jobs,
                         Clock::time_point start)
    : pending_(std::move(pending)),
      done_(finished_before),
      total_(finished_before + pending_.size()),
      jobs_(jobs),
      start_(start) {}

void RunProgress::started(std::size_t index, Clock::time_point at) { running_[index] = at; }

void RunProgress::finished(std::size_t index, int exit_code, double seconds) {
  running_.erase(index);
  ++done_;
  if (exit_code == 0) forecast_.add(pending_[index], seconds);
}

RunStatus RunProgress::status(Clock::time_point now) const {
  RunStatus status{.done = done_,
                   .total = total_,
                   .running = running_.size(),
                   .left = total_ - done_ - running_.size(),
                   .elapsed_seconds = seconds_between(start_, now),
                   .seconds_left = std::nullopt};
  double work = 0.0;
  for (std::size_t i = 0; i < pending_.size(); ++i) {
    const bool is_running = running_.contains(i);
    const bool is_done = !is_running && i < next_unstarted();
    if (is_done) continue;
    const auto expected = forecast_.expected(pending_[i]);
    if (!expected) return status;
    work +=
        is_running ? std::max(*expected - seconds_between(running_.at(i), now), 0.0) : *expected;
  }
  status.seconds_left = work / jobs_;
  return status;
}

// Trials start in order, so every index below the highest started one has started.
std::size_t RunProgress::next_unstarted() const {
  return running_.empty() ? done_ - (total_ - pending_.size()) : running_.rbegin()->first + 1;
}

}  // namespace hdrl
