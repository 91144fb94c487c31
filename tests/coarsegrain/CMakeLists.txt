# The coarsegrain stage binary on synthetic RUN.h5 files, and on a real short run of simulate.
add_test_suite(test_coarsegrain_stage test_coarsegrain_stage.cpp)
add_dependencies(test_coarsegrain_stage coarsegrain)
add_test_suite(test_leidenfrost_run test_leidenfrost_run.cpp)
add_dependencies(test_leidenfrost_run coarsegrain simulate)
