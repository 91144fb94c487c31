# Issue 4: sphere-slab volumes, the profile sampler, the field reductions and the coarsegrain stage.
add_test_suite(test_slab_volume test_slab_volume.cpp)
add_test_suite(test_fields test_fields.cpp)
