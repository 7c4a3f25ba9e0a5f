// vlf-read-vtp FILE [--require-emitter]: reads one .vtp scene for
// readSceneFile (vtkVLFSceneFile.cxx), which runs it as a process of its own
// because Debian's VTK 9.1 XML reader overruns buffers and allocates without
// bound on crafted files (tests/fuzz/README.md). It writes to its standard
// output 'S' and the scene (io/scene_bytes.h), or 'E' and the error naming
// the file; a crash is its own and becomes the caller's error.
#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkLogger.h"
#include "vtkNew.h"
#include "vtkOutputWindow.h"
#include "vtkPolyData.h"
#include "vtkVLFSceneConversion.h"
#include "vtkXMLPolyDataReader.h"

#include "io/scene_bytes.h"
#include "util/error.h"

#include <sys/resource.h>
#include <unistd.h>

#if defined(__SANITIZE_ADDRESS__)
#define VLF_UNDER_SANITIZER 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define VLF_UNDER_SANITIZER 1
#endif
#endif
#ifndef VLF_UNDER_SANITIZER
#define VLF_UNDER_SANITIZER 0
#endif

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <vector>

namespace vlf
{
namespace
{

// The text of a VTK message after "ClassName (0x...): ".
std::string messageOf(const char* text)
{
  std::string message = text ? text : "";
  const std::size_t start = message.find("): ");
  if (start != std::string::npos)
  {
    message.erase(0, start + 3);
  }
  while (!message.empty() && std::isspace(static_cast<unsigned char>(message.back())))
  {
    message.pop_back();
  }
  return message;
}

// The value of attribute `name` in an element's start tag; nullopt when absent.
std::optional<std::string_view> attribute(std::string_view tag, std::string_view name)
{
  for (std::size_t at = tag.find(name); at != std::string_view::npos; at = tag.find(name, at + 1))
  {
    const std::size_t quote = at + name.size() + 1;
    if (!std::isspace(static_cast<unsigned char>(tag[at - 1])) || quote >= tag.size() ||
      tag[at + name.size()] != '=' || (tag[quote] != '"' && tag[quote] != '\''))
    {
      continue;
    }
    const std::size_t end = tag.find(tag[quote], quote + 1);
    return tag.substr(quote + 1, end == std::string_view::npos ? std::string_view::npos : end - quote - 1);
  }
  return std::nullopt;
}

// VTK 9.1's XML reader dereferences a null array when the type of a field
// data array is not one it knows (found by fuzzing), so every array's type
// is checked first, in the XML before any appended data.
void checkArrayTypes(const std::filesystem::path& path, const std::string& name)
{
  std::ifstream in(path, std::ios::binary);
  const std::string text{ std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>() };
  const std::string_view xml = std::string_view(text).substr(0, text.find("<AppendedData"));
  static const std::set<std::string_view> known = { "Int8", "UInt8", "Int16", "UInt16", "Int32", "UInt32", "Int64",
    "UInt64", "Float32", "Float64", "String" };
  for (const std::string_view element : { "<DataArray", "<Array" })
  {
    for (std::size_t at = xml.find(element); at != std::string_view::npos; at = xml.find(element, at + 1))
    {
      const std::string_view tag = xml.substr(at, xml.find('>', at) - at);
      const std::optional<std::string_view> type = attribute(tag, "type");
      if (!type || !known.count(*type))
      {
        throw InputError(name + ": an array has " + (type ? "type '" + std::string(*type) + "'" : "no type") +
          ", not one of VTK's (Int8 to UInt64, Float32, Float64, String)");
      }
    }
  }
}

void checkReadable(const std::filesystem::path& path, const std::string& name)
{
  std::error_code error;
  if (!std::filesystem::exists(path, error))
  {
    throw InputError(name + ": no such file");
  }
  if (std::filesystem::is_directory(path, error))
  {
    throw InputError(name + ": is a directory, not a scene file");
  }
  if (!std::ifstream(path))
  {
    throw InputError(name + ": cannot open the file for reading");
  }
}

// The reader's errors and warnings, kept rather than printed: the first
// error becomes the message, the warnings go back with the scene's report.
struct ReaderMessages
{
  std::string firstError;
  std::vector<std::string> warnings;
};

void observeMessages(vtkXMLPolyDataReader* reader, ReaderMessages& messages, vtkCallbackCommand* onMessage)
{
  onMessage->SetClientData(&messages);
  onMessage->SetCallback(
    [](vtkObject*, unsigned long event, void* clientData, void* callData)
    {
      auto* kept = static_cast<ReaderMessages*>(clientData);
      const std::string text = messageOf(static_cast<const char*>(callData));
      if (event == vtkCommand::WarningEvent)
      {
        kept->warnings.push_back(text);
      }
      else if (kept->firstError.empty())
      {
        kept->firstError = text;
      }
    });
  reader->AddObserver(vtkCommand::ErrorEvent, onMessage);
  reader->AddObserver(vtkCommand::WarningEvent, onMessage);
}

Scene readVtp(const std::filesystem::path& path, bool requireEmitter, LoadReport& report)
{
  const std::string name = path.string();
  checkReadable(path, name);
  vtkNew<vtkXMLPolyDataReader> reader;
  if (!reader->CanReadFile(name.c_str()))
  {
    throw InputError(name + ": not a VTK XML PolyData file");
  }
  checkArrayTypes(path, name);
  ReaderMessages messages;
  vtkNew<vtkCallbackCommand> onMessage;
  observeMessages(reader, messages, onMessage);
  reader->SetFileName(name.c_str());
  reader->Update();
  if (!messages.firstError.empty() || reader->GetErrorCode() != 0)
  {
    throw InputError(
      name + ": cannot read the VTK XML PolyData" + (messages.firstError.empty() ? "" : ": " + messages.firstError));
  }
  Scene scene = sceneFromPolyData(reader->GetOutput(), name, requireEmitter, &report);
  report.warnings.insert(report.warnings.begin(), messages.warnings.begin(), messages.warnings.end());
  return scene;
}

#if !VLF_UNDER_SANITIZER
// The address space the process already has (its libraries, VTK's): the cap
// comes on top of it.
rlim_t baselineAddressSpace()
{
  std::ifstream status("/proc/self/status");
  for (std::string line; std::getline(status, line);)
  {
    if (line.rfind("VmSize:", 0) == 0)
    {
      return rlim_t(std::stoull(line.substr(7))) * 1024;
    }
  }
  return 0;
}
#endif

#if VLF_UNDER_SANITIZER
// A sanitizer's shadow memory reserves terabytes of address space, so the
// cap below cannot be set: ASan refuses any one allocation over 2 GiB
// instead, the size a crafted header asks for (malloc returns null, which
// becomes an error naming the file; new aborts the helper, which the caller
// reports as the reader failing), where it would otherwise fill it for
// minutes.
extern "C" const char* __asan_default_options()
{
  return "max_allocation_size_mb=2048:allocator_may_return_null=1";
}
#endif

// Without a sanitizer (which reserves address space of its own), the memory
// is capped: a scene's arrays take a few times the file's bytes (compressed
// data more), so 256 times the file, at least 2 GiB and at most the
// machine's memory, refuses the sizes a crafted header claims before VTK
// spends minutes filling them.
void capAddressSpace([[maybe_unused]] const std::filesystem::path& path)
{
#if !VLF_UNDER_SANITIZER
  std::error_code error;
  const double fileBytes = double(std::filesystem::file_size(path, error));
  const double machine = double(sysconf(_SC_PHYS_PAGES)) * double(sysconf(_SC_PAGE_SIZE));
  const double cap = std::min(machine > 0.0 ? machine : INFINITY, std::max(2.0 * (1 << 30), 256.0 * fileBytes));
  const auto bytes = rlim_t(cap) + baselineAddressSpace();
  const rlimit limit{ bytes, bytes };
  setrlimit(RLIMIT_AS, &limit);
#endif
}

// 'S' and the scene, or 'E' and the message naming the file.
std::string readAsMessage(const std::filesystem::path& path, bool requireEmitter)
{
  try
  {
    LoadReport report;
    const Scene scene = readVtp(path, requireEmitter, report);
    return 'S' + sceneToBytes(scene, report);
  }
  catch (const InputError& e)
  {
    return std::string("E") + e.what();
  }
  catch (const std::bad_alloc&)
  {
    return "E" + path.string() +
      ": asks for more memory than a scene file of its size can need; it is damaged or not a scene";
  }
  catch (const std::exception& e)
  {
    return "E" + path.string() + ": cannot read the VTK XML PolyData: " + e.what();
  }
}

bool writeAll(int out, const std::string& message)
{
  for (std::size_t at = 0; at < message.size();)
  {
    const ssize_t written = write(out, message.data() + at, message.size() - at);
    if (written < 0 && errno == EINTR)
    {
      continue;
    }
    if (written <= 0)
    {
      return false;
    }
    at += std::size_t(written);
  }
  return true;
}

} // namespace
} // namespace vlf

int main(int argc, char** argv)
{
  const bool requireEmitter = argc == 3 && std::strcmp(argv[2], "--require-emitter") == 0;
  if (argc != 2 && !requireEmitter)
  {
    std::cerr << "usage: vlf-read-vtp FILE [--require-emitter] (run by vlf to read a .vtp scene)\n";
    return 64;
  }
  // The message goes to the pipe on standard output alone: anything VTK
  // prints there goes to standard error instead.
  const int out = dup(STDOUT_FILENO);
  dup2(STDERR_FILENO, STDOUT_FILENO);
  vtkOutputWindow::GetInstance()->SetDisplayModeToNever();
  vtkLogger::SetStderrVerbosity(vtkLogger::VERBOSITY_OFF);
  vlf::capAddressSpace(argv[1]);
  const bool sent = vlf::writeAll(out, vlf::readAsMessage(argv[1], requireEmitter));
  // Straight out, without exit handlers: VTK's reader leaks on its error
  // paths, and a leak check at exit (the sanitizer builds) would turn the
  // message just sent into a failure.
  _exit(sent ? 0 : 3);
}
