# Experiments: the grid of trials behind a table or figure, running them as child processes
# (resumably), and the aggregate of their results.
add_library(hdrl_experiment STATIC experiment_spec.cpp statistics.cpp aggregate.cpp
  aggregate_json.cpp merge_aggregates.cpp resume.cpp run_progress.cpp child_processes.cpp
  trial_runner.cpp)
target_link_libraries(hdrl_experiment PUBLIC hdrl_core hdrl_run nlohmann_json::nlohmann_json
  PRIVATE hdrl_envs fmt::fmt tomlplusplus::tomlplusplus ${hdrl_own_code})
