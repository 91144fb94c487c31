# The simulate stage binary: determinism and resume, RUN.h5 read by MDAnalysis, chained starts.
# Under SANITIZE the runs are scaled down (ENGINE_TESTS_SANITIZE, core/engine/run_params_util.h).
add_test_suite(test_engine_determinism test_determinism.cpp)
target_include_directories(test_engine_determinism PRIVATE ${CMAKE_SOURCE_DIR}/tests/core/engine)
if(SANITIZE)
  target_compile_definitions(test_engine_determinism PRIVATE ENGINE_TESTS_SANITIZE=1)
endif()
add_dependencies(test_engine_determinism simulate)
add_test_suite(test_engine_mdanalysis test_mdanalysis_run.cpp)
add_dependencies(test_engine_mdanalysis simulate)
add_test_suite(test_simulate_start test_simulate_start.cpp)
add_dependencies(test_simulate_start simulate)
