#include "render/renderer.h"

#include "util/error.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <vector>
#include <limits>
#include <string>

namespace vlf {

namespace {

constexpr int tileSize = 16;

constexpr std::uint32_t background = std::numeric_limits<std::uint32_t>::max();
// Sample keys of a pixel's renderings: the first from 0, the edge samples and
// the penumbra's from these on, so each is a fresh set.
constexpr std::uint32_t edgeKey = 1u << 24, penumbraKey = 1u << 25;
// An emitter's rim is an edge a hundred times brighter on one side than on
// the other: at RenderOptions::edgeSamplesPerPixel its aliasing was a fifth
// of a Cornell box view's squared per-pixel error (docs/BENCHMARKS.md), so
// pixels there take this many times more samples; they are few.
constexpr int emitterEdgeFactor = 8;
constexpr std::uint32_t patternKey = 0x9e3779b9u; // sets the shadow patterns' seeds apart from the samples'

// One rendering of a pixel: its primary samples, each shaded with `settings`.
struct Pass {
  int samples;
  ShadingSettings settings;
  std::uint32_t key;
};

struct PixelValue {
  glm::dvec3 radiance{0.0};
  bool severalSurfaces = false; // the samples saw more than one surface
  bool shadowEdge = false;      // the shadow rays did not all agree
};

class PixelRenderer {
public:
  PixelRenderer(const Scene& scene, const EmbreeScene& embree, const SurfaceShader& shader, const Camera& camera)
      : scene_(scene), embree_(embree), shader_(shader), camera_(camera), surface_(planarSurfaces(scene)) {
    for (std::size_t t = 0; t < scene.triangleCount(); ++t) {
      if (surface_[t] >= emits_.size()) emits_.resize(surface_[t] + 1, false);
      if (scene.material(t).emission != glm::dvec3(0.0)) emits_[surface_[t]] = true;
    }
  }

  // Whether the surface (an id from surfaceAt) emits light.
  bool emits(std::uint32_t surface) const { return surface != background && emits_[surface]; }

  // The surface seen through (px, py), or background.
  std::uint32_t surfaceAt(double px, double py) const {
    const auto hit = embree_.intersect(camera_.eye, camera_.rayDirection(px, py), 0.0, std::numeric_limits<double>::infinity());
    return hit ? surface_[hit->triangle] : background;
  }

  // `pass.samples` stratified primary rays. Sample k's shadow rays are the
  // k-th run of the pixel's pattern for this pass, so that the pixel's rays
  // together are stratified over the emitters.
  PixelValue radiance(int x, int y, const Pass& pass) const {
    const auto pixel = std::uint32_t(y) * std::uint32_t(camera_.width) + std::uint32_t(x);
    const std::uint32_t pattern = pcgHash(pixel ^ pcgHash(pass.key ^ patternKey));
    PixelValue result;
    std::uint32_t first = 0;
    bool visible = false, hidden = false;
    for (int k = 0; k < pass.samples; ++k) {
      SampleRandom random(pixel, std::uint32_t(k) + pass.key,
                          LightPattern{pattern, std::uint32_t(k) * std::uint32_t(pass.settings.lightSamples)});
      const Stratum cell = stratum(k, pass.samples);
      const glm::dvec2 offset = cell.lower + cell.size * glm::dvec2(random.uniform(), random.uniform());
      const glm::dvec3 direction = camera_.rayDirection(x + offset.x, y + offset.y);
      const auto hit = embree_.intersect(camera_.eye, direction, 0.0, std::numeric_limits<double>::infinity());
      const std::uint32_t surface = hit ? surface_[hit->triangle] : background;
      if (k == 0) first = surface;
      else if (surface != first) result.severalSurfaces = true;
      if (!hit) continue; // the black background
      const glm::dvec3 p0 = scene_.vertex(hit->triangle, 0), p1 = scene_.vertex(hit->triangle, 1),
                       p2 = scene_.vertex(hit->triangle, 2);
      const SurfacePoint point{hit->triangle, hit->u, hit->v, (1.0 - hit->u - hit->v) * p0 + hit->u * p1 + hit->v * p2};
      result.radiance += cell.weight * shader_.radiance(embree_, point, -direction, pass.settings, random);
      switch (random.visibility) {
      case Visibility::Unlit: break;
      case Visibility::Visible: visible = true; break;
      case Visibility::Hidden: hidden = true; break;
      case Visibility::Partial:
      case Visibility::Unknown: result.shadowEdge = true; break;
      }
    }
    if (visible && hidden) result.shadowEdge = true;
    return result;
  }

private:
  const Scene& scene_;
  const EmbreeScene& embree_;
  const SurfaceShader& shader_;
  const Camera& camera_;
  std::vector<std::uint32_t> surface_;
  std::vector<bool> emits_; // per planar surface
};

// Whether any pixel of the 3x3 neighbourhood of (x, y) within the image has `flags` set.
bool anyAround(const std::vector<char>& flags, int width, int height, int x, int y) {
  for (int ny = std::max(0, y - 1); ny <= std::min(height - 1, y + 1); ++ny)
    for (int nx = std::max(0, x - 1); nx <= std::min(width - 1, x + 1); ++nx)
      if (flags[std::size_t(ny) * width + nx]) return true;
  return false;
}

// The image in tiles of tileSize pixels, rendered in parallel.
struct Tiling {
  int width, height;
  template <class Work> void forEach(Work&& work) const {
    const int tilesX = (width + tileSize - 1) / tileSize, tilesY = (height + tileSize - 1) / tileSize;
    tbb::parallel_for(tbb::blocked_range<int>(0, tilesX * tilesY, 1), [&](const tbb::blocked_range<int>& tiles) {
      for (int tile = tiles.begin(); tile != tiles.end(); ++tile) {
        const int x0 = tile % tilesX * tileSize, y0 = tile / tilesX * tileSize;
        work(x0, y0, std::min(x0 + tileSize, width), std::min(y0 + tileSize, height));
      }
    });
  }
};

enum EdgeKind : char { NoEdge = 0, SurfaceEdge, EmitterEdge };

// Where the surface seen at a pixel centre differs from a neighbour's: the
// pixels near geometric edges, known before shading, and which of them have
// an emitter on one side.
std::vector<char> edgesBetweenCentres(const PixelRenderer& pixels, const Tiling& tiling) {
  const int width = tiling.width, height = tiling.height;
  std::vector<std::uint32_t> centre(std::size_t(width) * height);
  tiling.forEach([&](int x0, int y0, int x1, int y1) {
    for (int y = y0; y < y1; ++y)
      for (int x = x0; x < x1; ++x) centre[std::size_t(y) * width + x] = pixels.surfaceAt(x + 0.5, y + 0.5);
  });
  std::vector<char> edge(centre.size(), 0);
  tiling.forEach([&](int x0, int y0, int x1, int y1) {
    for (int y = y0; y < y1; ++y)
      for (int x = x0; x < x1; ++x) {
        const std::uint32_t own = centre[std::size_t(y) * width + x];
        for (int ny = std::max(0, y - 1); ny <= std::min(height - 1, y + 1); ++ny)
          for (int nx = std::max(0, x - 1); nx <= std::min(width - 1, x + 1); ++nx)
            if (const std::uint32_t other = centre[std::size_t(ny) * width + nx]; other != own) {
              char& kind = edge[std::size_t(y) * width + x];
              kind = std::max<char>(kind, pixels.emits(own) || pixels.emits(other) ? EmitterEdge : SurfaceEdge);
            }
      }
  });
  return edge;
}

// A pixel's renderings: the first, and the penumbra's, each with more
// samples on geometric edges. Adaptive shadow rays (hybrid shading with a
// shader that reports what its rays saw) start with a quarter of
// RenderOptions::lightSamples and take twice that in penumbrae; an edge
// pixel's shadow rays are the same total, spread over its samples.
struct Passes {
  bool adaptiveLight;
  Pass first, edgeFirst, penumbra, edgePenumbra, emitterEdgeFirst, emitterEdgePenumbra;
  const Pass& firstFor(char edge) const { return edge == EmitterEdge ? emitterEdgeFirst : edge ? edgeFirst : first; }
  const Pass& penumbraFor(char edge) const {
    return edge == EmitterEdge ? emitterEdgePenumbra : edge ? edgePenumbra : penumbra;
  }
};

Passes passesFor(const RenderOptions& options, const SurfaceShader& shader) {
  const bool adaptiveLight = options.mode == FieldMode::Hybrid && shader.reportsVisibility();
  const int firstLight = adaptiveLight ? std::max(1, options.lightSamples / 4) : options.lightSamples;
  const int penumbraLight = 2 * options.lightSamples;
  const int emitterEdgeSamples = emitterEdgeFactor * options.edgeSamplesPerPixel;
  const auto perSample = [&](int perPixelSample, int samples) {
    return std::max(1, perPixelSample * options.samplesPerPixel / std::max(1, samples));
  };
  const auto pass = [&](int samples, int light, std::uint32_t key) {
    return Pass{samples, {options.mode, perSample(light, samples)}, key};
  };
  return {adaptiveLight,
          pass(options.samplesPerPixel, firstLight, 0),
          pass(options.edgeSamplesPerPixel, firstLight, edgeKey),
          pass(options.samplesPerPixel, penumbraLight, penumbraKey),
          pass(options.edgeSamplesPerPixel, penumbraLight, edgeKey | penumbraKey),
          pass(emitterEdgeSamples, firstLight, edgeKey),
          pass(emitterEdgeSamples, penumbraLight, edgeKey | penumbraKey)};
}

} // namespace

void RenderOptions::validate() const {
  if (samplesPerPixel < 1) throw ParameterError("samplesPerPixel", std::to_string(samplesPerPixel) + ": must be at least 1");
  if (edgeSamplesPerPixel < 1)
    throw ParameterError("edgeSamplesPerPixel", std::to_string(edgeSamplesPerPixel) + ": must be at least 1");
  if (lightSamples < 1)
    throw ParameterError("lightSamples", std::to_string(lightSamples) + ": must be at least 1");
}

Image render(const Scene& scene, const EmbreeScene& embree, const SurfaceShader& shader, const Camera& camera,
             const RenderOptions& options) {
  camera.validate();
  options.validate();

  Image image(camera.width, camera.height);
  const PixelRenderer pixels(scene, embree, shader, camera);
  const Tiling tiling{camera.width, camera.height};
  const bool adaptive = options.edgeSamplesPerPixel > options.samplesPerPixel;
  const std::vector<char> knownEdges = adaptive ? edgesBetweenCentres(pixels, tiling) : std::vector<char>();
  const Passes passes = passesFor(options, shader);
  const std::size_t pixelCount = std::size_t(camera.width) * camera.height;
  std::vector<char> edge(passes.adaptiveLight ? pixelCount : 0), shadowEdge(passes.adaptiveLight ? pixelCount : 0);
  Progress progress("rendering", (passes.adaptiveLight ? 2 : 1) * pixelCount, "pixels", options.quiet,
                    options.observer);
  tiling.forEach([&](int x0, int y0, int x1, int y1) {
    for (int y = y0; y < y1; ++y)
      for (int x = x0; x < x1; ++x) {
        // An edge seen from the centres is known before shading; one that only
        // the pixel's own samples find takes it again.
        const std::size_t i = std::size_t(y) * camera.width + x;
        const char knownEdge = adaptive ? knownEdges[i] : char(NoEdge);
        PixelValue value = pixels.radiance(x, y, passes.firstFor(knownEdge));
        const bool foundEdge = adaptive && !knownEdge && value.severalSurfaces;
        if (foundEdge) value = pixels.radiance(x, y, passes.edgeFirst);
        image.at(x, y) = glm::vec3(value.radiance);
        if (passes.adaptiveLight) {
          edge[i] = foundEdge ? char(SurfaceEdge) : knownEdge;
          shadowEdge[i] = value.shadowEdge;
        }
      }
    progress.advance(std::size_t(x1 - x0) * (y1 - y0));
  });
  // Penumbrae: pixels whose first rays, or a neighbour's, disagree. The
  // neighbours catch a penumbra's faint fringe, where a pixel's few first
  // rays can all agree by chance. An edge pixel whose share of the
  // penumbra's rays is no more than it had keeps its first rendering.
  if (passes.adaptiveLight)
    tiling.forEach([&](int x0, int y0, int x1, int y1) {
      for (int y = y0; y < y1; ++y)
        for (int x = x0; x < x1; ++x) {
          const char onEdge = edge[std::size_t(y) * camera.width + x];
          const Pass& again = passes.penumbraFor(onEdge);
          if (again.settings.lightSamples > passes.firstFor(onEdge).settings.lightSamples &&
              anyAround(shadowEdge, camera.width, camera.height, x, y))
            image.at(x, y) = glm::vec3(pixels.radiance(x, y, again).radiance);
        }
      progress.advance(std::size_t(x1 - x0) * (y1 - y0));
    });
  progress.finish();
  return image;
}

} // namespace vlf
