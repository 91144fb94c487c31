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
# RUN.h5 against the rules of H5MD 1.1 (h5md_check.py, also usable on any file) with damaged
# copies that each rule must catch; and its images against physics (h5md_spec_test.py).
foreach(check spec images)
  add_test(NAME simulate_h5md_${check}
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/h5md_spec_test.py ${check}
                   $<TARGET_FILE:simulate> ${CMAKE_CURRENT_BINARY_DIR}/h5md_${check})
  set_tests_properties(simulate_h5md_${check} PROPERTIES TIMEOUT 300 SKIP_RETURN_CODE 77)
endforeach()
add_test_suite(test_simulate_departure test_simulate_departure.cpp)
add_dependencies(test_simulate_departure simulate)
