#include "bench_scaling.h"

#include "bench_common.h"
#include "bench_plot.h"
#include "bench_reference.h"
#include "geometry/overlap.h"
#include "io/field_file.h"
#include "io/text_file.h"
#include "object_options.h"
#include "render/framing.h"
#include "render/image_metrics.h"
#include "render_view.h"
#include "scene_vtk.h"
#include "util/child_process.h"
#include "util/error.h"
#include "util/seconds.h"

#include <cmath>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <regex>
#include <span>
#include <sstream>

namespace vlf::cli {

namespace {
namespace fs = std::filesystem;
using nlohmann::json;

struct ScalingRow {
  BuildingSize size;
  std::size_t triangles = 0;
  Quality preset = Quality::Default;
  json build; // BuildStats::toJson: elements, crossings, the phases
  double buildSeconds = 0, loadSeconds = 0, firstViewSeconds = 0, furtherViewSeconds = 0, moveSeconds = 0;
  std::uint64_t peakMemoryBytes = 0, fileBytes = 0;
  // The first view without the object against the path tracer: 8x8-block
  // errors, and what the ground truth's own noise adds to the mean.
  BlockError accuracy;
  double referenceNoise = 0;
};

// make_building.py's building of `size`, written into `folder` (run without
// a shell, so that any folder name is passed as it is).
fs::path generateBuilding(const BuildingSize& size, const fs::path& folder) {
  const fs::path scene = folder / ("building-" + std::to_string(size.rooms) + "-" + std::to_string(size.level) + ".obj");
  const ChildExit exit = runChild({"python3", VLF_SOURCE_DIR "/pipelines/make_building.py", "--rooms",
                                   std::to_string(size.rooms), "--level", std::to_string(size.level), "-o",
                                   scene.string()},
                                  {.out = "/dev/null"});
  if (!exit.succeeded())
    throw InputError("bench --scaling: make_building.py failed for " + scene.string() + " (" + exit.describe() + ")");
  return scene;
}

// A sphere of radius 300 where it enters no surface, in the first room (x and
// z from 0 to 4000, y from 0 to 3000): the object the views place and move.
ObjectOptions freeSphere(const Scene& scene) {
  constexpr double radius = 300.0;
  for (double y : {1700.0, 2100.0, 1300.0})
    for (double x : {1200.0, 2000.0, 2800.0})
      for (double z : {2800.0, 2000.0, 1200.0}) {
        const glm::dvec3 c(x, y, z);
        if (!trianglesEntered(scene, Bounds{c - radius, c + radius}).empty()) continue;
        ObjectOptions sphere;
        sphere.object = "sphere";
        sphere.scale = radius;
        std::ostringstream at;
        at << x << "," << y << "," << z;
        sphere.translate = at.str();
        return sphere;
      }
  throw InputError("bench --scaling: no free place for the object in the building's first room");
}

// One building at one preset: built, saved, loaded and seen twice with the
// object in it.
ScalingRow measure(const Scene& scene, const BuildingSize& size, Quality preset, const ScalingSettings& s) {
  ScalingRow row;
  row.size = size;
  row.triangles = scene.triangleCount();
  row.preset = preset;
  BuildOptions quiet;
  quiet.quiet = true;
  resetPeakMemory();
  const auto start = SteadyClock::now();
  const FieldParameters parameters = FieldParameters::preset(preset, scene);
  const fs::path file = fs::path(s.output) / ".scaling-field.vdb";
  {
    const LightField built = buildLightField(scene, parameters, quiet);
    row.buildSeconds = secondsSince(start);
    row.peakMemoryBytes = peakMemoryBytes();
    row.build = built.stats.toJson();
    saveLightField(built, scene, file);
  }
  row.fileBytes = fs::file_size(file);

  const ObjectOptions objectOptions = freeSphere(scene);
  const std::optional<DynamicObject> object = objectOptions.resolve();
  const glm::dvec3 room(2000.0, 1500.0, 2000.0);
  const Camera first = frameScene(scene, room, std::nullopt, s.width, s.height);
  const Camera further = frameScene(scene, room + glm::dvec3(300.0, 0.0, 0.0), std::nullopt, s.width, s.height);
  const auto loading = SteadyClock::now();
  const LightField field = loadLightField(file, scene);
  row.loadSeconds = secondsSince(loading);
  fs::remove(file);
  const RenderedView view = renderView(scene, field, first, s.render, object, objectOptions);
  row.firstViewSeconds = row.loadSeconds + view.objectSetupSeconds + view.objectSeconds + view.renderSeconds;
  const RenderedView again = renderView(scene, field, further, s.render, object, objectOptions);
  row.furtherViewSeconds = again.renderSeconds;
  row.moveSeconds = again.objectSeconds;

  const RenderedView alone = renderView(scene, field, first, s.render, std::nullopt, ObjectOptions{});
  const std::string name = "scaling-" + std::to_string(size.rooms) + "-" + std::to_string(size.level);
  const ReferenceImage truth = cachedReference(scene, first, s.referenceSpp, 1, s.output, name);
  row.accuracy = blockError(truth.radiance, alone.image);
  row.referenceNoise = blockNoise(truth.radiance, truth.variance);
  return row;
}

// The exponent b of y = a n^b fitted by least squares on log-log axes.
double growthExponent(const std::vector<double>& n, const std::vector<double>& y) {
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (std::size_t i = 0; i < n.size(); ++i) {
    const double lx = std::log(n[i]), ly = std::log(y[i]);
    sx += lx, sy += ly, sxx += lx * lx, sxy += lx * ly;
  }
  const double k = double(n.size());
  return (k * sxy - sx * sy) / (k * sxx - sx * sx);
}

// The quantities tabulated and plotted, each read off a row.
struct Quantity {
  const char* name;
  const char* unit;
  double (*of)(const ScalingRow&);
};
const Quantity kQuantities[] = {
    {"build", "s", [](const ScalingRow& r) { return r.buildSeconds; }},
    {"peak memory", "MB", [](const ScalingRow& r) { return double(r.peakMemoryBytes) / 1e6; }},
    {"file", "MB", [](const ScalingRow& r) { return double(r.fileBytes) / 1e6; }},
    {"first view", "s", [](const ScalingRow& r) { return r.firstViewSeconds; }},
    {"further view", "s", [](const ScalingRow& r) { return r.furtherViewSeconds; }},
    {"move", "s", [](const ScalingRow& r) { return r.moveSeconds; }},
};
// Against the path tracer, plotted but not fitted.
const Quantity kErrors[] = {
    {"mean block error", "%", [](const ScalingRow& r) { return 100.0 * r.accuracy.relativeMeanError; }},
    {"worst block", "%", [](const ScalingRow& r) { return 100.0 * r.accuracy.maxBlockError; }},
    {"truth's noise", "%", [](const ScalingRow& r) { return 100.0 * r.referenceNoise; }},
};

json rowJson(const ScalingRow& r) {
  json j = {{"rooms", r.size.rooms}, {"level", r.size.level}, {"triangles", r.triangles},
            {"preset", toString(r.preset)}, {"build", r.build}, {"peak_memory_bytes", r.peakMemoryBytes},
            {"file_bytes", r.fileBytes}};
  j["seconds"] = {{"build", r.buildSeconds}, {"load", r.loadSeconds}, {"first_view", r.firstViewSeconds},
                  {"further_view", r.furtherViewSeconds}, {"move", r.moveSeconds}};
  j["against_path_tracer"] = {{"mean_block_error", r.accuracy.relativeMeanError},
                              {"worst_block_error", r.accuracy.maxBlockError},
                              {"worst_block_pixel", {r.accuracy.worstX, r.accuracy.worstY}},
                              {"reference_block_noise", r.referenceNoise}};
  return j;
}

std::string csv(const std::vector<ScalingRow>& rows) {
  std::ostringstream out;
  out << "rooms,level,triangles,preset,elements,build_s,peak_memory_bytes,file_bytes,load_s,first_view_s,"
         "further_view_s,move_s,mean_block_error,worst_block_error,reference_block_noise\n";
  for (const ScalingRow& r : rows)
    out << r.size.rooms << "," << r.size.level << "," << r.triangles << "," << toString(r.preset) << ","
        << r.build["elements"] << "," << r.buildSeconds << "," << r.peakMemoryBytes << "," << r.fileBytes << ","
        << r.loadSeconds << "," << r.firstViewSeconds << "," << r.furtherViewSeconds << "," << r.moveSeconds << ","
        << r.accuracy.relativeMeanError << "," << r.accuracy.maxBlockError << "," << r.referenceNoise << "\n";
  return out.str();
}

// `precision` significant digits, but whole numbers from 100 on (no exponents).
std::string number(double value, int precision = 3) {
  std::ostringstream s;
  if (std::abs(value) >= 100.0) s << std::fixed << std::setprecision(0);
  else s << std::setprecision(precision);
  s << value;
  return s.str();
}

// "default" or "default-high": what names a run's plots and Markdown section.
std::string presetsName(const ScalingSettings& s) {
  std::string name;
  for (Quality preset : s.presets) name += (name.empty() ? "" : "-") + std::string(toString(preset));
  return name;
}
std::string plotName(const ScalingSettings& s, const char* what) {
  return "scaling-" + std::string(what) + "-" + presetsName(s) + ".png";
}

// The table, the time by phase, and the growth exponents per preset.
std::string markdown(const std::vector<ScalingRow>& rows, const ScalingSettings& s) {
  std::ostringstream md;
  md << "Buildings from `pipelines/make_building.py` (rooms:level), views " << s.width << "x" << s.height
     << " from the stored field with a sphere placed in the first room; times in seconds. Against the path "
        "tracer: the first view without the sphere, 8x8-block errors (mean / worst) against "
     << s.referenceSpp << " paths a pixel, whose own noise adds up to about the figure in brackets to the mean.\n\n"
     << "| rooms:level | triangles | preset | elements | build | elements / trace / transport / direct / propagate "
        "| peak memory | file | first view | further view | move | against the path tracer |\n"
     << "|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const ScalingRow& r : rows) {
    const json& t = r.build["seconds"];
    md << "| " << r.size.rooms << ":" << r.size.level << " | " << r.triangles << " | " << toString(r.preset) << " | "
       << r.build["elements"] << " | " << number(r.buildSeconds) << " | " << number(t["elements"].get<double>(), 2)
       << " / " << number(t["trace"].get<double>(), 2) << " / " << number(t["transport"].get<double>(), 2) << " / "
       << number(t["direct"].get<double>(), 2) << " / " << number(t["propagate"].get<double>(), 2) << " | "
       << number(double(r.peakMemoryBytes) / 1e6) << " MB | " << number(double(r.fileBytes) / 1e6) << " MB | "
       << number(r.firstViewSeconds) << " | " << number(r.furtherViewSeconds) << " | " << number(r.moveSeconds)
       << " | " << percent(r.accuracy.relativeMeanError) << " / " << percent(r.accuracy.maxBlockError) << " ("
       << percent(r.referenceNoise) << ") |\n";
  }
  md << "\nGrowth with the triangle count n (least-squares exponent b of n^b over the sizes):\n\n";
  for (Quality preset : s.presets) {
    std::vector<double> n;
    for (const ScalingRow& r : rows)
      if (r.preset == preset) n.push_back(double(r.triangles));
    if (n.size() < 2) continue;
    md << "- " << toString(preset) << ":";
    for (const Quantity& q : kQuantities) {
      std::vector<double> y;
      for (const ScalingRow& r : rows)
        if (r.preset == preset) y.push_back(std::max(q.of(r), 1e-9));
      md << " " << q.name << " n^" << number(growthExponent(n, y), 2) << (&q == &kQuantities[5] ? "\n" : ",");
    }
  }
  md << "\n![time](bench/" << plotName(s, "time") << ") ![memory](bench/" << plotName(s, "memory")
     << ") ![accuracy](bench/" << plotName(s, "accuracy") << ")\n";
  return md.str();
}

// scaling-time-PRESETS.png (build, first and further view, move),
// scaling-memory-PRESETS.png (peak memory, file) and
// scaling-accuracy-PRESETS.png (mean and worst block error against the path
// tracer, and the truth's noise), against triangles, per preset.
void writePlots(const std::vector<ScalingRow>& rows, const ScalingSettings& s) {
  const unsigned char colours[6][3] = {{200, 30, 30}, {30, 90, 200}, {30, 160, 60},
                                       {150, 60, 180}, {230, 140, 20}, {90, 90, 90}};
  std::vector<PlotSeries> time, memory, accuracy;
  const auto add = [&](std::span<const Quantity> quantities) {
    for (Quality preset : s.presets)
      for (std::size_t k = 0; k < quantities.size(); ++k) {
        const Quantity& q = quantities[k];
        PlotSeries series{std::string(q.name) + " (" + toString(preset) + ")", {}, {}, preset == s.presets.front(),
                          colours[k][0], colours[k][1], colours[k][2]};
        for (const ScalingRow& r : rows)
          if (r.preset == preset) {
            series.x.push_back(double(r.triangles));
            series.y.push_back(q.of(r));
          }
        const std::string unit = q.unit;
        (unit == "s" ? time : unit == "MB" ? memory : accuracy).push_back(series);
      }
  };
  add(kQuantities);
  add(kErrors);
  const fs::path folder = s.output;
  writeLogLogPlot(time, "Time against scene size", "triangles", "seconds", folder / plotName(s, "time"));
  writeLogLogPlot(memory, "Memory and file size against scene size", "triangles", "MB", folder / plotName(s, "memory"));
  writeLogLogPlot(accuracy, "Error against the path tracer (8x8 blocks)", "triangles", "%",
                  folder / plotName(s, "accuracy"));
}
} // namespace

std::vector<BuildingSize> parseBuildingSizes(const std::string& text) {
  std::vector<BuildingSize> sizes;
  const std::regex item(R"((\d{1,2}):(\d))");
  std::stringstream list(text);
  for (std::string part; std::getline(list, part, ',');) {
    std::smatch match;
    if (!std::regex_match(part, match, item) || std::stoi(match[1]) < 1 || std::stoi(match[2]) > 7)
      throw InputError("--scaling-sizes " + text + ": '" + part +
                       "' is not ROOMS:LEVEL (rooms 1 to 64, level 0 to 7)");
    sizes.push_back({std::stoi(match[1]), std::stoi(match[2])});
  }
  if (sizes.empty()) throw InputError("--scaling-sizes " + text + ": no size given");
  return sizes;
}

void runScalingStudy(const ScalingSettings& s) {
  const fs::path scenes = fs::path(s.output) / "scaling-scenes";
  fs::create_directories(scenes);
  std::vector<ScalingRow> rows;
  for (const BuildingSize& size : s.sizes) {
    const Scene scene = loadSceneFile(generateBuilding(size, scenes).string());
    for (Quality preset : s.presets) {
      rows.push_back(measure(scene, size, preset, s));
      const ScalingRow& r = rows.back();
      std::cout << "bench --scaling: " << size.rooms << ":" << size.level << ", " << r.triangles << " triangles, "
                << toString(preset) << ": build " << number(r.buildSeconds) << " s, "
                << number(double(r.peakMemoryBytes) / 1e6) << " MB, first view " << number(r.firstViewSeconds)
                << " s, further " << number(r.furtherViewSeconds) << " s, move " << number(r.moveSeconds)
                << " s; against the path tracer " << percent(r.accuracy.relativeMeanError) << " mean block, "
                << percent(r.accuracy.maxBlockError) << " worst" << std::endl;
    }
  }
  fs::remove_all(scenes);
  json table = {{"machine", machine()}, {"rows", json::array()}};
  for (const ScalingRow& r : rows) table["rows"].push_back(rowJson(r));
  const fs::path folder = s.output;
  writeTextFile(folder / "scaling.json", table.dump(2) + "\n");
  writeTextFile(folder / "scaling.csv", csv(rows));
  writePlots(rows, s);
  const std::string md = markdown(rows, s);
  writeTextFile(folder / "scaling.md", md);
  if (!s.markdown.empty()) {
    const fs::path pictures = fs::path(s.markdown).parent_path() / "bench";
    for (const char* what : {"time", "memory", "accuracy"})
      fs::copy_file(folder / plotName(s, what), pictures / plotName(s, what), fs::copy_options::overwrite_existing);
    replaceSection(s.markdown, "scaling " + presetsName(s), md);
  }
  std::cout << "wrote " << (folder / "scaling.json").string() << ", scaling.csv, scaling.md and the plots"
            << (s.markdown.empty() ? "" : "; updated " + s.markdown) << "\n";
}

} // namespace vlf::cli
