# granular_hydro: the continuum (steady granular hydrodynamics) prediction of the Leidenfrost
# column. Closures (Revised Enskog, Garzo & Dufty 1999) and the 1D column solver; no I/O.
add_library(granular_hydro STATIC
  closures.cpp
  column.cpp
  compare.cpp
)
target_include_directories(granular_hydro PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(granular_hydro PUBLIC granular_core Eigen3::Eigen)
add_project_warnings(granular_hydro)
