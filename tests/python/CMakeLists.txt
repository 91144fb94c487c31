# python/leidenfrost_results (the loaders, the study helper, `make notebook`) on a tiny study made
# by the stages of this build through the Makefile in a scratch tree.
add_test(NAME python_results
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_results.py ${CMAKE_SOURCE_DIR}
                 ${CMAKE_BINARY_DIR}/bin)
set_tests_properties(python_results PROPERTIES TIMEOUT 600 SKIP_RETURN_CODE 77)
