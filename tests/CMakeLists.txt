find_package(GTest REQUIRED)
include(GoogleTest)

# add_test_suite(name sources...): one GoogleTest binary, every case discovered by ctest.
function(add_test_suite name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE granular_io granular_analysis granular_core GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE PROJECT_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
                                             BIN_DIR="${CMAKE_BINARY_DIR}/bin")
  target_include_directories(${name} PRIVATE ${CMAKE_SOURCE_DIR}/tests/support)
  add_project_warnings(${name})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 900)
endfunction()

# The libraries (tests/<library>/) and the stage programs (tests/<stage>/), then the
# cross-cutting reliability suites.
add_subdirectory(core)
add_subdirectory(analysis)
add_subdirectory(hydro)
add_subdirectory(io)
add_subdirectory(scale)
add_subdirectory(simulate)
add_subdirectory(coarsegrain)
add_subdirectory(lfo)
add_subdirectory(continuum)
add_subdirectory(render)
add_subdirectory(reliability)
