# The render stage: the claims' criteria on constructed numbers, and the stage binary on a
# synthetic study made by the real coarsegrain and lfo stages.
add_test_suite(test_render_claims test_render_claims.cpp)
# The claims are render's own headers (stages/render/).
target_include_directories(test_render_claims PRIVATE ${CMAKE_SOURCE_DIR}/stages)
add_test_suite(test_render_stage test_render_stage.cpp)
add_dependencies(test_render_stage render coarsegrain lfo fit)
