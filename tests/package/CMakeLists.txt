# The installed package, used as another project would: `cmake --install` of this build tree into
# a scratch prefix, then examples/downstream built against it with find_package, and a program
# built with pkg-config's flags alone. The projects are built with this build's compiler and
# flags (a sanitized build's libraries need the sanitizers' runtime). A cross build's package is
# for another machine, whose projects this one neither configures nor runs: it has no such test.
if(CMAKE_CROSSCOMPILING)
  return()
endif()
hdrl_test(installed_package_test installed_package_test.cpp)
target_link_libraries(installed_package_test PRIVATE fmt::fmt)
target_compile_definitions(installed_package_test PRIVATE
  HDRL_BUILD_DIR="${PROJECT_BINARY_DIR}"
  HDRL_INSTALL_LIBDIR="${CMAKE_INSTALL_LIBDIR}"
  HDRL_CMAKE_COMMAND="${CMAKE_COMMAND}"
  HDRL_CXX_COMPILER="${CMAKE_CXX_COMPILER}"
  HDRL_CXX_FLAGS="${CMAKE_CXX_FLAGS}"
  HDRL_EXE_LINKER_FLAGS="${CMAKE_EXE_LINKER_FLAGS}"
  HDRL_BUILD_HAS_DEBUG_INFO=$<IF:$<CONFIG:Debug,RelWithDebInfo>,1,0>
  HDRL_PYTHON_MODULE_DIR="$<$<TARGET_EXISTS:hdrl_python>:${HDRL_PYTHON_INSTALL_DIR}>"
  HDRL_PYTHON="${Python_EXECUTABLE}")
