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
# Suites owned by other areas, added once their folder exists.
foreach(area h5 lfo fields engine render hydro reliability slurm)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${area}/CMakeLists.txt)
    add_subdirectory(${area})
  endif()
endforeach()
