// The viewer's keys, driven through an interactor as a user's key presses
// are: exposure, energy chart and probe. Renders off screen (with no X
// display under ctest: through EGL).
#include "vtkLightFieldBuilder.h"
#include "vtkLightFieldEnergyChart.h"
#include "vtkLightFieldProbe.h"
#include "vtkLightFieldToneMap.h"
#include "vtkLightFieldViewer.h"
#include "vtkVLFSceneReader.h"

#include "vtkCamera.h"
#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkGenericRenderWindowInteractor.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"

#include "vtk_view_fixtures.h"

#include "io/image.h"

#include <gtest/gtest.h>

namespace
{

class Viewer : public ViewedCornellBox
{
protected:
  void SetUp() override
  {
    viewer->GetRenderWindow()->SetOffScreenRendering(1);
    viewer->GetRenderWindow()->SetSize(200, 200);
    aim(viewer->GetRenderer()->GetActiveCamera(), { 278, 273, -800 }, { 278, 273, 0 }, 39.3);
    viewer->SetupInteractor(interactor);
    viewer->Render();
  }

  void press(char key, const char* symbol, int x = 100, int y = 100)
  {
    interactor->SetEventInformation(x, y, 0, 0, key, 1, symbol);
    interactor->InvokeEvent(vtkCommand::KeyPressEvent);
    interactor->InvokeEvent(vtkCommand::CharEvent);
  }

  vtkNew<vtkGenericRenderWindowInteractor> interactor;
};

} // namespace

TEST_F(Viewer, PlusAndMinusChangeTheExposureByHalfAStop)
{
  press('+', "plus");
  press('+', "plus");
  EXPECT_DOUBLE_EQ(viewer->GetExposure(), 1.0);
  press('-', "minus");
  EXPECT_DOUBLE_EQ(viewer->GetExposure(), 0.5);
  // The colours on screen follow: they are the PNG tone map at that exposure.
  auto* mesh = vtkPolyData::SafeDownCast(viewer->GetToneMap()->GetOutput());
  vtkDataArray* colours = mesh->GetPointData()->GetArray("srgb");
  vtkDataArray* radiance = mesh->GetPointData()->GetArray("radiance");
  ASSERT_TRUE(colours && radiance);
  for (vtkIdType p = 0; p < mesh->GetNumberOfPoints(); p += 17)
  {
    EXPECT_EQ(colours->GetComponent(p, 1), vlf::toSrgb8(float(radiance->GetComponent(p, 1)), 0.5));
  }
}

TEST_F(Viewer, EOpensTheEnergyChartInsteadOfQuitting)
{
  EXPECT_EQ(viewer->GetEnergyWindow(), nullptr);
  press('e', "e");
  ASSERT_NE(viewer->GetEnergyWindow(), nullptr);
  EXPECT_GT(viewer->GetEnergyChart()->GetNumberOfPlots(), 3);
  EXPECT_TRUE(viewer->GetEnergyWindow()->GetOffScreenRendering());
}

TEST_F(Viewer, PProbesThePointUnderTheMouse)
{
  EXPECT_EQ(viewer->GetProbeWindow(), nullptr);
  // The centre of the view is the tall block's front face, z from 247 to 296.
  press('p', "p", 100, 100);
  ASSERT_NE(viewer->GetProbeWindow(), nullptr);
  const double* point = viewer->GetProbe()->GetPoint();
  EXPECT_NEAR(point[0], 278, 10);
  EXPECT_NEAR(point[1], 273, 10);
  EXPECT_GT(point[2], 240);
  EXPECT_LT(point[2], 300);
  vtkDataArray* incoming = viewer->GetProbe()->GetSphereOutput()->GetPointData()->GetArray("incoming_radiance");
  ASSERT_NE(incoming, nullptr);
  EXPECT_GT(incoming->GetRange(0)[1], 0.0);

  // Looking away from the scene, nothing is picked and the probe stays.
  const double z = point[2];
  viewer->GetRenderer()->GetActiveCamera()->SetFocalPoint(278, 273, -2000);
  viewer->Render();
  press('p', "p", 100, 100);
  EXPECT_EQ(viewer->GetProbe()->GetPoint()[2], z);
}
