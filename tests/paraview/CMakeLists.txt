# The plugin in ParaView itself (label paraview), when it is built
# (vtkmodules/CMakeLists.txt): pvbatch runs every reader and filter on a saved
# field and checks what comes out (test_pvbatch.py), its screenshot is
# compared with data/baselines/paraview-cornell.png, and, with an X display
# (label window), ParaView's window opens a field from the command line and
# its render view is compared with the CPU render (regression_compare
# paraview). Debian's ParaView draws through GLX only: `vlf pvbatch` runs
# under xvfb-run when DISPLAY is unset, as it is here (VLF_WITHOUT_X).
if(NOT VLF_PARAVIEW_PLUGIN)
  return()
endif()
set(out ${CMAKE_CURRENT_BINARY_DIR}/out)
file(MAKE_DIRECTORY ${out})
add_test(NAME paraview_field
  COMMAND $<TARGET_FILE:vlf> build ${PROJECT_SOURCE_DIR}/data/scenes/cornell-box.obj --quality draft
    -o ${out}/cornell-box.vdb)
add_test(NAME paraview_pvbatch
  COMMAND $<TARGET_FILE:vlf> pvbatch ${CMAKE_CURRENT_SOURCE_DIR}/test_pvbatch.py ${PROJECT_SOURCE_DIR}/data ${out}/cornell-box.vdb ${out})
add_test(NAME paraview_pvbatch_screenshot
  COMMAND regression_compare png ${PROJECT_SOURCE_DIR}/data/baselines/paraview-cornell.png
    ${out}/paraview-pvbatch.png --diff ${out}/paraview-pvbatch-diff.png)
add_test(NAME paraview_window COMMAND regression_compare paraview --vlf $<TARGET_FILE:vlf> --out ${out})
set_tests_properties(paraview_field PROPERTIES LABELS paraview FIXTURES_SETUP vlf_paraview_field)
set_tests_properties(paraview_pvbatch PROPERTIES LABELS paraview ${VLF_WITHOUT_X} TIMEOUT 300
  FIXTURES_REQUIRED vlf_paraview_field FIXTURES_SETUP vlf_paraview_screenshot)
set_tests_properties(paraview_pvbatch_screenshot PROPERTIES LABELS paraview FIXTURES_REQUIRED vlf_paraview_screenshot)
set_tests_properties(paraview_window PROPERTIES LABELS "paraview;window" TIMEOUT 300 SKIP_RETURN_CODE 77)
# The example pipeline runs to its end (pipelines/python/paraview_cornell.py).
add_test(NAME paraview_example
  COMMAND $<TARGET_FILE:vlf> pvpython ${PROJECT_SOURCE_DIR}/pipelines/python/paraview_cornell.py ${out}/example --frames 2 --size 64)
set_tests_properties(paraview_example PROPERTIES LABELS paraview ${VLF_WITHOUT_X} TIMEOUT 300)
