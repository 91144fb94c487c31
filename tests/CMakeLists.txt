find_package(GTest REQUIRED)
include(GoogleTest)

# add_test_suite(name sources...): one GoogleTest binary, every case discovered by ctest.
function(add_test_suite name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE granular_io granular_analysis granular_core GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE PROJECT_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
                                             BIN_DIR="${CMAKE_BINARY_DIR}/bin")
  add_project_warnings(${name})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 900)
endfunction()

add_subdirectory(core)
add_subdirectory(io)
add_subdirectory(analysis)
add_subdirectory(stages)
add_subdirectory(h5)
add_subdirectory(lfo)
add_subdirectory(fields)
add_subdirectory(engine)
add_subdirectory(render)
add_subdirectory(hydro)
add_subdirectory(reliability)
