# HDF5 and CSV sources of granular_io (included by stages/io/CMakeLists.txt).
target_sources(granular_io PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/h5_file.cpp
  ${CMAKE_CURRENT_LIST_DIR}/csv.cpp
)
target_sources(granular_io PRIVATE ${CMAKE_CURRENT_LIST_DIR}/run_h5.cpp ${CMAKE_CURRENT_LIST_DIR}/start_profile.cpp)
