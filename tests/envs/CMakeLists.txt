# One executable per unit under test; the golden tests read tests/data/golden.
foreach(unit acrobot cartpole chain deep_sea golden_replay mountain_car registry reset_draw rollout
        scene wrappers)
  hdrl_test(${unit}_test ${unit}_test.cpp)
  target_link_libraries(${unit}_test PRIVATE nlohmann_json::nlohmann_json fmt::fmt)
endforeach()
hdrl_test(lunar_lander_test lunar_lander_test.cpp)
hdrl_test(lunar_lander_readings_test lunar_lander_readings_test.cpp)
