# libFuzzer targets for every reader of outside input: checkpoint files (the file's frame, and a
# checkpoint's body loaded into an agent), TOML configs, and the JSON lines of `hdrl rollout`
# and `hdrl act`. Built by the `fuzz` preset (clang, with AddressSanitizer and UBSan); each test
# runs its fuzzer for HDRL_FUZZ_RUNS inputs, and a long run is the same binary with a larger
# -runs (docs/fuzzing.md). Every input a fuzzer ever failed on is kept in findings/TARGET/ and
# replayed by a test of its own, since a fuzzer's path through its inputs differs from machine
# to machine.
set(HDRL_FUZZ_RUNS 20000 CACHE STRING "Inputs each fuzzer runs in the test suite")
add_custom_target(fuzzers)
foreach(name checkpoint_file checkpoint_body toml_config json_lines)
  add_executable(${name}_fuzzer ${name}_fuzzer.cpp)
  target_link_libraries(${name}_fuzzer PRIVATE hdrl_run hdrl_warnings)
  target_link_options(${name}_fuzzer PRIVATE -fsanitize=fuzzer)
  add_dependencies(fuzzers ${name}_fuzzer)
  add_test(NAME Fuzz.${name} COMMAND ${name}_fuzzer -runs=${HDRL_FUZZ_RUNS} -seed=1)
  file(GLOB findings CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/findings/${name}/*)
  if(findings)
    add_test(NAME Fuzz.${name}.findings COMMAND ${name}_fuzzer ${findings})
  endif()
endforeach()
