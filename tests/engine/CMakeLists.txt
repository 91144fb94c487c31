# Issue 3: tests of the event-driven engine (helper engine-tests).
# Under SANITIZE the long runs are scaled down (engine_test_util.h, kSanitized).
function(engine_suite name)
  add_test_suite(${name} ${ARGN})
  if(SANITIZE)
    target_compile_definitions(${name} PRIVATE ENGINE_TESTS_SANITIZE=1)
  endif()
endfunction()

engine_suite(test_engine_oracle test_oracle.cpp)
engine_suite(test_engine_collisions test_collisions.cpp)
engine_suite(test_engine_energy test_energy_balance.cpp)
engine_suite(test_engine_equilibrium test_equilibrium.cpp)
engine_suite(test_engine_hard_cases test_hard_cases.cpp)
target_link_libraries(test_engine_hard_cases PRIVATE quadmath)
engine_suite(test_engine_dense test_dense.cpp)
engine_suite(test_engine_long_runs test_long_runs.cpp)
target_link_libraries(test_engine_long_runs PRIVATE quadmath)
