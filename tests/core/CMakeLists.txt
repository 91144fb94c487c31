# core: scaling laws, the initial state, sphere-slab volumes; the engine in engine/.
add_test_suite(test_scaling test_scaling.cpp)
add_test_suite(test_initial_state test_initial_state.cpp)
add_test_suite(test_slab_volume test_slab_volume.cpp)
add_subdirectory(engine)
