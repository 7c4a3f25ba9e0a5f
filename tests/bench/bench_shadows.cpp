// Shadow noise at equal render time (issue 16): the Cornell box's default
// camera at 256 x 256, default preset field, hybrid shading; the per-pixel
// relative RMSE against the path tracer (its variance taken out) over the
// penumbra pixels of the blocks and over the whole image. Figures and the
// command: docs/BENCHMARKS.md, "Shadow noise".
//
//   bench_shadows [--reference FILE.exr] [benchmark options]
//
// The reference is path-traced at the start (2048 paths per pixel, some
// minutes); with --reference it is read from FILE.exr and FILE.variance.exr,
// or, where FILE.exr does not exist, traced and written there.
#include "field/emitters.h"
#include "field/light_field.h"
#include "geometry/embree_scene.h"
#include "geometry/obj_loader.h"
#include "io/image.h"
#include "render/camera.h"
#include "render/field_shading.h"
#include "render/image_metrics.h"
#include "render/path_tracer.h"
#include "render/renderer.h"

#include <benchmark/benchmark.h>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <cstring>
#include <filesystem>
#include <iostream>
#include <limits>
#include <string>
#include <vector>

using namespace vlf;

namespace {

constexpr int size = 256;
constexpr int referencePaths = 2048;
constexpr int visibilityRays = 1024; // per pixel, for the penumbra mask

std::filesystem::path referenceFile; // --reference

// Where the direct light of the surface seen through a pixel's centre is
// neither wholly visible nor wholly hidden: the fraction of the emitters'
// unoccluded irradiance that reaches it, from many shadow rays, strictly
// between 0 and 1. Pixels that see no emitter at all (the ceiling) are out.
std::vector<bool> penumbraMask(const Scene& scene, const EmbreeScene& embree, const Camera& camera) {
  const Emitters emitters(scene);
  std::vector<bool> mask(std::size_t(camera.width) * camera.height, false);
  std::vector<char> inside(mask.size(), 0); // vector<bool> is not safe to write from threads
  tbb::parallel_for(tbb::blocked_range<int>(0, camera.height), [&](const tbb::blocked_range<int>& rows) {
    for (int y = rows.begin(); y != rows.end(); ++y)
      for (int x = 0; x < camera.width; ++x) {
        const glm::dvec3 direction = camera.rayDirection(x + 0.5, y + 0.5);
        const auto hit = embree.intersect(camera.eye, direction, 0.0, std::numeric_limits<double>::infinity());
        if (!hit) continue;
        glm::dvec3 normal = scene.normal(hit->triangle);
        if (glm::dot(normal, direction) > 0.0) normal = -normal;
        const glm::dvec3 point = camera.eye + hit->t * direction;
        const double unoccluded = emitters.unoccludedIrradiance(point, normal).x;
        if (unoccluded <= 0.0) continue;
        const double visible =
            emitters.irradiance(embree, point, normal, visibilityRays, std::uint64_t(y) * camera.width + x).x / unoccluded;
        inside[std::size_t(y) * camera.width + x] = visible > 0.0 && visible < 1.0;
      }
  });
  for (std::size_t i = 0; i < mask.size(); ++i) mask[i] = inside[i] != 0;
  return mask;
}

ReferenceImage traceReference(const Scene& scene, const Camera& camera) {
  PathTracerOptions options;
  options.samplesPerPixel = referencePaths;
  options.quiet = true;
  return pathTrace(scene, camera, options);
}

std::filesystem::path variancePath(std::filesystem::path file) { return file.replace_extension(".variance.exr"); }

struct Fixture {
  Scene scene = loadObj(VLF_DATA_DIR "/scenes/cornell-box.obj", true);
  Camera camera = cornellBoxCamera(size, size);
  LightField field;
  EmbreeScene embree{scene};
  ReferenceImage reference;
  std::vector<bool> penumbra;
  std::size_t penumbraPixels = 0;

  Fixture() {
    BuildOptions quiet;
    quiet.quiet = true;
    field = buildLightField(scene, FieldParameters::preset(Quality::Default, scene), quiet);
    if (!referenceFile.empty() && std::filesystem::exists(referenceFile)) {
      reference.radiance = readExr(referenceFile);
      reference.variance = readExr(variancePath(referenceFile));
    } else {
      std::cerr << "path-tracing the reference, " << referencePaths << " paths per pixel\n";
      reference = traceReference(scene, camera);
      if (!referenceFile.empty()) {
        writeExr(reference.radiance, referenceFile);
        writeExr(reference.variance, variancePath(referenceFile));
      }
    }
    if (reference.radiance.width != size || reference.radiance.height != size)
      throw std::runtime_error(referenceFile.string() + ": not a " + std::to_string(size) + "x" +
                               std::to_string(size) + " reference");
    penumbra = penumbraMask(scene, embree, camera);
    for (bool p : penumbra) penumbraPixels += p;
  }
};

const Fixture& fixture() {
  static const Fixture f;
  return f;
}

// One render per iteration at spp primary samples and lightSamples shadow rays each.
void Shadows(benchmark::State& state) {
  const Fixture& f = fixture();
  const FieldShading shading(f.scene, f.field);
  RenderOptions options;
  options.samplesPerPixel = int(state.range(0));
  options.lightSamples = int(state.range(1));
  options.quiet = true;
  Image image;
  for (auto _ : state) {
    image = render(f.scene, f.embree, shading, f.camera, options);
    benchmark::DoNotOptimize(image.pixels.data());
  }
  state.counters["penumbra_rmse_%"] =
      100.0 * relativeRmse(f.reference.radiance, image, &f.reference.variance, 0.05, &f.penumbra);
  state.counters["image_rmse_%"] = 100.0 * relativeRmse(f.reference.radiance, image, &f.reference.variance);
  state.counters["penumbra_pixels"] = double(f.penumbraPixels);
}

} // namespace

// The default (4 x 4), more shadow rays, and a converged direct light: the
// floor that the field's own error puts under the penumbra error.
BENCHMARK(Shadows)
    ->ArgNames({"spp", "light"})
    ->Args({4, 1})
    ->Args({4, 2})
    ->Args({4, 4})
    ->Args({4, 8})
    ->Args({4, 16})
    ->Args({4, 256})
    ->MeasureProcessCPUTime()
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond)
    ->MinTime(2.0);

int main(int argc, char** argv) {
  // --reference FILE is ours; the rest are Google Benchmark's.
  std::vector<char*> rest;
  for (int i = 0; i < argc; ++i) {
    if (std::strcmp(argv[i], "--reference") == 0 && i + 1 < argc) referenceFile = argv[++i];
    else rest.push_back(argv[i]);
  }
  int count = int(rest.size());
  benchmark::Initialize(&count, rest.data());
  if (benchmark::ReportUnrecognizedArguments(count, rest.data())) return 2;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
