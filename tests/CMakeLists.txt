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
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()

add_subdirectory(core)
add_subdirectory(envs)
add_subdirectory(hdc)
add_subdirectory(replay)
add_subdirectory(agents)
add_subdirectory(run)
add_subdirectory(experiment)
add_subdirectory(cli)
