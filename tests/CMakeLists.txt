find_package(GTest REQUIRED)
include(GoogleTest)

# hdrl_test(NAME sources...): one GoogleTest executable, its tests registered with CTest.
# Tests read their data from the repository alone (tests/data) and may run the hdrl command.
function(hdrl_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE hdrl::hdrl GTest::gtest_main GTest::gmock hdrl_warnings hdrl_arch)
  target_compile_definitions(${name} PRIVATE
    HDRL_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    HDRL_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data"
    HDRL_COMMAND="$<TARGET_FILE:hdrl>")
  add_dependencies(${name} hdrl)
  # A test program is not beside the DQN plugin, as hdrl is: it is told where the plugin is.
  set(plugin_location "")
  if(HDRL_WITH_TORCH)
    set(plugin_location PROPERTIES ENVIRONMENT
        "HDRL_DQN_PLUGIN=${PROJECT_BINARY_DIR}/bin/libhdrl_dqn_plugin.so")
  endif()
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 ${plugin_location})
endfunction()

# A build may take only some folders' tests: the fuzz preset, whose sanitized build CI runs
# beside the release suite, takes the HDC kernels' and the command's.
set(HDRL_TEST_FOLDERS core envs hdc replay agents run experiment cli render package python
    CACHE STRING "The folders of tests/ whose tests are built")
foreach(folder ${HDRL_TEST_FOLDERS})
  add_subdirectory(${folder})
endforeach()
