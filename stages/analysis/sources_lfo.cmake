# The lfo stage's analysis: Welch spectra and spectral peaks, power-law fits.
target_sources(granular_analysis PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/spectrum.cpp
  ${CMAKE_CURRENT_LIST_DIR}/powerlaw_fit.cpp)
