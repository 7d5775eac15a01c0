# A trained agent's policy as source code for other toolchains.
add_library(hdrl_export STATIC c_policy.cpp c_arrays.cpp hdc_model_source.cpp
                               network_model_source.cpp policy_library.cpp)
target_link_libraries(hdrl_export PUBLIC hdrl_agents PRIVATE fmt::fmt ${hdrl_own_code} ${CMAKE_DL_LIBS})
