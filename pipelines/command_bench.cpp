// vlf bench: run time against error. For the Cornell box (alone, and with the
// sphere placed in it), a path-traced ground truth; the path tracer's own
// convergence curve; and a sweep of field qualities, each with its build,
// render, further-view and move times, memory, file size and error. Writes
// bench.json, bench.csv, a log-log plot per configuration and a Markdown
// summary to the folder -o, and, only when --markdown names a file (such as
// docs/BENCHMARKS.md), replaces its section there.
#include "io/atomic_file.h"
#include "bench_common.h"
#include "bench_object.h"
#include "bench_plot.h"
#include "bench_reference.h"
#include "bench_scaling.h"
#include "commands.h"
#include "util/error.h"
#include "io/field_file.h"
#include "render/image_metrics.h"
#include "object_options.h"
#include "render/path_tracer.h"
#include "render_view.h"
#include "scene_vtk.h"
#include "io/text_file.h"
#include "util/seconds.h"

#include <nlohmann/json.hpp>

#include <malloc.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <map>
#include <memory>
#include <sstream>
#include <thread>
#include <tuple>

namespace vlf::cli {

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

// What the bench renders: the scene alone, or with the object placed.
struct Configuration {
  std::string name;
  ObjectOptions objectOptions; // object empty: none
  std::optional<DynamicObject> object;
};

struct SweepPoint {
  std::string label;
  FieldParameters parameters;
};

// The sweep: the presets, then one parameter at a time around the default.
std::vector<SweepPoint> sweepPoints(const Scene& scene, bool quick) {
  std::vector<SweepPoint> points;
  for (const char* name : {"draft", "default", "high"})
    points.push_back({name, FieldParameters::preset(parseQuality(name), scene)});
  if (quick) return points;
  const FieldParameters base = FieldParameters::preset(Quality::Default, scene);
  const double radius = scene.bounds().radius();
  auto vary = [&](const std::string& label, auto change) {
    FieldParameters p = base;
    change(p);
    points.push_back({label, p});
  };
  for (std::size_t n : {300u, 1728u}) vary("directions " + std::to_string(n), [&](FieldParameters& p) { p.directions = n; });
  for (int r : {64, 256}) vary("resolution " + std::to_string(r), [&](FieldParameters& p) { p.resolution = r; });
  for (int f : {8, 32})
    vary("element R/" + std::to_string(f), [&](FieldParameters& p) { p.elementSize = radius / f; });
  for (double t : {1e-2, 1e-3, 1e-5}) {
    std::ostringstream label;
    label << "tolerance " << t;
    vary(label.str(), [&](FieldParameters& p) { p.tolerance = t; });
  }
  return points;
}

// Mean radiance per material over the pixels whose centre sees it, for the
// per-surface comparison: the material of each pixel centre's first hit.
std::vector<int> pixelMaterials(const Scene& scene, const Camera& camera) {
  const EmbreeScene embree(scene);
  std::vector<int> materials(std::size_t(camera.width) * camera.height, -1);
  for (int y = 0; y < camera.height; ++y)
    for (int x = 0; x < camera.width; ++x)
      if (const auto hit = embree.intersect(camera.eye, camera.rayDirection(x + 0.5, y + 0.5), 0.0, INFINITY))
        materials[std::size_t(y) * camera.width + x] = int(scene.triangleMaterial[hit->triangle]);
  return materials;
}

json surfaceMeans(const Scene& scene, const std::vector<int>& materials, const Image& image, const Image& truth) {
  std::map<std::string, std::pair<double, double>> sums; // name: (image, truth)
  std::map<std::string, std::size_t> counts;
  for (std::size_t i = 0; i < materials.size(); ++i) {
    if (materials[i] < 0) continue;
    const std::string& name = scene.materials[std::size_t(materials[i])].name;
    const glm::vec3 a = image.pixels[i], b = truth.pixels[i];
    sums[name].first += (a.x + a.y + a.z) / 3.0;
    sums[name].second += (b.x + b.y + b.z) / 3.0;
    ++counts[name];
  }
  json result = json::object();
  for (const auto& [name, sum] : sums) {
    const double n = double(counts[name]), field = sum.first / n, reference = sum.second / n;
    result[name] = {{"pixels", counts[name]},
                    {"field", field},
                    {"reference", reference},
                    {"relative_error", reference > 0.0 ? (field - reference) / reference : 0.0}};
  }
  return result;
}

struct CurvePoint {
  int spp;
  double seconds, blockError, rmse;
};

// The reference's time to reach `rmse`, from its measured curve: the error of
// an unbiased estimate falls as 1/sqrt(time), so between and beyond the
// measured points time = t_i (rmse_i / rmse)^2 from the nearest point above
// `rmse`. Also whether it lies beyond the curve (extrapolated).
std::pair<double, bool> timeToReach(const std::vector<CurvePoint>& curve, double rmse) {
  const CurvePoint* anchor = &curve.front();
  for (const CurvePoint& p : curve)
    if (p.rmse >= rmse) anchor = &p;
  const bool extrapolated = curve.back().rmse > rmse;
  if (extrapolated) anchor = &curve.back();
  return {anchor->seconds * std::pow(anchor->rmse / rmse, 2.0), extrapolated};
}

std::string seconds(double value) {
  std::ostringstream s;
  if (value < 1.0) s << std::fixed << std::setprecision(value < 0.01 ? 4 : 3) << value << " s";
  else s << std::fixed << std::setprecision(1) << value << " s";
  return s.str();
}

// What the savings of the default build are worth, from its own counts and
// times: each skipped cell would have cost a traced ray, each iteration the
// tolerance saves (against the 1e-5 variation, when swept) a propagation step.
std::string workSkipped(const json& row, const json& tight) {
  if (row.is_null()) return "";
  const json& b = row["build"];
  const double rays = b["rays"].get<double>(), skipped = b["skipped_cells"].get<double>();
  const double perRay = rays > 0.0 ? b["seconds"]["trace"].get<double>() / rays : 0.0;
  const int iterations = b["iterations"].get<int>();
  std::ostringstream s;
  s << "Work the default build skips: " << std::fixed << std::setprecision(0) << skipped << " empty subfield cells of "
    << rays + skipped << " (" << percent(skipped / (rays + skipped)) << ", about " << seconds(skipped * perRay)
    << " of tracing); " << b["unsubdivided_triangles"].get<std::uint64_t>()
    << " triangles needed no subdivision; " << iterations << " iterations";
  if (!tight.is_null()) {
    const int more = tight["build"]["iterations"].get<int>() - iterations;
    const double perIteration = iterations > 0 ? b["seconds"]["propagate"].get<double>() / iterations : 0.0;
    s << " (tolerance 1e-5 needs " << more << " more, about " << seconds(more * perIteration) << ", for an RMSE of "
      << percent(tight["relative_rmse"].get<double>()) << " instead of " << percent(row["relative_rmse"].get<double>())
      << ")";
  }
  if (!row["object"].is_null()) {
    const json& e = row["object"]["energy"]["static"];
    const double evaluated = e["evaluated_sides"].get<double>(), left = e["skipped_sides"].get<double>();
    s << "; a move of the object re-evaluates " << evaluated << " element sides and leaves " << left << " ("
      << percent(left / (evaluated + left)) << ") alone";
  }
  s << ".\n\n";
  return s.str();
}

// What one run is asked for, checked before any long work.
struct BenchSettings {
  std::string scene, output, markdown;
  bool quick = false;
  int width = 0, height = 0, referenceSpp = 0;
  RenderOptions render;
  std::string sizeText() const { return std::to_string(width) + "x" + std::to_string(height); }
  std::string plotName(const std::string& configuration) const {
    return std::string(quick ? "quick-" : "full-") + configuration + ".png";
  }
};

// One field of the sweep in one configuration.
struct FieldRow {
  std::string label;
  FieldParameters parameters;
  double buildSeconds = 0.0, renderSeconds = 0.0, moveSeconds = 0.0, firstSeconds = 0.0, furtherSeconds = 0.0;
  std::uint64_t peakMemoryBytes = 0;
  std::uintmax_t fileBytes = 0;
  double blockError = 0.0, rmse = 0.0, referenceSeconds = 0.0;
  bool referenceExtrapolated = false;
  json surfaces, build, object;
};

// One object mode at default quality.
struct ModeRow {
  std::string shading, shadows;
  double moveSeconds = 0.0, blockError = 0.0, rmse = 0.0;
};

struct ConfigurationResult {
  std::string name;
  bool hasObject = false;
  std::string object; // its option, "" without
  double groundTruthSeconds = 0.0;
  std::vector<CurvePoint> curve; // the path tracer's own
  std::vector<FieldRow> field;
  std::vector<ModeRow> modes;
};

// Everything a run measured: the one table every output is written from.
struct BenchTable {
  BenchSettings settings;
  json machine;
  std::vector<ConfigurationResult> configurations;
  BenchObjectSections object;
};

// --reference-spp, or `fallback` where it was not given (0); InputError below 16.
int referenceSppOf(int given, int fallback) {
  const int spp = given != 0 ? given : fallback;
  if (spp < 16) throw InputError("--reference-spp " + std::to_string(spp) + ": must be at least 16");
  return spp;
}

BenchSettings settingsOf(const std::string& scene, const std::string& output, const std::string& markdown,
                         const std::string& size, bool quick, int referenceSpp, const RenderOptions& render) {
  BenchSettings s{scene, output, markdown, quick, 0, 0, 0, quietRenderOptions(render)};
  std::tie(s.width, s.height) = benchImageSize(size);
  s.referenceSpp = referenceSppOf(referenceSpp, quick ? 1024 : 4096);
  checkBenchOutputs(output, markdown, {"bench.json", "bench.csv", "summary.md"});
  return s;
}

// What the scaling study is asked for, checked before any long work.
ScalingSettings scalingSettingsOf(const std::string& output, const std::string& markdown, const std::string& size,
                                  const std::string& sizes, const std::string& presets, int referenceSpp,
                                  const RenderOptions& render) {
  ScalingSettings s;
  s.output = output;
  s.markdown = markdown;
  s.sizes = parseBuildingSizes(sizes);
  std::stringstream list(presets);
  for (std::string name; std::getline(list, name, ',');) s.presets.push_back(parseQuality(name));
  if (s.presets.empty()) throw InputError("--scaling-presets " + presets + ": no preset given");
  std::tie(s.width, s.height) = benchImageSize(size);
  s.referenceSpp = referenceSppOf(referenceSpp, s.referenceSpp);
  s.render = quietRenderOptions(render);
  checkBenchOutputs(output, markdown, {"scaling.json", "scaling.csv", "scaling.md"});
  return s;
}

// The scene alone, and with the sphere on the floor.
std::vector<Configuration> benchConfigurations() {
  std::vector<Configuration> configurations(2);
  configurations[0].name = "cornell";
  configurations[1].name = "cornell-sphere";
  ObjectOptions& sphere = configurations[1].objectOptions;
  sphere.object = "sphere";
  sphere.scale = 80.0;
  sphere.translate = "370,80,110";
  for (Configuration& c : configurations) c.object = c.objectOptions.resolve();
  return configurations;
}

// The path tracer's own curve: independent renders (seed 1) at growing spp.
std::vector<CurvePoint> measurePathTracer(const Scene& seen, const Camera& camera, const ReferenceImage& truth,
                                          int referenceSpp, const std::string& name) {
  std::vector<CurvePoint> curve;
  for (int spp = 4; spp <= referenceSpp / 4; spp *= 2) {
    PathTracerOptions options;
    options.samplesPerPixel = spp;
    options.seed = 1;
    options.quiet = true;
    const ReferenceImage r = pathTrace(seen, camera, options);
    curve.push_back({spp, r.seconds, blockError(truth.radiance, r.radiance).relativeMeanError,
                     relativeRmse(truth.radiance, r.radiance, &truth.variance)});
    std::cout << "bench: " << name << ": path tracer " << spp << " spp, " << seconds(r.seconds) << ", RMSE "
              << percent(curve.back().rmse) << std::endl;
  }
  return curve;
}

// What one configuration is measured against: its scene as seen, the views,
// the ground truth, the path tracer's curve and each pixel's material.
struct Measure {
  const Scene& scene;
  const Configuration& configuration;
  const BenchSettings& settings;
  Camera camera, further;
  ReferenceImage truth;
  std::vector<CurvePoint> curve;
  Scene seen;
  std::vector<int> materials;
};

// The field of `point`: built, saved once for its size, rendered from both views.
FieldRow measureField(const Measure& m, const SweepPoint& point) {
  FieldRow row;
  row.label = point.label;
  row.parameters = point.parameters;
  BuildOptions buildOptions;
  buildOptions.quiet = true;
  resetPeakMemory();
  const auto buildStart = SteadyClock::now();
  const LightField field = buildLightField(m.scene, point.parameters, buildOptions);
  row.buildSeconds = secondsSince(buildStart);
  row.peakMemoryBytes = peakMemoryBytes();
  const fs::path fieldFile = fs::path(m.settings.output) / ".bench-field.vdb";
  saveLightField(field, m.scene, fieldFile);
  row.fileBytes = fs::file_size(fieldFile);
  fs::remove(fieldFile);

  const Configuration& c = m.configuration;
  const RenderedView view = renderView(m.scene, field, m.camera, m.settings.render, c.object, c.objectOptions);
  const RenderedView furtherView = renderView(m.scene, field, m.further, m.settings.render, c.object, c.objectOptions);
  if (!allFinite(view.image)) throw std::runtime_error("bench: the " + point.label + " render is not finite");
  row.renderSeconds = view.renderSeconds;
  row.moveSeconds = view.objectSeconds;
  row.firstSeconds = row.buildSeconds + view.objectSetupSeconds + view.objectSeconds + view.renderSeconds;
  row.furtherSeconds = furtherView.renderSeconds + furtherView.objectSeconds;
  row.blockError = blockError(m.truth.radiance, view.image).relativeMeanError;
  row.rmse = relativeRmse(m.truth.radiance, view.image, &m.truth.variance);
  std::tie(row.referenceSeconds, row.referenceExtrapolated) = timeToReach(m.curve, row.rmse);
  row.surfaces = surfaceMeans(m.seen, m.materials, view.image, m.truth.radiance);
  row.build = field.stats.toJson();
  row.object = view.objectReport;
  return row;
}

// Each object mode at default quality: its cost per move and its error.
std::vector<ModeRow> measureObjectModes(const Measure& m) {
  BuildOptions quiet;
  quiet.quiet = true;
  const LightField field = buildLightField(m.scene, FieldParameters::preset(Quality::Default, m.scene), quiet);
  std::vector<ModeRow> rows;
  for (const char* shading : {"simple", "advanced", "full", "field"})
    for (const char* shadows : {"none", "hard", "soft", "full", "field"}) {
      ObjectOptions modes = m.configuration.objectOptions;
      modes.shading = shading;
      modes.shadows = shadows;
      const RenderedView view = renderView(m.scene, field, m.camera, m.settings.render, m.configuration.object, modes);
      rows.push_back({shading, shadows, view.objectSeconds, blockError(m.truth.radiance, view.image).relativeMeanError,
                      relativeRmse(m.truth.radiance, view.image, &m.truth.variance)});
      std::cout << "bench: " << m.configuration.name << ": object " << shading << "/" << shadows << ": move "
                << seconds(view.objectSeconds) << ", RMSE " << percent(rows.back().rmse) << std::endl;
    }
  return rows;
}

ConfigurationResult measureConfiguration(const Scene& scene, const Configuration& configuration,
                                         const std::vector<SweepPoint>& points, const BenchSettings& settings) {
  const Camera camera = cornellBoxCamera(settings.width, settings.height);
  // A further view: the field is view-independent, so a second view costs a render alone.
  Camera further = camera;
  further.eye = {120.0, 420.0, -350.0};
  further.at = {330.0, 150.0, 300.0};
  Scene seen = configuration.object ? placeObject(scene, *configuration.object) : scene;
  ReferenceImage truth = cachedReference(seen, camera, settings.referenceSpp, 0, settings.output, configuration.name);
  std::vector<CurvePoint> curve = measurePathTracer(seen, camera, truth, settings.referenceSpp, configuration.name);
  std::vector<int> materials = pixelMaterials(seen, camera);
  const Measure m{scene,           configuration,    settings,        camera, further, std::move(truth),
                  std::move(curve), std::move(seen), std::move(materials)};

  ConfigurationResult result;
  result.name = configuration.name;
  result.hasObject = configuration.object.has_value();
  result.object = configuration.objectOptions.object;
  result.groundTruthSeconds = m.truth.seconds;
  result.curve = m.curve;
  for (std::size_t i = 0; i < points.size(); ++i) {
    result.field.push_back(measureField(m, points[i]));
    const FieldRow& row = result.field.back();
    std::cout << "bench: " << configuration.name << ": [" << i + 1 << "/" << points.size() << "] " << row.label
              << ": build " << seconds(row.buildSeconds) << ", render " << seconds(row.renderSeconds) << ", RMSE "
              << percent(row.rmse) << ", block " << percent(row.blockError) << std::endl;
  }
  if (configuration.object) result.modes = measureObjectModes(m);
  return result;
}

json fieldRowJson(const FieldRow& row) {
  const json seconds = {{"build", row.buildSeconds},
                        {"render", row.renderSeconds},
                        {"move", row.moveSeconds},
                        {"first_view", row.firstSeconds},
                        {"further_view", row.furtherSeconds},
                        {"reference_to_equal_rmse", row.referenceSeconds}};
  return {{"label", row.label},
          {"parameters", row.parameters.toJson()},
          {"seconds", seconds},
          {"reference_time_extrapolated", row.referenceExtrapolated},
          {"bytes", {{"peak_memory", row.peakMemoryBytes}, {"file", row.fileBytes}}},
          {"block_error", row.blockError},
          {"relative_rmse", row.rmse},
          {"surfaces", row.surfaces},
          {"build", row.build},
          {"object", row.object}};
}

// bench.json
json benchJson(const BenchTable& table) {
  const BenchSettings& s = table.settings;
  json report = {{"machine", table.machine},  {"scene", s.scene},   {"width", s.width}, {"height", s.height},
                 {"quick", s.quick},          {"reference_spp", s.referenceSpp}, {"render_spp", s.render.samplesPerPixel},
                 {"light_samples", s.render.lightSamples}, {"configurations", json::array()}};
  for (const ConfigurationResult& c : table.configurations) {
    json curve = json::array(), field = json::array(), modes = json::array();
    for (const CurvePoint& p : c.curve)
      curve.push_back({{"spp", p.spp}, {"seconds", p.seconds}, {"block_error", p.blockError}, {"relative_rmse", p.rmse}});
    for (const FieldRow& row : c.field) field.push_back(fieldRowJson(row));
    for (const ModeRow& mode : c.modes)
      modes.push_back({{"shading", mode.shading}, {"shadows", mode.shadows}, {"move_seconds", mode.moveSeconds},
                       {"block_error", mode.blockError}, {"relative_rmse", mode.rmse}});
    report["configurations"].push_back({{"name", c.name},
                                        {"object", c.object},
                                        {"ground_truth_seconds", c.groundTruthSeconds},
                                        {"path_tracer", curve},
                                        {"field", field},
                                        {"object_modes", modes}});
  }
  report["object"] = table.object.json;
  return report;
}

// bench.csv
std::string benchCsv(const BenchTable& table) {
  std::ostringstream csv;
  csv << "configuration,kind,label,directions,resolution,element_size,tolerance,build_s,render_s,further_view_s,"
         "move_s,peak_memory_bytes,file_bytes,block_error,relative_rmse,reference_s_to_equal_rmse\n";
  for (const ConfigurationResult& c : table.configurations) {
    for (const CurvePoint& p : c.curve)
      csv << c.name << ",path_tracer," << p.spp << " spp,,,,,," << p.seconds << ",,,,," << p.blockError << ","
          << p.rmse << ",\n";
    for (const FieldRow& r : c.field) {
      const FieldParameters& p = r.parameters;
      csv << c.name << ",field," << r.label << "," << p.directions << "," << p.resolution << "," << p.elementSize
          << "," << p.tolerance << "," << r.buildSeconds << "," << r.renderSeconds << "," << r.furtherSeconds << ","
          << r.moveSeconds << "," << r.peakMemoryBytes << "," << r.fileBytes << "," << r.blockError << "," << r.rmse
          << "," << r.referenceSeconds << "\n";
    }
    for (const ModeRow& m : c.modes)
      csv << c.name << ",object_mode," << m.shading << "/" << m.shadows << ",,,,,,,," << m.moveSeconds << ",,,"
          << m.blockError << "," << m.rmse << ",\n";
  }
  return csv.str() + table.object.csv;
}

std::string markdownHeader(const BenchTable& table) {
  const BenchSettings& s = table.settings;
  const json& m = table.machine;
  const bool markdown = !s.markdown.empty();
  std::ostringstream md;
  md << "## `vlf bench" << (s.quick ? " --quick" : "") << "`: run time against error\n\n"
     << "Written by `./vlf bench" << (s.quick ? " --quick" : "") << " -o " << s.output
     << (markdown ? " --markdown " + s.markdown : "") << "` (" << s.sizeText() << ", ground truth " << s.referenceSpp
     << " paths per pixel, field renders " << s.render.samplesPerPixel << " spp (" << s.render.edgeSamplesPerPixel
     << " on edges) x " << s.render.lightSamples << " light samples, hybrid shading) on "
     << m["cpu"].get<std::string>() << ", " << m["cores"].get<unsigned>() << " cores, "
     << m["memory"].get<std::string>() << ", " << m["os"].get<std::string>()
     << ". Errors are against the ground truth with its own variance taken out "
     << "(src/render/image_metrics.h): the 8x8-block error measures bias, the per-pixel relative RMSE what a viewer "
     << "sees. *Reference to equal RMSE* is the path tracer's time to the field's RMSE on its measured curve "
     << "(1/sqrt(time) beyond it, marked ~). *First view* is everything from the scene to the image: the build, "
     << "and with an object its set-up over the field, its first placement (*move*) and the render; a *further "
     << "view* is a render (and a move) alone.\n\n";
  return md.str();
}

void markdownFieldTable(std::ostringstream& md, const ConfigurationResult& c) {
  md << "### " << c.name << (c.hasObject ? " (the 1280-triangle sphere on the floor, default modes)" : "") << "\n\n"
     << "| field | build | render | first view | further view | move | peak memory | file | block error | "
        "RMSE | reference to equal RMSE | first view sooner | further view sooner |\n"
     << "|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const FieldRow& r : c.field)
    md << "| " << r.label << " | " << seconds(r.buildSeconds) << " | " << seconds(r.renderSeconds) << " | "
       << seconds(r.firstSeconds) << " | " << seconds(r.furtherSeconds) << " | "
       << (c.hasObject ? seconds(r.moveSeconds) : "-") << " | " << std::fixed << std::setprecision(0)
       << double(r.peakMemoryBytes) / 1048576.0 << " MB | " << double(r.fileBytes) / 1048576.0 << " MB | "
       << percent(r.blockError) << " | " << percent(r.rmse) << " | " << (r.referenceExtrapolated ? "~" : "")
       << seconds(r.referenceSeconds) << " | " << std::setprecision(1) << r.referenceSeconds / r.firstSeconds
       << "x | " << std::setprecision(0) << r.referenceSeconds / r.furtherSeconds << "x |\n";
}

const FieldRow* rowLabelled(const ConfigurationResult& c, const std::string& label) {
  for (const FieldRow& row : c.field)
    if (row.label == label) return &row;
  return nullptr;
}

// The plot, the path tracer's curve, the surfaces and the work skipped.
void markdownNotes(std::ostringstream& md, const BenchTable& table, const ConfigurationResult& c) {
  const std::string plot = table.settings.plotName(c.name);
  md << "\n![" << c.name << "](" << (table.settings.markdown.empty() ? plot : (fs::path("bench") / plot).string())
     << ")\n\nPath tracer: ";
  for (const CurvePoint& p : c.curve) md << p.spp << " spp " << seconds(p.seconds) << " " << percent(p.rmse) << "; ";
  md << "ground truth " << table.settings.referenceSpp << " spp, " << seconds(c.groundTruthSeconds) << ".\n\n";
  const FieldRow* defaultRow = rowLabelled(c, "default");
  // The tolerance 1e-5 variation of the default, when swept.
  const FieldRow* tightRow = rowLabelled(c, "tolerance 1e-05");
  if (defaultRow) {
    md << "Mean radiance per surface, default field against the ground truth:";
    for (const auto& [name, surface] : defaultRow->surfaces.items())
      md << " " << name << " " << (surface["relative_error"].get<double>() >= 0.0 ? "+" : "")
         << percent(surface["relative_error"].get<double>()) << ";";
    md << "\n\n";
  }
  md << workSkipped(defaultRow ? fieldRowJson(*defaultRow) : json(), tightRow ? fieldRowJson(*tightRow) : json());
}

void markdownObjectModes(std::ostringstream& md, const ConfigurationResult& c) {
  if (c.modes.empty()) return;
  md << "Object modes at default quality (move: the object's light and its effect on the scene, per move):\n\n"
     << "| shading | shadows | move | block error | RMSE |\n|---|---|---|---|---|\n";
  for (const ModeRow& m : c.modes)
    md << "| " << m.shading << " | " << m.shadows << " | " << seconds(m.moveSeconds) << " | " << percent(m.blockError)
       << " | " << percent(m.rmse) << " |\n";
  md << "\n";
}

// summary.md, and the section of --markdown
std::string benchMarkdown(const BenchTable& table) {
  std::ostringstream md;
  md << markdownHeader(table);
  for (const ConfigurationResult& c : table.configurations) {
    markdownFieldTable(md, c);
    markdownNotes(md, table, c);
    markdownObjectModes(md, c);
  }
  return md.str() + table.object.markdown;
}

// A log-log plot per configuration: the path tracer's curve (carried on to
// the field's smallest error at 1/sqrt(time)) and the field's two views.
void writePlots(const BenchTable& table) {
  for (const ConfigurationResult& c : table.configurations) {
    PlotSeries pathTracer{"path tracer", {}, {}, true, 200, 30, 30};
    PlotSeries firstView{"field: first view", {}, {}, false, 30, 90, 200};
    PlotSeries furtherView{"field: further view (render)", {}, {}, false, 30, 160, 60};
    PlotSeries extrapolated{"path tracer, 1/sqrt(time) beyond", {}, {}, true, 240, 160, 160};
    for (const CurvePoint& p : c.curve) {
      pathTracer.x.push_back(p.seconds);
      pathTracer.y.push_back(p.rmse);
    }
    for (const FieldRow& r : c.field) {
      firstView.x.push_back(r.firstSeconds);
      firstView.y.push_back(r.rmse);
      furtherView.x.push_back(r.furtherSeconds);
      furtherView.y.push_back(r.rmse);
    }
    const double smallest = *std::min_element(firstView.y.begin(), firstView.y.end());
    if (smallest < c.curve.back().rmse) {
      extrapolated.x = {c.curve.back().seconds, timeToReach(c.curve, smallest).first};
      extrapolated.y = {c.curve.back().rmse, smallest};
    }
    writeLogLogPlot({pathTracer, extrapolated, firstView, furtherView},
                    c.name + ": per-pixel relative RMSE against time, " + table.settings.sizeText(), "seconds",
                    "relative RMSE", fs::path(table.settings.output) / table.settings.plotName(c.name));
  }
}

// The outputs, each written by its writer from the table; with --markdown,
// its section replaced and the plots copied to bench/ beside it, so that
// they are committed with it.
void writeOutputs(const BenchTable& table) {
  const BenchSettings& s = table.settings;
  const fs::path folder = s.output;
  writePlots(table);
  writeTextFile(folder / "bench.json", benchJson(table).dump(2) + "\n");
  writeTextFile(folder / "bench.csv", benchCsv(table));
  const std::string markdown = benchMarkdown(table);
  writeTextFile(folder / "summary.md", markdown);
  if (!s.markdown.empty()) {
    const fs::path pictures = fs::path(s.markdown).parent_path() / "bench";
    for (const ConfigurationResult& c : table.configurations)
      fs::copy_file(folder / s.plotName(c.name), pictures / s.plotName(c.name), fs::copy_options::overwrite_existing);
    replaceSection(s.markdown, s.quick ? "quick" : "full", markdown);
  }
  std::cout << "wrote " << (folder / "bench.json").string() << ", bench.csv, summary.md and the plots"
            << (s.markdown.empty() ? "" : "; updated " + s.markdown) << "\n";
}

} // namespace

void addBenchCommand(CLI::App& app) {
  struct Options {
    std::string scene = VLF_DEFAULT_SCENE, output, markdown, size = "256";
    std::string scalingSizes = "1:3,2:4,2:5,2:6,4:6", scalingPresets = "default";
    bool quick = false, scaling = false;
    int referenceSpp = 0, threads = 0;
    RenderOptions render;
  };
  auto o = std::make_shared<Options>();
  o->render.samplesPerPixel = 4;
  o->render.lightSamples = 16;
  CLI::App* command = app.add_subcommand(
      "bench", "Run time against error: the field at several qualities against a path-traced ground truth");
  command->add_flag("--quick", o->quick, "The presets only, and a shorter ground truth: a few minutes");
  command->add_option("-o,--output-dir", o->output,
                      "Folder for bench.json, bench.csv, the plots and summary.md, made if missing")
      ->required();
  command->add_option("--markdown", o->markdown,
                      "Also replace the bench section of this Markdown file with the summary, its plots in bench/ "
                      "beside it (docs/BENCHMARKS.md to update the repository's)");
  command->add_option("--size", o->size, "Image size in pixels: N (square) or WIDTHxHEIGHT, each side 16..4096")
      ->capture_default_str();
  command->add_option("--reference-spp", o->referenceSpp,
                      "Paths per pixel of the ground truth (default 4096, 1024 with --quick, 256 with --scaling)");
  command->add_option("--spp", o->render.samplesPerPixel, "Primary samples per pixel of the field's renders")
      ->capture_default_str();
  command->add_option("--edge-spp", o->render.edgeSamplesPerPixel,
                      "Primary samples per pixel on geometric edges (<= --spp: none extra)")
      ->capture_default_str();
  command->add_option("--light-samples", o->render.lightSamples, "Shadow rays per primary sample of the field's renders")
      ->capture_default_str();
  command->add_option("--threads", o->threads, "Worker threads (0: all cores)");
  command->add_flag("--scaling", o->scaling,
                    "Instead of the sweep, the scaling study: buildings of growing size (make_building.py) built, "
                    "stored, viewed and with an object moved, at each of --scaling-presets (issue 14)");
  command->add_option("--scaling-sizes", o->scalingSizes, "The study's buildings, ROOMS:LEVEL,...")
      ->capture_default_str();
  command->add_option("--scaling-presets", o->scalingPresets, "The study's presets, e.g. draft,default,high")
      ->capture_default_str();
  command->callback([o] {
    limitThreads(o->threads);
    if (o->scaling) {
      runScalingStudy(scalingSettingsOf(o->output, o->markdown, o->size, o->scalingSizes, o->scalingPresets,
                                        o->referenceSpp, o->render));
      return;
    }
    BenchTable table;
    table.settings = settingsOf(o->scene, o->output, o->markdown, o->size, o->quick, o->referenceSpp, o->render);
    table.machine = machine();
    const Scene scene = loadSceneFile(o->scene);
    const std::vector<SweepPoint> points = sweepPoints(scene, o->quick);
    for (const Configuration& configuration : benchConfigurations())
      table.configurations.push_back(measureConfiguration(scene, configuration, points, table.settings));
    BenchObjectOptions objectOptions;
    objectOptions.folder = o->output;
    objectOptions.quick = o->quick;
    objectOptions.size = o->quick ? 64 : 128;
    objectOptions.referenceSpp = table.settings.referenceSpp;
    table.object = benchObject(objectOptions);
    writeOutputs(table);
  });
}

} // namespace vlf::cli
