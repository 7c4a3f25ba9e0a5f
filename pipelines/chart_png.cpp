#include "chart_png.h"

#include "scene_vtk.h"
#include "vtkLightFieldOffscreenWindow.h"

#include <vtkContextItem.h>
#include <vtkContextScene.h>
#include <vtkContextView.h>
#include <vtkNew.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>

namespace vlf::cli {

void writeChartPng(vtkContextItem* chart, int width, int height, const std::filesystem::path& path,
                   VtkMessages& messages) {
  vtkNew<vtkContextView> view;
  view->SetRenderWindow(vtkSmartPointer<vtkRenderWindow>::Take(vtkLightFieldOffscreenWindow::NewRenderWindow()));
  view->GetScene()->AddItem(chart);
  view->GetRenderer()->SetBackground(1.0, 1.0, 1.0);
  view->GetRenderWindow()->SetOffScreenRendering(1);
  view->GetRenderWindow()->SetSize(width, height);
  view->GetRenderWindow()->Render();
  messages.check(path.string());
  writeWindowPng(view->GetRenderWindow(), path, messages);
}

} // namespace vlf::cli
