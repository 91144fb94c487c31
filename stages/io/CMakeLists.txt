add_library(granular_io STATIC
  errors.cpp
  json_reader.cpp
  atomic_file.cpp
  params.cpp
  code_version.cpp
)
include(${CMAKE_CURRENT_SOURCE_DIR}/sources_hdf5.cmake OPTIONAL)
add_dependencies(granular_io code_version)
target_include_directories(granular_io PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/.. ${HDF5_INCLUDE_DIRS})
target_compile_definitions(granular_io PUBLIC ${HDF5_DEFINITIONS})
target_link_libraries(granular_io PUBLIC granular_core nlohmann_json::nlohmann_json ${HDF5_CXX_LIBRARIES} ${HDF5_LIBRARIES})
add_project_warnings(granular_io)
