#include "commands.h"

#include "util/error.h"

#include <tbb/global_control.h>

#include <cctype>
#include <cmath>
#include <memory>

namespace vlf::cli {

void FieldOptions::add(CLI::App& command) {
  command.add_option("--quality", quality, "Preset: draft, default or high")->capture_default_str();
  command.add_option("--directions", directions, "Number of directions (rounded to a HEALPix count 12 nside^2)");
  command.add_option("--resolution", resolution, "Rays per side of each parallel subfield");
  command.add_option("--element-size", elementSize, "Surface element size, in scene units");
  command.add_option("--tolerance", tolerance, "Stop propagating when the residual power is below this fraction of the emitted");
  command.add_option("--max-memory", maxMemory, "Refuse to build a field estimated above this (e.g. 2G); default: available memory");
}

FieldParameters FieldOptions::resolve(const Scene& scene) const {
  FieldParameters p = FieldParameters::preset(parseQuality(quality), scene);
  if (directions) p.directions = *directions;
  if (resolution) p.resolution = *resolution;
  if (elementSize) p.elementSize = *elementSize;
  if (tolerance) p.tolerance = *tolerance;
  p.validate();
  return p;
}

BuildOptions FieldOptions::buildOptions() const {
  BuildOptions options;
  if (maxMemory) options.memoryLimit = parseBytes("--max-memory", *maxMemory);
  return options;
}

glm::dvec3 parseVector(const std::string& option, const std::string& text) {
  glm::dvec3 v;
  std::size_t start = 0;
  for (int i = 0; i < 3; ++i) {
    const std::size_t end = i < 2 ? text.find(',', start) : text.size();
    if (end == std::string::npos) throw InputError(option + " " + text + ": expected three numbers x,y,z");
    const std::string part = text.substr(start, end - start);
    char* stop = nullptr;
    v[i] = std::strtod(part.c_str(), &stop);
    if (part.empty() || *stop != '\0' || !std::isfinite(v[i]))
      throw InputError(option + " " + text + ": '" + part + "' is not a finite number");
    start = end + 1;
  }
  return v;
}

std::uint64_t parseBytes(const std::string& option, const std::string& text) {
  char* stop = nullptr;
  const double value = std::strtod(text.c_str(), &stop);
  std::string unit(stop);
  if (!unit.empty() && (unit.back() == 'B' || unit.back() == 'b')) unit.pop_back();
  double scale = 1.0;
  if (unit == "K" || unit == "k") scale = 1e3;
  else if (unit == "M" || unit == "m") scale = 1e6;
  else if (unit == "G" || unit == "g") scale = 1e9;
  else if (!unit.empty()) throw InputError(option + " " + text + ": unknown unit '" + unit + "' (use K, M or G)");
  if (stop == text.c_str() || !(value > 0.0) || !std::isfinite(value))
    throw InputError(option + " " + text + ": expected a positive size such as 512M or 2G");
  return std::uint64_t(value * scale);
}

void createOutputFolder(const std::string& option, const std::filesystem::path& folder) {
  std::error_code error;
  if (std::filesystem::exists(folder, error) && !std::filesystem::is_directory(folder, error))
    throw InputError(option + " " + folder.string() + ": is a file, not a folder");
  std::filesystem::create_directories(folder, error);
  if (error) throw InputError(option + " " + folder.string() + ": cannot create the folder (" + error.message() + ")");
}

void limitThreads(int threads) {
  static std::unique_ptr<tbb::global_control> control;
  if (threads < 0) throw InputError("--threads " + std::to_string(threads) + ": must be 0 (all cores) or more");
  if (threads > 0) control = std::make_unique<tbb::global_control>(tbb::global_control::max_allowed_parallelism, threads);
}

std::pair<int, int> parseSize(const std::string& text) {
  const auto fail = [&] {
    return InputError("--size " + text + ": expected N (square) or WIDTHxHEIGHT, each 1..32768 pixels");
  };
  const auto side = [&](const std::string& part) {
    char* stop = nullptr;
    const long value = std::strtol(part.c_str(), &stop, 10);
    if (part.empty() || !std::isdigit(static_cast<unsigned char>(part[0])) || *stop != '\0' || value < 1 ||
        value > 32768)
      throw fail();
    return int(value);
  };
  const std::size_t x = text.find_first_of("xX");
  if (x == std::string::npos) {
    const int n = side(text);
    return {n, n};
  }
  return {side(text.substr(0, x)), side(text.substr(x + 1))};
}

void CameraOptions::add(CLI::App& command) {
  command.add_option("--eye", eye, "Camera position x,y,z")->required();
  command.add_option("--at", at, "Point looked at x,y,z")->required();
  command.add_option("--up", up, "Up direction x,y,z")->capture_default_str();
  command.add_option("--fov", fov, "Vertical field of view, degrees")->capture_default_str();
  command.add_option("--size", size, "Image size WIDTHxHEIGHT in pixels")->required();
}

Camera CameraOptions::resolve() const {
  const auto [width, height] = parseSize(size);
  Camera camera;
  camera.eye = parseVector("--eye", eye);
  camera.at = parseVector("--at", at);
  camera.up = parseVector("--up", up);
  camera.fovDegrees = fov;
  camera.width = width;
  camera.height = height;
  camera.validate();
  return camera;
}

} // namespace vlf::cli
