# analysis: statistics, the profile sampler's reductions (fields; their halves of the window),
# the frequency theory, Welch spectra and peaks, power-law fits, the oscillator model of the LFO
# and its joint fit over the seeds of one S_d.
add_test_suite(test_statistics test_statistics.cpp)
add_test_suite(test_fields test_fields.cpp)
add_test_suite(test_fields_roundoff test_fields_roundoff.cpp)
add_test_suite(test_frequency_theory test_frequency_theory.cpp)
add_test_suite(test_fields_halves test_fields_halves.cpp)
add_test_suite(test_lfo_spectrum test_spectrum.cpp)
add_test_suite(test_lfo_fit test_powerlaw_fit.cpp)
add_test_suite(test_oscillator test_oscillator.cpp)
add_test_suite(test_joint_oscillator test_joint_oscillator.cpp)
# tools/analysis/order_profile.py (bond-orientational order per slab, report/ANOMALIES.md):
# q6 of FCC, HCP and an ideal gas, the slab volumes, its command line and bad input.
add_test(NAME analysis_order_profile
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/order_profile_check.py)
set_tests_properties(analysis_order_profile PROPERTIES TIMEOUT 120)
# tools/analysis/relaxation.py (relaxation times per S_d, report/relaxation/): tau recovered from
# synthetic exponential approaches under an oscillation and noise, the 1/d law, bad input.
add_test(NAME analysis_relaxation
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/relaxation_check.py)
set_tests_properties(analysis_relaxation PROPERTIES TIMEOUT 120)
# tools/analysis/drive.py (the drive's time scale against the dissipative downturn, report/drive/):
# responses, downturns and the three verdicts on synthetic FIELDS.h5 and figure data, bad input.
add_test(NAME analysis_drive COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/drive_check.py)
set_tests_properties(analysis_drive PROPERTIES TIMEOUT 120)
# tools/analysis/timings.py (report/TIMINGS.md from the reports' provenance): a synthetic report's
# cost table, the committed paper report's total, bad input.
add_test(NAME analysis_timings COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/timings_check.py)
set_tests_properties(analysis_timings PROPERTIES TIMEOUT 60)
# tools/analysis/beyond.py (the d -> 0 limit and what sets it, report/beyond/): Welch-Satterthwaite
# dof and the two one-sided tests by hand, the successive distance by hand and against the claims
# library's numbers in report/REPORT.md, the rate and the limit of synthetic X_0 + C d^p with their
# coverage, the whole tool on a fake study (verdicts, figures, --redraw, partial data), bad input.
add_test(NAME analysis_beyond COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/beyond_check.py)
set_tests_properties(analysis_beyond PROPERTIES TIMEOUT 180)
