#include "bench_object.h"

#include "bench_common.h"
#include "bench_reference.h"
#include "geometry/shapes.h"
#include "object/cases.h"
#include "object/object_view.h"
#include "render/image_metrics.h"
#include "scene_vtk.h"
#include "util/seconds.h"

#include <algorithm>
#include <iomanip>
#include <iostream>
#include <sstream>

namespace vlf::cli {

namespace {

using nlohmann::json;
std::string milliseconds(double seconds) {
  std::ostringstream s;
  s << std::fixed << std::setprecision(1) << 1e3 * seconds << " ms";
  return s.str();
}

struct Mode {
  const char* shading;
  const char* shadows;
};
// The field mode, then the older ones for comparison: full shading with full
// and with soft shadows (the former defaults), and Wither's advanced shading
// with hard shadows.
constexpr Mode caseModes[] = {{"field", "field"}, {"full", "full"}, {"full", "soft"}, {"advanced", "hard"}};

LightField quietBuild(const Scene& scene, const FieldParameters& parameters) {
  BuildOptions quiet;
  quiet.quiet = true;
  return buildLightField(scene, parameters, quiet);
}

// What the object changes against the reference, per case and mode.
json caseSection(const BenchObjectOptions& o, std::ostringstream& md, std::ostringstream& csv) {
  std::vector<ObjectCase> cases = loadObjectCases(VLF_DATA_FOLDER "/object-cases.json", o.size, o.size);
  if (o.quick) cases.resize(1);
  md << "### The object's effect against the path tracer\n\n"
     << "Delta error: the image with the object minus the image without, against the same difference of the "
        "path-traced images, summed over 8x8 blocks, the reference's noise taken out (`deltaError`, "
        "src/render/image_metrics.h); *noise* is what the reference's noise alone would show. Default preset, "
     << o.size << "x" << o.size << ", references " << o.referenceSpp
     << " paths per pixel. *Whole image* is the block error of the image with the object.\n\n"
     << "| case | change | noise | field/field | full/full | full/soft | advanced/hard | whole image (field) |\n"
     << "|---|---|---|---|---|---|---|---|\n";
  json rows = json::array();
  for (const ObjectCase& c : cases) {
    const PreparedCase p(c);
    const ReferenceImage truthWithout =
        cachedReference(p.scene, c.camera, o.referenceSpp, 0, o.folder, c.name + "-without");
    const ReferenceImage truthWith =
        cachedReference(placeObject(p.scene, p.object), c.camera, o.referenceSpp, 1, o.folder, c.name + "-with");
    json modes = json::array();
    md << "| " << c.name << " | ";
    double whole = 0.0;
    for (const Mode& mode : caseModes) {
      ObjectShadingSettings shading;
      shading.mode = parseObjectShading(mode.shading);
      ObjectShadowSettings shadows;
      shadows.mode = parseObjectShadows(mode.shadows);
      const ObjectView view = renderObjectView(p.scene, p.field, c.camera, p.options, p.object, shading, shadows);
      const DeltaError d = p.delta(truthWith, truthWithout, view.image);
      const double block = blockError(truthWith.radiance, view.image).relativeMeanError;
      if (modes.empty()) {
        md << percent(d.referenceChange) << " | " << percent(d.noiseFloor) << " | ";
        whole = block;
      }
      md << percent(d.relativeError) << " | ";
      modes.push_back({{"shading", mode.shading}, {"shadows", mode.shadows}, {"delta_error", d.relativeError},
                       {"block_error", block}, {"move_seconds", view.moveSeconds}});
      csv << "object-case," << c.name << "," << mode.shading << "/" << mode.shadows << ",,,,,,,,"
          << view.moveSeconds << ",,," << block << ",," << d.relativeError << "\n";
      std::cout << "bench: " << c.name << ": " << mode.shading << "/" << mode.shadows << ": delta error "
                << percent(d.relativeError) << " (noise " << percent(d.noiseFloor) << "), whole image "
                << percent(block) << std::endl;
    }
    md << percent(whole) << " |\n";
    rows.push_back({{"name", c.name}, {"what", c.description}, {"modes", modes}});
  }
  md << "\n";
  return rows;
}

// The median of five placements, and the last one's split.
struct MoveCost {
  double seconds = 0.0;
  FieldUpdate split;
};
MoveCost moveCost(const FieldCoupling& coupling, const DynamicObject& object) {
  std::vector<double> times;
  MoveCost cost;
  for (int k = 0; k < 5; ++k) {
    const auto start = SteadyClock::now();
    const ObjectPlacement placement = placeObjectInField(coupling, object, {}, {});
    times.push_back(secondsSince(start));
    cost.split = *placement.update;
  }
  std::sort(times.begin(), times.end());
  cost.seconds = times[2];
  return cost;
}

struct Mover {
  std::string label, shape;
  double scale;
  glm::dvec3 at;
};

json moveRow(const std::string& field, const Mover& m, const FieldCoupling& coupling, std::ostringstream& md,
             std::ostringstream& csv) {
  ObjectTransform t;
  t.scale = m.scale;
  t.translation = m.at;
  const DynamicObject object(*builtinShape(m.shape), m.shape, t);
  const MoveCost cost = moveCost(coupling, object);
  const FieldUpdate& u = cost.split;
  md << "| " << field << " | " << m.label << " | " << u.cutRays << " | " << milliseconds(cost.seconds) << " | "
     << milliseconds(u.secondsCut) << " | " << milliseconds(u.secondsDirect) << " | " << milliseconds(u.secondsSolve)
     << " (" << u.iterations << ") |\n";
  csv << "object-move," << field << "," << m.label << ",,,,,,,," << cost.seconds << ",,,,,\n";
  std::cout << "bench: move " << field << ", " << m.label << ": " << milliseconds(cost.seconds) << std::endl;
  return {{"field", field},         {"object", m.label},          {"cut_rays", u.cutRays},
          {"move_seconds", cost.seconds}, {"cut_seconds", u.secondsCut}, {"direct_seconds", u.secondsDirect},
          {"solve_seconds", u.secondsSolve}, {"iterations", u.iterations}};
}

// What a move costs in the field mode, and how that grows.
json moveSection(const BenchObjectOptions& o, std::ostringstream& md, std::ostringstream& csv) {
  const Scene scene = loadSceneFile(VLF_DEFAULT_SCENE);
  md << "### What a move costs (field mode)\n\n"
     << "Median of five placements in the Cornell box; *cut* finds the rays the object crosses and the links it "
        "changes, *direct* is the exact direct light with the object as occluder, *solve* the re-solve of the "
        "balance (its CG iterations in brackets) and the object's and the scene's new light.\n\n"
     << "| field | object | cut rays | move | cut | direct | solve |\n|---|---|---|---|---|---|---|\n";
  const std::vector<Mover> atDefault = {{"sphere 80 mm on the floor", "sphere", 80, {370, 80, 110}},
                                        {"cube 100 mm under the emitter", "cube", 100, {278, 440, 280}},
                                        {"cube 100 mm on the floor", "cube", 100, {190, 50, 350}},
                                        {"sphere 40 mm", "sphere", 40, {370, 40, 110}},
                                        {"sphere 160 mm", "sphere", 160, {330, 160, 200}}};
  struct Grid {
    std::string label;
    std::size_t directions;
    int resolution;
  };
  std::vector<Grid> grids = {{"default (768 x 128^2)", 768, 128}};
  if (!o.quick) {
    grids.push_back({"300 x 128^2", 300, 128});
    grids.push_back({"1728 x 128^2", 1728, 128});
    grids.push_back({"768 x 64^2", 768, 64});
    grids.push_back({"768 x 256^2", 768, 256});
  }
  json rows = json::array();
  for (const Grid& g : grids) {
    FieldParameters parameters = FieldParameters::preset(Quality::Default, scene);
    parameters.directions = g.directions;
    parameters.resolution = g.resolution;
    const LightField field = quietBuild(scene, parameters);
    const EmbreeScene embree(scene);
    const ObjectShading statics(scene, field, embree);
    const FieldCoupling coupling(statics);
    const std::size_t movers = g.directions == 768 && g.resolution == 128 ? atDefault.size() : 1;
    for (std::size_t m = 0; m < movers; ++m) rows.push_back(moveRow(g.label, atDefault[m], coupling, md, csv));
  }
  md << "\n";
  return rows;
}

} // namespace

BenchObjectSections benchObject(const BenchObjectOptions& options) {
  std::ostringstream md, csv;
  BenchObjectSections sections;
  sections.json["cases"] = caseSection(options, md, csv);
  sections.json["moves"] = moveSection(options, md, csv);
  sections.markdown = md.str();
  sections.csv = csv.str();
  return sections;
}

} // namespace vlf::cli
