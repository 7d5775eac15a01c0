add_executable(hdrl
  main.cpp
  env_options.cpp
  progress_line.cpp
  train_command.cpp
  rollout_command.cpp
  envs_command.cpp
  eval_command.cpp)
target_link_libraries(hdrl PRIVATE hdrl::hdrl CLI11::CLI11 nlohmann_json::nlohmann_json fmt::fmt
  hdrl_warnings hdrl_arch)
# build/<preset>/bin/hdrl: the one path the README and the scripts use.
set_target_properties(hdrl PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
