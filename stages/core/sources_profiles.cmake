# Sphere-slab volumes and the profile sampler (issue 4); included by core/CMakeLists.txt.
target_sources(granular_core PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/slab_volume.cpp
  ${CMAKE_CURRENT_LIST_DIR}/profile_sampler.cpp)
