hdrl_test(train_command_test train_command_test.cpp)
hdrl_test(rollout_command_test rollout_test.cpp)
hdrl_test(eval_command_test eval_command_test.cpp)
target_link_libraries(eval_command_test PRIVATE fmt::fmt)
