# What the Python module needs, found before HDRL_BUILD_PYTHON takes its default: a Python whose
# interpreter has numpy, and pybind11. Debian's python3 (python3-dev, python3-numpy) is preferred
# to one that comes first on PATH (pyenv's, say) without numpy; -DPython_EXECUTABLE=... overrides.
if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
  execute_process(COMMAND /usr/bin/python3 -c "import numpy" RESULT_VARIABLE no_numpy
                  OUTPUT_QUIET ERROR_QUIET)
  if(no_numpy EQUAL 0)
    set(Python_EXECUTABLE /usr/bin/python3)
  endif()
endif()
find_package(Python 3.8 QUIET COMPONENTS Interpreter Development.Module)
set(hdrl_python_found OFF)
# A sanitized module cannot be loaded into an unsanitized interpreter: the sanitize and fuzz
# builds leave the module out unless asked for it.
if(Python_FOUND AND NOT CMAKE_CXX_FLAGS MATCHES "-fsanitize")
  # Found after Python, pybind11 builds for that Python (its FindPython mode).
  find_package(pybind11 2.6 CONFIG QUIET)
  set(hdrl_python_found ${pybind11_FOUND})
endif()
