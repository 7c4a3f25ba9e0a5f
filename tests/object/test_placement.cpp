#include "object/placement.h"

#include "geometry/shapes.h"
#include "fields_for_tests.h"
#include "scenes_for_tests.h"
#include "util/error.h"

#include <gtest/gtest.h>

using namespace vlf;
using namespace vlf::fields;

namespace {

// The furnace: six inward faces, rho = 0.5, Le = 1; radiance 2 everywhere.
const Statics& furnace() {
  static const Statics f(scenes::furnaceBox(0.5, 1.0), parameters(192, 32, 0.2, 1e-4));
  return f;
}

DynamicObject cubeAt(const glm::dvec3& centre, bool emitting) {
  Scene mesh = makeCube();
  if (emitting) mesh.materials[0].emission = glm::dvec3(1.0);
  ObjectTransform t;
  t.translation = centre;
  t.scale = 0.3;
  return DynamicObject(std::move(mesh), "lamp cube", t);
}

} // namespace

TEST(Placement, FieldModesReportTheUpdateAndTheOthersDoNot) {
  const DynamicObject cube = cubeAt({0.5, 0.5, 0.5}, false);
  const ObjectPlacement field = placeObjectInField(*furnace().coupling, cube, {}, {});
  ASSERT_TRUE(field.update.has_value());
  EXPECT_EQ(field.changes.radiance, field.update->changes.radiance);
  EXPECT_EQ(field.lighting.radiance, field.update->lighting.radiance);
  const ObjectPlacement legacy = placeObjectInField(*furnace().coupling, cube, {.mode = ObjectShadingMode::Full},
                                                    {.mode = ObjectShadowMode::Soft});
  EXPECT_FALSE(legacy.update.has_value());
  EXPECT_EQ(legacy.changes.radiance.size(), field.changes.radiance.size());
}

TEST(Placement, AnEmittingObjectNeedsBothFieldModes) {
  const DynamicObject lamp = cubeAt({0.5, 0.5, 0.5}, true);
  EXPECT_NO_THROW(placeObjectInField(*furnace().coupling, lamp, {}, {}));
  try {
    placeObjectInField(*furnace().coupling, lamp, {}, {.mode = ObjectShadowMode::Soft});
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("lamp cube"), std::string::npos);
  }
}
