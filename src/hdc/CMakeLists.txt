add_library(hdrl_hdc STATIC phasor_encoder.cpp stacked_ensemble.cpp)
target_link_libraries(hdrl_hdc PUBLIC hdrl_core Eigen3::Eigen PRIVATE fmt::fmt ${hdrl_own_code})
