# analysis: statistics, the profile sampler's reductions (fields), Welch spectra and peaks,
# power-law fits, the oscillator model of the LFO.
add_test_suite(test_statistics test_statistics.cpp)
add_test_suite(test_fields test_fields.cpp)
add_test_suite(test_fields_roundoff test_fields_roundoff.cpp)
add_test_suite(test_lfo_spectrum test_spectrum.cpp)
add_test_suite(test_lfo_fit test_powerlaw_fit.cpp)
add_test_suite(test_oscillator test_oscillator.cpp)
