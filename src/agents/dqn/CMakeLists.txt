# The DQN baselines, the only code that sees LibTorch. Its headers cost about 20 s per source file,
# so they stay in dqn_agent.cpp and never reach a public header or another library; and its
# libraries cost about a second of start-up per process, so `hdrl` loads them (as the module
# hdrl_dqn_plugin) only when a DQN agent is asked for. make_dqn_agent (hdrl_dqn_factory) is in
# every build: it loads the plugin, or says that this build has none.
if(HDRL_WITH_TORCH)
  # hdrl_dqn: the agent itself, for the plugin and for the tests and benchmarks that use
  # DqnAgent directly. Position-independent, with the libraries it needs, to go into the module.
  add_library(hdrl_dqn STATIC dqn_agent.cpp)
  # Alone in its library, it gains nothing from a unity build, where g++ would take it for a
  # header and warn of its file-local network types inside DqnAgent (-Wsubobject-linkage).
  set_source_files_properties(dqn_agent.cpp PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
  target_link_libraries(hdrl_dqn PUBLIC hdrl_off_policy PRIVATE torch fmt::fmt ${hdrl_own_code})
  set_target_properties(hdrl_dqn hdrl_replay PROPERTIES POSITION_INDEPENDENT_CODE ON)

  hdrl_add_plugin(hdrl_dqn_plugin dqn_plugin.cpp hdrl_dqn)

  add_library(hdrl_dqn_factory STATIC dqn_loader.cpp)
  target_compile_definitions(hdrl_dqn_factory PRIVATE
    HDRL_DQN_PLUGIN_NAME="$<TARGET_FILE_NAME:hdrl_dqn_plugin>")
  target_link_libraries(hdrl_dqn_factory PUBLIC hdrl_core PRIVATE ${hdrl_own_code})
  add_dependencies(hdrl_dqn_factory hdrl_dqn_plugin)
else()
  add_library(hdrl_dqn_factory STATIC dqn_unavailable.cpp)
  target_link_libraries(hdrl_dqn_factory PUBLIC hdrl_core PRIVATE ${hdrl_own_code})
endif()
