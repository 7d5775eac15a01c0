#pragma once

// aggregate.json, the one place that knows its keys: what the plots and the docs' tables read,
// and what a later sitting merges (see merge_aggregates.hpp).

#include <filesystem>
#include <nlohmann/json.hpp>

#include "hdrl/experiment/aggregate.hpp"

namespace hdrl {

nlohmann::json to_json(const Aggregate& aggregate);

// Throws hdrl::Error naming what is missing or malformed.
Aggregate aggregate_from_json(const nlohmann::json& json);

// Throws hdrl::Error naming the file: unreadable, not JSON, or not an experiment's aggregate.
Aggregate read_aggregate(const std::filesystem::path& file);

}  // namespace hdrl
