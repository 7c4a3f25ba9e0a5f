vtk_module_add_module(VLF::ViewsLightField
  CLASSES
    vtkLightFieldEnergyChart
    vtkLightFieldInteractorStyle
    vtkLightFieldObjectView
    vtkLightFieldOffscreenWindow
    vtkLightFieldPictureChart
    vtkLightFieldStatusLine
    vtkLightFieldViewer)
# The off-screen window's context comes from EGL (Mesa's surfaceless platform).
vtk_module_link(VLF::ViewsLightField PRIVATE OpenGL::EGL)
