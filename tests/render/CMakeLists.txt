# The render stage: the stage binary on a synthetic study made by the real coarsegrain and lfo
# stages (the claims' criteria themselves: tests/claims/).
add_test_suite(test_render_stage test_render_stage.cpp)
add_dependencies(test_render_stage render coarsegrain lfo fit)
# A study of one diameter (params/study/single_d.json) through the Makefile's pipeline.
add_test(NAME render_single_d_study
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/single_d_study.py ${CMAKE_SOURCE_DIR}
                 ${CMAKE_BINARY_DIR}/bin)
set_tests_properties(render_single_d_study PROPERTIES TIMEOUT 600)
