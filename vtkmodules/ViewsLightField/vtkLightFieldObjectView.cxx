#include "vtkLightFieldObjectView.h"

#include "vtkActor.h"
#include "vtkBoxRepresentation.h"
#include "vtkBoxWidget2.h"
#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkLightFieldDynamicObject.h"
#include "vtkLightFieldEnergyChart.h"
#include "vtkLightFieldToneMap.h"
#include "vtkLightFieldViewer.h"
#include "vtkObjectFactory.h"
#include "vtkPolyData.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRenderWindow.h"
#include "vtkRenderWindowInteractor.h"
#include "vtkRenderer.h"
#include "vtkTextActor.h"
#include "vtkTextProperty.h"
#include "vtkTransform.h"

#include <cstdio>
#include <string>

vtkStandardNewMacro(vtkLightFieldObjectView);

vtkLightFieldObjectView::vtkLightFieldObjectView()
{
  this->Placement->PostMultiply();
  this->ToneMap->SetOutputArrayName("srgb");
  this->Mapper->SetInputConnection(this->ToneMap->GetOutputPort());
  this->Mapper->SetScalarModeToUsePointFieldData();
  this->Mapper->SelectColorArray("srgb");
  this->Mapper->SetColorModeToDirectScalars();
  this->Mapper->ScalarVisibilityOn();
  this->Actor->SetMapper(this->Mapper);
  this->Actor->GetProperty()->LightingOff();
  this->Actor->PickableOff();
  this->Status->GetTextProperty()->SetFontSize(14);
  this->Status->GetTextProperty()->SetColor(0.9, 0.9, 0.6);
  this->Status->SetDisplayPosition(8, 30);
  this->Representation->SetPlaceFactor(1.0);
  this->Representation->HandlesOn();
  this->Representation->OutlineFaceWiresOff();
  this->Widget->SetRepresentation(this->Representation);

  this->OnInteraction->SetClientData(this);
  this->OnInteraction->SetCallback([](vtkObject*, unsigned long, void* self, void*)
    { static_cast<vtkLightFieldObjectView*>(self)->ApplyWidget(); });
  this->Widget->AddObserver(vtkCommand::InteractionEvent, this->OnInteraction);
  this->Widget->AddObserver(vtkCommand::EndInteractionEvent, this->OnInteraction);

  this->OnChar->SetClientData(this);
  this->OnChar->SetCallback([](vtkObject* caller, unsigned long, void* self, void*)
    {
      auto* view = static_cast<vtkLightFieldObjectView*>(self);
      view->OnKey(static_cast<vtkRenderWindowInteractor*>(caller), view->OnChar);
    });

  // The object follows the viewer's exposure, and its status is current.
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

vtkLightFieldObjectView::~vtkLightFieldObjectView()
{
  this->Widget->Off();
}

void vtkLightFieldObjectView::SetUp(vtkLightFieldViewer* viewer, vtkLightFieldDynamicObject* filter)
{
  this->Viewer = viewer;
  this->Filter = filter;
  // The starting placement, as the filter had it.
  this->Start->Identity();
  this->Start->PostMultiply();
  if (filter->GetTransform())
  {
    this->Start->SetMatrix(filter->GetTransform()->GetMatrix());
  }
  else
  {
    // ObjectTransform: T * Rz * Ry * Rx * S.
    const double* r = filter->GetRotation();
    const double* t = filter->GetTranslation();
    this->Start->Scale(filter->GetScale(), filter->GetScale(), filter->GetScale());
    this->Start->RotateX(r[0]);
    this->Start->RotateY(r[1]);
    this->Start->RotateZ(r[2]);
    this->Start->Translate(t[0], t[1], t[2]);
  }
  this->WidgetTransform->Identity();
  this->Placement->Identity();
  this->Placement->Concatenate(this->Start->GetMatrix());
  this->Placement->Concatenate(this->WidgetTransform->GetMatrix());
  filter->SetTransform(this->Placement);

  viewer->SetMeshConnection(filter->GetOutputPort(1));
  this->ToneMap->SetInputConnection(filter->GetOutputPort(0));
  this->ToneMap->SetExposure(viewer->GetExposure());
  viewer->GetRenderer()->AddActor(this->Actor);
  viewer->GetRenderer()->AddViewProp(this->Status);
  viewer->GetRenderer()->AddObserver(vtkCommand::StartEvent, this->OnRenderStart);

  filter->Update(0);
  viewer->GetEnergyChart()->SetObjectEnergyTable(filter->GetEnergy());
  double bounds[6];
  filter->GetObjectMesh()->GetBounds(bounds);
  this->Representation->SetRenderer(viewer->GetRenderer());
  this->Representation->PlaceWidget(bounds);
  this->UpdateStatus();
}

void vtkLightFieldObjectView::SetupInteractor(vtkRenderWindowInteractor* interactor)
{
  this->Widget->SetInteractor(interactor);
  this->Widget->On();
  // Before the interactor style, which would take `s` for surfaces.
  interactor->AddObserver(vtkCommand::CharEvent, this->OnChar, 10.0);
}

void vtkLightFieldObjectView::OnKey(vtkRenderWindowInteractor* interactor, vtkCallbackCommand* command)
{
  const char key = interactor->GetKeyCode();
  if (key != 's' && key != 'S' && key != 'd' && key != 'D')
  {
    return;
  }
  // Before the style, which would take `s` for surfaces.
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

vtkTransform* vtkLightFieldObjectView::GetTransform()
{
  return this->Placement;
}

vtkBoxWidget2* vtkLightFieldObjectView::GetWidget()
{
  return this->Widget;
}

vtkBoxRepresentation* vtkLightFieldObjectView::GetWidgetRepresentation()
{
  return this->Representation;
}

vtkActor* vtkLightFieldObjectView::GetObjectActor()
{
  return this->Actor;
}

void vtkLightFieldObjectView::ApplyWidget()
{
  this->Representation->GetTransform(this->WidgetTransform);
  this->Placement->Identity();
  this->Placement->Concatenate(this->Start->GetMatrix());
  this->Placement->Concatenate(this->WidgetTransform->GetMatrix());
  this->Render();
}

void vtkLightFieldObjectView::MoveBy(double dx, double dy, double dz)
{
  // As a drag of the box: move the box, then read its transform.
  vtkNew<vtkTransform> move;
  move->Translate(dx, dy, dz);
  vtkNew<vtkTransform> current;
  this->Representation->GetTransform(current);
  current->PostMultiply();
  current->Concatenate(move);
  this->Representation->SetTransform(current);
  this->ApplyWidget();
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
  char text[384];
  std::snprintf(text, sizeof text,
    "object: shading %s  shadows %s   update %.0f ms (placement %.0f%s; mesh %.0f; %lld of %lld element sides)"
    "   [s] shading  [d] shadows  drag the box to move",
    f->GetShadingModeAsString(), f->GetShadowModeAsString(), f->GetLastUpdateTime(), f->GetLastShadingTime(), field,
    f->GetLastShadowTime(), static_cast<long long>(f->GetLastEvaluatedSides()),
    static_cast<long long>(f->GetLastEvaluatedSides() + f->GetLastSkippedSides()));
  this->StatusText = text;
  this->Status->SetInput(text);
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
  os << indent << "Status: " << this->StatusText << "\n";
}
