# The lfo stage: Welch spectra and peaks, power-law fits, and the stage binary itself.
add_test_suite(test_lfo_spectrum test_spectrum.cpp)
add_test_suite(test_lfo_fit test_powerlaw_fit.cpp)
add_test_suite(test_lfo_stage test_lfo_stage.cpp)
add_dependencies(test_lfo_stage lfo fit)
