# The Python module's tests (pytest), in a build that makes the module.
if(NOT TARGET hdrl_python)
  return()
endif()

# -p no:cacheprovider and no bytecode: the run writes nothing into the source tree. pytest exits
# non-zero when it collects no test, so a suite that lost its tests fails.
add_test(NAME python.pytest
  COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR})
set(test_environment
  "PYTHONPATH=$<TARGET_FILE_DIR:hdrl_python>"
  "PYTHONDONTWRITEBYTECODE=1"
  "HDRL_EXAMPLES_DIR=${PROJECT_SOURCE_DIR}/examples/python"
  "HDRL_COMMAND=$<TARGET_FILE:hdrl>")
list(APPEND test_environment ${hdrl_dqn_plugin_for_tests})
set_tests_properties(python.pytest PROPERTIES ENVIRONMENT "${test_environment}")
