#include "hdrl/experiment/run_progress.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <numeric>

#include "hdrl/envs/registry.hpp"

namespace hdrl {
namespace {

double seconds_between(RunProgress::Clock::time_point since, RunProgress::Clock::time_point now) {
  return std::chrono::duration<double>(now - since).count();
}

double mean(const std::vector<double>& values) {
  return std::accumulate(values.begin(), values.end(), 0.0) / static_cast<double>(values.size());
}

struct FamilyMember {
  std::string family;  // "DeepSea-N"
  int size = 0;
};

std::optional<FamilyMember> family_member(const std::string& env) {
  const std::string family = registered_name(env);
  if (family == env) return std::nullopt;
  const std::string_view digits = std::string_view(env).substr(family.size() - 1);
  int size = 0;
  std::from_chars(digits.data(), digits.data() + digits.size(), size);
  if (size <= 0) return std::nullopt;  // no power of it
  return FamilyMember{family, size};
}

}  // namespace

void Forecast::add(const Trial& trial, double seconds) {
  by_key_[trial.algo + "/" + trial.env].push_back(seconds);
  by_key_[trial.algo].push_back(seconds);
  by_key_[""].push_back(seconds);
}

std::optional<double> Forecast::expected(const Trial& trial) const {
  if (const auto found = by_key_.find(trial.algo + "/" + trial.env); found != by_key_.end()) {
    return mean(found->second);
  }
  if (const auto extrapolated = extrapolated_over_sizes(trial)) return extrapolated;
  for (const std::string& key : {trial.algo, std::string()}) {
    if (const auto found = by_key_.find(key); found != by_key_.end()) return mean(found->second);
  }
  return std::nullopt;
}

// Least squares of log(seconds) on log(N) over the sizes finished, one point per size.
std::optional<double> Forecast::extrapolated_over_sizes(const Trial& trial) const {
  const auto member = family_member(trial.env);
  if (!member) return std::nullopt;
  std::vector<std::pair<double, double>> points;  // log N, log mean seconds
  const std::string prefix = trial.algo + "/";
  for (const auto& [key, seconds] : by_key_) {
    if (!key.starts_with(prefix)) continue;
    const auto other = family_member(key.substr(prefix.size()));
    if (other && other->family == member->family) {
      points.emplace_back(std::log(other->size), std::log(std::max(mean(seconds), 1e-3)));
    }
  }
  if (points.size() < 2) return std::nullopt;
  const double n = static_cast<double>(points.size());
  double x_mean = 0.0;
  double y_mean = 0.0;
  for (const auto& [x, y] : points) {
    x_mean += x / n;
    y_mean += y / n;
  }
  double covariance = 0.0;
  double variance = 0.0;
  for (const auto& [x, y] : points) {
    covariance += (x - x_mean) * (y - y_mean);
    variance += (x - x_mean) * (x - x_mean);
  }
  if (variance == 0.0) return std::nullopt;
  const double exponent = covariance / variance;
  return std::exp(y_mean + exponent * (std::log(member->size) - x_mean));
}

RunProgress::RunProgress(std::vector<Trial> pending, std::size_t finished_before, int jobs,
                         Clock::time_point start)
    : pending_(std::move(pending)),
      done_(finished_before),
      total_(finished_before + pending_.size()),
      jobs_(jobs),
      start_(start) {}

void RunProgress::finished_earlier(const Trial& trial, double seconds) {
  forecast_.add(trial, seconds);
}

void RunProgress::started(std::size_t index, Clock::time_point at) { running_[index] = at; }

void RunProgress::finished(std::size_t index, int exit_code, std::optional<double> run_seconds) {
  running_.erase(index);
  ++done_;
  if (exit_code == 0 && run_seconds) forecast_.add(pending_[index], *run_seconds);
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
