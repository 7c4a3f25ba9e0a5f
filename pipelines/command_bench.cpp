// vlf bench: run time against error. For the Cornell box (alone, and with the
// sphere placed in it), a path-traced ground truth; the path tracer's own
// convergence curve; and a sweep of field qualities, each with its build,
// render, further-view and move times, memory, file size and error. Writes
// bench.json, bench.csv, a log-log plot per configuration and a Markdown
// summary to the folder -o, and, only when --markdown names a file (such as
// docs/BENCHMARKS.md), replaces its section there.
#include "io/atomic_file.h"
#include "bench_object.h"
#include "bench_plot.h"
#include "bench_reference.h"
#include "commands.h"
#include "util/error.h"
#include "io/field_file.h"
#include "render/image_metrics.h"
#include "object_options.h"
#include "render/path_tracer.h"
#include "render_view.h"
#include "scene_vtk.h"
#include "io/text_file.h"

#include <nlohmann/json.hpp>

#include <malloc.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <map>
#include <memory>
#include <sstream>
#include <thread>

namespace vlf::cli {

namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;
using nlohmann::json;

double since(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

// The peak resident memory of the process is reset before each build
// (/proc/self/clear_refs, "5"), so each point reports its own peak; the heap's
// free pages go back to the system first, or the last build's would count.
void resetPeakMemory() {
  malloc_trim(0);
  std::ofstream("/proc/self/clear_refs") << "5";
}
std::uint64_t peakMemoryBytes() {
  std::ifstream status("/proc/self/status");
  for (std::string line; std::getline(status, line);)
    if (line.rfind("VmHWM:", 0) == 0) return std::stoull(line.substr(6)) * 1024;
  return 0;
}

std::string firstLineWith(const std::string& file, const std::string& key) {
  std::ifstream in(file);
  for (std::string line; std::getline(in, line);)
    if (line.rfind(key, 0) == 0) {
      std::string value = line.substr(line.find_first_of(":=") + 1);
      value.erase(0, value.find_first_not_of(" \t\""));
      value.erase(value.find_last_not_of(" \t\"") + 1);
      return value;
    }
  return "unknown";
}

// "24683612 kB" -> "23.5 GiB"
std::string memoryText(const std::string& meminfo) {
  std::ostringstream s;
  s << std::fixed << std::setprecision(1) << std::atof(meminfo.c_str()) / 1048576.0 << " GiB";
  return s.str();
}

json machine() {
  return {{"cpu", firstLineWith("/proc/cpuinfo", "model name")},
          {"cores", std::thread::hardware_concurrency()},
          {"memory", memoryText(firstLineWith("/proc/meminfo", "MemTotal"))},
          {"os", firstLineWith("/etc/os-release", "PRETTY_NAME")},
          {"compiler", std::string("g++ ") + __VERSION__}};
}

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

std::string percent(double value) {
  std::ostringstream s;
  s << std::fixed << std::setprecision(value < 0.1 ? 2 : 1) << 100.0 * value << "%";
  return s.str();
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

// Replaces the text between the markers in `file`, or appends it with them.
void replaceSection(const fs::path& file, const std::string& name, const std::string& text) {
  const std::string begin = "<!-- vlf bench " + name + ": begin (written by vlf bench, do not edit) -->";
  const std::string end = "<!-- vlf bench " + name + ": end -->";
  std::string content;
  if (fs::exists(file)) {
    std::ifstream in(file);
    content.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }
  const std::string section = begin + "\n" + text + end + "\n";
  const std::size_t a = content.find(begin), b = content.find(end);
  if (a != std::string::npos && b != std::string::npos && b > a)
    content.replace(a, b + end.size() + 1 - a, section);
  else
    content += (content.empty() || content.back() == '\n' ? "\n" : "\n\n") + section;
  writeTextFile(file, content);
}

} // namespace

void addBenchCommand(CLI::App& app) {
  struct Options {
    std::string scene = VLF_DEFAULT_SCENE, output, markdown, size = "256";
    bool quick = false;
    int referenceSpp = 0, spp = 4, edgeSpp = RenderOptions().edgeSamplesPerPixel, lightSamples = 16,
        threads = 0;
  };
  auto o = std::make_shared<Options>();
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
                      "Paths per pixel of the ground truth (default 4096, 1024 with --quick)");
  command->add_option("--spp", o->spp, "Primary samples per pixel of the field's renders")->capture_default_str();
  command->add_option("--edge-spp", o->edgeSpp, "Primary samples per pixel on geometric edges (<= --spp: none extra)")
      ->capture_default_str();
  command->add_option("--light-samples", o->lightSamples, "Shadow rays per primary sample of the field's renders")
      ->capture_default_str();
  command->add_option("--threads", o->threads, "Worker threads (0: all cores)");
  command->callback([o] {
    limitThreads(o->threads);
    const auto [width, height] = parseSize(o->size);
    if (std::min(width, height) < 16 || std::max(width, height) > 4096)
      throw InputError("--size " + o->size + ": each side must be 16..4096 pixels");
    const std::string sizeText = std::to_string(width) + "x" + std::to_string(height);
    const int referenceSpp = o->referenceSpp > 0 ? o->referenceSpp : (o->quick ? 1024 : 4096);
    if (referenceSpp < 16) throw InputError("--reference-spp " + std::to_string(referenceSpp) + ": must be at least 16");
    RenderOptions renderOptions;
    renderOptions.samplesPerPixel = o->spp;
    renderOptions.edgeSamplesPerPixel = o->edgeSpp;
    renderOptions.lightSamples = o->lightSamples;
    renderOptions.quiet = true;
    renderOptions.validate();
    const bool markdown = !o->markdown.empty();
    if (markdown) checkWritable(o->markdown);
    createOutputFolder("--output-dir", o->output);
    const fs::path folder = o->output;
    for (const char* name : {"bench.json", "bench.csv", "summary.md"}) checkWritable(folder / name);

    const Scene scene = loadSceneFile(o->scene);
    const Camera camera = cornellBoxCamera(width, height);
    // A further view: the field is view-independent, so a second view costs a render alone.
    Camera further = camera;
    further.eye = {120.0, 420.0, -350.0};
    further.at = {330.0, 150.0, 300.0};

    std::vector<Configuration> configurations(2);
    configurations[0].name = "cornell";
    configurations[1].name = "cornell-sphere";
    ObjectOptions& sphere = configurations[1].objectOptions;
    sphere.object = "sphere";
    sphere.scale = 80.0;
    sphere.translate = "370,80,110";
    for (Configuration& c : configurations) c.object = c.objectOptions.resolve();

    const std::vector<SweepPoint> points = sweepPoints(scene, o->quick);
    // The summary's pictures: beside the Markdown file (in bench/) when it
    // is updated, so that they are committed with it; else beside the summary.
    const fs::path pictures = markdown ? fs::path(o->markdown).parent_path() / "bench" : folder;
    if (markdown) createOutputFolder("--markdown", pictures);
    const auto plotLink = [&](const std::string& name) {
      return markdown ? (fs::path("bench") / name).string() : name;
    };
    json report = {{"machine", machine()},   {"scene", o->scene},  {"width", width}, {"height", height},
                   {"quick", o->quick},      {"reference_spp", referenceSpp}, {"render_spp", o->spp},
                   {"light_samples", o->lightSamples}, {"configurations", json::array()}};
    std::ostringstream csv;
    csv << "configuration,kind,label,directions,resolution,element_size,tolerance,build_s,render_s,further_view_s,"
           "move_s,peak_memory_bytes,file_bytes,block_error,relative_rmse,reference_s_to_equal_rmse\n";
    std::ostringstream md;
    const json m = report["machine"];
    md << "## `vlf bench" << (o->quick ? " --quick" : "") << "`: run time against error\n\n"
       << "Written by `./vlf bench" << (o->quick ? " --quick" : "") << " -o " << o->output
       << (markdown ? " --markdown " + o->markdown : "") << "` (" << sizeText
       << ", ground truth " << referenceSpp << " paths per pixel, field renders " << o->spp << " spp ("
       << renderOptions.edgeSamplesPerPixel << " on edges) x " << o->lightSamples << " light samples, hybrid shading) on " << m["cpu"].get<std::string>() << ", "
       << m["cores"].get<unsigned>() << " cores, " << m["memory"].get<std::string>() << ", "
       << m["os"].get<std::string>() << ". Errors are against the ground truth with its own variance taken out "
       << "(src/render/image_metrics.h): the 8x8-block error measures bias, the per-pixel relative RMSE what a viewer "
       << "sees. *Reference to equal RMSE* is the path tracer's time to the field's RMSE on its measured curve "
       << "(1/sqrt(time) beyond it, marked ~). *First view* is everything from the scene to the image: the build, "
       << "and with an object its set-up over the field, its first placement (*move*) and the render; a *further "
       << "view* is a render (and a move) alone.\n\n";

    for (const Configuration& configuration : configurations) {
      const Scene seen = configuration.object ? placeObject(scene, *configuration.object) : scene;
      const ReferenceImage truth = cachedReference(seen, camera, referenceSpp, 0, folder, configuration.name);
      const std::vector<int> materials = pixelMaterials(seen, camera);

      // The path tracer's own curve: independent renders (seed 1) at growing spp.
      std::vector<CurvePoint> curve;
      for (int spp = 4; spp <= referenceSpp / 4; spp *= 2) {
        PathTracerOptions options;
        options.samplesPerPixel = spp;
        options.seed = 1;
        options.quiet = true;
        const ReferenceImage r = pathTrace(seen, camera, options);
        curve.push_back({spp, r.seconds, blockError(truth.radiance, r.radiance).relativeMeanError,
                         relativeRmse(truth.radiance, r.radiance, &truth.variance)});
        std::cout << "bench: " << configuration.name << ": path tracer " << spp << " spp, " << seconds(r.seconds)
                  << ", RMSE " << percent(curve.back().rmse) << std::endl;
        csv << configuration.name << ",path_tracer," << spp << " spp,,,,,," << r.seconds << ",,,,,"
            << curve.back().blockError << "," << curve.back().rmse << ",\n";
      }

      json fieldRows = json::array();
      md << "### " << configuration.name
         << (configuration.object ? " (the 1280-triangle sphere on the floor, default modes)" : "") << "\n\n"
         << "| field | build | render | first view | further view | move | peak memory | file | block error | "
            "RMSE | reference to equal RMSE | first view sooner | further view sooner |\n"
         << "|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
      PlotSeries pathTracer{"path tracer", {}, {}, true, 200, 30, 30};
      PlotSeries firstView{"field: first view", {}, {}, false, 30, 90, 200};
      PlotSeries furtherView{"field: further view (render)", {}, {}, false, 30, 160, 60};
      PlotSeries extrapolated{"path tracer, 1/sqrt(time) beyond", {}, {}, true, 240, 160, 160};
      for (const CurvePoint& p : curve) {
        pathTracer.x.push_back(p.seconds);
        pathTracer.y.push_back(p.rmse);
      }
      json defaultRow, tightRow; // the default preset, and the tolerance 1e-5 variation of it
      for (std::size_t i = 0; i < points.size(); ++i) {
        const SweepPoint& point = points[i];
        BuildOptions buildOptions;
        buildOptions.quiet = true;
        resetPeakMemory();
        const auto buildStart = Clock::now();
        const LightField field = buildLightField(scene, point.parameters, buildOptions);
        const double buildSeconds = since(buildStart);
        const std::uint64_t peak = peakMemoryBytes();
        const fs::path fieldFile = folder / ".bench-field.vdb";
        saveLightField(field, scene, fieldFile);
        const std::uintmax_t fileBytes = fs::file_size(fieldFile);
        fs::remove(fieldFile);

        const RenderedView view =
            renderView(scene, field, camera, renderOptions, configuration.object, configuration.objectOptions);
        const RenderedView furtherRender =
            renderView(scene, field, further, renderOptions, configuration.object, configuration.objectOptions);
        const double firstSeconds = buildSeconds + view.objectSetupSeconds + view.objectSeconds + view.renderSeconds;
        const double furtherSeconds = furtherRender.renderSeconds + furtherRender.objectSeconds;
        const double block = blockError(truth.radiance, view.image).relativeMeanError;
        const double rmse = relativeRmse(truth.radiance, view.image, &truth.variance);
        const auto [referenceSeconds, extrapolated] = timeToReach(curve, rmse);
        if (!allFinite(view.image)) throw std::runtime_error("bench: the " + point.label + " render is not finite");
        std::cout << "bench: " << configuration.name << ": [" << i + 1 << "/" << points.size() << "] "
                  << point.label << ": build " << seconds(buildSeconds) << ", render " << seconds(view.renderSeconds)
                  << ", RMSE " << percent(rmse) << ", block " << percent(block) << std::endl;
        const FieldParameters& p = point.parameters;
        fieldRows.push_back({{"label", point.label},
                             {"parameters", p.toJson()},
                             {"build_seconds", buildSeconds},
                             {"render_seconds", view.renderSeconds},
                             {"move_seconds", view.objectSeconds},
                             {"first_view_seconds", firstSeconds},
                             {"further_view_seconds", furtherSeconds},
                             {"peak_memory_bytes", peak},
                             {"file_bytes", fileBytes},
                             {"block_error", block},
                             {"relative_rmse", rmse},
                             {"reference_seconds_to_equal_rmse", referenceSeconds},
                             {"reference_time_extrapolated", extrapolated},
                             {"surfaces", surfaceMeans(seen, materials, view.image, truth.radiance)},
                             {"build", field.stats.toJson()},
                             {"object", view.objectReport}});
        if (point.label == "default") defaultRow = fieldRows.back();
        if (point.label == "tolerance 1e-05") tightRow = fieldRows.back();
        csv << configuration.name << ",field," << point.label << "," << p.directions << "," << p.resolution << ","
            << p.elementSize << "," << p.tolerance << "," << buildSeconds << "," << view.renderSeconds << ","
            << furtherSeconds << "," << view.objectSeconds << "," << peak << "," << fileBytes << "," << block << ","
            << rmse << "," << referenceSeconds << "\n";
        md << "| " << point.label << " | " << seconds(buildSeconds) << " | " << seconds(view.renderSeconds) << " | "
           << seconds(firstSeconds) << " | " << seconds(furtherSeconds) << " | "
           << (configuration.object ? seconds(view.objectSeconds) : "-") << " | " << std::fixed
           << std::setprecision(0) << double(peak) / 1048576.0 << " MB | " << double(fileBytes) / 1048576.0
           << " MB | " << percent(block) << " | " << percent(rmse) << " | " << (extrapolated ? "~" : "")
           << seconds(referenceSeconds) << " | " << std::setprecision(1) << referenceSeconds / firstSeconds
           << "x | " << std::setprecision(0) << referenceSeconds / furtherSeconds << "x |\n";
        firstView.x.push_back(firstSeconds);
        firstView.y.push_back(rmse);
        furtherView.x.push_back(furtherSeconds);
        furtherView.y.push_back(rmse);
      }
      // The path tracer's curve carried on to the field's smallest error.
      const double smallest = *std::min_element(firstView.y.begin(), firstView.y.end());
      if (smallest < curve.back().rmse) {
        extrapolated.x = {curve.back().seconds, timeToReach(curve, smallest).first};
        extrapolated.y = {curve.back().rmse, smallest};
      }
      const std::string plotName = std::string(o->quick ? "quick-" : "full-") + configuration.name + ".png";
      const fs::path plot = folder / plotName;
      writeLogLogPlot({pathTracer, extrapolated, firstView, furtherView},
                      configuration.name + ": per-pixel relative RMSE against time, " + sizeText,
                      "seconds", "relative RMSE", plot);
      md << "\n![" << configuration.name << "](" << plotLink(plotName) << ")\n\nPath tracer: ";
      for (const CurvePoint& p : curve) md << p.spp << " spp " << seconds(p.seconds) << " " << percent(p.rmse) << "; ";
      md << "ground truth " << referenceSpp << " spp, " << seconds(truth.seconds) << ".\n\n";
      if (!defaultRow.is_null()) {
        md << "Mean radiance per surface, default field against the ground truth:";
        for (const auto& [name, surface] : defaultRow["surfaces"].items())
          md << " " << name << " " << (surface["relative_error"].get<double>() >= 0.0 ? "+" : "")
             << percent(surface["relative_error"].get<double>()) << ";";
        md << "\n\n";
      }
      md << workSkipped(defaultRow, tightRow);

      json modeRows = json::array();
      if (configuration.object) {
        // Each object mode at default quality: its cost per move and its error.
        const LightField field = buildLightField(scene, FieldParameters::preset(Quality::Default, scene), [] {
          BuildOptions quiet;
          quiet.quiet = true;
          return quiet;
        }());
        md << "Object modes at default quality (move: the object's light and its effect on the scene, per move):\n\n"
           << "| shading | shadows | move | block error | RMSE |\n|---|---|---|---|---|\n";
        for (const char* shading : {"simple", "advanced", "full", "field"})
          for (const char* shadows : {"none", "hard", "soft", "full", "field"}) {
            ObjectOptions modes = configuration.objectOptions;
            modes.shading = shading;
            modes.shadows = shadows;
            const RenderedView view = renderView(scene, field, camera, renderOptions, configuration.object, modes);
            const double block = blockError(truth.radiance, view.image).relativeMeanError;
            const double rmse = relativeRmse(truth.radiance, view.image, &truth.variance);
            modeRows.push_back({{"shading", shading}, {"shadows", shadows}, {"move_seconds", view.objectSeconds},
                                {"block_error", block}, {"relative_rmse", rmse}});
            std::cout << "bench: " << configuration.name << ": object " << shading << "/" << shadows << ": move "
                      << seconds(view.objectSeconds) << ", RMSE " << percent(rmse) << std::endl;
            csv << configuration.name << ",object_mode," << shading << "/" << shadows << ",,,,,,,,"
                << view.objectSeconds << ",,," << block << "," << rmse << ",\n";
            md << "| " << shading << " | " << shadows << " | " << seconds(view.objectSeconds) << " | "
               << percent(block) << " | " << percent(rmse) << " |\n";
          }
        md << "\n";
      }

      json curveRows = json::array();
      for (const CurvePoint& p : curve)
        curveRows.push_back({{"spp", p.spp}, {"seconds", p.seconds}, {"block_error", p.blockError}, {"relative_rmse", p.rmse}});
      report["configurations"].push_back({{"name", configuration.name},
                                          {"object", configuration.objectOptions.object},
                                          {"ground_truth_seconds", truth.seconds},
                                          {"path_tracer", curveRows},
                                          {"field", fieldRows},
                                          {"object_modes", modeRows}});
    }
    BenchObjectOptions objectOptions;
    objectOptions.folder = folder;
    objectOptions.quick = o->quick;
    objectOptions.size = o->quick ? 64 : 128;
    objectOptions.referenceSpp = referenceSpp;
    report["object"] = benchObject(objectOptions, md, csv);
    writeTextFile(folder / "bench.json", report.dump(2) + "\n");
    writeTextFile(folder / "bench.csv", csv.str());
    writeTextFile(folder / "summary.md", md.str());
    if (markdown) {
      for (const Configuration& c : configurations) {
        const std::string name = std::string(o->quick ? "quick-" : "full-") + c.name + ".png";
        fs::copy_file(folder / name, pictures / name, fs::copy_options::overwrite_existing);
      }
      replaceSection(o->markdown, o->quick ? "quick" : "full", md.str());
    }
    std::cout << "wrote " << (folder / "bench.json").string() << ", bench.csv, summary.md and the plots"
              << (markdown ? "; updated " + o->markdown : "") << "\n";
  });
}

} // namespace vlf::cli
