add_library(hdrl_core STATIC rng.cpp config.cpp)
target_include_directories(hdrl_core PUBLIC ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(hdrl_core
  PUBLIC nlohmann_json::nlohmann_json
  PRIVATE tomlplusplus::tomlplusplus fmt::fmt hdrl_warnings hdrl_arch)
