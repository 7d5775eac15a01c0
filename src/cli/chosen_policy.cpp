#include "chosen_policy.hpp"

#include <fmt/format.h>

#include <CLI/CLI.hpp>

#include "env_options.hpp"
#include "hdrl/envs/registry.hpp"
#include "hdrl/error.hpp"
#include "hdrl/export/policy_library.hpp"
#include "hdrl/run/greedy_policy.hpp"
#include "hdrl/run/make_policy.hpp"
#include "train_run.hpp"

namespace hdrl::cli {
namespace {

PolicyOnEnv trained_policy(const PolicyOptions& options) {
  TrainedRun trained = load_trained_run(options.checkpoint);
  PolicyOnEnv chosen{
      .name = fmt::format("{} greedy ({})", trained.run.args.algo,
                          options.member ? fmt::format("sub-model {}", *options.member)
                                         : std::string("majority vote")),
      .env = options.env.empty() ? trained.run.args.env : options.env,
      .env_options =
          parse_env_options(options.env.empty() ? trained.run.args.env_opts : options.env_opts)};
  const std::unique_ptr<Env> env = make_env(chosen.env, chosen.env_options);
  if (env->observation_space().size() != trained.env->observation_space().size() ||
      env->action_space().n != trained.env->action_space().n) {
    throw Error(fmt::format(
        "--env {}: its observations have {} values and {} actions, the agent's {} has {} and {}",
        chosen.env, env->observation_space().size(), env->action_space().n, trained.run.args.env,
        trained.env->observation_space().size(), trained.env->action_space().n));
  }
  chosen.policy = std::make_unique<GreedyPolicy>(std::move(trained.agent), options.member);
  return chosen;
}

PolicyOnEnv fixed_policy(const PolicyOptions& options) {
  if (options.env.empty())
    throw Error("--env NAME is needed unless --checkpoint DIR gives the run's own");
  const EnvOptions env_options = parse_env_options(options.env_opts);
  const std::unique_ptr<Env> env = make_env(options.env, env_options);
  const int actions = env->action_space().n;
  if (!options.policy_library.empty()) {
    return {.name = fmt::format("exported policy {}", options.policy_library),
            .policy = std::make_unique<PolicyLibrary>(
                options.policy_library, static_cast<int>(env->observation_space().size()), actions),
            .env = options.env,
            .env_options = env_options};
  }
  return {.name = options.policy,
          .policy = make_policy(options.policy, options.env, actions, options.seed),
          .env = options.env,
          .env_options = env_options};
}

}  // namespace

PolicyFlags add_policy_options(CLI::App& cmd, PolicyOptions& choice) {
  auto* policy = cmd.add_option("--policy", choice.policy,
                                "Policy: heuristic (LunarLander only) or random (any environment)");
  cmd.add_option("--env", choice.env,
                 "Environment name (see `hdrl envs`); with --checkpoint, the run's own by default");
  auto* checkpoint = cmd.add_option(
      "--checkpoint", choice.checkpoint,
      "A training run's directory: its saved agent acts greedily (an ensemble by majority vote)");
  cmd.add_option("--member", choice.member,
                 "With --checkpoint: sub-model I of the ensemble acts alone, instead of the vote")
      ->needs(checkpoint);
  checkpoint->excludes(policy);
  cmd.add_option("--env-opt", choice.env_opts, "Environment option: key=value (repeatable)");
  return {policy, checkpoint};
}

PolicyOnEnv choose_policy(const PolicyOptions& options) {
  return options.checkpoint.empty() ? fixed_policy(options) : trained_policy(options);
}

}  // namespace hdrl::cli
