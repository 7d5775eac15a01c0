add_subdirectory(dqn)

add_library(hdrl_agents STATIC hdc_agent.cpp make_agent.cpp
  lunar_lander_heuristic.cpp random_policy.cpp)
target_link_libraries(hdrl_agents PUBLIC hdrl_hdc hdrl_replay PRIVATE hdrl_dqn_factory fmt::fmt hdrl_warnings hdrl_arch)
