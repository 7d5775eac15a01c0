find_package(benchmark REQUIRED)

# hdc_bench: the encoder, the stacked Q-values and one training update at the paper's sizes,
# beside the machine's single-core matrix-product throughput for the same shapes.
add_executable(hdc_bench hdc_bench.cpp)
target_link_libraries(hdc_bench PRIVATE hdrl::hdrl benchmark::benchmark_main hdrl_warnings hdrl_arch)

# env_bench: environment steps per second (LunarLander-v3 beside CartPole-v1 and Acrobot-v1).
add_executable(env_bench env_bench.cpp)
target_link_libraries(env_bench PRIVATE hdrl::hdrl benchmark::benchmark_main hdrl_warnings hdrl_arch)

# dqn_bench: one DDQN and one BDQN (k = 10) training update on LibTorch, and one greedy action.
if(HDRL_WITH_TORCH)
  add_executable(dqn_bench dqn_bench.cpp)
  target_link_libraries(dqn_bench PRIVATE hdrl_dqn hdrl_agents benchmark::benchmark_main hdrl_warnings hdrl_arch)
endif()

# training_step_bench: one training step of every algorithm on CartPole-long, HDC and DQN side
# by side in one run. It lives beside the hdrl command because the DQN plugin is found next to
# the executable.
add_executable(training_step_bench training_step_bench.cpp)
target_link_libraries(training_step_bench PRIVATE hdrl::hdrl benchmark::benchmark_main hdrl_warnings
  hdrl_arch)
set_target_properties(training_step_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
if(HDRL_WITH_TORCH)
  add_dependencies(training_step_bench hdrl_dqn_plugin)
endif()

# roofline_bench: an HDC training step against the bound that this machine's measured speeds on
# its parts (products, sin/cos, memory) set.
add_executable(roofline_bench roofline_bench.cpp)
target_link_libraries(roofline_bench PRIVATE hdrl::hdrl benchmark::benchmark fmt::fmt hdrl_warnings
  hdrl_arch)
