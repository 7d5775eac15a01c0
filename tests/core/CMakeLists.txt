hdrl_test(config_test config_test.cpp)
hdrl_test(rng_test rng_test.cpp)
hdrl_test(readme_test readme_test.cpp)
target_link_libraries(readme_test PRIVATE fmt::fmt)
