add_test_suite(test_scaling test_scaling.cpp)
