# The continuum stage binary on a synthetic FIELDS.h5.
add_test_suite(test_hydro_stage test_continuum_stage.cpp)
target_link_libraries(test_hydro_stage PRIVATE granular_hydro)
add_dependencies(test_hydro_stage continuum)
