// Rendering from a stored field and moving the dynamic object, on the Cornell
// box at the default preset: the figures of docs/BENCHMARKS.md.
#include "render/camera.h"
#include "geometry/embree_scene.h"
#include "io/field_file.h"
#include "render/field_shading.h"
#include "field/light_field.h"
#include "geometry/obj_loader.h"
#include "object/shader.h"
#include "object/shading.h"
#include "object/placement.h"
#include "render/renderer.h"
#include "geometry/shapes.h"

#include <benchmark/benchmark.h>

#include <filesystem>
#include <unistd.h>

using namespace vlf;

namespace {

struct Fixture {
  Scene scene = loadObj(VLF_DATA_DIR "/scenes/cornell-box.obj", true);
  LightField field;
  Fixture() {
    BuildOptions quiet;
    quiet.quiet = true;
    const LightField built = buildLightField(scene, FieldParameters::preset(Quality::Default, scene), quiet);
    // Render from a stored field, as `vlf render --field` does.
    const auto file = std::filesystem::temp_directory_path() / ("vlf-bench-" + std::to_string(getpid()) + ".vdb");
    saveLightField(built, scene, file);
    field = loadLightField(file, scene);
    std::filesystem::remove(file);
  }
};

const Fixture& fixture() {
  static const Fixture f;
  return f;
}

void RenderStoredField(benchmark::State& state, FieldMode mode) {
  const Fixture& f = fixture();
  const EmbreeScene embree(f.scene);
  const FieldShading shading(f.scene, f.field);
  RenderOptions options;
  options.mode = mode;
  options.quiet = true;
  for (auto _ : state) benchmark::DoNotOptimize(render(f.scene, embree, shading, cornellBoxCamera(512, 512), options));
  state.counters["pixels_per_s"] = benchmark::Counter(512.0 * 512.0, benchmark::Counter::kIsIterationInvariantRate);
}

ObjectTransform sphereAt(double x) {
  ObjectTransform t;
  t.scale = 80.0;
  t.translation = {x, 80.0, 110.0};
  return t;
}

// One move: the object's light and what it does to the static elements
// (object/placement.h), the sphere sliding along the floor or the cube
// hanging under the emitter.
void MoveObject(benchmark::State& state, ObjectShadingMode shadingMode, ObjectShadowMode shadowMode, bool cube) {
  const Fixture& f = fixture();
  const EmbreeScene embree(f.scene);
  const ObjectShading objectShading(f.scene, f.field, embree);
  const FieldCoupling coupling(objectShading);
  ObjectShadingSettings shadingSettings;
  shadingSettings.mode = shadingMode;
  ObjectShadowSettings shadowSettings;
  shadowSettings.mode = shadowMode;
  double x = 300.0;
  ObjectTransform under;
  under.scale = 100.0;
  under.translation = {278.0, 440.0, 280.0};
  DynamicObject object = cube ? DynamicObject(makeCube(), "cube", under) : DynamicObject(makeSphere(3), "sphere", sphereAt(x));
  double cut = 0.0, direct = 0.0, solve = 0.0;
  for (auto _ : state) {
    x = x < 420.0 ? x + 5.0 : 300.0;
    if (cube) under.translation.x = x - 22.0;
    object.moveTo(cube ? under : sphereAt(x));
    const ObjectPlacement placement = placeObjectInField(coupling, object, shadingSettings, shadowSettings);
    if (placement.update) {
      cut += placement.update->secondsCut;
      direct += placement.update->secondsDirect;
      solve += placement.update->secondsSolve;
    }
    benchmark::DoNotOptimize(placement);
  }
  // The field mode's split, in ms per move.
  if (cut > 0.0)
    for (const auto& [name, seconds] : {std::pair{"cut_ms", cut}, {"direct_ms", direct}, {"solve_ms", solve}})
      state.counters[name] = benchmark::Counter(1e3 * seconds, benchmark::Counter::kAvgIterations);
}

} // namespace

BENCHMARK_CAPTURE(RenderStoredField, hybrid, FieldMode::Hybrid)->Unit(benchmark::kMillisecond)->MinTime(2.0);
BENCHMARK_CAPTURE(RenderStoredField, elements, FieldMode::Elements)->Unit(benchmark::kMillisecond)->MinTime(2.0);
BENCHMARK_CAPTURE(RenderStoredField, lookup, FieldMode::Lookup)->Unit(benchmark::kMillisecond)->MinTime(2.0);
BENCHMARK_CAPTURE(MoveObject, simple_none, ObjectShadingMode::Simple, ObjectShadowMode::None, false)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(MoveObject, advanced_hard, ObjectShadingMode::Advanced, ObjectShadowMode::Hard, false)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(MoveObject, full_soft, ObjectShadingMode::Full, ObjectShadowMode::Soft, false)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(MoveObject, full_full, ObjectShadingMode::Full, ObjectShadowMode::Full, false)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(MoveObject, field_field, ObjectShadingMode::Field, ObjectShadowMode::Field, false)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(MoveObject, cube_under_light_full_full, ObjectShadingMode::Full, ObjectShadowMode::Full, true)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(MoveObject, cube_under_light_field_field, ObjectShadingMode::Field, ObjectShadowMode::Field, true)->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
