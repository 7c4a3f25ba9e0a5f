// The dynamic object in the viewer, driven through an interactor as a user
// would: the object dragged, the mode keys pressed; and `vlf view
// --object --animate`. Renders off screen (with no X display under ctest:
// through EGL).
#include "vtkLightFieldBuilder.h"
#include "vtkLightFieldDynamicObject.h"
#include "vtkLightFieldEnergyChart.h"
#include "vtkLightFieldObjectView.h"
#include "vtkLightFieldOffscreenWindow.h"
#include "vtkLightFieldViewer.h"
#include "vtkVLFSceneConversion.h"
#include "vtkVLFSceneReader.h"

#include "vtkActor.h"
#include "vtkCallbackCommand.h"
#include "vtkCamera.h"
#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkGenericRenderWindowInteractor.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPNGReader.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkTransform.h"
#include "vtkUnsignedCharArray.h"

#include "vtk_view_fixtures.h"

#include "geometry/shapes.h"
#include "render/camera.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <sstream>
#include <string>
#include <vector>
#include <sys/wait.h>

namespace fs = std::filesystem;

namespace
{

constexpr int size = 240;

struct Shadow
{
  double x = 0.0, y = 0.0; // centroid, pixels
  int pixels = 0;
};

class ObjectView : public ViewedCornellBox
{
protected:
  void SetUp() override
  {
    this->PlaceBall(filter, { 330.0, 110.0, 150.0 }, vtkLightFieldDynamicObject::SHADING_ADVANCED,
      vtkLightFieldDynamicObject::SHADOWS_SOFT);
    viewer->GetRenderWindow()->SetOffScreenRendering(1);
    viewer->GetRenderWindow()->SetSize(size, size);
    viewer->SetShowStatus(false);
    // From above and in front, so the floor around the ball is in view.
    aim(viewer->GetRenderer()->GetActiveCamera(), { 278, 450, -500 }, { 300, 50, 200 }, 45);
    viewer->SetupInteractor(interactor);
    view->SetUp(viewer, filter);
    view->SetShowStatus(false);
    view->SetupInteractor(interactor);
    view->Render();
  }

  vtkSmartPointer<vtkUnsignedCharArray> grab()
  {
    viewer->Render();
    const auto pixels =
      vtkSmartPointer<vtkImageData>::Take(vtkLightFieldOffscreenWindow::NewPixels(viewer->GetRenderWindow()));
    return vtkUnsignedCharArray::SafeDownCast(pixels->GetPointData()->GetScalars());
  }

  // Where the image is darker with soft shadows than without: the shadow.
  Shadow shadow()
  {
    const int mode = filter->GetShadowMode();
    filter->SetShadowMode(vtkLightFieldDynamicObject::SHADOWS_NONE);
    const vtkSmartPointer<vtkUnsignedCharArray> lit = grab();
    filter->SetShadowMode(vtkLightFieldDynamicObject::SHADOWS_SOFT);
    const vtkSmartPointer<vtkUnsignedCharArray> shadowed = grab();
    filter->SetShadowMode(mode);
    Shadow s;
    for (vtkIdType p = 0; p < lit->GetNumberOfTuples(); ++p)
    {
      double drop = 0.0;
      for (int c = 0; c < 3; ++c)
      {
        drop += lit->GetComponent(p, c) - shadowed->GetComponent(p, c);
      }
      if (drop > 30.0)
      {
        s.x += double(p % size);
        s.y += double(p / size);
        ++s.pixels;
      }
    }
    if (s.pixels)
    {
      s.x /= s.pixels;
      s.y /= s.pixels;
    }
    return s;
  }

  // The display position of a world point.
  glm::dvec2 display(const double* world)
  {
    vtkRenderer* renderer = viewer->GetRenderer();
    renderer->SetWorldPoint(world[0], world[1], world[2], 1.0);
    renderer->WorldToDisplay();
    const double* d = renderer->GetDisplayPoint();
    return { d[0], d[1] };
  }

  void mouse(unsigned long event, int x, int y)
  {
    interactor->SetEventInformation(x, y, 0, 0, 0, 0, nullptr);
    interactor->InvokeEvent(event);
  }

  void press(char key, const char* symbol)
  {
    interactor->SetEventInformation(size / 2, size / 2, 0, 0, key, 1, symbol);
    interactor->InvokeEvent(vtkCommand::KeyPressEvent);
    interactor->InvokeEvent(vtkCommand::CharEvent);
  }

  vtkNew<vtkLightFieldDynamicObject> filter;
  vtkNew<vtkLightFieldObjectView> view;
  vtkNew<vtkGenericRenderWindowInteractor> interactor;
};

} // namespace

TEST_F(ObjectView, DraggingTheObjectMovesItAndItsShadow)
{
  const Shadow before = shadow();
  ASSERT_GT(before.pixels, 20) << "no shadow on the floor";
  const double centreBefore[3] = { 330.0, 110.0, 150.0 };
  const glm::dvec2 start = display(centreBefore);

  // Drag the object by its centre 50 pixels to the left of the screen (world
  // +x from this camera, towards the red wall and clear of the short block).
  int builderRuns = 0;
  vtkNew<vtkCallbackCommand> countBuilder;
  countBuilder->SetClientData(&builderRuns);
  countBuilder->SetCallback([](vtkObject*, unsigned long, void* count, void*) { ++*static_cast<int*>(count); });
  builder->AddObserver(vtkCommand::StartEvent, countBuilder);
  const int x = int(std::lround(start.x)), y = int(std::lround(start.y));
  mouse(vtkCommand::MouseMoveEvent, x, y);
  mouse(vtkCommand::LeftButtonPressEvent, x, y);
  for (int step = 1; step <= 5; ++step)
  {
    mouse(vtkCommand::MouseMoveEvent, x - 10 * step, y);
    std::cout << "update after a drag step: " << filter->GetLastUpdateTime() << " ms\n";
  }
  mouse(vtkCommand::LeftButtonReleaseEvent, x - 50, y);
  EXPECT_EQ(builderRuns, 0);

  double bounds[6];
  filter->GetObjectMesh()->GetBounds(bounds);
  const double centreAfter[3] = { 0.5 * (bounds[0] + bounds[1]), 0.5 * (bounds[2] + bounds[3]),
    0.5 * (bounds[4] + bounds[5]) };
  const glm::dvec2 end = display(centreAfter);
  std::cout << "object centre moved on screen by " << end.x - start.x << ", " << end.y - start.y << "\n";
  ASSERT_LT(end.x - start.x, -25.0) << "the drag did not move the object";
  EXPECT_GT(centreAfter[0], 360.0);

  const Shadow after = shadow();
  ASSERT_GT(after.pixels, 20);
  std::cout << "shadow centroid " << before.x << "," << before.y << " -> " << after.x << "," << after.y << " ("
            << before.pixels << " -> " << after.pixels << " pixels)\n";
  EXPECT_LT(after.x - before.x, -10.0);
}

TEST_F(ObjectView, MovingByAVectorMovesTheShadowTheSameWay)
{
  const Shadow before = shadow();
  ASSERT_GT(before.pixels, 20);
  view->MoveBy(100.0, 0.0, 0.0); // world +x: the left of the screen from this camera
  const Shadow after = shadow();
  ASSERT_GT(after.pixels, 20);
  const double* t = view->GetTransform()->GetPosition();
  EXPECT_NEAR(t[0], 430.0, 1e-6);
  std::cout << "shadow centroid x " << before.x << " -> " << after.x << "\n";
  EXPECT_LT(after.x - before.x, -10.0);
}

TEST_F(ObjectView, SAndDCycleTheModesAndTheStatusSaysSo)
{
  EXPECT_NE(std::string(view->GetStatusText()).find("shading advanced"), std::string::npos);
  // Each press is one step, though the key reaches the interactor twice;
  // the field modes come last. Each row: the key, the mode it steps and where
  // to, and what the status line then says.
  using Filter = vtkLightFieldDynamicObject;
  const struct
  {
    char key;
    int (Filter::*mode)();
    int next;
    std::vector<std::string> status;
  } presses[] = {
    { 's', &Filter::GetShadingMode, Filter::SHADING_FULL, { "shading full" } },
    { 'd', &Filter::GetShadowMode, Filter::SHADOWS_FULL, { "shadows full", " ms" } },
    { 's', &Filter::GetShadingMode, Filter::SHADING_FIELD, { "shading field" } },
    { 'd', &Filter::GetShadowMode, Filter::SHADOWS_FIELD, { "shadows field", "iterations" } },
    { 's', &Filter::GetShadingMode, Filter::SHADING_SIMPLE, {} },
    { 'd', &Filter::GetShadowMode, Filter::SHADOWS_NONE, {} },
  };
  for (std::size_t i = 0; i < std::size(presses); ++i)
  {
    const auto& p = presses[i];
    const char symbol[] = { p.key, '\0' };
    press(p.key, symbol);
    EXPECT_EQ((filter.Get()->*p.mode)(), p.next) << "press " << i + 1 << ", " << p.key;
    for (const std::string& part : p.status)
      EXPECT_NE(std::string(view->GetStatusText()).find(part), std::string::npos)
        << "press " << i + 1 << ", " << p.key << ": " << view->GetStatusText();
  }
}

TEST_F(ObjectView, TheEnergyChartDrawsTheCoupledLedgerInAFieldMode)
{
  viewer->ShowEnergy();
  vtkLightFieldEnergyChart* chart = viewer->GetEnergyChart();
  const vtkIdType propagation = chart->GetNumberOfPlots();
  EXPECT_GT(propagation, 3);
  EXPECT_FALSE(chart->GetShowsObjectLedger());
  filter->SetShadowMode(vtkLightFieldDynamicObject::SHADOWS_FIELD);
  view->Render();
  EXPECT_TRUE(chart->GetShowsObjectLedger());
  EXPECT_EQ(chart->GetNumberOfPlots(), propagation + 4);
  // Back to a mode without it: the levels go.
  filter->SetShadowMode(vtkLightFieldDynamicObject::SHADOWS_SOFT);
  view->Render();
  EXPECT_FALSE(chart->GetShowsObjectLedger());
  EXPECT_EQ(chart->GetNumberOfPlots(), propagation);
}

TEST(ViewCommand, AnimateChangesOnlyThePixelsTheObjectCoversAndWritesAnEnergyRowEach)
{
  const fs::path folder = fs::temp_directory_path() / ("vlf_animate_" + std::to_string(::getpid()));
  fs::remove_all(folder);
  fs::create_directories(folder);
  const fs::path keyframes = folder / "path.json";
  // Above the short block, then above the tall one: in front of the back
  // wall all the way, nothing hiding it.
  std::ofstream(keyframes) << R"([{"translate":[150,260,150],"scale":50},)"
                              R"( {"translate":[400,420,150],"rotate":[0,90,0],"scale":60}])";
  // The object neither shadows the box nor changes its light (shadows none,
  // advanced shading): from frame to frame exactly the pixels it covers in
  // one frame or the other may change.
  const int size = 160;
  vlf::Camera camera;
  camera.eye = { 278.0, 273.0, -800.0 };
  camera.at = { 278.0, 273.0, 0.0 };
  camera.fovDegrees = 39.3077;
  camera.width = camera.height = size;
  const Outcome run = runVlf("view " + cornellBoxPath +
      " --quality draft --size 160x160 --eye 278,273,-800 --at 278,273,0 --fov 39.3077"
      " --object sphere --object-shading advanced --object-shadows none"
      " --animate " + keyframes.string() + " --frames 3 -o " + (folder / "frames").string());
  const std::string& output = run.output;
  ASSERT_EQ(run.status, 0) << output;
  std::vector<vtkSmartPointer<vtkImageData>> frames;
  for (int f = 0; f < 3; ++f)
  {
    char name[32];
    std::snprintf(name, sizeof name, "frame_%04d.png", f);
    ASSERT_TRUE(fs::exists(folder / "frames" / name)) << name << "\n" << output;
    frames.push_back(readPng(folder / "frames" / name));
    ASSERT_EQ(frames.back()->GetDimensions()[0], size);
    ASSERT_EQ(frames.back()->GetDimensions()[1], size);
  }
  EXPECT_FALSE(fs::exists(folder / "frames" / "frame_0003.png"));

  // The unit sphere along the keyframes, halfway at frame 1: its picture is a
  // disc (the view is narrow) around its projected centre.
  struct Disc
  {
    glm::dvec2 centre;
    double radius;
  };
  auto footprint = [&](const glm::dvec3& centre, double radius)
  {
    const glm::dvec2 middle = *camera.project(centre);
    const glm::dvec2 side = *camera.project(centre + glm::dvec3(radius, 0.0, 0.0));
    return Disc{ middle, glm::length(side - middle) };
  };
  const Disc discs[3] = { footprint({ 150.0, 260.0, 150.0 }, 50.0), footprint({ 275.0, 340.0, 150.0 }, 55.0),
    footprint({ 400.0, 420.0, 150.0 }, 60.0) };
  // Signed distance in pixels from a pixel's centre (VTK's rows go up) to a disc's rim.
  auto beyond = [&](const Disc& disc, vtkIdType p)
  {
    const glm::dvec2 pixel(double(p % size) + 0.5, double(size - 1 - p / size) + 0.5);
    return glm::length(pixel - disc.centre) - disc.radius;
  };
  // Within this of a rim, pixels are partly covered (and the icosphere's rim
  // lies up to 1.2% of the radius inside the sphere's).
  const double edge = 1.5;
  for (int f = 0; f + 1 < 3; ++f)
  {
    SCOPED_TRACE("frames " + std::to_string(f) + " and " + std::to_string(f + 1));
    vtkDataArray* a = frames[f]->GetPointData()->GetScalars();
    vtkDataArray* b = frames[f + 1]->GetPointData()->GetScalars();
    int outside = 0, uncovered = 0, uncoveredChanged = 0;
    for (vtkIdType p = 0; p < a->GetNumberOfTuples(); ++p)
    {
      double difference = 0.0;
      for (int c = 0; c < 3; ++c)
      {
        difference = std::max(difference, std::abs(a->GetComponent(p, c) - b->GetComponent(p, c)));
      }
      const double before = beyond(discs[f], p), after = beyond(discs[f + 1], p);
      if (before > edge && after > edge)
      {
        outside += difference > 0.0;
      }
      // Covered in one frame and not in the other: the object or the box
      // behind it shows instead.
      if ((before < -edge) != (after < -edge) && std::abs(before) > edge && std::abs(after) > edge)
      {
        ++uncovered;
        uncoveredChanged += difference > 0.0;
      }
    }
    EXPECT_EQ(outside, 0) << "pixels changed away from the object";
    // Measured: all of them (744 and 914 pixels); a pixel where the object
    // looks exactly like what is behind it may stay.
    ASSERT_GT(uncovered, 500);
    EXPECT_GE(uncoveredChanged, 0.99 * uncovered) << "of the " << uncovered << " pixels the object came to or left";
  }
  std::ifstream table(folder / "frames" / "energy.csv");
  std::string header, row;
  std::getline(table, header);
  EXPECT_EQ(header.rfind("frame,translate_x,", 0), 0u) << header;
  EXPECT_NE(header.find("intercepted"), std::string::npos) << header;
  int rows = 0;
  while (std::getline(table, row))
  {
    ++rows;
  }
  EXPECT_EQ(rows, 3);
  // No temporaries left behind.
  for (const auto& entry : fs::directory_iterator(folder / "frames"))
  {
    EXPECT_NE(entry.path().filename().string()[0], '.') << entry.path();
  }
  fs::remove_all(folder);
}

TEST(ViewCommand, AnimateWithoutAnObjectOrWithBadKeyframesFails)
{
  const fs::path folder = fs::temp_directory_path() / ("vlf_animate_bad_" + std::to_string(::getpid()));
  fs::create_directories(folder);
  std::ofstream(folder / "bad.json") << R"([{"translate":[1,2]}])";
  EXPECT_NE(runVlf("view " + cornellBoxPath + " --animate " + (folder / "bad.json").string() + " -o " +
                   (folder / "out").string()).status, 0);
  const Outcome run = runVlf("view " + cornellBoxPath + " --quality draft --object sphere --animate " +
                             (folder / "bad.json").string() + " -o " + (folder / "out").string());
  EXPECT_NE(run.status, 0);
  EXPECT_NE(run.output.find("translate"), std::string::npos) << run.output;
  fs::remove_all(folder);
}
