#include "vtkVLFSceneFile.h"

#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkVLFSceneConversion.h"
#include "vtkXMLPolyDataReader.h"

#include "error.h"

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

} // namespace

Scene readSceneFile(const std::filesystem::path& path, bool requireEmitter, LoadReport* report)
{
  if (hasVtpExtension(path))
  {
    return readVtp(path, requireEmitter, report);
  }
  return loadObj(path, requireEmitter, report);
}

} // namespace vlf
