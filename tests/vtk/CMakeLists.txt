# Tests of the VTK layer (label vtk): the filters and the viewer in-process,
# the commands and the Python example through the vlf executable. They render
# off screen with DISPLAY removed (VLF_WITHOUT_X), so through EGL
# (vtkLightFieldOffscreenWindow) and with no X server.
include(GoogleTest)

function(vlf_vtk_test name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE ${ARGN} vlfcore GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  target_compile_definitions(${name} PRIVATE VLF_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
  gtest_discover_tests(${name} PROPERTIES LABELS vtk ${VLF_WITHOUT_X} DISCOVERY_TIMEOUT 60)
endfunction()

vlf_vtk_test(test_vtk_filters VLF::FiltersLightField VLF::IOLightField VTK::IOXML)

vlf_vtk_test(test_vtk_viewer VLF::ViewsLightField VLF::IOLightField
  VTK::RenderingOpenGL2 VTK::RenderingFreeType VTK::RenderingContextOpenGL2 VTK::RenderingUI VTK::InteractionStyle)
vtk_module_autoinit(TARGETS test_vtk_viewer MODULES
  VTK::InteractionStyle VTK::RenderingContextOpenGL2 VTK::RenderingFreeType VTK::RenderingOpenGL2 VTK::RenderingUI)

vlf_vtk_test(test_vtk_offscreen_window VLF::ViewsLightField
  VTK::RenderingOpenGL2 VTK::RenderingFreeType VTK::RenderingContextOpenGL2 VTK::RenderingUI VTK::InteractionStyle)
vtk_module_autoinit(TARGETS test_vtk_offscreen_window MODULES
  VTK::InteractionStyle VTK::RenderingContextOpenGL2 VTK::RenderingFreeType VTK::RenderingOpenGL2 VTK::RenderingUI)

vlf_vtk_test(test_vtk_pictures VLF::ViewsLightField
  VTK::RenderingOpenGL2 VTK::RenderingFreeType VTK::RenderingContextOpenGL2 VTK::RenderingUI VTK::ViewsContext2D)
vtk_module_autoinit(TARGETS test_vtk_pictures MODULES
  VTK::RenderingContextOpenGL2 VTK::RenderingFreeType VTK::RenderingOpenGL2 VTK::RenderingUI)

vlf_vtk_test(test_vtk_dynamic_object VLF::FiltersLightField VLF::IOLightField)

vlf_vtk_test(test_vtk_object_view VLF::ViewsLightField VLF::IOLightField VTK::IOImage
  VTK::RenderingOpenGL2 VTK::RenderingFreeType VTK::RenderingContextOpenGL2 VTK::RenderingUI VTK::InteractionStyle)
vtk_module_autoinit(TARGETS test_vtk_object_view MODULES
  VTK::InteractionStyle VTK::RenderingContextOpenGL2 VTK::RenderingFreeType VTK::RenderingOpenGL2 VTK::RenderingUI)
target_compile_definitions(test_vtk_object_view PRIVATE VLF_EXECUTABLE="$<TARGET_FILE:vlf>")
add_dependencies(test_vtk_object_view vlf)

# The interactive window with VTK's X window and interactor (label window):
# ./vlf test runs it under xvfb-run; without an X display it skips.
add_executable(test_vtk_window test_vtk_window.cpp)
target_link_libraries(test_vtk_window PRIVATE VLF::ViewsLightField VLF::IOLightField vlfcore GTest::gtest_main
  VTK::RenderingOpenGL2 VTK::RenderingFreeType VTK::RenderingContextOpenGL2 VTK::RenderingUI VTK::InteractionStyle)
target_compile_definitions(test_vtk_window PRIVATE VLF_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
vtk_module_autoinit(TARGETS test_vtk_window MODULES
  VTK::InteractionStyle VTK::RenderingContextOpenGL2 VTK::RenderingFreeType VTK::RenderingOpenGL2 VTK::RenderingUI)
gtest_discover_tests(test_vtk_window PROPERTIES LABELS window SKIP_REGULAR_EXPRESSION "\\[  SKIPPED \\]"
  DISCOVERY_TIMEOUT 60)

vlf_vtk_test(test_vtk_commands VLF::FiltersLightField VLF::IOLightField VTK::IOImage VTK::IOXML)
target_compile_definitions(test_vtk_commands PRIVATE VLF_EXECUTABLE="$<TARGET_FILE:vlf>")
add_dependencies(test_vtk_commands vlf)

# The Python example, run and checked through `vlf python`.
set(animation ${CMAKE_CURRENT_BINARY_DIR}/animation)
add_test(NAME vtk_python_animate_object
  COMMAND $<TARGET_FILE:vlf> python ${PROJECT_SOURCE_DIR}/pipelines/python/animate_object.py ${animation} --frames 6)
add_test(NAME vtk_python_check_animation
  COMMAND $<TARGET_FILE:vlf> python ${CMAKE_CURRENT_SOURCE_DIR}/check_animation.py ${animation} 6)
set_tests_properties(vtk_python_animate_object PROPERTIES LABELS vtk ${VLF_WITHOUT_X} FIXTURES_SETUP vlf_animation)
set_tests_properties(vtk_python_check_animation PROPERTIES LABELS vtk FIXTURES_REQUIRED vlf_animation)
