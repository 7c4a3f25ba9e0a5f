#include "scene_vtk.h"

#include "io/atomic_file.h"
#include "util/error.h"
#include "geometry/obj_loader.h"
#include "vtkVLFSceneFile.h"

#include <vtkAlgorithm.h>
#include <vtkLogger.h>
#include <vtkObjectFactory.h>
#include <vtkOutputWindow.h>
#include <vtkSmartPointer.h>

#include <cctype>
#include <iostream>

namespace vlf::cli {

namespace {

// "ERROR: In file, line N\nvtkClass (0x...): message\n\n": the message.
std::string messageOf(const char* text) {
  std::string message = text ? text : "";
  const std::size_t start = message.find("): ");
  if (start != std::string::npos) message.erase(0, start + 3);
  while (!message.empty() && std::isspace(static_cast<unsigned char>(message.back()))) message.pop_back();
  return message;
}

class CollectingOutputWindow : public vtkOutputWindow {
public:
  static CollectingOutputWindow* New();
  vtkTypeMacro(CollectingOutputWindow, vtkOutputWindow);

  void DisplayErrorText(const char* text) override {
    if (firstError.empty()) firstError = messageOf(text);
  }
  void DisplayWarningText(const char* text) override { std::cerr << "vlf: warning: " << messageOf(text) << "\n"; }
  void DisplayGenericWarningText(const char* text) override { DisplayWarningText(text); }
  void DisplayDebugText(const char*) override {}
  void DisplayText(const char* text) override { std::cerr << text; }

  std::string firstError;

protected:
  CollectingOutputWindow() = default;
};
vtkStandardNewMacro(CollectingOutputWindow);

} // namespace

struct VtkMessages::Window {
  vtkSmartPointer<CollectingOutputWindow> collector = vtkSmartPointer<CollectingOutputWindow>::New();
  vtkSmartPointer<vtkOutputWindow> previous;
};

VtkMessages::VtkMessages() : window_(std::make_unique<Window>()) {
  window_->previous = vtkOutputWindow::GetInstance();
  vtkOutputWindow::SetInstance(window_->collector);
  vtkLogger::SetStderrVerbosity(vtkLogger::VERBOSITY_OFF);
}

VtkMessages::~VtkMessages() {
  vtkOutputWindow::SetInstance(window_->previous);
}

void VtkMessages::check(const std::string& what) {
  std::string error;
  std::swap(error, window_->collector->firstError);
  if (!error.empty()) throw InputError(what.empty() ? error : what + ": " + error);
}

void update(vtkAlgorithm* algorithm, VtkMessages& messages, const std::string& what) {
  algorithm->Update();
  messages.check(what);
}

void writeAtomically(const std::filesystem::path& path, VtkMessages& messages,
                     const std::function<bool(const char* fileName)>& write) {
  AtomicFile file(path);
  const bool written = write(file.temporary().c_str());
  messages.check("cannot write " + path.string());
  if (!written) throw InputError("cannot write " + path.string());
  file.commit();
}

Scene loadSceneFile(const std::string& path) {
  VtkMessages messages;
  LoadReport report;
  // Files that read in well under a second show no progress.
  constexpr std::uintmax_t progressFrom = 16 << 20;
  std::error_code unknown;
  const std::uintmax_t bytes = std::filesystem::file_size(path, unknown);
  Scene scene = readSceneFile(path, true, &report, unknown || bytes < progressFrom);
  for (const std::string& warning : report.warnings) std::cerr << "vlf: warning: " << warning << "\n";
  return scene;
}

} // namespace vlf::cli
