# The lfo and fit stage binaries on synthetic RUN.h5 files.
add_test_suite(test_lfo_stage test_lfo_stage.cpp)
add_dependencies(test_lfo_stage lfo fit)
