#pragma once

// One experiment's results from several sittings: a long experiment (the chain runs for about
// a day of CPU) may be finished on machines that keep only each sitting's aggregate.json, not
// its trials. Merging takes, for every configuration, the group of the newer aggregate, else
// the earlier one's; where both hold a group, their per-seed results must agree (trials are
// deterministic), so a merge can never mix two builds' or two settings' numbers unseen.

#include <string>

#include "hdrl/experiment/aggregate.hpp"
#include "hdrl/experiment/experiment_spec.hpp"

namespace hdrl {

// `newer` and `earlier` are aggregates of `spec`; `source` names where `earlier` came from,
// for messages. The result has newer's groups, then earlier's for the configurations newer
// lacks, in the experiment's order, and left_out recomputed. Throws hdrl::Error if the two
// were run with other sizes (seeds, episodes, stopping rule, --quick) or disagree on a result
// other than a time, and for an experiment whose plots need the learning curves, which an
// aggregate does not carry.
Aggregate merge_aggregates(const ExperimentSpec& spec, Aggregate newer, const Aggregate& earlier,
                           const std::string& source);

// The aggregate with only the groups of these algorithms: an earlier sitting's results that
// still hold when the others' settings have changed since (an empty list keeps every group).
Aggregate only_algorithms(Aggregate aggregate, const std::vector<std::string>& algos);

}  // namespace hdrl
