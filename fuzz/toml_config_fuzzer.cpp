// The TOML config reader on any text: it sets keys or throws hdrl::Error, and nothing else.

#include <cstddef>
#include <cstdint>
#include <string_view>

#include "hdrl/agents/algorithms.hpp"
#include "hdrl/config.hpp"
#include "hdrl/error.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  hdrl::Config config;
  try {
    hdrl::apply_toml_text(config, std::string_view(reinterpret_cast<const char*>(data), size),
                          "fuzzed.toml", {.selected = "bqhd", .known = hdrl::all_algorithms()});
    hdrl::validate(config);
  } catch (const hdrl::Error&) {
  }
  return 0;
}
