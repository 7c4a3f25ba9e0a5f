// The field against the unbiased reference on the Cornell box: the field at
// high quality must agree with the path tracer within stated tolerances.
#include "render/field_shading.h"
#include "render/image_metrics.h"
#include "field/light_field.h"
#include "geometry/obj_loader.h"
#include "render/path_tracer.h"
#include "render/renderer.h"

#include <gtest/gtest.h>

#include <iostream>

using namespace vlf;

namespace {

constexpr int size = 64;

const Scene& cornellBox() {
  static const Scene scene = loadObj(VLF_DATA_DIR "/scenes/cornell-box.obj", true);
  return scene;
}

const LightField& highField() {
  static const LightField field = [] {
    BuildOptions quiet;
    quiet.quiet = true;
    return buildLightField(cornellBox(), FieldParameters::preset(Quality::High, cornellBox()), quiet);
  }();
  return field;
}

ReferenceImage reference(const Scene& scene) {
  PathTracerOptions options;
  options.samplesPerPixel = 2048;
  options.quiet = true;
  return pathTrace(scene, cornellBoxCamera(size, size), options);
}

} // namespace

TEST(ReferenceAgreement, CornellBoxAtHighQuality) {
  const EmbreeScene embree(cornellBox());
  const FieldShading shading(cornellBox(), highField());
  RenderOptions options;
  options.samplesPerPixel = 16;
  options.quiet = true;
  const Image field = render(cornellBox(), embree, shading, cornellBoxCamera(size, size), options);
  const ReferenceImage truth = reference(cornellBox());
  const BlockError bias = blockError(truth.radiance, field);
  const double rmse = relativeRmse(truth.radiance, field, &truth.variance);
  std::cout << "block error " << 100 * bias.relativeMeanError << "%, max block " << 100 * bias.maxBlockError
            << "% at " << bias.worstX << "," << bias.worstY << ", relative RMSE " << 100 * rmse << "%\n";
  // Stated tolerances (measured: 0.50% and 5.8%): the bias below 1.5%; the
  // per-pixel error, which at 64x64 and 16 spp is mostly the shadow rays'
  // noise in the penumbrae, below 8%.
  EXPECT_LT(bias.relativeMeanError, 0.015);
  EXPECT_LT(rmse, 0.08);
  EXPECT_NEAR(meanValue(field), meanValue(truth.radiance), 0.01 * meanValue(truth.radiance));
}
