# The layer that sees both environments and agents; they never see each other.
add_library(hdrl_run STATIC train_loop.cpp task_defaults.cpp run_recorder.cpp make_policy.cpp
  recorded_training.cpp evaluation.cpp checkpoint_file.cpp training_checkpoint.cpp
  greedy_policy.cpp act_on_lines.cpp training_speed.cpp)
target_link_libraries(hdrl_run PUBLIC hdrl_core hdrl_envs hdrl_agents nlohmann_json::nlohmann_json
  PRIVATE fmt::fmt ZLIB::ZLIB ${hdrl_own_code})
