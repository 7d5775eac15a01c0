hdrl_test(phasor_encoder_test phasor_encoder_test.cpp)
hdrl_test(stacked_ensemble_test stacked_ensemble_test.cpp)
hdrl_test(kernels_test kernels_test.cpp)
# It holds the baseline path's sine and cosine to Eigen's own, compiled here: at the library's
# optimisation, where GCC fuses a product and a sum into one multiply-add as it does in the path.
target_compile_options(kernels_test PRIVATE $<$<CONFIG:Release,RelWithDebInfo>:-O3>)
