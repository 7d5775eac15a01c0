hdrl_test(config_test config_test.cpp)
hdrl_test(rng_test rng_test.cpp)
