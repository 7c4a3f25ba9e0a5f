#include "vtkVLFSceneFile.h"

#include "io/scene_bytes.h"
#include "util/child_process.h"
#include "util/error.h"

#include <dlfcn.h>
#include <fcntl.h>
#include <link.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <string>
#include <vector>

namespace vlf
{
namespace
{

bool hasVtpExtension(const std::filesystem::path& path)
{
  std::string extension = path.extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(),
    [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return extension == ".vtp";
}

// vlf-read-vtp lives in libexec/ beside the folder of the code that runs it:
// build/lib/ for the shared library (the vlf command, the VTK tests, Python)
// or build/bin/ for the executables this file is compiled into (the .vtp
// fuzz target and its tests). That code's own file comes from the loader
// (an empty name is the main executable).
std::filesystem::path readerHelperPath()
{
  Dl_info symbol;
  link_map* object = nullptr;
  if (dladdr1(reinterpret_cast<void*>(&readerHelperPath), &symbol, reinterpret_cast<void**>(&object),
        RTLD_DL_LINKMAP) == 0 ||
    object == nullptr)
  {
    throw std::runtime_error("cannot find vlf's .vtp reader: the loader does not know where vlf's code is");
  }
  const std::filesystem::path file = object->l_name[0] != '\0' ? object->l_name : "/proc/self/exe";
  return std::filesystem::canonical(file).parent_path().parent_path() / "libexec" / "vlf-read-vtp";
}

std::string readAll(int in)
{
  std::string message;
  char buffer[1 << 16];
  for (ssize_t got; (got = read(in, buffer, sizeof buffer)) != 0;)
  {
    if (got < 0 && errno == EINTR)
    {
      continue;
    }
    if (got < 0)
    {
      break;
    }
    message.append(buffer, std::size_t(got));
  }
  return message;
}

// Debian's VTK 9.1 XML reader overruns buffers and allocates without bound
// on crafted files (tests/fuzz/README.md), which vlf cannot fix: a process of
// its own (vlf-read-vtp) reads the file with its memory capped and sends the
// scene back through a pipe, so that a crash costs that process and the user
// gets an error naming the file. A process started afresh rather than a
// fork(): the caller has threads (TBB's), and a forked copy of a threaded
// process may not take a lock another thread held.
Scene readVtpIsolated(const std::filesystem::path& path, bool requireEmitter, LoadReport* report)
{
  const std::filesystem::path helper = readerHelperPath();
  int channel[2];
  if (pipe2(channel, O_CLOEXEC) != 0)
  {
    throw std::runtime_error(std::string("pipe: ") + std::strerror(errno));
  }
  const std::string name = path.string();
  std::vector<std::string> arguments = { helper.string(), name };
  if (requireEmitter)
  {
    arguments.push_back("--require-emitter");
  }
  pid_t child = -1;
  try
  {
    // Every signal at its default and none blocked, whatever the calling
    // thread had.
    child = startChild(arguments, { .out = channel[1], .defaultSignals = true });
  }
  catch (const std::runtime_error& error)
  {
    close(channel[0]);
    close(channel[1]);
    throw std::runtime_error(name + ": cannot read .vtp scenes: " + error.what());
  }
  close(channel[1]);
  const std::string message = readAll(channel[0]);
  close(channel[0]);
  const ChildExit exit = waitForChild(child);
  if (!exit.exited)
  {
    throw InputError(name + ": VTK's XML reader crashed on it (" + strsignal(exit.signal) +
      "): the file is damaged or not VTK PolyData");
  }
  if (exit.status != 0 || message.empty() || (message[0] != 'E' && message[0] != 'S'))
  {
    throw InputError(name + ": VTK's XML reader failed on it: the file is damaged or not VTK PolyData");
  }
  if (message[0] == 'E')
  {
    throw InputError(message.substr(1));
  }
  return sceneFromBytes(std::string_view(message).substr(1), report);
}

} // namespace

Scene readSceneFile(const std::filesystem::path& path, bool requireEmitter, LoadReport* report, bool quiet)
{
  if (hasVtpExtension(path))
  {
    return readVtpIsolated(path, requireEmitter, report);
  }
  return loadObj(path, requireEmitter, report, quiet);
}

} // namespace vlf
