# Environment code must reproduce Gymnasium's float64 arithmetic bit for bit: no contraction of
# a*b+c into fused multiply-adds (which -march=native or aarch64 would otherwise allow).
add_library(hdrl_envs STATIC
  acrobot.cpp
  cartpole.cpp
  chain.cpp
  checks.cpp
  deep_sea.cpp
  lunar_lander.cpp
  lunar_lander_world.cpp
  mountain_car.cpp
  option_reader.cpp
  registry.cpp
  rollout.cpp
  scene_shapes.cpp
  wrappers.cpp)
# LunarLander's physics; only this library sees Box2D (its headers stay out of include/hdrl).
find_package(box2d 2.4 REQUIRED)
target_link_libraries(hdrl_envs PUBLIC hdrl_core
  PRIVATE nlohmann_json::nlohmann_json fmt::fmt box2d::box2d ${hdrl_own_code})
target_compile_options(hdrl_envs PRIVATE -ffp-contract=off -fno-fast-math)
# Python's x**2 in Acrobot's dynamics calls libm's pow(x, 2.0), which rounds differently from
# x*x for some x; GCC folds pow(x, 2.0) into x*x unless pow is not treated as a builtin.
set_source_files_properties(acrobot.cpp PROPERTIES COMPILE_OPTIONS -fno-builtin-pow)
