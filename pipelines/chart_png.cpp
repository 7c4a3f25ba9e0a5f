#include "chart_png.h"

#include "scene_vtk.h"
#include "vtkLightFieldOffscreenWindow.h"

#include <vtkContextView.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPNGWriter.h>
#include <vtkRenderWindow.h>
#include <vtkSmartPointer.h>

namespace vlf::cli {

void writeWindowPng(vtkRenderWindow* window, const std::filesystem::path& path, VtkMessages& messages) {
  vtkNew<vtkPNGWriter> png;
  png->SetInputData(vtkSmartPointer<vtkImageData>::Take(vtkLightFieldOffscreenWindow::NewPixels(window)));
  writeAtomically(path, messages, [&](const char* name) {
    png->SetFileName(name);
    png->Write();
    return png->GetErrorCode() == 0;
  });
}

void writeChartPng(vtkContextItem* chart, int width, int height, const std::filesystem::path& path,
                   VtkMessages& messages) {
  const auto view =
      vtkSmartPointer<vtkContextView>::Take(vtkLightFieldOffscreenWindow::NewChartView(chart, width, height));
  messages.check(path.string());
  writeWindowPng(view->GetRenderWindow(), path, messages);
}

} // namespace vlf::cli
