# HDF5 and CSV layer of granular_io.
add_test_suite(test_h5_file test_h5_file.cpp)
add_test_suite(test_csv test_csv.cpp)
add_test_suite(test_run_h5 test_run_h5.cpp)
add_test_suite(test_mdanalysis test_mdanalysis.cpp)
