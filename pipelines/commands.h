#pragma once
// The vlf command line: each subcommand lives in its own command_*.cpp and is
// registered in vlf_main.cpp. Helpers here are the options several share.
#include "render/camera.h"
#include "field/light_field.h"
#include "geometry/scene.h"

#include <CLI/CLI.hpp>
#include <glm/glm.hpp>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace vlf::cli {

void addBuildCommand(CLI::App& app);
void addDemoCommand(CLI::App& app);
void addRenderCommand(CLI::App& app);
void addViewCommand(CLI::App& app);
void addInspectCommand(CLI::App& app);
void addPythonCommand(CLI::App& app);
// paraview, pvpython, pvbatch: ParaView with vlf's plugin (command_paraview.cpp).
void addParaViewCommands(CLI::App& app);
void addReferenceCommand(CLI::App& app);
void addBenchCommand(CLI::App& app);
// test and fuzz: handed to the ./vlf script.
void addScriptCommands(CLI::App& app);

// Field quality: a preset, optionally overridden value by value.
struct FieldOptions {
  std::string quality = "default";
  std::optional<std::size_t> directions;
  std::optional<int> resolution;
  std::optional<double> elementSize, tolerance;
  std::optional<std::string> maxMemory;

  void add(CLI::App& command);
  FieldParameters resolve(const Scene& scene) const;
  BuildOptions buildOptions() const;
};

// The camera of `vlf render`, `vlf view` and `vlf reference` (render/camera.h):
// each of eye, at, up and fov from its option, else from the --camera file,
// else framed from the scene's bounds (render/framing.h).
struct CameraOptions {
  std::optional<std::string> eye, at, up;
  std::optional<double> fov;
  std::string file, size;
  void add(CLI::App& command, const std::string& defaultSize);
  // InputError naming the option or the file for a bad value.
  Camera resolve(const Scene& scene) const;
};

// The --camera file: {"eye": [x, y, z], "at": [x, y, z], "up": [x, y, z], "fov": degrees},
// lengths in scene units.
nlohmann::json cameraJson(const Camera& camera);

// The --size of every command: "N" (N x N) or "WIDTHxHEIGHT", each side
// 1..32768 pixels; InputError naming --size otherwise.
std::pair<int, int> parseSize(const std::string& text);

// [x, y, z] in a JSON file; InputError naming `where` otherwise.
glm::dvec3 readTriple(const nlohmann::json& value, const std::string& where);

// "x,y,z" given to `option`; InputError naming the option otherwise.
glm::dvec3 parseVector(const std::string& option, const std::string& text);
// "64M", "2G", "1.5GB", "123456": bytes.
std::uint64_t parseBytes(const std::string& option, const std::string& text);

// Makes the output folder `folder` given to `option` (and its parents) if
// missing; InputError naming the option when it cannot.
void createOutputFolder(const std::string& option, const std::filesystem::path& folder);

// The flag that sets the core's parameter `parameter` (ParameterError):
// "--resolution" for "resolution"; the parameter's own name when no flag sets it.
std::string flagOf(const std::string& parameter);

// For the commands that hand over to another program (python, pvpython, ...):
// puts `first` in front of the search path in environment variable `name`;
// sets VLF_EXECUTABLE to this vlf, for the scripts to run its commands; the
// first argument, when it names a script file (InputError naming it, or
// `command`'s usage when there is none); replaces this process with
// arguments[0] (InputError when it cannot).
void prependPath(const char* name, const std::string& first);
void setExecutableVariable();
const std::string& scriptArgument(const std::vector<std::string>& arguments, const std::string& command);
[[noreturn]] void execProgram(std::vector<std::string> arguments);

// Limits TBB to `threads` for the rest of the process (0: all cores).
void limitThreads(int threads);

} // namespace vlf::cli
