# Profiles, totals and checks of one S_d (issue 4); included by analysis/CMakeLists.txt.
target_sources(granular_analysis PRIVATE ${CMAKE_CURRENT_LIST_DIR}/fields.cpp)
