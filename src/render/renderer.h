#pragma once
// The CPU renderer: primary rays through a pinhole camera, stratified
// supersampling (more of it on geometric edges), more shadow rays in penumbrae, shading by a
// SurfaceShader (FieldShading for the static scene). Background black. The image depends on nothing but its inputs: not
// on the thread count, nor on the order in which tiles are done.
#include "render/camera.h"
#include "geometry/embree_scene.h"
#include "render/field_shading.h"
#include "io/image.h"
#include "util/progress.h"
#include "geometry/scene.h"

namespace vlf {

struct RenderOptions {
  int samplesPerPixel = 4; // primary rays per pixel, stratified over it; any count >= 1
  // Pixels on a geometric edge (their samples, or the centres of their eight
  // neighbours, see more than one surface) take this many primary rays
  // instead, with the shadow rays per sample cut so that the pixel's shadow
  // rays stay the same: the aliasing of edges is most of a render's per-pixel
  // error at a few samples, and edges are few. Pixels on an emitter's rim
  // take 8 times as many (its contrast is a hundredfold). Below
  // samplesPerPixel: off.
  int edgeSamplesPerPixel = 32;
  FieldShading::Mode mode = FieldShading::Mode::Hybrid;
  // Shadow rays per primary sample (Hybrid). With a shader that reports
  // what its rays saw (FieldShading), each pixel first takes a quarter of
  // them (at least one); where they do not all agree, in the pixel or one of
  // its eight neighbours, a shadow's edge crosses it and it is rendered again
  // with twice as many. Fully lit and fully hidden pixels are exact with one
  // ray (LightSampler's ratio estimator), so the rays go where the noise is,
  // and a Cornell box view costs about what lightSamples everywhere did
  // (docs/BENCHMARKS.md, "Shadow noise"). Other shaders take lightSamples
  // everywhere.
  int lightSamples = 4;
  bool quiet = false;   // no progress on the terminal
  Progress::Observer observer = {};
  // InputError naming --spp, --edge-spp or --light-samples for a count below 1.
  void validate() const;
};

// `scene` and `embree` are the rendered geometry (the same triangles, in the
// same order); `shader` gives the radiance of their surfaces. InputError for an
// invalid camera or sample count.
Image render(const Scene& scene, const EmbreeScene& embree, const SurfaceShader& shader, const Camera& camera,
             const RenderOptions& options);

} // namespace vlf
