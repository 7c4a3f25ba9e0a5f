// vtkLightFieldOffscreenWindow with no X server at all (each test removes
// DISPLAY itself): NewRenderWindow chooses it (and VTK's own window when
// DISPLAY is set), it draws into VTK's own framebuffer and reads it back, it
// is set up once rather than on every frame, and windows side by side keep
// their own contexts (the viewer has three).
#include "vtkLightFieldOffscreenWindow.h"

#include "vtkActor.h"
#include "vtkCallbackCommand.h"
#include "vtkCamera.h"
#include "vtkCommand.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkPlaneSource.h"
#include "vtkPointData.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRenderer.h"
#include "vtkSmartPointer.h"
#include "vtkUnsignedCharArray.h"

#include <gtest/gtest.h>

#include <array>
#include <cstdlib>
#include <string>
#include <utility>
#include <vector>

namespace
{

using Rgb = std::array<int, 3>;

// 0.2, 0.4, 0.6 and 1, 0.8, 0 in 8 bits.
const Rgb background = { 51, 102, 153 };
const Rgb square = { 255, 204, 0 };

// A window of `width` x `height` showing, unlit and face on, a square over
// the middle half of its height on the background; VTK's errors reported by
// the window itself are kept.
struct Picture
{
  Picture(int width, int height, vtkSmartPointer<vtkRenderWindow> w)
    : window(std::move(w))
  {
    plane->SetOrigin(-1, -1, 0);
    plane->SetPoint1(1, -1, 0);
    plane->SetPoint2(-1, 1, 0);
    mapper->SetInputConnection(plane->GetOutputPort());
    actor->SetMapper(mapper);
    actor->GetProperty()->LightingOff();
    actor->GetProperty()->SetColor(1.0, 0.8, 0.0);
    renderer->AddActor(actor);
    renderer->SetBackground(0.2, 0.4, 0.6);
    vtkCamera* camera = renderer->GetActiveCamera();
    camera->ParallelProjectionOn();
    camera->SetParallelScale(2.0);
    camera->SetPosition(0, 0, 5);
    camera->SetFocalPoint(0, 0, 0);
    camera->SetViewUp(0, 1, 0);
    window->AddRenderer(renderer);
    window->SetSize(width, height);
    window->SetOffScreenRendering(1);
    onError->SetClientData(&errors);
    onError->SetCallback([](vtkObject*, unsigned long, void* errors, void* text)
      { static_cast<std::vector<std::string>*>(errors)->push_back(static_cast<const char*>(text)); });
    window->AddObserver(vtkCommand::ErrorEvent, onError);
  }

  // Renders a frame and reads it back.
  vtkSmartPointer<vtkImageData> grab()
  {
    window->Render();
    return vtkSmartPointer<vtkImageData>::Take(vtkLightFieldOffscreenWindow::NewPixels(window));
  }

  vtkSmartPointer<vtkRenderWindow> window;
  vtkNew<vtkPlaneSource> plane;
  vtkNew<vtkPolyDataMapper> mapper;
  vtkNew<vtkActor> actor;
  vtkNew<vtkRenderer> renderer;
  vtkNew<vtkCallbackCommand> onError;
  std::vector<std::string> errors;
};

Rgb pixel(vtkImageData* image, int x, int y)
{
  auto* colours = vtkUnsignedCharArray::SafeDownCast(image->GetPointData()->GetScalars());
  const vtkIdType i = vtkIdType(y) * image->GetDimensions()[0] + x;
  return { colours->GetValue(3 * i), colours->GetValue(3 * i + 1), colours->GetValue(3 * i + 2) };
}

// Equal but for the rounding of a colour to 8 bits.
void expectColour(const Rgb& actual, const Rgb& expected, const std::string& where)
{
  for (int c = 0; c < 3; ++c)
  {
    EXPECT_NEAR(actual[c], expected[c], 1) << where << ", channel " << c;
  }
}

class OffscreenWindow : public ::testing::Test
{
protected:
  void SetUp() override { unsetenv("DISPLAY"); }
};

} // namespace

TEST_F(OffscreenWindow, IsTheWindowChosenWithoutAnXDisplay)
{
  EXPECT_FALSE(vtkLightFieldOffscreenWindow::HasDisplay());
  const auto window = vtkSmartPointer<vtkRenderWindow>::Take(vtkLightFieldOffscreenWindow::NewRenderWindow());
  EXPECT_TRUE(window->IsA("vtkLightFieldOffscreenWindow")) << window->GetClassName();
}

TEST_F(OffscreenWindow, IsNotChosenWhenDisplayNamesAnXDisplay)
{
  // Only chosen, not drawn in: VTK's window connects to X when it first draws.
  setenv("DISPLAY", ":0", 1);
  EXPECT_TRUE(vtkLightFieldOffscreenWindow::HasDisplay());
  const auto window = vtkSmartPointer<vtkRenderWindow>::Take(vtkLightFieldOffscreenWindow::NewRenderWindow());
  EXPECT_TRUE(window->IsA("vtkXOpenGLRenderWindow")) << window->GetClassName();
}

TEST_F(OffscreenWindow, DrawsAndReadsBackWithoutAnXServer)
{
  // 150 x 90: rows of 450 bytes, not a multiple of 4.
  Picture picture(150, 90, vtkSmartPointer<vtkRenderWindow>::Take(vtkLightFieldOffscreenWindow::NewRenderWindow()));
  const vtkSmartPointer<vtkImageData> image = picture.grab();
  ASSERT_EQ(image->GetDimensions()[0], 150);
  ASSERT_EQ(image->GetDimensions()[1], 90);
  expectColour(pixel(image, 75, 45), square, "centre");
  // The square spans rows 22.5 to 67.5 and columns 52.5 to 97.5.
  expectColour(pixel(image, 75, 25), square, "inside its lower edge");
  expectColour(pixel(image, 75, 20), background, "below it");
  expectColour(pixel(image, 55, 45), square, "inside its left edge");
  expectColour(pixel(image, 50, 45), background, "left of it");
  const std::pair<int, int> corners[] = { { 0, 0 }, { 149, 0 }, { 0, 89 }, { 149, 89 } };
  for (const auto& [x, y] : corners)
  {
    expectColour(pixel(image, x, y), background, "corner " + std::to_string(x) + "," + std::to_string(y));
  }
  EXPECT_TRUE(picture.errors.empty()) << picture.errors.front();
}

TEST_F(OffscreenWindow, IsSetUpOnceNotOnEveryFrame)
{
  Picture picture(64, 64, vtkSmartPointer<vtkRenderWindow>::Take(vtkLightFieldOffscreenWindow::NewRenderWindow()));
  picture.grab();
  auto* window = vtkOpenGLRenderWindow::SafeDownCast(picture.window);
  ASSERT_NE(window, nullptr);
  const vtkMTimeType created = window->GetContextCreationTime();
  picture.actor->GetProperty()->SetColor(0.0, 0.0, 1.0);
  const vtkSmartPointer<vtkImageData> image = picture.grab();
  picture.grab();
  // A context set up anew would make VTK rebuild every OpenGL object.
  EXPECT_EQ(window->GetContextCreationTime(), created);
  expectColour(pixel(image, 32, 32), { 0, 0, 255 }, "the square after its colour changed");
  EXPECT_TRUE(picture.errors.empty()) << picture.errors.front();
}

TEST_F(OffscreenWindow, WindowsSideBySideKeepTheirOwnPictures)
{
  Picture first(80, 80, vtkSmartPointer<vtkRenderWindow>::Take(vtkLightFieldOffscreenWindow::NewRenderWindow()));
  Picture second(60, 60, vtkSmartPointer<vtkRenderWindow>::Take(vtkLightFieldOffscreenWindow::NewRenderWindow()));
  second.renderer->SetBackground(0.0, 1.0, 0.0);
  first.grab();
  second.grab();
  // Each frame drawn and read in its own window's context, interleaved.
  first.actor->GetProperty()->SetColor(1.0, 0.0, 0.0);
  const vtkSmartPointer<vtkImageData> a = first.grab();
  const vtkSmartPointer<vtkImageData> b = second.grab();
  EXPECT_EQ(a->GetDimensions()[0], 80);
  EXPECT_EQ(b->GetDimensions()[0], 60);
  expectColour(pixel(a, 40, 40), { 255, 0, 0 }, "first window's square");
  expectColour(pixel(a, 2, 2), background, "first window's background");
  expectColour(pixel(b, 30, 30), square, "second window's square");
  expectColour(pixel(b, 2, 2), { 0, 255, 0 }, "second window's background");
  EXPECT_TRUE(first.errors.empty()) << first.errors.front();
  EXPECT_TRUE(second.errors.empty()) << second.errors.front();
}
