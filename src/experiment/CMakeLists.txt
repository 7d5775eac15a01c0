# Experiments: the grid of trials behind a table or figure, and the aggregate of their results.
add_library(hdrl_experiment STATIC experiment_spec.cpp statistics.cpp aggregate.cpp
  merge_aggregates.cpp)
target_link_libraries(hdrl_experiment PUBLIC hdrl_core hdrl_run nlohmann_json::nlohmann_json
  PRIVATE hdrl_envs fmt::fmt tomlplusplus::tomlplusplus hdrl_warnings hdrl_arch)
