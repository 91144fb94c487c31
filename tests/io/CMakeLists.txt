add_test_suite(test_params test_params.cpp)
