// Field construction on the Cornell box: each preset's build split by phase,
// against Embree's own throughput for the same kind of parallel rays.
#include "geometry/embree_scene.h"
#include "io/field_file.h"
#include "field/light_field.h"
#include "geometry/obj_loader.h"
#include "field/subfield.h"

#include <benchmark/benchmark.h>

#include <filesystem>
#include <unistd.h>

using namespace vlf;

namespace {

const Scene& cornellBox() {
  static const Scene scene = loadObj(VLF_DATA_DIR "/scenes/cornell-box.obj", true);
  return scene;
}

// One direction off the axes, so the rays meet edges at general positions.
SubfieldGrid benchGrid(const Scene& scene, int resolution) {
  const Bounds b = scene.bounds();
  return SubfieldGrid(glm::normalize(glm::dvec3(0.3, -0.8, 0.52)), b.centre(), b.radius(), resolution);
}

void BuildField(benchmark::State& state, Quality quality) {
  const Scene& scene = cornellBox();
  const FieldParameters parameters = FieldParameters::preset(quality, scene);
  BuildOptions options;
  options.quiet = true;
  LightField field;
  for (auto _ : state) field = buildLightField(scene, parameters, options);
  const BuildStats& s = field.stats;
  state.counters["s_trace"] = s.secondsTrace;
  state.counters["s_transport"] = s.secondsTransport;
  state.counters["s_direct"] = s.secondsDirect;
  state.counters["s_propagate"] = s.secondsPropagate;
  state.counters["s_total"] = s.totalSeconds();
  state.counters["trace_rays_per_s"] = double(s.rays) / s.secondsTrace;
  state.counters["crossings"] = double(s.crossings);
  state.counters["elements"] = double(s.elements);
  state.counters["iterations"] = s.iterations;
  state.counters["peak_MB"] = double(s.peakMemoryBytes) / 1e6;
  const std::filesystem::path file =
      std::filesystem::temp_directory_path() / ("vlf-bench-" + std::to_string(getpid()) + ".vdb");
  saveLightField(field, scene, file);
  state.counters["file_MB"] = double(std::filesystem::file_size(file)) / 1e6;
  std::filesystem::remove(file);
}

// Embree's first-hit throughput for one grid of parallel rays, 8-wide coherent
// packets over 4x2 tiles: the ceiling for our all-crossings tracing.
void EmbreePacketFirstHit(benchmark::State& state) {
  const Scene& scene = cornellBox();
  const EmbreeScene embree(scene);
  const int n = 1024;
  const SubfieldGrid grid = benchGrid(scene, n);
  std::int64_t rays = 0;
  for (auto _ : state) {
    RTCIntersectContext context;
    alignas(32) RTCRayHit8 packet;
    alignas(32) int valid[8];
    for (int tj = 0; tj < n; tj += 2)
      for (int ti = 0; ti < n; ti += 4) {
        for (int k = 0; k < 8; ++k) {
          valid[k] = -1;
          embree.startRay(packet.ray, k, grid.rayOrigin(ti + k % 4, tj + k / 4), grid.w);
          packet.ray.tfar[k] = 2.0f;
          packet.hit.geomID[k] = RTC_INVALID_GEOMETRY_ID;
        }
        rtcInitIntersectContext(&context);
        context.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
        rtcIntersect8(valid, embree.handle(), &context, &packet);
        benchmark::DoNotOptimize(packet.hit.primID[0]);
      }
    rays += std::int64_t(n) * n;
  }
  state.counters["rays_per_s"] = benchmark::Counter(double(rays), benchmark::Counter::kIsRate);
}

// Our tracing of the same grid, every crossing of every ray.
void TraceSubfieldAllCrossings(benchmark::State& state) {
  const Scene& scene = cornellBox();
  const EmbreeScene embree(scene);
  const ElementMesh elements(scene, FieldParameters::preset(Quality::Default, scene).elementSize);
  const SubfieldGrid grid = benchGrid(scene, 1024);
  std::int64_t rays = 0, crossings = 0;
  for (auto _ : state) {
    const Subfield field = traceSubfield(embree, scene, elements, grid);
    rays += std::int64_t(field.tracedRays + field.skippedCells);
    crossings += std::int64_t(field.crossings.size());
  }
  state.counters["rays_per_s"] = benchmark::Counter(double(rays), benchmark::Counter::kIsRate);
  state.counters["crossings_per_s"] = benchmark::Counter(double(crossings), benchmark::Counter::kIsRate);
}

} // namespace

BENCHMARK(EmbreePacketFirstHit)->Unit(benchmark::kMillisecond);
BENCHMARK(TraceSubfieldAllCrossings)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BuildField, draft, Quality::Draft)->Unit(benchmark::kSecond)->Iterations(1);
BENCHMARK_CAPTURE(BuildField, default, Quality::Default)->Unit(benchmark::kSecond)->Iterations(1);
BENCHMARK_CAPTURE(BuildField, high, Quality::High)->Unit(benchmark::kSecond)->Iterations(1);
BENCHMARK_MAIN();
