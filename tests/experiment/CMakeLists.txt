hdrl_test(statistics_test statistics_test.cpp)
hdrl_test(experiment_spec_test experiment_spec_test.cpp)
hdrl_test(experiment_command_test experiment_command_test.cpp)
# Experiments that run the DQN baselines are refused up front in a build without them.
if(HDRL_WITH_TORCH)
  target_compile_definitions(experiment_command_test PRIVATE HDRL_HAS_DQN=1)
else()
  target_compile_definitions(experiment_command_test PRIVATE HDRL_HAS_DQN=0)
endif()
