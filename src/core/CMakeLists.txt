add_library(hdrl_core STATIC rng.cpp config.cpp json_line.cpp plugin.cpp)
target_include_directories(hdrl_core PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
                                            $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
# The public headers are C++20: a project that links hdrl compiles as C++20 at least.
target_compile_features(hdrl_core PUBLIC cxx_std_20)
# A native build's Eigen objects are laid out for the host's vector width, so a project that
# links the installed libraries compiles their headers for the same instruction set.
if(HDRL_NATIVE)
  target_compile_options(hdrl_core INTERFACE $<INSTALL_INTERFACE:-march=native>)
endif()
# Position-independent: it goes into the plugins (hdrl/plugin.hpp) as well as into programs.
set_target_properties(hdrl_core PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_link_libraries(hdrl_core
  PUBLIC nlohmann_json::nlohmann_json
  PUBLIC fmt::fmt
  PRIVATE tomlplusplus::tomlplusplus ${CMAKE_DL_LIBS} ${hdrl_own_code})
set_source_files_properties(plugin.cpp PROPERTIES COMPILE_DEFINITIONS
  "HDRL_PLUGINS_FROM_BIN=\"${HDRL_PLUGINS_FROM_BIN}\";HDRL_PLUGINS_INSTALL_DIR=\"${HDRL_PLUGINS_INSTALL_DIR}\"")
# The generator's floats must be numpy's to the last bit (environment resets are Gymnasium's):
# with -march=native GCC would otherwise fuse uniform()'s scale and shift into one FMA.
set_source_files_properties(rng.cpp PROPERTIES COMPILE_OPTIONS -ffp-contract=off)
