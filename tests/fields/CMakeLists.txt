# Sphere-slab volumes, the profile sampler, the field reductions and the coarsegrain stage.
add_test_suite(test_slab_volume test_slab_volume.cpp)
add_test_suite(test_fields test_fields.cpp)
add_test_suite(test_fields_roundoff test_fields_roundoff.cpp)
add_test_suite(test_coarsegrain_stage test_coarsegrain_stage.cpp)
add_dependencies(test_coarsegrain_stage coarsegrain)
# A real short run: build/bin/simulate, then build/bin/coarsegrain.
add_test_suite(test_leidenfrost_run test_leidenfrost_run.cpp)
add_dependencies(test_leidenfrost_run coarsegrain simulate)
