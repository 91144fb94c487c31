# hydro: the Revised Enskog closures and the column solver.
add_test_suite(test_hydro_closures test_closures.cpp)
target_link_libraries(test_hydro_closures PRIVATE granular_hydro)
add_test_suite(test_hydro_column test_column.cpp)
target_link_libraries(test_hydro_column PRIVATE granular_hydro)
