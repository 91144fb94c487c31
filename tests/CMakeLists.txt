find_package(GTest REQUIRED)
include(GoogleTest)

# tests/support: the helpers every suite shares (build.h, files.h, stage_runner.h, test_rng.h),
# header-only, included by name ("stage_runner.h").
add_library(test_support INTERFACE)
target_include_directories(test_support INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/support)
target_compile_definitions(test_support INTERFACE PROJECT_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
                                                  BIN_DIR="${CMAKE_BINARY_DIR}/bin")
if(SANITIZE)
  # the sanitizer build: long runs scaled down (test_support::kSanitized)
  target_compile_definitions(test_support INTERFACE TESTS_SANITIZE=1)
endif()
target_link_libraries(test_support INTERFACE granular_core GTest::gtest)

# add_test_suite(name sources...): one GoogleTest binary, every case discovered by ctest.
function(add_test_suite name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE test_support granular_io granular_analysis granular_core
                                        GTest::gtest_main)
  add_project_warnings(${name})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 900)
endfunction()

# The libraries (tests/<library>/) and the stage programs (tests/<stage>/), then the
# cross-cutting reliability suites, the Makefile (tests/make/) and the Python package (python/).
add_subdirectory(core)
add_subdirectory(analysis)
add_subdirectory(hydro)
add_subdirectory(io)
add_subdirectory(claims)
add_subdirectory(scale)
add_subdirectory(simulate)
add_subdirectory(coarsegrain)
add_subdirectory(lfo)
add_subdirectory(continuum)
add_subdirectory(render)
add_subdirectory(view)
add_subdirectory(reliability)
add_subdirectory(make)
add_subdirectory(python)
