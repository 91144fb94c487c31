add_library(granular_core STATIC
  scaling.cpp
  run_params.cpp
)
target_sources(granular_core PRIVATE
  slab_volume.cpp
  profile_sampler.cpp)
target_include_directories(granular_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(granular_core PUBLIC Eigen3::Eigen)
add_project_warnings(granular_core)
target_sources(granular_core PRIVATE floor.cpp cell_grid.cpp engine.cpp initial_state.cpp simulation.cpp)
