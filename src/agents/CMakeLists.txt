# The step schedule every learning agent shares, the DQNs' plugin included (so
# position-independent).
add_library(hdrl_off_policy STATIC step_schedule.cpp off_policy_agent.cpp)
target_link_libraries(hdrl_off_policy PUBLIC hdrl_replay PRIVATE fmt::fmt ${hdrl_own_code})
set_target_properties(hdrl_off_policy PROPERTIES POSITION_INDEPENDENT_CODE ON)

add_subdirectory(dqn)

add_library(hdrl_agents STATIC hdc_agent.cpp algorithms.cpp
  lunar_lander_heuristic.cpp random_policy.cpp)
target_link_libraries(hdrl_agents PUBLIC hdrl_hdc hdrl_off_policy PRIVATE hdrl_dqn_factory fmt::fmt ${hdrl_own_code})
