# Writes OUT (a one-line text file) with the code version from `git describe`; rewrites only on
# change. The binaries read it at run time (stages/lib/io/code_version.cpp), so a new commit or a
# dirty tree changes no binary and makes no pipeline target rerun.
execute_process(COMMAND git -C ${SRC} describe --always --dirty --tags
                OUTPUT_VARIABLE version OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET
                RESULT_VARIABLE rc)
if(NOT rc EQUAL 0 OR version STREQUAL "")
  set(version "unknown")
endif()
if(EXISTS ${OUT})
  file(READ ${OUT} old)
else()
  set(old "")
endif()
if(NOT old STREQUAL "${version}\n")
  file(WRITE ${OUT} "${version}\n")
endif()
