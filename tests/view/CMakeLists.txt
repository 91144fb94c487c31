# Looking at a run (tools/view/, RUN.xdmf; docs/HOWTO.md "Look at a run"): RUN.h5's H5MD
# additions, RUN.xdmf read by meshio, the extended XYZ, GSD and LAMMPS dump exports read back by
# their own readers, the MDAnalysis call and a tiny movie, each against RUN.h5 as h5py reads it
# (view_check.py says what each asserts).
foreach(check h5md xdmf extxyz gsd lammpsdump mdanalysis movie)
  add_test(NAME view_${check}
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/view_check.py ${check}
                   $<TARGET_FILE:simulate> ${CMAKE_CURRENT_BINARY_DIR}/${check})
  set_tests_properties(view_${check} PROPERTIES TIMEOUT 300 SKIP_RETURN_CODE 77)
endforeach()
