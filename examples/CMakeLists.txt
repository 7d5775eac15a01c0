add_executable(example_train_bqhd train_bqhd.cpp)
target_link_libraries(example_train_bqhd PRIVATE hdrl::hdrl hdrl_warnings hdrl_arch)
