# The continuum prediction: closures, the column solver, and the continuum stage.
add_test_suite(test_hydro_closures test_closures.cpp)
target_link_libraries(test_hydro_closures PRIVATE granular_hydro)
add_test_suite(test_hydro_column test_column.cpp)
target_link_libraries(test_hydro_column PRIVATE granular_hydro)
add_test_suite(test_hydro_stage test_continuum_stage.cpp)
target_link_libraries(test_hydro_stage PRIVATE granular_hydro)
add_dependencies(test_hydro_stage continuum)
