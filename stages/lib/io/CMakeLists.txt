add_library(granular_io STATIC
  errors.cpp
  json_reader.cpp
  atomic_file.cpp
  params.cpp
  code_version.cpp
  h5_file.cpp
  csv.cpp
  run_h5.cpp
  lfo_h5.cpp
  fields_h5.cpp
  manifest.cpp
  fit_h5.cpp
  continuum_h5.cpp
  start_profile.cpp
  file_kind.cpp
  json_diff.cpp
)
add_dependencies(granular_io code_version)
target_include_directories(granular_io PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/.. ${HDF5_INCLUDE_DIRS})
target_compile_definitions(granular_io PUBLIC ${HDF5_DEFINITIONS})
target_link_libraries(granular_io PUBLIC granular_core nlohmann_json::nlohmann_json CLI11::CLI11 ${HDF5_CXX_LIBRARIES} ${HDF5_LIBRARIES})
add_project_warnings(granular_io)
