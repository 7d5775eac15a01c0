#pragma once

// Where a run of an experiment's trials stands, for a progress display: how many trials are
// done, running and left, and a forecast of the time left.

#include <chrono>
#include <cstddef>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "hdrl/experiment/experiment_spec.hpp"

namespace hdrl {

struct RunStatus {
  std::size_t done = 0;  // the trials finished before this run among them
  std::size_t total = 0;
  std::size_t running = 0;
  std::size_t left = 0;  // not started
  double elapsed_seconds = 0.0;
  // unknown until a trial has finished, in this sitting or with its time recorded in an earlier
  std::optional<double> seconds_left;
};

// A trial's expected time, from the finished trials' times: the mean of those of the same
// algorithm and environment if any finished; else, for a member of a sized family (DeepSea-40),
// the power law in N fitted to the means of the same algorithm's other sizes, if two or more
// finished, since a larger size costs more steps and more per step; else the mean of the same
// algorithm's trials; else of all of them.
class Forecast {
 public:
  void add(const Trial& trial, double seconds);
  std::optional<double> expected(const Trial& trial) const;

 private:
  std::optional<double> extrapolated_over_sizes(const Trial& trial) const;

  std::map<std::string, std::vector<double>> by_key_;
};

// Follows the trials of `pending` as they start, in their order, and end. Times are passed in,
// so that the arithmetic of the forecast can be checked without a clock.
class RunProgress {
 public:
  using Clock = std::chrono::steady_clock;

  RunProgress(std::vector<Trial> pending, std::size_t finished_before, int jobs,
              Clock::time_point start);

  // A trial finished in an earlier sitting, with the whole time its run took: the forecast
  // knows it before any trial of this sitting ends.
  void finished_earlier(const Trial& trial, double seconds);
  void started(std::size_t index, Clock::time_point at);
  // exit_code 0 is a finished trial, whose whole run took run_seconds over all its sittings if
  // known; a failed one, or one of unknown time, does not feed the forecast.
  void finished(std::size_t index, int exit_code, std::optional<double> run_seconds);

  // The time left is the expected time of every trial not started and the expected rest of
  // every running one, shared among the jobs.
  RunStatus status(Clock::time_point now) const;

 private:
  std::size_t next_unstarted() const;

  std::vector<Trial> pending_;
  std::size_t done_;
  std::size_t total_;
  int jobs_;
  Clock::time_point start_;
  std::map<std::size_t, Clock::time_point> running_;
  Forecast forecast_;
};

}  // namespace hdrl
