vtk_module_add_module(VLF::FiltersLightField
  CLASSES
    vtkLightFieldAlgorithm
    vtkLightFieldBuilder
    vtkLightFieldDataObject
    vtkLightFieldDynamicObject
    vtkLightFieldEnergy
    vtkLightFieldProbe
    vtkLightFieldProducer
    vtkLightFieldSlice
    vtkLightFieldToneMap
  SOURCES
    vtkLightFieldArrays.cxx
    vtkVLFSceneConversion.cxx
  NOWRAP_HEADERS
    vtkLightFieldArrays.h
    vtkVLFSceneConversion.h)
vtk_module_link(VLF::FiltersLightField PUBLIC vlfcore PRIVATE "-Wl,--exclude-libs,libvlfcore.a")
