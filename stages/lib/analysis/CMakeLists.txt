add_library(granular_analysis STATIC
  spectrum.cpp
  powerlaw_fit.cpp
  fields.cpp
  frequency_theory.cpp
  statistics.cpp
  lfo.cpp
  oscillator.cpp
  whittle.cpp
  joint_oscillator.cpp
  joint_lfo.cpp
)
target_include_directories(granular_analysis PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(granular_analysis PUBLIC granular_core granular_hydro Eigen3::Eigen
                                               PkgConfig::FFTW3 Boost::headers)
add_project_warnings(granular_analysis)
