# Reliability. Bad input to every stage (table-driven) and faults: simulate killed,
# stopped and resumed, a full disk during the writes of every stage.
foreach(suite bad_input faults)
  add_test_suite(test_reliability_${suite} test_${suite}.cpp)
  target_include_directories(test_reliability_${suite} PRIVATE ${CMAKE_SOURCE_DIR}/tests/render)
  add_dependencies(test_reliability_${suite} scale simulate coarsegrain lfo fit continuum render)
endforeach()
# Two `make -j2` at once in a scratch copy of the tree, and make killed and rerun (about 40 s
# in Release; not in the sanitizer build, where the four runs alone would take minutes).
if(NOT SANITIZE)
  add_test(NAME reliability_make_concurrent
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/make_concurrent.sh ${CMAKE_BINARY_DIR}/bin
                   ${CMAKE_SOURCE_DIR})
  set_tests_properties(reliability_make_concurrent PROPERTIES TIMEOUT 600 SKIP_RETURN_CODE 77)
endif()
# The soak harness: built with the tests, run by hand or by tools, not by ctest.
add_executable(reliability_soak soak.cpp)
target_link_libraries(reliability_soak PRIVATE granular_io granular_core)
add_project_warnings(reliability_soak)
set_target_properties(reliability_soak PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
