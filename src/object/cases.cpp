#include "object/cases.h"

#include "geometry/embree_scene.h"
#include "geometry/obj_loader.h"
#include "geometry/shapes.h"
#include "render/field_shading.h"
#include "util/error.h"

#include <nlohmann/json.hpp>

#include <fstream>

namespace vlf {

namespace {
glm::dvec3 vector3(const nlohmann::json& value) {
  if (!value.is_array() || value.size() != 3) throw std::invalid_argument("expected [x, y, z]");
  return {value[0].get<double>(), value[1].get<double>(), value[2].get<double>()};
}
} // namespace

namespace {
LightField quietDefaultBuild(const Scene& scene) {
  BuildOptions quiet;
  quiet.quiet = true;
  return buildLightField(scene, FieldParameters::preset(Quality::Default, scene), quiet);
}
RenderOptions measuredOptions() {
  RenderOptions options;
  options.samplesPerPixel = 16;
  options.quiet = true;
  return options;
}
} // namespace

PreparedCase::PreparedCase(const ObjectCase& c)
    : scene(loadObj(c.scene, true)), field(quietDefaultBuild(scene)), object(c.object()), options(measuredOptions()),
      without(render(scene, EmbreeScene(scene), FieldShading(scene, field), c.camera, options)) {}

DeltaError PreparedCase::delta(const ReferenceImage& truthWith, const ReferenceImage& truthWithout,
                               const Image& with) const {
  return deltaError(truthWith.radiance, truthWithout.radiance, truthWith.variance, truthWithout.variance, with,
                    without);
}

DynamicObject ObjectCase::object() const {
  return DynamicObject(*builtinShape(shape), shape, transform, colour);
}

std::vector<ObjectCase> loadObjectCases(const std::filesystem::path& file, int width, int height) {
  std::vector<ObjectCase> cases;
  std::ifstream in(file);
  if (!in) throw InputError(file.string() + ": cannot be read");
  nlohmann::json document;
  try {
    document = nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    throw InputError(file.string() + ": not JSON (" + e.what() + ")");
  }
  for (const nlohmann::json& entry : document.value("cases", nlohmann::json::array())) {
    const std::string name = entry.value("name", "?");
    try {
      ObjectCase c;
      c.name = name;
      c.description = entry.value("what", "");
      c.scene = file.parent_path() / entry.at("scene").get<std::string>();
      const nlohmann::json& camera = entry.at("camera");
      if (camera.is_string() && camera.get<std::string>() == "cornell") {
        c.camera = cornellBoxCamera(width, height);
      } else {
        c.camera.eye = vector3(camera.at("eye"));
        c.camera.at = vector3(camera.at("at"));
        c.camera.up = vector3(camera.at("up"));
        c.camera.fovDegrees = camera.at("fov").get<double>();
        c.camera.width = width;
        c.camera.height = height;
      }
      c.shape = entry.at("object").get<std::string>();
      if (!builtinShape(c.shape)) throw std::invalid_argument("object " + c.shape + " is not a built-in shape");
      c.transform.scale = entry.at("scale").get<double>();
      c.transform.translation = vector3(entry.at("translate"));
      if (entry.contains("colour")) c.colour = vector3(entry["colour"]);
      cases.push_back(c);
    } catch (const std::exception& e) {
      throw InputError(file.string() + ": case " + name + ": " + e.what());
    }
  }
  if (cases.empty()) throw InputError(file.string() + ": no cases");
  return cases;
}

} // namespace vlf
