#include "agent_file.hpp"

#include <fmt/format.h>

#include <nlohmann/json.hpp>

#include "hdrl/agents/algorithms.hpp"
#include "hdrl/error.hpp"
#include "hdrl/run/checkpoint_file.hpp"
#include "hdrl/run/training_checkpoint.hpp"
#include "hdrl/serialization.hpp"

namespace hdrl::python {
namespace {

// What the header says the file is: a training run's checkpoint has "run" instead.
constexpr const char* kAgentKey = "agent";

AgentSpec read_spec(const nlohmann::json& header, const std::string& source) {
  if (!header.contains(kAgentKey) || !header[kAgentKey].is_object()) {
    throw Error(fmt::format("{}: not an agent file (its header lacks '{}')", source, kAgentKey));
  }
  const nlohmann::json& agent = header[kAgentKey];
  try {
    return {.algo = agent.at("algo").get<std::string>(),
            .config = config_from_json(agent.at("config")),
            .observation_size = agent.at("observation_size").get<int>(),
            .action_count = agent.at("action_count").get<int>(),
            .seed = agent.at("seed").get<std::uint64_t>()};
  } catch (const nlohmann::json::exception& error) {
    throw Error(fmt::format("{}: its agent header is malformed ({})", source, error.what()));
  } catch (const Error& error) {
    throw Error(fmt::format("{}: {}", source, error.what()));
  }
}

}  // namespace

std::unique_ptr<Agent> make_agent_from(const AgentSpec& spec) {
  return make_agent(spec.algo, spec.config, spec.observation_size, spec.action_count, spec.seed);
}

void save_agent_file(const std::filesystem::path& path, const AgentSpec& spec, const Agent& agent) {
  // The build's instruction sets, as a training checkpoint records them: another build's
  // kernels round differently, so its copy of the agent learns on, but not bit for bit.
  const nlohmann::json header = {{kAgentKey,
                                  {{"algo", spec.algo},
                                   {"config", to_json(spec.config)},
                                   {"observation_size", spec.observation_size},
                                   {"action_count", spec.action_count},
                                   {"seed", spec.seed}}},
                                 {"build", build_instruction_sets()}};
  write_checkpoint_file(path, header, [&agent](ByteWriter& body) { agent.save(body); });
}

LoadedAgent load_agent_file(const std::filesystem::path& path) {
  const std::string source = fmt::format("agent file '{}'", path.string());
  const CheckpointContents contents = read_checkpoint_file(path);
  LoadedAgent loaded{.spec = read_spec(contents.header, source), .agent = nullptr};
  loaded.agent = make_agent_from(loaded.spec);
  ByteReader in(contents.body, source);
  loaded.agent->load(in);
  in.expect_end();
  return loaded;
}

}  // namespace hdrl::python
