# granular_claims: the paper's claims judged by the criteria of docs/CLAIMS.md (no I/O); render
# reads the study's files into its model (model.h, records.h) and draws and writes the verdicts.
add_library(granular_claims STATIC
  text.cpp
  verdict.cpp
  profile.cpp
  series.cpp
  records.cpp
  family.cpp
  claims.cpp
  own_tests.cpp
  steadiness.cpp
  v4.cpp
)
target_include_directories(granular_claims PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(granular_claims PUBLIC granular_analysis granular_core)
add_project_warnings(granular_claims)
