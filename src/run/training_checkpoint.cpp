#include "hdrl/run/training_checkpoint.hpp"

#include <fmt/format.h>

#include <Eigen/Core>

#include "hdrl/error.hpp"
#include "hdrl/hdc/kernels.hpp"
#include "hdrl/run/checkpoint_file.hpp"
#include "hdrl/serialization.hpp"

namespace hdrl {
namespace {

void put_evaluation(ByteWriter& out, const std::optional<EvaluationRecord>& record) {
  out.put_bool(record.has_value());
  if (!record) return;
  out.put(record->total_steps);
  out.put(record->episodes);
  out.put(record->mean_return);
  out.put(record->min_return);
  out.put(record->max_return);
}

std::optional<EvaluationRecord> get_evaluation(ByteReader& in) {
  if (!in.get_bool("evaluation flag")) return std::nullopt;
  EvaluationRecord record;
  record.total_steps = in.get<long long>("evaluation steps");
  record.episodes = in.get<long long>("evaluation episodes");
  record.mean_return = in.get<double>("evaluation mean");
  record.min_return = in.get<double>("evaluation minimum");
  record.max_return = in.get<double>("evaluation maximum");
  return record;
}

void put_progress(ByteWriter& out, const RunState& progress) {
  out.put(progress.totals.episodes);
  out.put(progress.totals.total_steps);
  out.put(progress.totals.wall_seconds);
  out.put(progress.solve_count);
  out.put_array(std::span<const double>(progress.recent_returns));
  out.put(progress.evaluations);
  put_evaluation(out, progress.last_evaluation);
  put_evaluation(out, progress.best_evaluation);
}

RunState get_progress(ByteReader& in) {
  RunState progress;
  progress.totals.episodes = in.get<long long>("episodes");
  progress.totals.total_steps = in.get<long long>("total steps");
  progress.totals.wall_seconds = in.get<double>("wall seconds");
  progress.solve_count = in.get<long long>("solve count");
  progress.recent_returns = in.get_array<double>("recent returns");
  progress.evaluations = in.get<long long>("evaluations");
  progress.last_evaluation = get_evaluation(in);
  progress.best_evaluation = get_evaluation(in);
  if (progress.totals.episodes < 0 || progress.totals.total_steps < progress.totals.episodes ||
      progress.solve_count < 0 || progress.solve_count > progress.totals.episodes ||
      progress.recent_returns.size() > kAverageWindow || progress.evaluations < 0) {
    in.fail("its run progress is impossible");
  }
  return progress;
}

void put_generator(ByteWriter& out, Env& env) {
  const std::optional<Pcg64>* generator = env.generator();
  out.put_bool(generator != nullptr && generator->has_value());
  if (generator != nullptr && generator->has_value()) (*generator)->save(out);
}

void restore_generator(Env& env, const TrainingCheckpoint& checkpoint, const std::string& bytes) {
  ByteReader in(bytes, checkpoint.source, checkpoint.format_version);
  const bool saved = in.get_bool("generator flag");
  std::optional<Pcg64>* generator = env.generator();
  if (saved != (generator != nullptr)) {
    in.fail(saved ? "it has a generator, and this environment draws nothing"
                  : "it has no generator, and this environment draws from one");
  }
  if (saved) *generator = Pcg64::load(in);
  in.expect_end();
}

nlohmann::json checkpoint_header(const nlohmann::json& run, bool finished,
                                 const RunState& progress) {
  return {{"run", run},
          {"finished", finished},
          {"build", build_instruction_sets()},
          {"episodes", progress.totals.episodes},
          {"total_steps", progress.totals.total_steps},
          {"wall_seconds", progress.totals.wall_seconds}};
}

void put_checkpoint_body(ByteWriter& body, const RunState& progress, const Agent& agent, Env& env,
                         Env* evaluation_env) {
  put_progress(body, progress);
  body.put_record([&agent](ByteWriter& out) { agent.save(out); });
  body.put_record([&env](ByteWriter& out) { put_generator(out, env); });
  body.put_record([&](ByteWriter& out) {
    if (evaluation_env != nullptr && progress.evaluations > 0) put_generator(out, *evaluation_env);
  });
}

}  // namespace

// The HDC kernels' path is chosen at run time, so that the same build may compute on another one.
std::string build_instruction_sets() {
  return fmt::format("kernels: {}; elsewhere {}", kernels().name,
                     Eigen::SimdInstructionSetsInUse());
}

CheckpointContents training_checkpoint_contents(const nlohmann::json& run, bool finished,
                                                const RunState& progress, const Agent& agent,
                                                Env& env, Env* evaluation_env) {
  ByteWriter body;
  put_checkpoint_body(body, progress, agent, env, evaluation_env);
  return {.header = checkpoint_header(run, finished, progress), .body = std::move(body).bytes()};
}

void save_training_checkpoint(const std::filesystem::path& path, const nlohmann::json& run,
                              bool finished, const RunState& progress, const Agent& agent, Env& env,
                              Env* evaluation_env) {
  write_checkpoint_file(path, checkpoint_header(run, finished, progress), [&](ByteWriter& body) {
    put_checkpoint_body(body, progress, agent, env, evaluation_env);
  });
}

TrainingCheckpoint read_training_checkpoint(const std::filesystem::path& path) {
  return parse_training_checkpoint(read_checkpoint_file(path),
                                   fmt::format("checkpoint '{}'", path.string()));
}

TrainingCheckpoint parse_training_checkpoint(const CheckpointContents& contents,
                                             const std::string& source) {
  const nlohmann::json& header = contents.header;
  for (const auto& [key, is_right_type] :
       {std::pair{"run", header.contains("run") && header["run"].is_object()},
        {"finished", header.contains("finished") && header["finished"].is_boolean()},
        {"build", header.contains("build") && header["build"].is_string()}}) {
    if (!is_right_type) throw Error(fmt::format("{}: its header lacks '{}'", source, key));
  }
  TrainingCheckpoint checkpoint{.source = source,
                                .run = header["run"],
                                .finished = header["finished"].get<bool>(),
                                .build = header["build"].get<std::string>(),
                                .format_version = contents.format_version};
  ByteReader in(contents.body, source, contents.format_version);
  checkpoint.progress = get_progress(in);
  checkpoint.agent = in.get_string("agent state");
  checkpoint.environment = in.get_string("environment generator");
  checkpoint.evaluation_environment = in.get_string("evaluation environment generator");
  in.expect_end();
  return checkpoint;
}

std::optional<nlohmann::json> resumable_run(const std::filesystem::path& path) {
  if (!std::filesystem::exists(path)) return std::nullopt;
  try {
    TrainingCheckpoint checkpoint = read_training_checkpoint(path);
    if (checkpoint.finished) return std::nullopt;
    return std::move(checkpoint.run);
  } catch (const Error&) {
    return std::nullopt;
  }
}

void restore_agent(const TrainingCheckpoint& checkpoint, Agent& agent) {
  ByteReader in(checkpoint.agent, checkpoint.source, checkpoint.format_version);
  agent.load(in);
  in.expect_end();
}

void restore_environments(const TrainingCheckpoint& checkpoint, std::uint64_t seed, Env& env,
                          Env* evaluation_env) {
  env.reset(seed);
  restore_generator(env, checkpoint, checkpoint.environment);
  if (evaluation_env == nullptr || checkpoint.progress.evaluations == 0) return;
  evaluation_env->reset(evaluation_seed(seed));
  restore_generator(*evaluation_env, checkpoint, checkpoint.evaluation_environment);
}

}  // namespace hdrl
