find_package(GTest REQUIRED)
include(GoogleTest)

# What every test's own code is compiled with. Tests read their data from the repository alone
# (tests/data) and may run the hdrl command. A test file is assertions around calls into the
# library, which keeps its own optimisation: at -O1 a test file compiles in about two thirds of
# -O3's time, and the suite ran no slower.
function(hdrl_test_settings target)
  target_link_libraries(${target} PRIVATE hdrl::hdrl GTest::gtest_main GTest::gmock hdrl_warnings
    hdrl_arch)
  target_compile_definitions(${target} PRIVATE
    HDRL_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    HDRL_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data"
    HDRL_COMMAND="$<TARGET_FILE:hdrl>")
  target_compile_options(${target} PRIVATE $<$<CONFIG:Release,RelWithDebInfo>:-O1>)
endfunction()

# GoogleTest's and GoogleMock's headers take over a second to parse, in each of the suite's test
# files: they are compiled once, here, and every test reuses them.
add_library(hdrl_test_headers OBJECT support/precompiled_headers.cpp)
hdrl_test_settings(hdrl_test_headers)
target_precompile_headers(hdrl_test_headers PRIVATE <gmock/gmock.h> <gtest/gtest.h>)

# A test program, like the Python module's tests, is not beside the DQN plugin as hdrl is: it is
# told where the plugin is.
set(hdrl_dqn_plugin_for_tests "")
if(HDRL_WITH_TORCH)
  set(hdrl_dqn_plugin_for_tests "HDRL_DQN_PLUGIN=${PROJECT_BINARY_DIR}/bin/libhdrl_dqn_plugin.so")
endif()

# hdrl_test(NAME sources...): one GoogleTest executable, its tests registered with CTest.
function(hdrl_test name)
  add_executable(${name} ${ARGN})
  hdrl_test_settings(${name})
  target_precompile_headers(${name} REUSE_FROM hdrl_test_headers)
  add_dependencies(${name} hdrl)
  set(plugin_location "")
  if(hdrl_dqn_plugin_for_tests)
    set(plugin_location PROPERTIES ENVIRONMENT "${hdrl_dqn_plugin_for_tests}")
  endif()
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 ${plugin_location})
endfunction()

# A build may take only some folders' tests: the fuzz preset, whose sanitized build CI runs
# beside the release suite, takes the HDC kernels' and the command's. Empty means every folder,
# so that a build tree configured before a folder was added still builds that folder's tests.
set(HDRL_TEST_FOLDERS "" CACHE STRING "The folders of tests/ whose tests are built (empty: all)")
set(hdrl_test_folders ${HDRL_TEST_FOLDERS})
if(NOT hdrl_test_folders)
  set(hdrl_test_folders core envs hdc replay agents run experiment cli render package python style)
endif()
foreach(folder ${hdrl_test_folders})
  add_subdirectory(${folder})
endforeach()
