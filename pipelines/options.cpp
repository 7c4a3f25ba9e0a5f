#include "commands.h"

#include "render/framing.h"
#include "util/error.h"

#include <tbb/global_control.h>

#include <cctype>
#include <cmath>
#include <fstream>
#include <map>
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

std::string flagOf(const std::string& parameter) {
  static const std::map<std::string, std::string> flags = {
      {"quality", "--quality"},     {"directions", "--directions"},       {"resolution", "--resolution"},
      {"elementSize", "--element-size"}, {"tolerance", "--tolerance"},   {"samplesPerPixel", "--spp"},
      {"minBounces", "--min-bounces"}, {"eye", "--eye"},                  {"at", "--at"},
      {"up", "--up"},               {"fovDegrees", "--fov"},              {"width", "--size"},
      {"height", "--size"},         {"directSamples", "--direct-samples"}, {"maxIterations", "--max-iterations"},
      {"edgeSamplesPerPixel", "--edge-spp"}, {"lightSamples", "--light-samples"}, {"object", "--object"},
      {"scale", "--object-scale"},  {"rotationDegrees", "--object-rotate"}, {"translation", "--object-translate"},
      {"colour", "--object-color"}, {"sampleSpacing", "--object-sample-spacing"},
      {"shadingMode", "--object-shading"}, {"shadowMode", "--object-shadows"}};
  const auto flag = flags.find(parameter);
  return flag == flags.end() ? parameter : flag->second;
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

glm::dvec3 readTriple(const nlohmann::json& value, const std::string& where) {
  if (!value.is_array() || value.size() != 3) throw InputError(where + ": expected an array of three numbers");
  glm::dvec3 v;
  for (int i = 0; i < 3; ++i) {
    if (!value[i].is_number()) throw InputError(where + ": expected an array of three numbers");
    v[i] = value[i].get<double>();
    if (!std::isfinite(v[i])) throw InputError(where + ": not a finite number");
  }
  return v;
}

nlohmann::json cameraJson(const Camera& camera) {
  const auto triple = [](const glm::dvec3& v) { return nlohmann::json::array({v.x, v.y, v.z}); };
  return {{"eye", triple(camera.eye)}, {"at", triple(camera.at)}, {"up", triple(camera.up)}, {"fov", camera.fovDegrees}};
}

namespace {

// What a --camera file sets; InputError naming the file and the problem.
struct CameraFile {
  std::optional<glm::dvec3> eye, at, up;
  std::optional<double> fov;
};

CameraFile readCameraFile(const std::string& path) {
  const std::string where = "--camera " + path;
  std::ifstream in(path);
  if (!in) throw InputError(where + ": cannot be read");
  nlohmann::json document;
  try {
    document = nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    throw InputError(where + ": not JSON (" + e.what() + ")");
  }
  if (!document.is_object()) throw InputError(where + ": expected an object {\"eye\": [x, y, z], \"at\": ...}");
  CameraFile camera;
  for (const auto& [key, value] : document.items()) {
    if (key == "eye") camera.eye = readTriple(value, where + " eye");
    else if (key == "at") camera.at = readTriple(value, where + " at");
    else if (key == "up") camera.up = readTriple(value, where + " up");
    else if (key == "fov") {
      if (!value.is_number()) throw InputError(where + " fov: expected a number of degrees");
      camera.fov = value.get<double>();
    } else
      throw InputError(where + ": unknown key \"" + key + "\" (eye, at, up, fov)");
  }
  return camera;
}

} // namespace

void CameraOptions::add(CLI::App& command, const std::string& defaultSize) {
  size = defaultSize;
  command.add_option("--eye", eye, "Camera position x,y,z, in scene units (the Cornell box's are millimetres); "
                                   "default: framed from the scene's bounds (below)");
  command.add_option("--at", at, "Point looked at, x,y,z, in scene units; default: the centre of the scene's bounds");
  command.add_option("--up", up, "Up direction x,y,z; default: 0,1,0");
  command.add_option("--fov", fov, "Vertical field of view in degrees; default: 40, or wider from inside a room (below)");
  command.add_option("--camera", file,
                     "Camera file {\"eye\":[x,y,z],\"at\":[x,y,z],\"up\":[x,y,z],\"fov\":degrees} (all "
                     "optional; `vlf view --save-camera` writes one): what the options above leave out");
  command.add_option("--size", size, "Image size in pixels: N (square) or WIDTHxHEIGHT")->capture_default_str();
  command.footer(
      "Default camera, without --eye: y is up; the camera looks along the longer of the scene's x and z sides "
      "(towards +x or +z) at the centre of its bounds. It stands in front of the bounds, far enough for their near "
      "face to fill the view; if a surface hides the centre from there (a closed room's wall), it stands just "
      "inside that surface instead, and the view widens until the room's cross-section fills it (at most 120 "
      "degrees).\nUnits: lengths in scene units; radiance in the units of the scene's emitters (Ke, read as "
      "W sr^-1 m^-2).");
}

Camera CameraOptions::resolve(const Scene& scene) const {
  const auto [width, height] = parseSize(size);
  const CameraFile fromFile = file.empty() ? CameraFile{} : readCameraFile(file);
  const auto pick = [](const std::optional<std::string>& option, const char* name, const std::optional<glm::dvec3>& fallback) {
    return option ? std::optional<glm::dvec3>(parseVector(name, *option)) : fallback;
  };
  const std::optional<glm::dvec3> givenEye = pick(eye, "--eye", fromFile.eye), givenUp = pick(up, "--up", fromFile.up);
  const glm::dvec3 target = pick(at, "--at", fromFile.at).value_or(scene.bounds().centre());
  const std::optional<double> givenFov = fov ? fov : fromFile.fov;
  if (givenFov) checkFieldOfView(*givenFov); // before the framing uses it
  Camera camera;
  if (givenEye) {
    camera.eye = *givenEye;
    camera.at = target;
    camera.fovDegrees = givenFov.value_or(defaultFovDegrees);
    camera.width = width;
    camera.height = height;
  } else {
    camera = frameScene(scene, target, givenFov, width, height);
  }
  if (givenUp) camera.up = *givenUp;
  try {
    camera.validate();
  } catch (const ParameterError& e) {
    if (file.empty()) throw;
    throw InputError("--camera " + file + ": " + e.namedAs(flagOf(e.parameter())));
  }
  return camera;
}

} // namespace vlf::cli
