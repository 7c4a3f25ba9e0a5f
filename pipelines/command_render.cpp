// vlf render SCENE [--field FIELD.vdb] [camera options] -o OUT.exr: render a
// view of a static scene from its light field (loaded, or built here).
#include "io/atomic_file.h"
#include "render/camera.h"
#include "commands.h"
#include "scene_vtk.h"
#include "util/error.h"
#include "io/field_file.h"
#include "io/image.h"
#include "render_view.h"
#include "render/renderer.h"
#include "io/text_file.h"
#include "summary.h"
#include "util/seconds.h"

#include <chrono>
#include <filesystem>
#include <iostream>
#include <map>
#include <memory>

namespace vlf::cli {

namespace {

const std::map<std::string, FieldMode> shadingModes = {
    {"hybrid", FieldMode::Hybrid}, {"elements", FieldMode::Elements}, {"lookup", FieldMode::Lookup}};

// A field file is built already: the options of a build do not apply.
void refuseBuildOptions(const CLI::App& command, const std::string& fieldFile) {
  for (const char* option : {"--quality", "--directions", "--resolution", "--element-size", "--tolerance", "--max-memory"})
    if (command.count(option) > 0)
      throw InputError(std::string(option) + ": sets how a field is built; --field " + fieldFile +
                       " loads one already built");
}

void printRender(const Camera& camera, const RenderOptions& options, const std::string& shading,
                 const RenderedView& view, const ObjectOptions& object) {
  std::cout << "render: " << camera.width << "x" << camera.height << ", " << options.samplesPerPixel << " spp, "
            << shading << " shading";
  if (options.mode == FieldMode::Hybrid) std::cout << ", " << options.lightSamples << " light samples";
  std::cout << ", " << view.renderSeconds << " s\n";
  if (!view.objectReport.is_null())
    std::cout << "object: " << object.object << ", shading " << object.shading << ", shadows " << object.shadows
              << ", " << view.objectSeconds * 1e3 << " ms per move\n";
}

// --report: timings, the field's build and, with an object, its energy;
// loadSeconds is what reading fieldFile took ("" when the field was built):
// its subfields and transport, when the object needs them, are read in the
// object's seconds_static_setup.
void writeRenderReport(const std::string& path, const std::string& scene, const Camera& camera,
                       const RenderedView& view, const LightField& field, const std::string& fieldFile,
                       double loadSeconds) {
  nlohmann::json report = {{"units", unitsJson()},        {"scene", scene},
                           {"camera", cameraJson(camera)}, {"render_seconds", view.renderSeconds},
                           {"field", field.stats.toJson()}, {"object", view.objectReport}};
  if (!fieldFile.empty())
    report["field_file"] = {{"load_seconds", loadSeconds}, {"bytes", std::filesystem::file_size(fieldFile)}};
  writeTextFile(path, report.dump(2) + "\n");
}

} // namespace

void addRenderCommand(CLI::App& app) {
  struct Options {
    std::string scene, field, output, png, report, shading = "hybrid";
    double exposure = 0.0;
    CameraOptions camera;
    int spp = 4, edgeSpp = RenderOptions().edgeSamplesPerPixel, lightSamples = 4, threads = 0;
    FieldOptions build;
    ObjectOptions object;
  };
  auto o = std::make_shared<Options>();
  CLI::App* command = app.add_subcommand("render", "Render a view of a static scene from its light field");
  command->add_option("scene", o->scene, "Scene file (.obj with its .mtl, or .vtp)")->required();
  command->add_option("--field", o->field, "Field file from `vlf build` (.vdb); without it the field is built here");
  o->camera.add(*command, "512");
  command->add_option("-o,--output", o->output, "Radiance image to write (.exr)")->required();
  command->add_option("--png", o->png, "Also write a tone-mapped sRGB PNG");
  command->add_option("--exposure", o->exposure, "PNG exposure, in stops")->capture_default_str();
  command->add_option("--spp", o->spp, "Primary samples per pixel (any count)")->capture_default_str();
  command->add_option("--edge-spp", o->edgeSpp, "Primary samples per pixel on geometric edges (<= --spp: none extra)")
      ->capture_default_str();
  command->add_option("--light-samples", o->lightSamples, "Shadow rays per primary sample (hybrid shading)")
      ->capture_default_str();
  command->add_option("--shading", o->shading, "hybrid (direct light per pixel), elements or lookup")
      ->check(CLI::IsMember({"hybrid", "elements", "lookup"}))
      ->capture_default_str();
  command->add_option("--threads", o->threads, "Worker threads (0: all cores); images do not depend on it");
  command->add_option("--report", o->report, "Write timings and, with an object, its energy balance as JSON");
  o->build.add(*command);
  o->object.add(*command);
  command->callback([o, command] {
    limitThreads(o->threads);
    RenderOptions options;
    options.samplesPerPixel = o->spp;
    options.edgeSamplesPerPixel = o->edgeSpp;
    options.lightSamples = o->lightSamples;
    options.mode = shadingModes.at(o->shading);
    options.validate(); // before the field is built: that can take minutes
    const std::optional<DynamicObject> object = o->object.resolve();
    checkWritable(o->output);
    if (!o->png.empty()) checkWritable(o->png);
    if (!o->report.empty()) checkWritable(o->report);
    if (!o->field.empty()) refuseBuildOptions(*command, o->field);

    const Scene scene = loadSceneFile(o->scene);
    const Camera camera = o->camera.resolve(scene);
    const auto loading = std::chrono::steady_clock::now();
    const LightField field = o->field.empty()
                                 ? buildLightField(scene, o->build.resolve(scene), o->build.buildOptions())
                                 : loadLightField(o->field, scene, false);
    const double loadSeconds = secondsSince(loading);
    if (o->field.empty()) printFieldSummary(field, std::cout);

    const RenderedView view = renderView(scene, field, camera, options, object, o->object);
    writeExr(view.image, o->output);
    if (!o->png.empty()) writePng(view.image, o->png, o->exposure);
    printRender(camera, options, o->shading, view, o->object);
    if (!o->report.empty()) writeRenderReport(o->report, o->scene, camera, view, field, o->field, loadSeconds);
    std::cout << "wrote " << o->output << (o->png.empty() ? "" : " and " + o->png) << "\n";
  });
}

} // namespace vlf::cli
