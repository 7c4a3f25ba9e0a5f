# The vlf command: one file per subcommand, all registered in vlf_main.cpp.
find_package(VTK 9.1 REQUIRED COMPONENTS ${VLF_VTK_COMPONENTS})
file(GLOB vlf_command_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(vlf ${vlf_command_sources})
# `mpirun -np K vlf build`: the build split across ranks (mpi_communicator.cpp).
find_package(MPI REQUIRED COMPONENTS CXX)
target_link_libraries(vlf PRIVATE vlfcore CLI11::CLI11 TBB::tbb MPI::MPI_CXX
  VLF::FiltersLightField VLF::IOLightField VLF::ViewsLightField
  VTK::ChartsCore VTK::CommonCore VTK::CommonDataModel VTK::IOCore VTK::IOImage VTK::IOXML VTK::ImagingCore
  VTK::InteractionStyle VTK::RenderingContext2D VTK::RenderingContextOpenGL2 VTK::RenderingCore
  VTK::RenderingFreeType VTK::RenderingOpenGL2 VTK::RenderingUI VTK::ViewsContext2D)
target_compile_definitions(vlf PRIVATE VLF_DEFAULT_SCENE="${PROJECT_SOURCE_DIR}/data/scenes/cornell-box.obj"
  VLF_DATA_FOLDER="${PROJECT_SOURCE_DIR}/data" VLF_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  # `vlf python`: the interpreter with Debian's VTK, and where `import vlfvtk` is found.
  VLF_PYTHON_INTERPRETER="${VLF_PYTHON_INTERPRETER}" VLF_PYTHON_PATH="${VLF_PYTHON_PATH}"
  VLF_LIBRARY_PATH="${CMAKE_LIBRARY_OUTPUT_DIRECTORY}"
  # `vlf paraview|pvpython|pvbatch`: the plugin (empty when it is not built) and ParaView's Python.
  VLF_PARAVIEW_PLUGIN="${VLF_PARAVIEW_PLUGIN}" VLF_PARAVIEW_PYTHON_PATH="${VLF_PARAVIEW_PYTHON_PATH}"
  VLF_PVPYTHON="${VLF_PVPYTHON}" VLF_LIBRARY_ARCHITECTURE="${CMAKE_LIBRARY_ARCHITECTURE}")
# Without the OpenGL, X interactor and font back ends registered, VTK's
# windows are abstract and draw nothing.
vtk_module_autoinit(TARGETS vlf MODULES
  VTK::InteractionStyle VTK::RenderingContextOpenGL2 VTK::RenderingFreeType VTK::RenderingOpenGL2 VTK::RenderingUI)
