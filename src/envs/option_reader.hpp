#pragma once

// Typed access to an environment's options, with errors that name the environment, the key and
// the value, and a final check that rejects every key the environment did not ask for.

#include <optional>
#include <set>
#include <string>

#include "hdrl/env.hpp"

namespace hdrl::envs_detail {

class OptionReader {
 public:
  OptionReader(std::string env_name, const EnvOptions& options);

  std::optional<std::string> take(const std::string& key);
  // "true" or "false".
  bool take_bool(const std::string& key, bool fallback);
  // A finite decimal number, as Python's float() reads it.
  double take_double(const std::string& key, double fallback);

  // Throws hdrl::Error("CartPole-v1: option key=value is not <expected>").
  [[noreturn]] void reject(const std::string& key, const std::string& value,
                           const std::string& expected) const;
  // Throws hdrl::Error naming the first option no take() asked for.
  void finish() const;

 private:
  std::string env_name_;
  const EnvOptions& options_;
  std::set<std::string> known_;
};

}  // namespace hdrl::envs_detail
