// What the dynamic object changes in the image, against the path tracer
// (issue #12): for each case of data/object-cases.json, the change of the
// image (with the object minus without) compared block by block with the
// reference's change, the reference's own noise taken out (deltaError).
#include "field/light_field.h"
#include "object/cases.h"
#include "object/object_view.h"
#include "render/image_metrics.h"
#include "render/path_tracer.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <iostream>

using namespace vlf;

namespace {

constexpr int size = 64;
constexpr int referenceSpp = 4096;

struct Measured {
  DeltaError field, legacy; // the field mode; the former default (full shading, soft shadows)
  BlockError whole;         // the field mode's whole image
};

Measured measure(const std::string& name) {
  for (const ObjectCase& c : loadObjectCases(VLF_DATA_DIR "/object-cases.json", size, size)) {
    if (c.name != name) continue;
    const PreparedCase p(c);
    const Image with = renderObjectView(p.scene, p.field, c.camera, p.options, p.object, {}, {}).image;
    ObjectShadingSettings full;
    full.mode = ObjectShadingMode::Full;
    ObjectShadowSettings soft;
    soft.mode = ObjectShadowMode::Soft;
    const Image legacy = renderObjectView(p.scene, p.field, c.camera, p.options, p.object, full, soft).image;

    PathTracerOptions trace;
    trace.samplesPerPixel = referenceSpp;
    trace.quiet = true;
    const ReferenceImage truthWithout = pathTrace(p.scene, c.camera, trace);
    trace.seed = 1;
    const ReferenceImage truthWith = pathTrace(placeObject(p.scene, p.object), c.camera, trace);
    Measured m;
    m.field = p.delta(truthWith, truthWithout, with);
    m.legacy = p.delta(truthWith, truthWithout, legacy);
    m.whole = blockError(truthWith.radiance, with);
    std::cout << name << ": delta error " << 100 * m.field.relativeError << "% (full/soft "
              << 100 * m.legacy.relativeError << "%; the reference's noise alone " << 100 * m.field.noiseFloor
              << "%; the change is " << 100 * m.field.referenceChange << "% of the image), whole-image block error "
              << 100 * m.whole.relativeMeanError << "%\n";
    return m;
  }
  ADD_FAILURE() << "no case " << name;
  return {};
}

} // namespace

// Stated tolerances, each above the measured value by about the reference's
// noise (figures in docs/BENCHMARKS.md): the target is a delta error
// of at most 15% and a whole-image block error of at most 1.5%; the field
// mode's delta error must also be under half the former default's.
struct Expected {
  const char* name;
  double wholeImage; // block error of the image with the object
};

class ObjectDelta : public testing::TestWithParam<Expected> {};

TEST_P(ObjectDelta, AgainstThePathTracer) {
  const Measured m = measure(GetParam().name);
  EXPECT_LT(m.field.relativeError, 0.15);
  EXPECT_LT(m.field.relativeError, 0.5 * m.legacy.relativeError);
  EXPECT_LT(m.whole.relativeMeanError, GetParam().wholeImage);
}

INSTANTIATE_TEST_SUITE_P(
    Cases, ObjectDelta,
    testing::Values(Expected{"sphere-floor", 0.015}, Expected{"cube-under-light", 0.015},
                    Expected{"coloured-by-wall", 0.015}, Expected{"doorway", 0.015},
                    Expected{"beside-the-bunny", 0.015}),
    [](const testing::TestParamInfo<Expected>& info) {
      std::string name = info.param.name;
      std::replace(name.begin(), name.end(), '-', '_');
      return name;
    });
