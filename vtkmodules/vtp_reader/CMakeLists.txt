# vlf-read-vtp, the process that reads a .vtp scene for readSceneFile
# (vtkVLFSceneFile.cxx), built wherever VTK is found, with the VTK modules or
# without (the sanitizer and fuzz builds read .vtp scenes too). It goes to
# libexec/ in the build folder, where readSceneFile looks for it: beside the
# folder (lib/ or bin/) of the library or executable that runs it.
find_package(VTK 9.1 QUIET COMPONENTS CommonCore CommonDataModel CommonExecutionModel IOXML)
if(NOT VTK_FOUND)
  return()
endif()
# vtkVLFSceneConversion.cxx and its arrays are compiled in outside their module, which would
# generate its export header: a stand-in exports nothing.
set(exports ${CMAKE_CURRENT_BINARY_DIR}/exports)
file(WRITE ${exports}/vlfFiltersLightFieldModule.h "#pragma once\n#define VLFFILTERSLIGHTFIELD_EXPORT\n")
add_executable(vlf-read-vtp vlf_read_vtp.cxx ${PROJECT_SOURCE_DIR}/vtkmodules/FiltersLightField/vtkVLFSceneConversion.cxx
  ${PROJECT_SOURCE_DIR}/vtkmodules/FiltersLightField/vtkLightFieldArrays.cxx)
target_include_directories(vlf-read-vtp PRIVATE ${exports} ${PROJECT_SOURCE_DIR}/vtkmodules/FiltersLightField)
target_link_libraries(vlf-read-vtp PRIVATE vlfcore
  VTK::CommonCore VTK::CommonDataModel VTK::CommonExecutionModel VTK::IOXML)
set_target_properties(vlf-read-vtp PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/libexec)
