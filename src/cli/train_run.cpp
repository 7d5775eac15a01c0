#include "train_run.hpp"

#include <fmt/format.h>

#include "env_options.hpp"
#include "hdrl/agents/algorithms.hpp"
#include "hdrl/envs/registry.hpp"
#include "hdrl/error.hpp"

namespace hdrl::cli {
namespace {

template <typename T>
nlohmann::json or_null(const std::optional<T>& value) {
  return value ? nlohmann::json(*value) : nlohmann::json(nullptr);
}

template <typename T>
std::optional<T> optional_field(const nlohmann::json& description, const char* name) {
  const nlohmann::json& value = description.at(name);
  if (value.is_null()) return std::nullopt;
  return value.get<T>();
}

}  // namespace

nlohmann::json describe_run(const TrainArgs& args, const Config& config) {
  return {{"algo", args.algo},
          {"env", args.env},
          {"env_options", args.env_opts},
          {"seed", args.seed},
          {"episodes", or_null(args.episodes)},
          {"steps", or_null(args.steps)},
          {"solve_return", or_null(args.solve_return)},
          {"solve_count", args.solve_count},
          {"eval_every", or_null(args.eval_every)},
          {"eval_episodes", args.eval_episodes},
          {"checkpoint_every", or_null(args.checkpoint_every)},
          {"config", to_json(config)}};
}

DescribedRun read_run_description(const nlohmann::json& description, const std::string& source) {
  try {
    DescribedRun run;
    TrainArgs& args = run.args;
    args.algo = description.at("algo").get<std::string>();
    args.env = description.at("env").get<std::string>();
    args.env_opts = description.at("env_options").get<std::vector<std::string>>();
    args.seed = description.at("seed").get<std::uint64_t>();
    args.episodes = optional_field<long long>(description, "episodes");
    args.steps = optional_field<long long>(description, "steps");
    args.solve_return = optional_field<double>(description, "solve_return");
    args.solve_count = description.at("solve_count").get<long long>();
    args.eval_every = optional_field<long long>(description, "eval_every");
    args.eval_episodes = description.at("eval_episodes").get<int>();
    args.checkpoint_every = optional_field<long long>(description, "checkpoint_every");
    run.config = config_from_json(description.at("config"));
    return run;
  } catch (const nlohmann::json::exception& error) {
    throw Error(fmt::format("{}: its run description is malformed ({})", source, error.what()));
  } catch (const Error& error) {
    throw Error(fmt::format("{}: {}", source, error.what()));
  }
}

SavedRun read_saved_run(const std::filesystem::path& directory) {
  const std::filesystem::path path = directory / kCheckpointFileName;
  if (!std::filesystem::exists(path)) {
    throw Error(fmt::format("'{}' holds no checkpoint ({} is missing)", directory.string(),
                            kCheckpointFileName));
  }
  TrainingCheckpoint checkpoint = read_training_checkpoint(path);
  DescribedRun run = read_run_description(checkpoint.run, checkpoint.source);
  return {.run = std::move(run), .checkpoint = std::move(checkpoint)};
}

TrainedRun load_trained_run(const std::filesystem::path& directory) {
  SavedRun saved = read_saved_run(directory);
  const TrainArgs& args = saved.run.args;
  EnvOptions env_options = parse_env_options(args.env_opts);
  std::unique_ptr<Env> env = make_env(args.env, env_options);
  std::unique_ptr<Agent> agent =
      make_agent(args.algo, saved.run.config, static_cast<int>(env->observation_space().size()),
                 env->action_space().n, args.seed);
  restore_agent(saved.checkpoint, *agent);
  return {.run = std::move(saved.run),
          .checkpoint = std::move(saved.checkpoint),
          .env_options = std::move(env_options),
          .env = std::move(env),
          .agent = std::move(agent)};
}

}  // namespace hdrl::cli
