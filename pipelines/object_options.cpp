#include "object_options.h"

#include "commands.h"
#include "geometry/obj_loader.h"
#include "geometry/shapes.h"

#include <iostream>

namespace vlf::cli {

void ObjectOptions::add(CLI::App& command, bool withModes) {
  CLI::Option* objectOption =
      command.add_option("--object", object, "Dynamic object: an OBJ file, or the built-in cube or sphere");
  const auto needsObject = [objectOption](CLI::Option* option) { option->needs(objectOption); };
  needsObject(command.add_option("--object-scale", scale, "Uniform scale of the object, applied first")
                  ->capture_default_str());
  needsObject(command.add_option("--object-rotate", rotate,
                                 "Rotation in degrees ax,ay,az: about x, then y, then z, after scaling"));
  needsObject(command.add_option("--object-translate", translate, "Translation x,y,z in scene units, applied last"));
  needsObject(command.add_option("--object-color", colour, "Reflectance r,g,b replacing the object's materials"));
  needsObject(command.add_option("--object-sample-spacing", sampleSpacing,
                                 "Spacing of the object's shading samples, as a fraction of its bounding radius")
                  ->capture_default_str());
  if (!withModes) return;
  needsObject(command.add_option("--object-shading", shading, "Light the object receives: simple, advanced, full or field")
                  ->capture_default_str());
  needsObject(command.add_option("--object-shadows", shadows,
                                 "What the object does to the scene: none, hard, soft, full or field")
                  ->capture_default_str());
}

std::optional<DynamicObject> ObjectOptions::resolve() const {
  if (object.empty()) return std::nullopt;
  // Modes first: a typo should not wait for a mesh to load.
  shadingSettings();
  shadowSettings();
  ObjectTransform transform;
  transform.scale = scale;
  if (rotate) transform.rotationDegrees = parseVector("--object-rotate", *rotate);
  if (translate) transform.translation = parseVector("--object-translate", *translate);
  transform.validate();
  std::optional<glm::dvec3> reflectance;
  if (colour) reflectance = parseVector("--object-color", *colour);

  std::optional<Scene> mesh = builtinShape(object);
  if (!mesh) {
    LoadReport report;
    mesh = loadObj(object, false, &report);
    for (const std::string& warning : report.warnings) std::cerr << "vlf: warning: " << warning << "\n";
  }
  return DynamicObject(std::move(*mesh), object, transform, reflectance, sampleSpacing);
}

ObjectShadingSettings ObjectOptions::shadingSettings() const {
  ObjectShadingSettings settings;
  settings.mode = parseObjectShading(shading);
  return settings;
}

ObjectShadowSettings ObjectOptions::shadowSettings() const {
  ObjectShadowSettings settings;
  settings.mode = parseObjectShadows(shadows);
  return settings;
}

} // namespace vlf::cli
