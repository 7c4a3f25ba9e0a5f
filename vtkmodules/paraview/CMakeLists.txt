# The ParaView plugin (docs/ARCHITECTURE.md, "ParaView"): the same VTK modules
# as ../ (FiltersLightField, IOLightField; not the viewer, ParaView has its
# own views) compiled again against the VTK that ParaView carries, which is
# not Debian's VTK 9.1 that the main build uses: the two cannot be found in
# one configure (their targets have the same names). So this is a project of
# its own, configured and built by the main build through ExternalProject
# (vtkmodules/CMakeLists.txt) into BUILD/paraview, and it links the main
# build's vlfcore as it is.
#   -DParaView_DIR=...           ParaView's CMake package
#   -DVLF_SOURCE_DIR=...         the vlf source tree
#   -DVLF_CORE_LIBRARY=...       the main build's libvlfcore.a
#   -DVLF_READ_VTP=...           the main build's vlf-read-vtp
#   -DVLF_PARAVIEW_PYTHON_ROOT=... where python3-paraview is unpacked
cmake_minimum_required(VERSION 3.25)
project(vlf-paraview LANGUAGES C CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(BUILD_SHARED_LIBS ON)
add_compile_options(-Wall -Wextra)

# Debian's paraview-dev lists ParaView's Python modules and pvpython among
# its targets, but they are in python3-paraview, which cannot be installed
# beside Debian's python3-vtk9 (both own vtkmodules/), and CMake refuses a
# package whose imported files are missing. The plugin uses none of those
# export sets (the Python modules, the applications): each of their targets is
# declared beforehand as an empty one, so that their files skip the check.
foreach(targets vtk/VTKPython-targets.cmake ParaViewPython-targets.cmake ParaViewTools-targets.cmake)
  file(STRINGS ${ParaView_DIR}/${targets} expected REGEX "^foreach\\(_cmake_expected_target IN ITEMS ")
  string(REGEX REPLACE "^foreach\\(_cmake_expected_target IN ITEMS (.*)\\)$" "\\1" expected "${expected}")
  separate_arguments(expected UNIX_COMMAND "${expected}")
  foreach(target IN LISTS expected)
    add_library(${target} INTERFACE IMPORTED)
  endforeach()
endforeach()
find_package(ParaView 5.11 REQUIRED COMPONENTS RemotingCore RemotingServerManager)
# The wrappers' class hierarchies of ParaView's own modules are in
# python3-paraview too: the main build unpacks that package into
# VLF_PARAVIEW_PYTHON_ROOT (the `vlf` script does), and they are read there.
get_directory_property(imported IMPORTED_TARGETS)
foreach(target IN LISTS imported)
  get_target_property(hierarchy ${target} INTERFACE_vtk_module_hierarchy)
  if(hierarchy AND NOT EXISTS "${hierarchy}")
    set_target_properties(${target} PROPERTIES INTERFACE_vtk_module_hierarchy ${VLF_PARAVIEW_PYTHON_ROOT}${hierarchy})
  endif()
endforeach()

include(${VLF_SOURCE_DIR}/src/dependencies.cmake)
add_library(vlfcore STATIC IMPORTED)
set_target_properties(vlfcore PROPERTIES
  IMPORTED_LOCATION ${VLF_CORE_LIBRARY}
  INTERFACE_INCLUDE_DIRECTORIES ${VLF_SOURCE_DIR}/src
  INTERFACE_LINK_LIBRARIES "${VLF_CORE_PUBLIC_LIBRARIES};${VLF_CORE_PRIVATE_LIBRARIES}")

paraview_plugin_scan(
  PLUGIN_FILES ${CMAKE_CURRENT_SOURCE_DIR}/plugin/paraview.plugin
  PROVIDES_PLUGINS plugins
  ENABLE_BY_DEFAULT ON
  HIDE_PLUGINS_FROM_CACHE ON)
paraview_plugin_build(
  PLUGINS ${plugins}
  LIBRARY_DESTINATION plugins
  AUTOLOAD ${plugins})

# The scene reader runs vlf-read-vtp from libexec/ beside the folder of the
# library that holds it (vtkVLFSceneFile.cxx): plugins/libexec/ here, the
# modules being in plugins/VLFLightField/. It is a process of its own,
# reading through Debian's VTK, so the main build's copy serves.
set(libexec ${CMAKE_BINARY_DIR}/plugins/libexec)
add_custom_target(vlf-read-vtp-link ALL
  ${CMAKE_COMMAND} -E make_directory ${libexec}
  COMMAND ${CMAKE_COMMAND} -E create_symlink ${VLF_READ_VTP} ${libexec}/vlf-read-vtp
  VERBATIM)
