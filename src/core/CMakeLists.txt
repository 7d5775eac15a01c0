add_library(hdrl_core STATIC rng.cpp config.cpp json_line.cpp)
target_include_directories(hdrl_core PUBLIC ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(hdrl_core
  PUBLIC nlohmann_json::nlohmann_json
  PUBLIC fmt::fmt
  PRIVATE tomlplusplus::tomlplusplus hdrl_warnings hdrl_arch)
# The generator's floats must be numpy's to the last bit (environment resets are Gymnasium's):
# with -march=native GCC would otherwise fuse uniform()'s scale and shift into one FMA.
set_source_files_properties(rng.cpp PROPERTIES COMPILE_OPTIONS -ffp-contract=off)
