#pragma once
// Set-up the tests of the views share: the draft Cornell box's field shown
// in a viewer, and the ball the object tests place in it.
#include "vtk_fixtures.h"

#include "vtkLightFieldDynamicObject.h"
#include "vtkLightFieldViewer.h"
#include "vtkVLFSceneConversion.h"

#include "geometry/shapes.h"

// reader -> draft builder -> viewer: the draft Cornell box's element mesh
// and field in a viewer (built when first drawn).
class ViewedCornellBox : public ::testing::Test
{
protected:
  ViewedCornellBox()
  {
    reader->SetFileName(cornellBoxPath.c_str());
    builder->SetInputConnection(reader->GetOutputPort());
    builder->SetQualityToDraft();
    viewer->SetMeshConnection(builder->GetOutputPort(0));
    viewer->SetFieldConnection(builder->GetOutputPort(1));
  }

  // `filter` places a ball (an icosphere of level 2, radius 50) centred at
  // `at` in the field, in these modes.
  void PlaceBall(vtkLightFieldDynamicObject* filter, const double (&at)[3], int shading, int shadows)
  {
    filter->SetInputConnection(0, builder->GetOutputPort(1));
    filter->SetObjectData(vlf::polyDataFromScene(vlf::makeSphere(2)));
    filter->SetScale(50.0);
    filter->SetTranslation(at[0], at[1], at[2]);
    filter->SetShadingMode(shading);
    filter->SetShadowMode(shadows);
  }

  vtkNew<vtkVLFSceneReader> reader;
  vtkNew<vtkLightFieldBuilder> builder;
  vtkNew<vtkLightFieldViewer> viewer;
};
