#pragma once
// Pictures for people: a window's frame and VTK's 2-D charts as PNG, drawn
// off screen with or without an X server
// (vtkLightFieldOffscreenWindow::NewRenderWindow).
#include <filesystem>

class vtkContextItem;
class vtkRenderWindow;

namespace vlf::cli {

class VtkMessages;

// The window's current frame as an RGB PNG, written atomically.
void writeWindowPng(vtkRenderWindow* window, const std::filesystem::path& path, VtkMessages& messages);

// `chart` (any 2-D context item) on white, width x height pixels, as an RGB
// PNG written atomically; VTK's errors as InputError naming the file.
void writeChartPng(vtkContextItem* chart, int width, int height, const std::filesystem::path& path,
                   VtkMessages& messages);

} // namespace vlf::cli
