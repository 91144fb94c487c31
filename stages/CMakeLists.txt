# Five libraries (lib/) under thin stage executables:
#   granular_core     the physics: scaling laws, the event-driven engine, sphere-slab volumes (no I/O)
#   granular_analysis reductions of simulation data: profiles, spectra, fits (no I/O)
#   granular_io       JSON parameter files, HDF5 run/field files, CSV, atomic output, exit codes
#   granular_hydro    the steady 1D hydrodynamics of the column (no I/O; the continuum stage, and
#                     analysis for the equation of state of its frequency theory)
#   granular_claims   the paper's claims judged by the criteria of docs/CLAIMS.md (no I/O; render only)
add_subdirectory(lib/core)
add_subdirectory(lib/analysis)
add_subdirectory(lib/io)
add_subdirectory(lib/hydro)
add_subdirectory(lib/claims)

# add_stage(name [extra sources...]): build/bin/<name> from <name>/main.cpp.
function(add_stage name)
  add_executable(${name} ${name}/main.cpp ${ARGN})
  # A stage's own headers are included as "<stage>/<header>.h".
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(${name} PRIVATE granular_io granular_analysis granular_core)
  add_project_warnings(${name})
endfunction()

foreach(stage scale simulate coarsegrain lfo fit render continuum)
  add_stage(${stage})
endforeach()
# Only the continuum stage uses the hydrodynamics library: a change there must not relink (and
# so rerun) the simulations.
target_link_libraries(continuum PRIVATE granular_hydro)
# The claims are judged by render alone.
target_link_libraries(render PRIVATE granular_claims)
