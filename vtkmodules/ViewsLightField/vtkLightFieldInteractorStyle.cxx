#include "vtkLightFieldInteractorStyle.h"

#include "vtkLightFieldViewer.h"
#include "vtkObjectFactory.h"
#include "vtkRenderWindowInteractor.h"

#include <string>

vtkStandardNewMacro(vtkLightFieldInteractorStyle);

void vtkLightFieldInteractorStyle::OnChar()
{
  vtkRenderWindowInteractor* interactor = this->Interactor;
  if (!this->Viewer || !interactor)
  {
    this->Superclass::OnChar();
    return;
  }
  const char key = interactor->GetKeyCode();
  const std::string symbol = interactor->GetKeySym() ? interactor->GetKeySym() : "";
  if (key == '+' || key == '=' || symbol == "KP_Add")
  {
    this->Viewer->AdjustExposure(0.5);
  }
  else if (key == '-' || symbol == "KP_Subtract")
  {
    this->Viewer->AdjustExposure(-0.5);
  }
  else if (key == 'e' || key == 'E')
  {
    this->Viewer->ToggleEnergy();
  }
  else if (key == 'p' || key == 'P')
  {
    const int* position = interactor->GetEventPosition();
    this->Viewer->ProbeAtDisplay(position[0], position[1]);
  }
  else
  {
    this->Superclass::OnChar();
  }
}

void vtkLightFieldInteractorStyle::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Viewer: " << this->Viewer << "\n";
}
