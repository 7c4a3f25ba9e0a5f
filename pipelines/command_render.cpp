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

#include <chrono>
#include <filesystem>
#include <iostream>
#include <map>
#include <memory>

namespace vlf::cli {

namespace {

const std::map<std::string, FieldMode> shadingModes = {
    {"hybrid", FieldMode::Hybrid}, {"elements", FieldMode::Elements}, {"lookup", FieldMode::Lookup}};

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
    if (!o->field.empty())
      for (const char* option : {"--quality", "--directions", "--resolution", "--element-size", "--tolerance", "--max-memory"})
        if (command->count(option) > 0)
          throw InputError(std::string(option) + ": sets how a field is built; --field " + o->field +
                           " loads one already built");

    const Scene scene = loadSceneFile(o->scene);
    const Camera camera = o->camera.resolve(scene);
    const auto loading = std::chrono::steady_clock::now();
    const LightField field = o->field.empty()
                                 ? buildLightField(scene, o->build.resolve(scene), o->build.buildOptions())
                                 : loadLightField(o->field, scene);
    const double loadSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - loading).count();
    if (o->field.empty()) printFieldSummary(field, std::cout);

    const RenderedView view = renderView(scene, field, camera, options, object, o->object);
    const Image& image = view.image;
    const double seconds = view.renderSeconds;

    writeExr(image, o->output);
    if (!o->png.empty()) writePng(image, o->png, o->exposure);
    std::cout << "render: " << camera.width << "x" << camera.height << ", " << o->spp << " spp, " << o->shading << " shading";
    if (options.mode == FieldMode::Hybrid) std::cout << ", " << o->lightSamples << " light samples";
    std::cout << ", " << seconds << " s\n";
    if (!view.objectReport.is_null())
      std::cout << "object: " << o->object.object << ", shading " << o->object.shading << ", shadows "
                << o->object.shadows << ", " << view.objectSeconds * 1e3 << " ms per move\n";
    if (!o->report.empty()) {
      nlohmann::json report = {{"units", unitsJson()},        {"scene", o->scene},
                               {"camera", cameraJson(camera)}, {"render_seconds", seconds},
                               {"field", field.stats.toJson()}, {"object", view.objectReport}};
      // What reading --field took; its subfields and transport, when the object
      // needs them, are read in its seconds_static_setup.
      if (!o->field.empty())
        report["field_file"] = {{"load_seconds", loadSeconds}, {"bytes", std::filesystem::file_size(o->field)}};
      writeTextFile(o->report, report.dump(2) + "\n");
    }
    std::cout << "wrote " << o->output << (o->png.empty() ? "" : " and " + o->png) << "\n";
  });
}

} // namespace vlf::cli
