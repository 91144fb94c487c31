# The scale stage binary: the paper study's run files and bad input.
add_test_suite(test_scale_stage test_scale_stage.cpp)
add_dependencies(test_scale_stage scale)
