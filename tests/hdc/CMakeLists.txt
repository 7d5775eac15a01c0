hdrl_test(phasor_encoder_test phasor_encoder_test.cpp)
hdrl_test(stacked_ensemble_test stacked_ensemble_test.cpp)
hdrl_test(kernels_test kernels_test.cpp)
# It holds the baseline path's sine and cosine to Eigen's own, compiled here: so at the library's
# optimisation, not the tests' -O1, under which GCC would not fuse a product and a sum into one
# multiply-add where the path does.
get_target_property(kernels_test_options kernels_test COMPILE_OPTIONS)
list(REMOVE_ITEM kernels_test_options "$<$<CONFIG:Release,RelWithDebInfo>:-O1>")
set_target_properties(kernels_test PROPERTIES COMPILE_OPTIONS "${kernels_test_options}")
