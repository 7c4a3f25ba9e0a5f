#pragma once
// Charts for people: VTK's 2-D charts drawn off screen to PNG, with or
// without an X server (vtkLightFieldOffscreenWindow::NewRenderWindow).
#include <filesystem>

class vtkContextItem;

namespace vlf::cli {

class VtkMessages;

// `chart` (any 2-D context item) on white, width x height pixels, as an RGB
// PNG written atomically; VTK's errors as InputError naming the file.
void writeChartPng(vtkContextItem* chart, int width, int height, const std::filesystem::path& path,
                   VtkMessages& messages);

} // namespace vlf::cli
