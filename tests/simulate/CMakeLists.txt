# The simulate stage binary: determinism and resume, RUN.h5 read by MDAnalysis, chained starts,
# continue (--extend) and branch (start_from), departures from the scaling.
add_test_suite(test_engine_determinism test_determinism.cpp)
add_dependencies(test_engine_determinism simulate)
add_test_suite(test_engine_mdanalysis test_mdanalysis_run.cpp)
add_dependencies(test_engine_mdanalysis simulate)
add_test_suite(test_simulate_start test_simulate_start.cpp)
add_dependencies(test_simulate_start simulate)
add_test_suite(test_simulate_continue test_simulate_continue.cpp)
add_dependencies(test_simulate_continue simulate)
add_test_suite(test_simulate_departure test_simulate_departure.cpp)
add_dependencies(test_simulate_departure simulate)
