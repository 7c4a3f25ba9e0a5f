// The interactive window as a user drives it (label window: VTK's X window
// and X interactor, under Xvfb), with synthetic mouse and key events: a
// left drag on the object moves it in the plane facing the camera, Shift
// along the view, Ctrl turns it; no drag takes it into a wall unless asked;
// the status line wraps to the window's width; `e` opens the energy chart
// drawn at once and closes it again.
#include "vtkLightFieldBuilder.h"
#include "vtkLightFieldDataObject.h"
#include "vtkLightFieldDynamicObject.h"
#include "vtkLightFieldEnergyChart.h"
#include "vtkLightFieldObjectView.h"
#include "vtkLightFieldStatusLine.h"
#include "vtkLightFieldViewer.h"
#include "vtkVLFSceneConversion.h"
#include "vtkVLFSceneReader.h"

#include "vtkCamera.h"
#include "vtkCommand.h"
#include "vtkCoordinate.h"
#include "vtkImageData.h"
#include "vtkMatrix4x4.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkRenderWindow.h"
#include "vtkRenderWindowInteractor.h"
#include "vtkRenderer.h"
#include "vtkStdString.h"
#include "vtkTextProperty.h"
#include "vtkTextRenderer.h"
#include "vtkTransform.h"
#include "vtkUnsignedCharArray.h"
#include "vtkWindowToImageFilter.h"

#include "vtk_view_fixtures.h"

#include "geometry/overlap.h"
#include "geometry/shapes.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <sstream>
#include <string>

namespace
{

constexpr int size = 320;

class Window : public ViewedCornellBox
{
protected:
  void SetUp() override
  {
    if (!std::getenv("DISPLAY") || !*std::getenv("DISPLAY"))
    {
      GTEST_SKIP() << "no X display (ctest -L window runs under xvfb-run)";
    }
    // Its box clear of the blocks: x 350 to 450, y 60 to 160, z 100 to 200.
    this->PlaceBall(filter, { 400.0, 110.0, 150.0 }, vtkLightFieldDynamicObject::SHADING_SIMPLE,
      vtkLightFieldDynamicObject::SHADOWS_HARD);
    viewer->GetRenderWindow()->SetSize(size, size);
    aim(viewer->GetRenderer()->GetActiveCamera(), { 278, 450, -500 }, { 300, 50, 200 }, 45);
    viewer->SetupInteractor(interactor);
    view->SetUp(viewer, filter);
    view->SetupInteractor(interactor);
    interactor->Initialize();
    view->Render();
    ASSERT_TRUE(vlf::trianglesEntered(scene(), objectBounds()).empty());
  }

  glm::dvec3 centre()
  {
    filter->Update(0);
    const double* c = filter->GetObjectMesh()->GetCenter();
    return { c[0], c[1], c[2] };
  }

  glm::dvec2 display(const glm::dvec3& world)
  {
    vtkRenderer* renderer = viewer->GetRenderer();
    renderer->SetWorldPoint(world.x, world.y, world.z, 1.0);
    renderer->WorldToDisplay();
    const double* d = renderer->GetDisplayPoint();
    return { d[0], d[1] };
  }

  glm::dvec3 cameraPosition()
  {
    glm::dvec3 p;
    viewer->GetRenderer()->GetActiveCamera()->GetPosition(&p.x);
    return p;
  }

  glm::dvec3 viewDirection()
  {
    glm::dvec3 d;
    viewer->GetRenderer()->GetActiveCamera()->GetDirectionOfProjection(&d.x);
    return d;
  }

  void mouse(unsigned long event, int x, int y, bool control = false, bool shift = false)
  {
    interactor->SetEventInformation(x, y, control, shift, 0, 0, nullptr);
    interactor->InvokeEvent(event);
  }

  // A left drag from the object's centre on screen by (dx, dy) pixels, in steps of at most 10.
  void drag(int dx, int dy, bool control = false, bool shift = false)
  {
    const glm::dvec2 start = display(centre());
    const int x = int(std::lround(start.x)), y = int(std::lround(start.y));
    mouse(vtkCommand::MouseMoveEvent, x, y, control, shift);
    mouse(vtkCommand::LeftButtonPressEvent, x, y, control, shift);
    ASSERT_TRUE(view->IsDragging()) << "the press at the object's centre did not grab it";
    const int steps = std::max(1, std::max(std::abs(dx), std::abs(dy)) / 10);
    for (int s = 1; s <= steps; ++s)
    {
      mouse(vtkCommand::MouseMoveEvent, x + dx * s / steps, y + dy * s / steps, control, shift);
    }
    mouse(vtkCommand::LeftButtonReleaseEvent, x + dx, y + dy, control, shift);
    EXPECT_FALSE(view->IsDragging());
  }

  void press(char key, const char* symbol)
  {
    interactor->SetEventInformation(size / 2, size / 2, 0, 0, key, 1, symbol);
    interactor->InvokeEvent(vtkCommand::KeyPressEvent);
    interactor->InvokeEvent(vtkCommand::CharEvent);
  }

  vlf::Bounds objectBounds()
  {
    filter->Update(0);
    const double* b = filter->GetObjectMesh()->GetBounds();
    return { { b[0], b[2], b[4] }, { b[1], b[3], b[5] } };
  }

  const vlf::Scene& scene()
  {
    builder->Update();
    return *vtkLightFieldDataObject::SafeDownCast(builder->GetOutputDataObject(1))->GetScene();
  }

  vtkNew<vtkLightFieldDynamicObject> filter;
  vtkNew<vtkLightFieldObjectView> view;
  vtkNew<vtkRenderWindowInteractor> interactor;
};

} // namespace

TEST_F(Window, ALeftDragMovesTheObjectInThePlaneFacingTheCameraUnderTheCursor)
{
  EXPECT_TRUE(interactor->IsA("vtkXRenderWindowInteractor")) << interactor->GetClassName();
  const glm::dvec3 before = centre();
  const glm::dvec3 cameraBefore = cameraPosition();
  drag(-40, 30);
  const glm::dvec3 moved = centre() - before;
  std::cout << "moved " << moved.x << ", " << moved.y << ", " << moved.z << "\n";
  ASSERT_GT(glm::length(moved), 20.0);
  EXPECT_LT(std::abs(glm::dot(moved, viewDirection())), 1e-6 * glm::length(moved)) << "left the camera plane";
  // The object followed the cursor (its centre lies a radius behind the
  // point grabbed, so on screen it moves a little less), and the camera stayed.
  const glm::dvec2 step = display(centre()) - display(before);
  EXPECT_NEAR(step.x, -40.0, 4.0);
  EXPECT_NEAR(step.y, 30.0, 4.0);
  EXPECT_EQ(cameraPosition(), cameraBefore);
}

TEST_F(Window, ShiftDragMovesItAlongTheViewAndCtrlDragTurnsIt)
{
  glm::dvec3 before = centre();
  drag(0, 30, false, true); // up: away from the camera
  glm::dvec3 moved = centre() - before;
  ASSERT_GT(glm::length(moved), 10.0);
  EXPECT_GT(glm::dot(moved, viewDirection()), 0.999 * glm::length(moved));

  before = centre();
  vtkNew<vtkMatrix4x4> placement;
  placement->DeepCopy(view->GetTransform()->GetMatrix());
  drag(40, 0, true, false);
  EXPECT_LT(glm::length(centre() - before), 1e-6 * 50.0) << "a turn about the centre keeps the centre";
  // Turned by 20 degrees (40 pixels) about the screen's up: the object's
  // local x axis v turned by the angle whose cosine is cos 20 + (1 - cos 20) (v.up)^2.
  glm::dvec3 up;
  viewer->GetRenderer()->GetActiveCamera()->GetViewUp(&up.x);
  up = glm::normalize(up - glm::dot(up, viewDirection()) * viewDirection());
  const glm::dvec3 axisBefore = glm::normalize(
    glm::dvec3(placement->GetElement(0, 0), placement->GetElement(1, 0), placement->GetElement(2, 0)));
  vtkMatrix4x4* after = view->GetTransform()->GetMatrix();
  const glm::dvec3 axisAfter =
    glm::normalize(glm::dvec3(after->GetElement(0, 0), after->GetElement(1, 0), after->GetElement(2, 0)));
  const double turn = 20.0 * M_PI / 180.0, along = glm::dot(axisBefore, up);
  const double expected = std::acos(std::cos(turn) + (1.0 - std::cos(turn)) * along * along);
  const double turned = std::acos(std::clamp(glm::dot(axisBefore, axisAfter), -1.0, 1.0));
  std::cout << "turned " << turned * 180.0 / M_PI << " degrees\n";
  EXPECT_NEAR(turned, expected, 1e-6);
  EXPECT_NEAR(glm::dot(axisAfter, up), along, 1e-9) << "the turn is about the screen's up";
}

TEST_F(Window, ADragIntoTheWallStopsAtItUnlessAsked)
{
  // World +x is the left of the screen from this camera: the red wall.
  const glm::dvec3 before = centre();
  drag(-300, 0);
  const vlf::Bounds stopped = objectBounds();
  const glm::dvec3 moved = centre() - before;
  std::cout << "stopped after " << glm::length(moved) << " at x up to " << stopped.upper.x << "\n";
  EXPECT_TRUE(vlf::trianglesEntered(scene(), stopped).empty()) << "entered the wall";
  // At contact: a millimetre further along the drag, it would enter.
  const glm::dvec3 further = glm::normalize(moved);
  EXPECT_LT(vlf::freeFraction(scene(), [&](double s) { return vlf::sweep(stopped, s * 1.0 * further); }, {}), 1.0);
  EXPECT_GT(stopped.upper.x, 540.0);

  view->KeepOutOfSceneOff();
  drag(-30, 0);
  EXPECT_FALSE(vlf::trianglesEntered(scene(), objectBounds()).empty()) << "asked to pass, it did not";
}

TEST_F(Window, EOpensTheChartDrawnAtOnceAndEAgainClosesIt)
{
  auto curvePixels = [&]
  {
    vtkNew<vtkWindowToImageFilter> grab;
    grab->SetInput(viewer->GetEnergyWindow());
    grab->SetInputBufferTypeToRGB();
    // What is on the screen, not drawn again for the grab.
    grab->ReadFrontBufferOn();
    grab->ShouldRerenderOff();
    grab->Update();
    auto* colours = vtkUnsignedCharArray::SafeDownCast(grab->GetOutput()->GetPointData()->GetScalars());
    int orange = 0;
    for (vtkIdType p = 0; p < colours->GetNumberOfTuples(); ++p)
    {
      // The emitted power's line, (230, 160, 30).
      orange += std::abs(colours->GetValue(3 * p) - 230) + std::abs(colours->GetValue(3 * p + 1) - 160) +
          std::abs(colours->GetValue(3 * p + 2) - 30) < 60;
    }
    return orange;
  };
  for (int round = 0; round < 2; ++round)
  {
    press('e', "e");
    ASSERT_NE(viewer->GetEnergyWindow(), nullptr) << "round " << round;
    EXPECT_GT(viewer->GetEnergyChart()->GetNumberOfPlots(), 3);
    EXPECT_FALSE(viewer->GetEnergyWindow()->GetOffScreenRendering());
    // One key press, no later frame of the main window: the curves are there.
    EXPECT_GT(curvePixels(), 300) << "round " << round;
    press('e', "e");
    EXPECT_EQ(viewer->GetEnergyWindow(), nullptr) << "round " << round;
  }
}

TEST_F(Window, TheStatusLinesWrapToTheWindowsWidth)
{
  viewer->GetRenderWindow()->SetSize(360, 360);
  viewer->Render();
  for (vtkLightFieldStatusLine* status : { viewer->GetStatusLine(), view->GetStatusLine() })
  {
    const std::string wrapped = status->GetWrappedText();
    std::istringstream lines(wrapped);
    std::string line, joined;
    int count = 0;
    const int dpi = viewer->GetRenderWindow()->GetDPI();
    while (std::getline(lines, line))
    {
      int box[4];
      ASSERT_TRUE(vtkTextRenderer::GetInstance()->GetBoundingBox(status->GetTextProperty(), vtkStdString(line), box, dpi));
      EXPECT_LE(box[1] - box[0] + 1, 360 - 2 * status->GetMargin()) << line;
      joined += (joined.empty() ? "" : " ") + line;
      ++count;
    }
    EXPECT_GT(count, 1) << wrapped;
    // Nothing cut: the words are all there, in order.
    std::istringstream a(status->GetText()), b(joined);
    std::string wa, wb;
    while (a >> wa)
    {
      ASSERT_TRUE(b >> wb);
      EXPECT_EQ(wa, wb);
    }
    // And drawn inside the window: the lines' box about the anchor, where it is.
    int box[4];
    ASSERT_TRUE(vtkTextRenderer::GetInstance()->GetBoundingBox(status->GetTextProperty(), vtkStdString(wrapped), box, dpi));
    const int* anchor = status->GetPositionCoordinate()->GetComputedDisplayValue(viewer->GetRenderer());
    EXPECT_GE(anchor[0] + box[0], 0);
    EXPECT_LE(anchor[0] + box[1], 360);
    EXPECT_GE(anchor[1] + box[2], 0);
    EXPECT_LE(anchor[1] + box[3], 360);
  }
}
