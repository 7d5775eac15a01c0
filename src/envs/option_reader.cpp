#include "option_reader.hpp"

#include <fmt/format.h>

#include <charconv>
#include <cmath>
#include <utility>

#include "hdrl/error.hpp"

namespace hdrl::envs_detail {

OptionReader::OptionReader(std::string env_name, const EnvOptions& options)
    : env_name_(std::move(env_name)), options_(options) {}

std::optional<std::string> OptionReader::take(const std::string& key) {
  known_.insert(key);
  const auto found = options_.find(key);
  if (found == options_.end()) return std::nullopt;
  return found->second;
}

bool OptionReader::take_bool(const std::string& key, bool fallback) {
  const auto value = take(key);
  if (!value) return fallback;
  if (*value == "true") return true;
  if (*value == "false") return false;
  reject(key, *value, "true or false");
}

double OptionReader::take_double(const std::string& key, double fallback) {
  const auto value = take(key);
  if (!value) return fallback;
  double number = 0.0;
  const char* end = value->data() + value->size();
  const auto [stop, error] = std::from_chars(value->data(), end, number);
  if (value->empty() || error != std::errc{} || stop != end || !std::isfinite(number)) {
    reject(key, *value, "a finite number");
  }
  return number;
}

void OptionReader::reject(const std::string& key, const std::string& value,
                          const std::string& expected) const {
  throw Error(fmt::format("{}: option {}={} is not {}", env_name_, key, value, expected));
}

void OptionReader::finish() const {
  for (const auto& [key, value] : options_) {
    if (known_.contains(key)) continue;
    const std::string accepted = known_.empty()
                                     ? "it takes no options"
                                     : fmt::format("its options are {}", fmt::join(known_, ", "));
    throw Error(fmt::format("{} has no option '{}' ({})", env_name_, key, accepted));
  }
}

}  // namespace hdrl::envs_detail
