set(modules ${VLF_SOURCE_DIR}/vtkmodules)
paraview_add_plugin(VLFLightField
  REQUIRED_ON_SERVER
  VERSION 0.1
  MODULES VLF::FiltersLightField VLF::IOLightField
  MODULE_FILES ${modules}/FiltersLightField/vtk.module ${modules}/IOLightField/vtk.module
  SERVER_MANAGER_XML vlf.xml
  XML_DOCUMENTATION OFF)
