hdrl_test(hdc_agent_test hdc_agent_test.cpp)
