add_library(hdrl_run STATIC train_loop.cpp task_defaults.cpp run_recorder.cpp
  recorded_training.cpp)
target_link_libraries(hdrl_run PUBLIC hdrl_core hdrl_envs nlohmann_json::nlohmann_json
  PRIVATE fmt::fmt hdrl_warnings hdrl_arch)
