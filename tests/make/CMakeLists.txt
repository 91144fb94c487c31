# The Makefile itself, each test in a scratch copy of the tree (tree.sh) with the stage binaries
# of this build: help, bad input, clean and clean-results, FORCE, make -n and rebuilds, the
# progress lines (and their model, test_progress_model.py). Not in the sanitizer build: they
# test make's rules, not the compiled code (the runs would only be slower).
if(NOT SANITIZE)
  foreach(t help bad_input clean force dry_run progress)
    add_test(NAME make_${t}
             COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/${t}.sh ${CMAKE_BINARY_DIR}/bin ${CMAKE_SOURCE_DIR})
    set_tests_properties(make_${t} PROPERTIES TIMEOUT 300 SKIP_RETURN_CODE 77)
  endforeach()
  add_test(NAME make_progress_model
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_progress_model.py ${CMAKE_SOURCE_DIR})
endif()
