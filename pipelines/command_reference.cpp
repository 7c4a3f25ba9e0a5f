// vlf reference SCENE [camera options] -o OUT.exr: the
// unbiased path-traced image of the scene (with the dynamic object, if one is
// given) and, beside it, the variance of each pixel's estimate.
#include "io/atomic_file.h"
#include "commands.h"
#include "util/error.h"
#include "io/image.h"
#include "render/image_metrics.h"
#include "object_options.h"
#include "render/path_tracer.h"
#include "scene_vtk.h"
#include "summary.h"
#include "io/text_file.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <iostream>
#include <memory>

namespace vlf::cli {

namespace {

// OUT.exr -> OUT.variance.exr, in the same folder.
std::filesystem::path variancePath(const std::filesystem::path& output) {
  std::filesystem::path path = output;
  return path.replace_extension(".variance.exr");
}

} // namespace

void addReferenceCommand(CLI::App& app) {
  struct Options {
    std::string scene, output, variance, png, report;
    CameraOptions camera;
    ObjectOptions object;
    PathTracerOptions tracer;
    double exposure = 0.0;
    int threads = 0;
  };
  auto o = std::make_shared<Options>();
  CLI::App* command =
      app.add_subcommand("reference", "Path-trace an unbiased reference image, with its per-pixel variance");
  command->add_option("scene", o->scene, "Scene file (.obj with its .mtl, or .vtp)")->required();
  o->camera.add(*command, "512");
  command->add_option("-o,--output", o->output, "Radiance image to write (.exr)")->required();
  command->add_option("--variance", o->variance, "Variance image (.exr; default: OUT.variance.exr beside the output)");
  command->add_option("--png", o->png, "Also write a tone-mapped sRGB PNG");
  command->add_option("--exposure", o->exposure, "PNG exposure, in stops")->capture_default_str();
  command->add_option("--spp", o->tracer.samplesPerPixel, "Paths per pixel (at least 2)")->capture_default_str();
  command->add_option("--min-bounces", o->tracer.minBounces, "Bounces before Russian roulette may end a path")
      ->capture_default_str();
  command->add_option("--seed", o->tracer.seed, "Seed: independent images for different seeds")->capture_default_str();
  command->add_option("--threads", o->threads, "Worker threads (0: all cores); images do not depend on it");
  command->add_option("--report", o->report, "Write the rays, time and noise level as JSON");
  o->object.add(*command, false);
  command->callback([o] {
    limitThreads(o->threads);
    o->tracer.validate();
    if (!std::isfinite(o->exposure)) throw InputError("--exposure: must be a finite number of stops");
    const std::optional<DynamicObject> object = o->object.resolve();
    const std::filesystem::path variance = o->variance.empty() ? variancePath(o->output) : std::filesystem::path(o->variance);
    if (std::filesystem::weakly_canonical(variance) == std::filesystem::weakly_canonical(o->output))
      throw InputError("--variance " + variance.string() + ": is the output image itself");
    for (const std::string& path : {o->output, variance.string(), o->png, o->report})
      if (!path.empty()) checkWritable(path);

    const Scene staticScene = loadSceneFile(o->scene);
    const Camera camera = o->camera.resolve(staticScene);
    const Scene scene = object ? placeObject(staticScene, *object) : staticScene;
    const ReferenceImage reference = pathTrace(scene, camera, o->tracer);

    writeExr(reference.radiance, o->output);
    writeExr(reference.variance, variance);
    if (!o->png.empty()) writePng(reference.radiance, o->png, o->exposure);
    // The noise in one number: the root of the mean variance over the mean radiance.
    const double meanRadiance = meanValue(reference.radiance);
    const double relativeNoise = meanRadiance > 0.0 ? std::sqrt(meanValue(reference.variance)) / meanRadiance : 0.0;
    std::cout << "reference: " << camera.width << "x" << camera.height << ", " << o->tracer.samplesPerPixel
              << " paths per pixel, " << double(reference.rays) / 1e6 << " M rays, " << reference.seconds << " s ("
              << double(reference.rays) / reference.seconds / 1e6 << " M rays/s); relative noise "
              << 100.0 * relativeNoise << "%\n";
    if (!o->report.empty()) {
      const nlohmann::json report = {{"units", unitsJson()},
                                     {"scene", o->scene},
                                     {"camera", cameraJson(camera)},
                                     {"object", o->object.object},
                                     {"width", camera.width},
                                     {"height", camera.height},
                                     {"samples_per_pixel", o->tracer.samplesPerPixel},
                                     {"seed", o->tracer.seed},
                                     {"rays", reference.rays},
                                     {"seconds", reference.seconds},
                                     {"relative_noise", relativeNoise}};
      writeTextFile(o->report, report.dump(2) + "\n");
    }
    std::cout << "wrote " << o->output << " and " << variance.string() << (o->png.empty() ? "" : " and " + o->png)
              << "\n";
  });
}

} // namespace vlf::cli
