add_library(hdrl_replay STATIC replay_buffer.cpp observation_rows.cpp feature_store.cpp)
target_link_libraries(hdrl_replay PUBLIC hdrl_core Eigen3::Eigen PRIVATE fmt::fmt ${hdrl_own_code})
