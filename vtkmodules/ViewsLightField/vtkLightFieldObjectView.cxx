#include "vtkLightFieldObjectView.h"

#include "vtkActor.h"
#include "vtkCallbackCommand.h"
#include "vtkCamera.h"
#include "vtkCellLocator.h"
#include "vtkCommand.h"
#include "vtkLightFieldDataObject.h"
#include "vtkLightFieldDynamicObject.h"
#include "vtkLightFieldEnergyChart.h"
#include "vtkLightFieldStatusLine.h"
#include "vtkLightFieldToneMap.h"
#include "vtkLightFieldViewer.h"
#include "vtkMath.h"
#include "vtkMatrix4x4.h"
#include "vtkObjectFactory.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRenderWindow.h"
#include "vtkRenderWindowInteractor.h"
#include "vtkRenderer.h"
#include "vtkTextProperty.h"
#include "vtkTransform.h"

#include "geometry/overlap.h"

#include <cstdio>
#include <string>

vtkStandardNewMacro(vtkLightFieldObjectView);

namespace
{
// How far a Ctrl-drag turns the object per pixel.
constexpr double degreesPerPixel = 0.5;

glm::dvec3 transformed(vtkMatrix4x4* m, const double p[3])
{
  glm::dvec3 q;
  for (int r = 0; r < 3; ++r)
  {
    q[r] = m->GetElement(r, 0) * p[0] + m->GetElement(r, 1) * p[1] + m->GetElement(r, 2) * p[2] + m->GetElement(r, 3);
  }
  return q;
}

// The box of `points` moved by `change`.
vlf::Bounds boundsOf(vtkPoints* points, vtkMatrix4x4* change)
{
  vlf::Bounds box{ glm::dvec3(VTK_DOUBLE_MAX), glm::dvec3(-VTK_DOUBLE_MAX) };
  for (vtkIdType i = 0; i < points->GetNumberOfPoints(); ++i)
  {
    const glm::dvec3 p = transformed(change, points->GetPoint(i));
    box.lower = glm::min(box.lower, p);
    box.upper = glm::max(box.upper, p);
  }
  return box;
}

vtkSmartPointer<vtkMatrix4x4> translation(const glm::dvec3& move)
{
  auto m = vtkSmartPointer<vtkMatrix4x4>::New();
  for (int r = 0; r < 3; ++r)
  {
    m->SetElement(r, 3, move[r]);
  }
  return m;
}

// A turn by `degrees` about `axis` through `centre`.
vtkSmartPointer<vtkMatrix4x4> turn(const glm::dvec3& centre, const glm::dvec3& axis, double degrees)
{
  vtkNew<vtkTransform> t;
  t->PostMultiply();
  t->Translate(-centre.x, -centre.y, -centre.z);
  t->RotateWXYZ(degrees, axis.x, axis.y, axis.z);
  t->Translate(centre.x, centre.y, centre.z);
  auto m = vtkSmartPointer<vtkMatrix4x4>::New();
  m->DeepCopy(t->GetMatrix());
  return m;
}
} // namespace

vtkLightFieldObjectView::vtkLightFieldObjectView()
{
  this->ToneMap->SetOutputArrayName("srgb");
  this->Mapper->SetInputConnection(this->ToneMap->GetOutputPort());
  this->Mapper->SetScalarModeToUsePointFieldData();
  this->Mapper->SelectColorArray("srgb");
  this->Mapper->SetColorModeToDirectScalars();
  this->Mapper->ScalarVisibilityOn();
  this->Actor->SetMapper(this->Mapper);
  this->Actor->GetProperty()->LightingOff();
  // The viewer's probe looks at the static scene behind the object.
  this->Actor->PickableOff();
  this->Status->GetTextProperty()->SetColor(0.9, 0.9, 0.6);
  this->Status->SetAnchor(vtkLightFieldStatusLine::BOTTOM_LEFT);

  this->OnChar->SetClientData(this);
  this->OnChar->SetCallback([](vtkObject* caller, unsigned long, void* self, void*)
    {
      auto* view = static_cast<vtkLightFieldObjectView*>(self);
      view->OnKey(static_cast<vtkRenderWindowInteractor*>(caller), view->OnChar);
    });
  this->OnMouseEvent->SetClientData(this);
  this->OnMouseEvent->SetCallback([](vtkObject* caller, unsigned long event, void* self, void*)
    {
      auto* view = static_cast<vtkLightFieldObjectView*>(self);
      view->OnMouse(static_cast<vtkRenderWindowInteractor*>(caller), event, view->OnMouseEvent);
    });

  // The object follows the viewer's exposure.
  this->OnRenderStart->SetClientData(this);
  this->OnRenderStart->SetCallback([](vtkObject*, unsigned long, void* self, void*)
    {
      auto* view = static_cast<vtkLightFieldObjectView*>(self);
      if (view->Viewer)
      {
        view->ToneMap->SetExposure(view->Viewer->GetExposure());
      }
    });
}

vtkLightFieldObjectView::~vtkLightFieldObjectView() = default;

void vtkLightFieldObjectView::SetUp(vtkLightFieldViewer* viewer, vtkLightFieldDynamicObject* filter)
{
  this->Viewer = viewer;
  this->Filter = filter;
  // The starting placement, as the filter had it.
  vtkNew<vtkTransform> start;
  start->PostMultiply();
  if (filter->GetTransform())
  {
    start->SetMatrix(filter->GetTransform()->GetMatrix());
  }
  else
  {
    // ObjectTransform: T * Rz * Ry * Rx * S.
    const double* r = filter->GetRotation();
    const double* t = filter->GetTranslation();
    start->Scale(filter->GetScale(), filter->GetScale(), filter->GetScale());
    start->RotateX(r[0]);
    start->RotateY(r[1]);
    start->RotateZ(r[2]);
    start->Translate(t[0], t[1], t[2]);
  }
  this->Placement->SetMatrix(start->GetMatrix());
  filter->SetTransform(this->Placement);

  viewer->SetMeshConnection(filter->GetOutputPort(1));
  this->ToneMap->SetInputConnection(filter->GetOutputPort(0));
  this->ToneMap->SetExposure(viewer->GetExposure());
  viewer->GetRenderer()->AddActor(this->Actor);
  viewer->GetRenderer()->AddViewProp(this->Status);
  viewer->GetRenderer()->AddObserver(vtkCommand::StartEvent, this->OnRenderStart);

  filter->Update(0);
  viewer->GetEnergyChart()->SetObjectEnergyTable(filter->GetEnergy());
  this->UpdateStatus();
}

void vtkLightFieldObjectView::SetupInteractor(vtkRenderWindowInteractor* interactor)
{
  // Before the interactor style, which would take `s` for surfaces and a
  // left drag for the camera.
  interactor->AddObserver(vtkCommand::CharEvent, this->OnChar, 10.0);
  for (unsigned long event :
    { vtkCommand::LeftButtonPressEvent, vtkCommand::MouseMoveEvent, vtkCommand::LeftButtonReleaseEvent })
  {
    interactor->AddObserver(event, this->OnMouseEvent, 10.0);
  }
}

void vtkLightFieldObjectView::OnKey(vtkRenderWindowInteractor* interactor, vtkCallbackCommand* command)
{
  const char key = interactor->GetKeyCode();
  if (key != 's' && key != 'S' && key != 'd' && key != 'D')
  {
    return;
  }
  command->SetAbortFlag(1);
  if (key == 's' || key == 'S')
  {
    this->CycleShadingMode();
  }
  else
  {
    this->CycleShadowMode();
  }
}

void vtkLightFieldObjectView::OnMouse(
  vtkRenderWindowInteractor* interactor, unsigned long event, vtkCallbackCommand* command)
{
  const int* position = interactor->GetEventPosition();
  if (event == vtkCommand::LeftButtonPressEvent)
  {
    const DragMode mode = interactor->GetControlKey() ? DragMode::Turn
      : interactor->GetShiftKey()                       ? DragMode::Depth
                                                        : DragMode::Plane;
    if (this->StartDrag(position[0], position[1], mode))
    {
      command->SetAbortFlag(1);
    }
    return;
  }
  if (this->Drag == DragMode::None)
  {
    return;
  }
  command->SetAbortFlag(1);
  if (event == vtkCommand::MouseMoveEvent)
  {
    this->DragTo(position[0], position[1]);
  }
  else
  {
    this->Drag = DragMode::None;
  }
}

void vtkLightFieldObjectView::DisplayToWorld(double x, double y, double z, double world[3])
{
  vtkRenderer* renderer = this->Viewer->GetRenderer();
  renderer->SetDisplayPoint(x, y, z);
  renderer->DisplayToWorld();
  const double* w = renderer->GetWorldPoint();
  for (int k = 0; k < 3; ++k)
  {
    world[k] = w[k] / w[3];
  }
}

bool vtkLightFieldObjectView::StartDrag(int x, int y, DragMode mode)
{
  if (!this->Viewer || !this->Filter)
  {
    return false;
  }
  this->Locator->SetDataSet(this->Filter->GetObjectMesh());
  this->Locator->Update();
  double nearPoint[3], farPoint[3], hit[3], pcoords[3], t;
  int subId;
  this->DisplayToWorld(x, y, 0.0, nearPoint);
  this->DisplayToWorld(x, y, 1.0, farPoint);
  if (!this->Locator->IntersectWithLine(nearPoint, farPoint, 0.0, t, hit, pcoords, subId))
  {
    return false;
  }
  vtkRenderer* renderer = this->Viewer->GetRenderer();
  renderer->SetWorldPoint(hit[0], hit[1], hit[2], 1.0);
  renderer->WorldToDisplay();
  this->DragDepth = renderer->GetDisplayPoint()[2];
  this->Drag = mode;
  this->LastPosition[0] = x;
  this->LastPosition[1] = y;
  return true;
}

void vtkLightFieldObjectView::DragTo(int x, int y)
{
  const int dx = x - this->LastPosition[0], dy = y - this->LastPosition[1];
  if (dx == 0 && dy == 0)
  {
    return;
  }
  double from[3], to[3], above[3];
  this->DisplayToWorld(this->LastPosition[0], this->LastPosition[1], this->DragDepth, from);
  this->LastPosition[0] = x;
  this->LastPosition[1] = y;
  if (this->Drag == DragMode::Plane)
  {
    this->DisplayToWorld(x, y, this->DragDepth, to);
    this->MoveBy(to[0] - from[0], to[1] - from[1], to[2] - from[2]);
    return;
  }
  vtkCamera* camera = this->Viewer->GetRenderer()->GetActiveCamera();
  glm::dvec3 forward, up;
  camera->GetDirectionOfProjection(&forward.x);
  camera->GetViewUp(&up.x);
  // The screen's up: the camera's, square to the view (VTK does not keep it so).
  up = glm::normalize(up - glm::dot(up, forward) * forward);
  if (this->Drag == DragMode::Depth)
  {
    // A pixel at the grabbed depth, so the object keeps pace with the mouse.
    this->DisplayToWorld(x - dx, y - dy + 1, this->DragDepth, above);
    const double pixel = std::sqrt(vtkMath::Distance2BetweenPoints(from, above));
    const glm::dvec3 move = forward * (pixel * dy);
    this->MoveBy(move.x, move.y, move.z);
    return;
  }
  const double* c = this->Filter->GetObjectMesh()->GetCenter();
  const glm::dvec3 centre(c[0], c[1], c[2]), right = glm::cross(forward, up);
  this->Apply(
    [&](double t)
    {
      auto both = vtkSmartPointer<vtkMatrix4x4>::New();
      vtkMatrix4x4::Multiply4x4(turn(centre, right, -degreesPerPixel * dy * t),
        turn(centre, up, degreesPerPixel * dx * t), both);
      return both;
    },
    false);
}

double vtkLightFieldObjectView::MoveBy(double dx, double dy, double dz)
{
  const glm::dvec3 move(dx, dy, dz);
  return this->Apply([&](double t) { return translation(t * move); }, true);
}

double vtkLightFieldObjectView::RotateBy(double degrees, double x, double y, double z)
{
  this->Filter->Update(0);
  const double* c = this->Filter->GetObjectMesh()->GetCenter();
  const glm::dvec3 centre(c[0], c[1], c[2]), axis(x, y, z);
  return this->Apply([&](double t) { return turn(centre, axis, degrees * t); }, false);
}

double vtkLightFieldObjectView::Apply(
  const std::function<vtkSmartPointer<vtkMatrix4x4>(double)>& changeAt, bool swept)
{
  if (!this->Filter)
  {
    return 0.0;
  }
  this->Filter->Update(0);
  auto* field = vtkLightFieldDataObject::SafeDownCast(this->Filter->GetInputDataObject(0, 0));
  double fraction = 1.0;
  if (this->KeepOutOfScene && field && field->GetScene())
  {
    const vlf::Scene& scene = *field->GetScene();
    vtkPoints* points = this->Filter->GetObjectMesh()->GetPoints();
    const vlf::Bounds now = boundsOf(points, changeAt(0.0));
    const std::vector<std::size_t> entered = vlf::trianglesEntered(scene, now);
    fraction = vlf::freeFraction(
      scene,
      [&](double t)
      {
        const vlf::Bounds at = boundsOf(points, changeAt(t));
        return swept ? vlf::Bounds{ glm::min(now.lower, at.lower), glm::max(now.upper, at.upper) } : at;
      },
      entered);
  }
  vtkNew<vtkMatrix4x4> placed;
  vtkMatrix4x4::Multiply4x4(changeAt(fraction), this->Placement->GetMatrix(), placed);
  this->Placement->SetMatrix(placed);
  this->Render();
  return fraction;
}

vtkTransform* vtkLightFieldObjectView::GetTransform()
{
  return this->Placement;
}

vtkActor* vtkLightFieldObjectView::GetObjectActor()
{
  return this->Actor;
}

void vtkLightFieldObjectView::CycleShadingMode()
{
  const int modes = vtkLightFieldDynamicObject::SHADING_FIELD + 1;
  this->Filter->SetShadingMode((this->Filter->GetShadingMode() + 1) % modes);
  this->Render();
}

void vtkLightFieldObjectView::CycleShadowMode()
{
  const int modes = vtkLightFieldDynamicObject::SHADOWS_FIELD + 1;
  this->Filter->SetShadowMode((this->Filter->GetShadowMode() + 1) % modes);
  this->Render();
}

void vtkLightFieldObjectView::SetShowStatus(bool show)
{
  this->Status->SetVisibility(show);
}

const char* vtkLightFieldObjectView::GetStatusText()
{
  return this->StatusText.c_str();
}

vtkLightFieldStatusLine* vtkLightFieldObjectView::GetStatusLine()
{
  return this->Status;
}

void vtkLightFieldObjectView::UpdateStatus()
{
  if (!this->Filter)
  {
    return;
  }
  vtkLightFieldDynamicObject* f = this->Filter;
  // With a field mode, the placement's split and the solve's iterations.
  char field[96] = "";
  if (f->GetLastIterations() >= 0)
  {
    std::snprintf(field, sizeof field, ": cut %.0f, direct %.0f, solve %.0f, %d iterations", f->GetLastCutTime(),
      f->GetLastDirectTime(), f->GetLastSolveTime(), f->GetLastIterations());
  }
  char text[512];
  std::snprintf(text, sizeof text,
    "object: shading %s  shadows %s   update %.0f ms (placement %.0f%s; mesh %.0f; %lld of %lld element sides)"
    "   [s] shading  [d] shadows   drag the object: across the view; Shift+drag: nearer or farther;"
    " Ctrl+drag: turn it%s",
    f->GetShadingModeAsString(), f->GetShadowModeAsString(), f->GetLastUpdateTime(), f->GetLastShadingTime(), field,
    f->GetLastShadowTime(), static_cast<long long>(f->GetLastEvaluatedSides()),
    static_cast<long long>(f->GetLastEvaluatedSides() + f->GetLastSkippedSides()),
    this->KeepOutOfScene ? " (it stops at surfaces)" : " (it passes through surfaces)");
  this->StatusText = text;
  this->Status->SetText(text);
}

void vtkLightFieldObjectView::Render()
{
  if (!this->Viewer || !this->Filter)
  {
    return;
  }
  this->Filter->Update(0);
  this->UpdateStatus();
  this->Viewer->GetEnergyChart()->SetObjectEnergyTable(this->Filter->GetEnergy());
  this->Viewer->Render();
}

void vtkLightFieldObjectView::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Filter: " << this->Filter.Get() << "\n";
  os << indent << "KeepOutOfScene: " << (this->KeepOutOfScene ? "on" : "off") << "\n";
  os << indent << "Status: " << this->StatusText << "\n";
}
