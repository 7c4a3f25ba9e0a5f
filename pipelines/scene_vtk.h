#pragma once
// VTK for the commands: scene files through VTK, and what `vlf view` and
// `vlf inspect` share: VTK's messages turned into vlf's, and atomic writes
// through VTK writers.
#include "geometry/scene.h"

#include <filesystem>
#include <functional>
#include <memory>
#include <string>

class vtkAlgorithm;

namespace vlf::cli {

// The static scene in `path`: .vtp through VTK, anything else as OBJ (+MTL).
// InputError naming the file and the problem; warnings go to stderr, and
// progress for an OBJ of 16 MB or more.
Scene loadSceneFile(const std::string& path);

// While it lives, VTK's errors and warnings come here instead of being
// printed with source lines and object addresses: warnings go to stderr as
// "vlf: warning: ...", errors are kept for check(). VTK's own log is silenced
// on stderr for the rest of the process. Nests: each restores the previous.
class VtkMessages {
public:
  VtkMessages();
  ~VtkMessages();
  VtkMessages(const VtkMessages&) = delete;
  VtkMessages& operator=(const VtkMessages&) = delete;

  // InputError "<what>: <first error>" (or the error alone when `what` is
  // empty: vlf's filters name their inputs) when VTK reported an error since
  // the last check.
  void check(const std::string& what);

private:
  struct Window;
  std::unique_ptr<Window> window_;
};

// algorithm->Update(), then messages.check(what).
void update(vtkAlgorithm* algorithm, VtkMessages& messages, const std::string& what);

// Writes `path` through a temporary file beside it that is renamed over the
// target only when complete (vlf::AtomicFile): `write` points a VTK writer
// at the file name it is given and writes, returning whether it succeeded.
void writeAtomically(const std::filesystem::path& path, VtkMessages& messages,
                     const std::function<bool(const char* fileName)>& write);

} // namespace vlf::cli
