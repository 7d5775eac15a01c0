hdrl_test(hdc_agent_test hdc_agent_test.cpp hdc_switches_test.cpp hdc_prior_unit_test.cpp)
hdrl_test(lunar_lander_heuristic_test lunar_lander_heuristic_test.cpp)
hdrl_test(random_policy_test random_policy_test.cpp)
hdrl_test(agent_layering_test layering_test.cpp)
hdrl_test(step_schedule_test step_schedule_test.cpp)
hdrl_test(algorithms_test algorithms_test.cpp)

# The DQN baselines. Only dqn_agent_test compiles against LibTorch (the Double-DQN target, the
# gradient clipping and the one-hot first layer on tensors of their own) and links the agent
# itself; dqn_run_test goes through make_agent and the hdrl command, which load the DQN plugin.
hdrl_test(dqn_config_test dqn_config_test.cpp)
if(HDRL_WITH_TORCH)
  hdrl_test(dqn_agent_test dqn_agent_test.cpp dqn_target_test.cpp gradient_clipping_test.cpp
            one_hot_layer_test.cpp)
  target_link_libraries(dqn_agent_test PRIVATE hdrl_dqn torch)
  target_include_directories(dqn_agent_test PRIVATE ${PROJECT_SOURCE_DIR}/src/agents/dqn)
  # LibTorch defines _GLIBCXX_USE_CXX11_ABI, which the shared precompiled headers were built
  # without: GCC would refuse them, with a warning, in each file.
  set_target_properties(dqn_agent_test PROPERTIES DISABLE_PRECOMPILE_HEADERS ON)
  hdrl_test(dqn_run_test dqn_determinism_test.cpp dqn_learning_test.cpp dqn_train_command_test.cpp)
else()
  hdrl_test(dqn_unavailable_test dqn_unavailable_test.cpp)
endif()
hdrl_test(training_allocation_test training_allocation_test.cpp)
