# The Python module `hdrl`: environments, agents and the training loop of the C++ library.
if(NOT hdrl_python_found)
  message(FATAL_ERROR "HDRL_BUILD_PYTHON needs pybind11 and a Python with numpy: install "
    "pybind11-dev, python3-dev and python3-numpy (scripts/setup-debian.sh does), or configure "
    "with -DHDRL_BUILD_PYTHON=OFF.")
endif()

# NO_EXTRAS: no link-time optimisation, which would reach only these few files (the libraries
# are not compiled for it), and no stripping.
pybind11_add_module(hdrl_python NO_EXTRAS
  module.cpp
  arrays.cpp
  text_values.cpp
  env_bindings.cpp
  python_env.cpp
  agent_file.cpp
  agent_bindings.cpp
  train_bindings.cpp)
target_link_libraries(hdrl_python PRIVATE hdrl::hdrl fmt::fmt nlohmann_json::nlohmann_json
  ${hdrl_own_code})
target_compile_definitions(hdrl_python PRIVATE HDRL_VERSION="${PROJECT_VERSION}")
set_target_properties(hdrl_python PROPERTIES OUTPUT_NAME hdrl)

# A Python extension is a shared object, and every object file linked into one must be
# position-independent; the static libraries of src/ are not by default (their programs do not
# need it), so the libraries the module links are built so here, in the build that makes it.
get_target_property(hdrl_libraries hdrl_all INTERFACE_LINK_LIBRARIES)
set_target_properties(${hdrl_libraries} hdrl_off_policy hdrl_dqn_factory
                      PROPERTIES POSITION_INDEPENDENT_CODE ON)

# `cmake --install` puts the module where that Python looks under the prefix: Debian's
# dist-packages, which is on sys.path for the prefix /usr/local (PYTHONPATH for any other).
set(HDRL_PYTHON_INSTALL_DIR
    "${CMAKE_INSTALL_LIBDIR}/python${Python_VERSION_MAJOR}.${Python_VERSION_MINOR}/dist-packages"
    CACHE STRING "Where cmake --install puts the Python module, under the prefix")
install(TARGETS hdrl_python LIBRARY DESTINATION ${HDRL_PYTHON_INSTALL_DIR})
