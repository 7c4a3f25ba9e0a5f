#include "vtkVLFSceneFile.h"

#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkVLFSceneConversion.h"
#include "vtkXMLPolyDataReader.h"

#include "util/error.h"

#include <sys/resource.h>
#include <sys/wait.h>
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
#if VLF_UNDER_SANITIZER
#include <sanitizer/common_interface_defs.h>
#endif

#include <cmath>
#include <csignal>
#include <cstring>
#include <stdexcept>
#include <string>
#include <vector>

#include <algorithm>
#include <cctype>
#include <fstream>
#include <iterator>
#include <optional>
#include <set>
#include <string_view>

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

// The text of a VTK error message after "ClassName (0x...): ".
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

Scene readVtp(const std::filesystem::path& path, bool requireEmitter, LoadReport* report)
{
  const std::string name = path.string();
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
  vtkNew<vtkXMLPolyDataReader> reader;
  if (!reader->CanReadFile(name.c_str()))
  {
    throw InputError(name + ": not a VTK XML PolyData file");
  }
  checkArrayTypes(path, name);
  // Errors are collected rather than printed: the first becomes the message.
  std::string firstError;
  vtkNew<vtkCallbackCommand> onError;
  onError->SetClientData(&firstError);
  onError->SetCallback(
    [](vtkObject*, unsigned long, void* clientData, void* callData)
    {
      auto* first = static_cast<std::string*>(clientData);
      if (first->empty())
      {
        *first = messageOf(static_cast<const char*>(callData));
      }
    });
  reader->AddObserver(vtkCommand::ErrorEvent, onError);
  reader->SetFileName(name.c_str());
  reader->Update();
  if (!firstError.empty() || reader->GetErrorCode() != 0)
  {
    throw InputError(name + ": cannot read the VTK XML PolyData" + (firstError.empty() ? "" : ": " + firstError));
  }
  return sceneFromPolyData(reader->GetOutput(), name, requireEmitter, report);
}

// The scene and report as bytes, for the way back from the child process.
class Bytes
{
public:
  void put(const void* data, std::size_t size) { text_.append(static_cast<const char*>(data), size); }
  template <typename T>
  void put(const T& value)
  {
    put(&value, sizeof value);
  }
  void put(const std::string& value)
  {
    put(std::uint64_t(value.size()));
    put(value.data(), value.size());
  }
  template <typename T>
  void putVector(const std::vector<T>& values)
  {
    put(std::uint64_t(values.size()));
    put(values.data(), values.size() * sizeof(T));
  }
  const std::string& text() const { return text_; }

private:
  std::string text_;
};

class Reader
{
public:
  explicit Reader(std::string_view text)
    : text_(text)
  {
  }
  void get(void* data, std::size_t size)
  {
    if (size > text_.size() - at_)
    {
      throw std::runtime_error("truncated scene from the reading process");
    }
    std::memcpy(data, text_.data() + at_, size);
    at_ += size;
  }
  template <typename T>
  T get()
  {
    T value;
    get(&value, sizeof value);
    return value;
  }
  std::string getString()
  {
    const auto size = get<std::uint64_t>();
    if (size > text_.size() - at_)
    {
      throw std::runtime_error("truncated scene from the reading process");
    }
    std::string value(text_.substr(at_, size));
    at_ += size;
    return value;
  }
  template <typename T>
  std::vector<T> getVector()
  {
    const auto count = get<std::uint64_t>();
    if (count > (text_.size() - at_) / sizeof(T))
    {
      throw std::runtime_error("truncated scene from the reading process");
    }
    std::vector<T> values(count);
    get(values.data(), count * sizeof(T));
    return values;
  }

private:
  std::string_view text_;
  std::size_t at_ = 0;
};

std::string encode(const Scene& scene, const LoadReport& report)
{
  Bytes bytes;
  bytes.put('S');
  bytes.putVector(scene.positions);
  bytes.putVector(scene.triangles);
  bytes.putVector(scene.triangleMaterial);
  bytes.put(std::uint64_t(scene.materials.size()));
  for (const Material& m : scene.materials)
  {
    bytes.put(m.name);
    bytes.put(m.reflectance);
    bytes.put(m.emission);
  }
  bytes.put(std::uint64_t(report.droppedDegenerate));
  bytes.put(std::uint64_t(report.warnings.size()));
  for (const std::string& warning : report.warnings)
  {
    bytes.put(warning);
  }
  return bytes.text();
}

Scene decode(std::string_view text, LoadReport* report)
{
  Reader in(text.substr(1));
  Scene scene;
  scene.positions = in.getVector<glm::dvec3>();
  scene.triangles = in.getVector<glm::uvec3>();
  scene.triangleMaterial = in.getVector<std::uint32_t>();
  scene.materials.resize(in.get<std::uint64_t>());
  for (Material& m : scene.materials)
  {
    m.name = in.getString();
    m.reflectance = in.get<glm::dvec3>();
    m.emission = in.get<glm::dvec3>();
  }
  LoadReport read;
  read.droppedDegenerate = in.get<std::uint64_t>();
  read.warnings.resize(in.get<std::uint64_t>());
  for (std::string& warning : read.warnings)
  {
    warning = in.getString();
  }
  if (report)
  {
    *report = std::move(read);
  }
  return scene;
}

#if !VLF_UNDER_SANITIZER
// The address space the process already has (libraries, VTK's, the parent's
// heap): the child's cap comes on top of it.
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

// The child's side: read, send the scene or the message, and leave without
// running the parent's exit handlers. A crash kills the child alone: its
// signals go to their default action, and a sanitizer's report does not call
// back into a fuzzer that forked it.
[[noreturn]] void readInChild(int out, const std::filesystem::path& path, bool requireEmitter)
{
  for (const int signal : { SIGSEGV, SIGBUS, SIGABRT, SIGFPE, SIGILL })
  {
    std::signal(signal, SIG_DFL);
  }
#if VLF_UNDER_SANITIZER
  __sanitizer_set_death_callback(nullptr);
#else
  // Without a sanitizer (which reserves address space of its own), the
  // child's memory is capped: a scene's arrays take a few times the file's
  // bytes (compressed data more), so 256 times the file, at least 2 GiB and
  // at most the machine's memory, refuses the sizes a crafted header claims
  // before VTK spends minutes filling them.
  std::error_code error;
  const double fileBytes = double(std::filesystem::file_size(path, error));
  const double machine = double(sysconf(_SC_PHYS_PAGES)) * double(sysconf(_SC_PAGE_SIZE));
  const double cap = std::min(machine > 0.0 ? machine : INFINITY, std::max(2.0 * (1 << 30), 256.0 * fileBytes));
  const auto bytes = rlim_t(cap) + baselineAddressSpace();
  const rlimit limit{ bytes, bytes };
  setrlimit(RLIMIT_AS, &limit);
#endif
  std::string message;
  try
  {
    LoadReport report;
    const Scene scene = readVtp(path, requireEmitter, &report);
    message = encode(scene, report);
  }
  catch (const InputError& e)
  {
    message = std::string("E") + e.what();
  }
  catch (const std::bad_alloc&)
  {
    message = "E" + path.string() + ": asks for more memory than a scene file of its size can need; it is damaged or not a scene";
  }
  catch (const std::exception& e)
  {
    message = "E" + path.string() + ": cannot read the VTK XML PolyData: " + e.what();
  }
  for (std::size_t at = 0; at < message.size();)
  {
    const ssize_t written = write(out, message.data() + at, message.size() - at);
    if (written <= 0)
    {
      _exit(3);
    }
    at += std::size_t(written);
  }
  _exit(0);
}

// VTK 9.1's XML reader overruns buffers and allocates without bound on
// crafted files (tests/fuzz/README.md), which vlf cannot fix: it reads in a
// child process that sends the scene back through a pipe, so that a crash
// costs the child and the user gets an error naming the file.
Scene readVtpIsolated(const std::filesystem::path& path, bool requireEmitter, LoadReport* report)
{
  int channel[2];
  if (pipe(channel) != 0)
  {
    throw std::runtime_error(std::string("pipe: ") + std::strerror(errno));
  }
  const pid_t child = fork();
  if (child < 0)
  {
    close(channel[0]);
    close(channel[1]);
    throw std::runtime_error(std::string("fork: ") + std::strerror(errno));
  }
  if (child == 0)
  {
    close(channel[0]);
    readInChild(channel[1], path, requireEmitter);
  }
  close(channel[1]);
  std::string message;
  char buffer[1 << 16];
  for (ssize_t got; (got = read(channel[0], buffer, sizeof buffer)) != 0;)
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
  close(channel[0]);
  int status = 0;
  while (waitpid(child, &status, 0) < 0 && errno == EINTR)
  {
  }
  const std::string name = path.string();
  if (WIFSIGNALED(status))
  {
    throw InputError(name + ": VTK's XML reader crashed on it (" + strsignal(WTERMSIG(status)) +
      "): the file is damaged or not VTK PolyData");
  }
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0 || message.empty())
  {
    throw InputError(name + ": VTK's XML reader failed on it: the file is damaged or not VTK PolyData");
  }
  if (message[0] == 'E')
  {
    throw InputError(message.substr(1));
  }
  return decode(message, report);
}

} // namespace

Scene readSceneFile(const std::filesystem::path& path, bool requireEmitter, LoadReport* report)
{
  if (hasVtpExtension(path))
  {
    return readVtpIsolated(path, requireEmitter, report);
  }
  return loadObj(path, requireEmitter, report);
}

} // namespace vlf
