#include "vtkLightFieldViewer.h"

#include "vtkActor.h"
#include "vtkAlgorithmOutput.h"
#include "vtkCallbackCommand.h"
#include "vtkCamera.h"
#include "vtkCellPicker.h"
#include "vtkCommand.h"
#include "vtkContextActor.h"
#include "vtkContextScene.h"
#include "vtkLightFieldEnergy.h"
#include "vtkLightFieldEnergyChart.h"
#include "vtkLightFieldInteractorStyle.h"
#include "vtkLightFieldOffscreenWindow.h"
#include "vtkLightFieldProbe.h"
#include "vtkLightFieldStatusLine.h"
#include "vtkLightFieldToneMap.h"
#include "vtkMath.h"
#include "vtkObjectFactory.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRenderWindow.h"
#include "vtkRenderWindowInteractor.h"
#include "vtkRenderer.h"
#include "vtkTable.h"
#include "vtkTextActor.h"
#include "vtkTextProperty.h"

#include <algorithm>
#include <cstdio>

vtkStandardNewMacro(vtkLightFieldViewer);

namespace
{
// Colours are the radiance: no lighting, direct 8-bit colours.
void showColoursAsTheyAre(vtkPolyDataMapper* mapper, vtkActor* actor, const char* colours)
{
  mapper->SetScalarModeToUsePointFieldData();
  mapper->SelectColorArray(colours);
  mapper->SetColorModeToDirectScalars();
  mapper->ScalarVisibilityOn();
  actor->SetMapper(mapper);
  actor->GetProperty()->LightingOff();
}

void styleText(vtkTextActor* text)
{
  text->GetTextProperty()->SetFontSize(14);
  text->GetTextProperty()->SetColor(0.9, 0.9, 0.9);
  text->SetDisplayPosition(8, 8);
}

// A point just off the surface of a pick, on the side of the camera, so that
// the probe sees the surface upstream rather than sitting on it.
constexpr double probeOffset = 1e-3;

// A window of its own (NewRenderWindow) of width x height pixels, titled
// `title`, drawing `renderer` on a grey background of that level.
vtkSmartPointer<vtkRenderWindow> windowOf(vtkRenderer* renderer, double grey, int width, int height, const char* title)
{
  renderer->SetBackground(grey, grey, grey);
  auto window = vtkSmartPointer<vtkRenderWindow>::Take(vtkLightFieldOffscreenWindow::NewRenderWindow());
  window->AddRenderer(renderer);
  window->SetSize(width, height);
  window->SetWindowName(title);
  return window;
}
}

vtkLightFieldViewer::vtkLightFieldViewer()
  : RenderWindow(vtkSmartPointer<vtkRenderWindow>::Take(vtkLightFieldOffscreenWindow::NewRenderWindow()))
{
  this->ToneMap->SetOutputArrayName("srgb");
  showColoursAsTheyAre(this->Mapper, this->Actor, "srgb");
  this->Mapper->SetInputConnection(this->ToneMap->GetOutputPort());
  this->Renderer->AddActor(this->Actor);
  this->Renderer->SetBackground(0.0, 0.0, 0.0);
  this->StatusLine->SetAnchor(vtkLightFieldStatusLine::TOP_LEFT);
  this->Renderer->AddViewProp(this->StatusLine);
  this->RenderWindow->AddRenderer(this->Renderer);
  this->RenderWindow->SetWindowName("vlf view");
  this->Style->SetViewer(this);
  this->Picker->SetTolerance(0.0005);

  this->OnRendered->SetClientData(this);
  this->OnRendered->SetCallback([](vtkObject*, unsigned long, void* self, void*)
    { static_cast<vtkLightFieldViewer*>(self)->UpdateStatus(); });
  this->Renderer->AddObserver(vtkCommand::EndEvent, this->OnRendered);

  this->OnFrame->SetClientData(this);
  this->OnFrame->SetCallback([](vtkObject*, unsigned long, void* self, void*)
    { static_cast<vtkLightFieldViewer*>(self)->FollowMainWindow(); });
  this->RenderWindow->AddObserver(vtkCommand::EndEvent, this->OnFrame);

  // `q` or closing the window: vtkXRenderWindowInteractor::TerminateApp of
  // VTK 9.0.2 to 9.1 can crash or hang the event loop (VTK issue 18749);
  // marking the interactor done ends it cleanly.
  this->OnExit->SetCallback([](vtkObject* caller, unsigned long, void*, void*)
    { static_cast<vtkRenderWindowInteractor*>(caller)->SetDone(true); });

  this->ProbeToneMap->SetInputConnection(this->Probe->GetOutputPort(0));
  this->ProbeToneMap->SetInputArrayToProcess(
    0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "incoming_radiance");
  showColoursAsTheyAre(this->ProbeMapper, this->ProbeActor, "srgb");
  this->ProbeMapper->SetInputConnection(this->ProbeToneMap->GetOutputPort());
  styleText(this->ProbeLabel);
  this->UpdateStatus();
}

vtkLightFieldViewer::~vtkLightFieldViewer()
{
  this->Style->SetViewer(nullptr);
}

void vtkLightFieldViewer::SetMeshConnection(vtkAlgorithmOutput* mesh)
{
  this->ToneMap->SetInputConnection(mesh);
  this->Modified();
}

void vtkLightFieldViewer::SetFieldConnection(vtkAlgorithmOutput* field)
{
  this->FieldConnection = field;
  this->Energy->SetInputConnection(field);
  this->Probe->SetInputConnection(field);
  this->Modified();
}

void vtkLightFieldViewer::SetExposure(double exposure)
{
  if (exposure == this->Exposure)
  {
    return;
  }
  this->Exposure = exposure;
  this->ToneMap->SetExposure(exposure);
  this->ProbeToneMap->SetExposure(exposure);
  this->UpdateStatus();
  this->Modified();
  if (this->Interactor)
  {
    this->Render();
  }
}

void vtkLightFieldViewer::SetShowStatus(bool show)
{
  this->ShowStatus = show;
  this->StatusLine->SetVisibility(show);
  this->Modified();
}

void vtkLightFieldViewer::SetupInteractor(vtkRenderWindowInteractor* interactor)
{
  this->Interactor = interactor;
  interactor->SetRenderWindow(this->RenderWindow);
  interactor->SetInteractorStyle(this->Style);
  interactor->SetPicker(this->Picker);
  interactor->AddObserver(vtkCommand::ExitEvent, this->OnExit);
}

void vtkLightFieldViewer::Render()
{
  // A camera placed by hand keeps VTK's default clipping range otherwise.
  this->Renderer->ResetCameraClippingRange();
  this->RenderWindow->Render();
}

void vtkLightFieldViewer::FollowMainWindow()
{
  if (this->ProbeWindow)
  {
    vtkCamera* main = this->Renderer->GetActiveCamera();
    vtkCamera* camera = this->ProbeRenderer->GetActiveCamera();
    const double* point = this->Probe->GetPoint();
    double direction[3];
    main->GetDirectionOfProjection(direction);
    camera->SetFocalPoint(point[0], point[1], point[2]);
    camera->SetPosition(point[0] - direction[0], point[1] - direction[1], point[2] - direction[2]);
    camera->SetViewUp(main->GetViewUp());
    this->ProbeRenderer->ResetCamera();
    this->ProbeWindow->Render();
  }
  if (this->EnergyWindow)
  {
    this->EnergyWindow->Render();
  }
}

void vtkLightFieldViewer::UpdateStatus()
{
  char text[160];
  const double seconds = this->Renderer->GetLastRenderTimeInSeconds();
  const double fps = seconds > 0.0 ? 1.0 / seconds : 0.0;
  std::snprintf(text, sizeof text,
    "exposure %+.1f EV   %.0f fps   [+/-] exposure  [e] energy chart (again: close)  [p] probe under the mouse"
    "  [c] camera  [q] quit",
    this->Exposure, fps);
  this->StatusLine->SetText(text);
}

void vtkLightFieldViewer::ShowSecondaryWindow(vtkRenderWindow* window)
{
  window->SetOffScreenRendering(this->RenderWindow->GetOffScreenRendering());
}

void vtkLightFieldViewer::ShowEnergy()
{
  if (!this->FieldConnection)
  {
    vtkErrorMacro("no field: SetFieldConnection first");
    return;
  }
  this->Energy->Update();
  this->EnergyChart->SetEnergyTable(this->Energy->GetOutput());
  const bool opening = !this->EnergyWindow;
  if (opening)
  {
    // A context actor in a plain window rather than a vtkContextView, which
    // would bring an interactor of its own; a new one with each window, as
    // VTK 9.1's does not draw again in a second window once the first is gone.
    this->EnergyActor = vtkSmartPointer<vtkContextActor>::New();
    this->EnergyActor->GetScene()->AddItem(this->EnergyChart);
    this->EnergyRenderer = vtkSmartPointer<vtkRenderer>::New();
    this->EnergyRenderer->AddActor(this->EnergyActor);
    this->EnergyWindow = windowOf(this->EnergyRenderer, 1.0, 900, 520, "vlf view: energy ledger (e: close)");
  }
  this->ShowSecondaryWindow(this->EnergyWindow);
  this->EnergyWindow->Render();
  if (opening)
  {
    // A chart lays itself out on its first frame, from the scene size that
    // frame gives it, and only draws its curves on the next.
    this->EnergyWindow->Render();
  }
}

void vtkLightFieldViewer::HideEnergy()
{
  if (!this->EnergyWindow)
  {
    return;
  }
  this->EnergyWindow->Finalize();
  this->EnergyActor->GetScene()->RemoveItem(this->EnergyChart.Get());
  this->EnergyWindow = nullptr;
  this->EnergyRenderer = nullptr;
  this->EnergyActor = nullptr;
}

void vtkLightFieldViewer::ToggleEnergy()
{
  if (this->EnergyWindow)
  {
    this->HideEnergy();
  }
  else
  {
    this->ShowEnergy();
  }
}

bool vtkLightFieldViewer::ProbeAtDisplay(int x, int y)
{
  if (!this->Picker->Pick(x, y, 0.0, this->Renderer) || this->Picker->GetCellId() < 0)
  {
    return false;
  }
  double position[3], normal[3], towardsEye[3];
  this->Picker->GetPickPosition(position);
  this->Picker->GetPickNormal(normal);
  vtkMath::Subtract(this->Renderer->GetActiveCamera()->GetPosition(), position, towardsEye);
  if (vtkMath::Dot(normal, towardsEye) < 0.0)
  {
    vtkMath::MultiplyScalar(normal, -1.0);
  }
  const double offset = probeOffset * this->Actor->GetLength();
  this->ProbeAt(position[0] + offset * normal[0], position[1] + offset * normal[1], position[2] + offset * normal[2]);
  return true;
}

void vtkLightFieldViewer::ProbeAt(double x, double y, double z)
{
  if (!this->FieldConnection)
  {
    vtkErrorMacro("no field: SetFieldConnection first");
    return;
  }
  this->Probe->SetPoint(x, y, z);
  if (!this->ProbeWindow)
  {
    this->ProbeRenderer = vtkSmartPointer<vtkRenderer>::New();
    this->ProbeRenderer->AddActor(this->ProbeActor);
    this->ProbeRenderer->AddViewProp(this->ProbeLabel);
    this->ProbeWindow =
      windowOf(this->ProbeRenderer, 0.15, 480, 480, "vlf view: radiance arriving from each direction");
  }
  char text[160];
  std::snprintf(text, sizeof text, "radiance arriving at (%.4g, %.4g, %.4g) from each direction", x, y, z);
  this->ProbeLabel->SetInput(text);
  this->Probe->Update();
  this->ShowSecondaryWindow(this->ProbeWindow);
  this->FollowMainWindow();
}

void vtkLightFieldViewer::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Exposure: " << this->Exposure << "\n";
  os << indent << "ShowStatus: " << (this->ShowStatus ? "on" : "off") << "\n";
  os << indent << "EnergyWindow: " << (this->EnergyWindow ? "open" : "none") << "\n";
  os << indent << "ProbeWindow: " << (this->ProbeWindow ? "open" : "none") << "\n";
}
