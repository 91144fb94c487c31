# Each analysis area lists its own sources in a fragment beside this file.
add_library(granular_analysis STATIC)
include(${CMAKE_CURRENT_SOURCE_DIR}/sources_lfo.cmake OPTIONAL)
include(${CMAKE_CURRENT_SOURCE_DIR}/sources_fields.cmake OPTIONAL)
target_sources(granular_analysis PRIVATE statistics.cpp)
target_include_directories(granular_analysis PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(granular_analysis PUBLIC granular_core Eigen3::Eigen PkgConfig::FFTW3)
add_project_warnings(granular_analysis)
