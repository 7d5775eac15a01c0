#pragma once

// SIGINT and SIGTERM ask a training run to stop at the end of its episode, where it writes its
// checkpoint; a second signal ends the process at once (the handler resets itself), leaving the
// last checkpoint as it was.

namespace hdrl::cli {

class StopSignals {
 public:
  StopSignals();
  ~StopSignals();
  StopSignals(const StopSignals&) = delete;
  StopSignals& operator=(const StopSignals&) = delete;

  bool requested() const;
  const char* name() const;  // "SIGINT" or "SIGTERM", once requested
};

}  // namespace hdrl::cli
