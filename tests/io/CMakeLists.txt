# io: JSON parameter files, the HDF5 and CSV layer, RUN.h5 (also read by MDAnalysis), CONTINUUM.h5,
# FIELDS.h5's halves and frequency theory.
add_test_suite(test_params test_params.cpp)
add_test_suite(test_h5_file test_h5_file.cpp)
add_test_suite(test_csv test_csv.cpp)
add_test_suite(test_run_h5 test_run_h5.cpp)
add_test_suite(test_continuum_h5 test_continuum_h5.cpp)
add_test_suite(test_fields_h5 test_fields_h5.cpp)
add_test_suite(test_mdanalysis test_mdanalysis.cpp)
# The JSON Schemas of docs/schema/ against every params file and every RUN.json scale writes.
add_test(NAME io_json_schemas
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/schema_check.py ${CMAKE_SOURCE_DIR}
                 $<TARGET_FILE:scale>)
set_tests_properties(io_json_schemas PROPERTIES TIMEOUT 120 SKIP_RETURN_CODE 77)
# The strict JSON reader (unknown keys, did-you-mean, diffs) and the kinds of pipeline file.
add_test_suite(test_json_reader test_json_reader.cpp)
add_test_suite(test_file_kind test_file_kind.cpp)
