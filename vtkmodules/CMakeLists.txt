# VTK modules: thin filters over src/, wrapped for Python (docs/ARCHITECTURE.md,
# "VTK pipeline"). Every VTK component used anywhere in the project is listed
# here: without components, Debian's VTK looks for Qt5 and fails. Imported
# targets are seen only below the directory that finds them, so pipelines/
# finds the same list again.
set(VLF_VTK_COMPONENTS
  CommonColor CommonCore CommonDataModel CommonExecutionModel CommonMath CommonTransforms
  FiltersCore FiltersGeneral FiltersSources
  IOCore IOGeometry IOImage IOLegacy IOXML
  ImagingCore
  RenderingCore RenderingOpenGL2 RenderingFreeType RenderingContext2D RenderingContextOpenGL2 RenderingUI
  InteractionStyle InteractionWidgets
  ChartsCore ViewsCore ViewsContext2D
  Python WrappingPythonCore
  CACHE INTERNAL "The VTK components vlf uses")
find_package(VTK 9.1 REQUIRED COMPONENTS ${VLF_VTK_COMPONENTS})
# EGL: vtkLightFieldOffscreenWindow's context without an X server (libegl-dev).
find_package(OpenGL REQUIRED COMPONENTS EGL)

# The modules are shared libraries so that the Python modules and the vlf
# command share one copy of each class. Each links its own private copy of the
# static vlfcore (symbols not re-exported), so no core state is shared with,
# or interposed by, the executable's copy.
set(BUILD_SHARED_LIBS ON)
vtk_module_find_modules(vlf_module_files ${CMAKE_CURRENT_SOURCE_DIR})
vtk_module_scan(
  MODULE_FILES ${vlf_module_files}
  REQUEST_MODULES VLF::FiltersLightField VLF::IOLightField VLF::ViewsLightField
  PROVIDES_MODULES vlf_modules
  ENABLE_TESTS OFF)
vtk_module_build(
  MODULES ${vlf_modules}
  PACKAGE vlf
  INSTALL_HEADERS OFF
  TEST_DIRECTORY_NAME NONE)
# The scene reader runs vlf-read-vtp (vtp_reader/): whatever reads scenes needs it built.
add_dependencies(IOLightField vlf-read-vtp)

# Python: `import vlfvtk` from /usr/bin/python3 (which has Debian's vtkmodules)
# with build/lib/python on PYTHONPATH; `vlf python` sets that up.
set(VLF_PYTHON_MODULE_DIR lib/python)
vtk_module_wrap_python(
  MODULES ${vlf_modules}
  TARGET VLF::vlfpython
  PYTHON_PACKAGE vlfvtk
  MODULE_DESTINATION ${VLF_PYTHON_MODULE_DIR}
  LIBRARY_DESTINATION lib
  INSTALL_HEADERS OFF
  BUILD_STATIC OFF)
configure_file(python/__init__.py ${CMAKE_BINARY_DIR}/${VLF_PYTHON_MODULE_DIR}/vlfvtk/__init__.py COPYONLY)
set(VLF_PYTHON_PATH ${CMAKE_BINARY_DIR}/${VLF_PYTHON_MODULE_DIR} CACHE INTERNAL "Where `import vlfvtk` is found")
set(VLF_PYTHON_INTERPRETER /usr/bin/python3 CACHE FILEPATH "The Python that has Debian's VTK modules")

add_subdirectory(${PROJECT_SOURCE_DIR}/tests/vtk ${CMAKE_BINARY_DIR}/tests/vtk)

# The ParaView plugin (paraview/, docs/ARCHITECTURE.md "ParaView"), when
# Debian's paraview-dev is installed and python3-paraview is unpacked in
# VLF_PARAVIEW_PYTHON_ROOT (the `vlf` script does both): a project of its own,
# since ParaView carries another VTK than the one found above, configured and
# built through ExternalProject into BUILD/paraview with this build's vlfcore.
set(VLF_PARAVIEW_DIR /usr/lib/${CMAKE_LIBRARY_ARCHITECTURE}/cmake/paraview-5.11
  CACHE PATH "ParaView's CMake package (paraview-dev)")
set(VLF_PARAVIEW_PYTHON_ROOT ${CMAKE_BINARY_DIR}/paraview-python
  CACHE PATH "Where python3-paraview is unpacked (it cannot be installed beside python3-vtk9)")
set(paraview_python ${VLF_PARAVIEW_PYTHON_ROOT}/usr/lib/python3/dist-packages)
if(EXISTS ${VLF_PARAVIEW_DIR}/paraview-config.cmake AND EXISTS ${paraview_python}/paraview/simple.py)
  include(ExternalProject)
  set(paraview_build ${CMAKE_BINARY_DIR}/paraview)
  ExternalProject_Add(vlf-paraview
    SOURCE_DIR ${CMAKE_CURRENT_SOURCE_DIR}/paraview
    BINARY_DIR ${paraview_build}
    CMAKE_GENERATOR ${CMAKE_GENERATOR}
    CMAKE_ARGS -DCMAKE_BUILD_TYPE=${CMAKE_BUILD_TYPE} -DParaView_DIR=${VLF_PARAVIEW_DIR}
      -DVLF_SOURCE_DIR=${PROJECT_SOURCE_DIR} -DVLF_CORE_LIBRARY=$<TARGET_FILE:vlfcore>
      -DVLF_READ_VTP=$<TARGET_FILE:vlf-read-vtp> -DVLF_PARAVIEW_PYTHON_ROOT=${VLF_PARAVIEW_PYTHON_ROOT}
    # Its own build decides what is out of date (the shared sources, vlfcore).
    BUILD_ALWAYS ON
    INSTALL_COMMAND ""
    DEPENDS vlfcore vlf-read-vtp)
  set(VLF_PARAVIEW_PLUGIN ${paraview_build}/plugins/VLFLightField/VLFLightField.so
    CACHE INTERNAL "The ParaView plugin, when it is built")
  set(VLF_PARAVIEW_PYTHON_PATH ${paraview_python} CACHE INTERNAL "ParaView's Python modules")
  set(VLF_PVPYTHON ${VLF_PARAVIEW_PYTHON_ROOT}/usr/bin/pvpython CACHE INTERNAL "pvpython, unpacked")
else()
  unset(VLF_PARAVIEW_PLUGIN CACHE)
  message(STATUS "ParaView plugin: not built (needs paraview-dev and python3-paraview unpacked in "
    "${VLF_PARAVIEW_PYTHON_ROOT}; ./vlf does both)")
endif()
