# Image regression tests (label regression): regression_compare renders fixed
# views through the built vlf at draft quality and compares them in linear
# space with data/baselines/*.exr (regression_truth_*: the baselines against the
# path tracer, or the furnace's against its value); the vtk entry compares the VTK window with
# the CPU render of the same view. All draw with no X server (VLF_WITHOUT_X),
# but regression_window (label window), which compares VTK's X window with
# the EGL one and needs an X display. Renders go to build/tests/regression/out.
# Baselines change only on purpose:
#   cmake --build BUILD --target regression_update_baselines
# (then look at the PNGs next to them in the output folder and commit).
if(TARGET vlf)
  add_executable(regression_compare regression_compare.cpp)
  target_link_libraries(regression_compare PRIVATE vlfcore PNG::PNG)
  target_compile_definitions(regression_compare PRIVATE VLF_DATA_DIR="${PROJECT_SOURCE_DIR}/data"
    VLF_PARAVIEW_GUI_SCRIPT="${PROJECT_SOURCE_DIR}/tests/paraview/gui_screenshot.py")
  add_dependencies(regression_compare vlf)

  set(out ${CMAKE_CURRENT_BINARY_DIR}/out)
  set(cases cornell furnace pillar-room)
  set(update_commands)
  foreach(case ${cases})
    add_test(NAME regression_${case}
      COMMAND regression_compare run ${case} --vlf $<TARGET_FILE:vlf> --out ${out})
    add_test(NAME regression_truth_${case}
      COMMAND regression_compare truth ${case} --vlf $<TARGET_FILE:vlf> --out ${out})
    list(APPEND update_commands
      COMMAND regression_compare run ${case} --vlf $<TARGET_FILE:vlf> --out ${out} --update)
  endforeach()
  add_test(NAME regression_vtk_window COMMAND regression_compare vtk --vlf $<TARGET_FILE:vlf> --out ${out})
  set_tests_properties(regression_vtk_window PROPERTIES LABELS "regression;vtk" ${VLF_WITHOUT_X} TIMEOUT 120)
  foreach(case ${cases})
    set_tests_properties(regression_${case} regression_truth_${case} PROPERTIES LABELS regression ${VLF_WITHOUT_X}
      TIMEOUT 120)
  endforeach()
  # Skipped without an X display: ./vlf test runs `ctest -L window` under xvfb-run.
  add_test(NAME regression_window COMMAND regression_compare window --vlf $<TARGET_FILE:vlf> --out ${out})
  set_tests_properties(regression_window PROPERTIES LABELS window TIMEOUT 120 SKIP_RETURN_CODE 77)

  add_custom_target(regression_update_baselines ${update_commands}
    DEPENDS regression_compare vlf
    COMMENT "Rewriting data/baselines/*.exr from the current renders"
    USES_TERMINAL VERBATIM)
endif()
