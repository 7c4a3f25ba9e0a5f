#include "object/field_update.h"

#include "geometry/obj_loader.h"
#include "geometry/shapes.h"
#include "fields_for_tests.h"
#include "scenes_for_tests.h"

#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <memory>

using namespace vlf;
using namespace vlf::fields;

namespace {

FieldParameters furnaceParameters(int directSamples) {
  FieldParameters p = parameters(300, 64, 0.1, 1e-7);
  p.directSamples = directSamples;
  return p;
}

// The furnace: six inward faces, rho = 0.5, Le = 1; radiance 2 everywhere.
const Statics& furnace(int directSamples) {
  static Statics fieldOnly(scenes::furnaceBox(0.5, 1.0), furnaceParameters(0));
  static Statics directApart(scenes::furnaceBox(0.5, 1.0), furnaceParameters(64));
  return directSamples == 0 ? fieldOnly : directApart;
}

const Statics& cornell() {
  static Statics s(loadObj(std::string(VLF_DATA_DIR) + "/scenes/cornell-box.obj", false, nullptr),
                   parameters(300, 64, 60.0));
  return s;
}

// A cube of the furnace's own material: it emits 1 and reflects 0.5.
DynamicObject furnaceCube(const glm::dvec3& centre, double side) {
  Scene mesh = makeCube();
  for (Material& m : mesh.materials) {
    m.reflectance = glm::dvec3(0.5);
    m.emission = glm::dvec3(1.0);
  }
  return DynamicObject(std::move(mesh), "furnace cube", at(centre, side));
}

double largestAbs(const std::vector<glm::dvec3>& values) {
  double worst = 0.0;
  for (const glm::dvec3& v : values) worst = std::max({worst, std::abs(v.x), std::abs(v.y), std::abs(v.z)});
  return worst;
}

// The largest radiance a static surface reflects: the scale of a change.
double reflectedScale(const Statics& s) {
  double scale = 0.0;
  for (std::size_t x = 0; x < s.field.solution.radiance.size(); ++x)
    if (sideEmission(s.scene, s.field.elements, x) == glm::dvec3(0.0))
      scale = std::max(scale, std::max({s.field.solution.radiance[x].x, s.field.solution.radiance[x].y,
                                        s.field.solution.radiance[x].z}));
  return scale;
}

bool allZero(const ElementChanges& changes) {
  return largestAbs(changes.radiance) == 0.0 && largestAbs(changes.directIrradiance) == 0.0 &&
         largestAbs(changes.indirectIrradiance) == 0.0;
}

} // namespace

TEST(FieldUpdate, AnObjectOfTheFurnacesMaterialChangesNothing) {
  // The field carries all the light here, so the answer is exact up to the
  // solver: every side, static or the object's, stays at Le / (1 - rho) = 2.
  const Statics& s = furnace(0);
  const DynamicObject cube = furnaceCube({0.45, 0.4, 0.55}, 0.3);
  const FieldUpdate update = s.coupling->place(cube);
  EXPECT_GT(update.cutRays, 1000u);
  EXPECT_LT(largestAbs(update.changes.radiance), 0.005 * 2.0);
  for (std::size_t k = 0; k < update.lighting.radiance.size(); k += 2)
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(update.lighting.radiance[k][c], 2.0, 0.005 * 2.0) << "sample " << k / 2;
  EXPECT_LT(update.ledger.imbalance(), 1e-6);
}

TEST(FieldUpdate, InTheFurnaceWithTheDirectLightApartTheChangeIsWithinDiscretisation) {
  // The emitters' first bounce is exact per element and the object blocks it
  // exactly, while the object's own emission travels along the rays: the two
  // agree to the field's discretisation of solid angle.
  const Statics& s = furnace(64);
  const DynamicObject cube = furnaceCube({0.45, 0.4, 0.55}, 0.3);
  const FieldUpdate update = s.coupling->place(cube);
  double mean = 0.0;
  for (const glm::dvec3& c : update.changes.radiance) mean += std::abs(c.x) / double(update.changes.radiance.size());
  double worstObject = 0.0;
  for (std::size_t k = 0; k < update.lighting.radiance.size(); k += 2) worstObject = std::max(worstObject, std::abs(update.lighting.radiance[k].x - 2.0));
  // Measured: at most 2.2% on the elements next to the cube, 0.2% on average,
  // 0.1% on the cube.
  EXPECT_LT(largestAbs(update.changes.radiance), 0.03 * 2.0);
  EXPECT_LT(mean, 0.005 * 2.0);
  EXPECT_LT(worstObject, 0.005 * 2.0);
  EXPECT_LT(update.ledger.imbalance(), 1e-6);
}

TEST(FieldUpdate, TheLedgerBalancesWithTheObjectInPlace) {
  const Statics& s = cornell();
  for (const glm::dvec3& position : {glm::dvec3(370, 80, 110), glm::dvec3(278, 480, 280), glm::dvec3(60, 100, 300)}) {
    const DynamicObject sphere(makeSphere(), "sphere", at(position, 80));
    const FieldUpdate update = s.coupling->place(sphere);
    const CoupledLedger& l = update.ledger;
    EXPECT_LT(l.imbalance(), 1e-6) << "at " << position.x;
    // The object takes light and absorbs part of it: 1 - rho of the sphere
    // (0.8) in the room; poking through the ceiling or a wall, its dark
    // inside also takes all that the static surface inside it sends ...
    const bool free = position.y + 80 < 548 && position.x - 80 > 0;
    for (int c = 0; c < 3; ++c) {
      EXPECT_GT(l.absorbedByObject[c], 0.0);
      const double share = l.absorbedByObject[c] / l.interceptedByObject[c];
      const double rho = sphere.mesh().material(0).reflectance[c];
      if (free) EXPECT_NEAR(share, 1.0 - rho, 0.02);
      else EXPECT_GT(share, 1.0 - rho + 1e-3);
    }
    // ... and the solve stops where it was asked to.
    EXPECT_LE(update.residual, FieldUpdateSettings{}.tolerance);
    EXPECT_GT(update.iterations, 0);
  }
}

TEST(FieldUpdate, TheShadowDarkensTheFloorAndTheObjectLightsTheWallBesideIt) {
  const Statics& s = cornell();
  const DynamicObject sphere(makeSphere(), "sphere", at({370, 80, 110}, 80));
  const FieldUpdate update = s.coupling->place(sphere);
  const ElementMesh& elements = s.field.elements;
  glm::dvec3 under(0.0);
  for (std::uint32_t e = 0; e < elements.size(); ++e) {
    const glm::dvec3 c = elements.centroid(s.scene, e);
    if (c.y < 1.0 && glm::length(glm::dvec2(c.x - 370, c.z - 110)) < 60.0)
      under += update.changes.radiance[sideIndex(e, Front)];
  }
  EXPECT_LT(under.x, 0.0);
  // Everything the field carries sees the object: the indirect light changes
  // far from its shadow too (the ceiling sees less of the lit floor).
  double ceiling = 0.0;
  for (std::uint32_t e = 0; e < elements.size(); ++e)
    if (elements.centroid(s.scene, e).y > 547.0) ceiling += update.changes.indirectIrradiance[sideIndex(e, Front)].x;
  EXPECT_NE(ceiling, 0.0);
}

TEST(FieldUpdate, MovedAwayAndBackGivesTheSameResultBitForBit) {
  const Statics& s = cornell();
  DynamicObject sphere(makeSphere(), "sphere", at({370, 80, 110}, 80));
  const FieldUpdate first = s.coupling->place(sphere);
  sphere.moveTo(at({150, 300, 300}, 80));
  const FieldUpdate elsewhere = s.coupling->place(sphere);
  sphere.moveTo(at({370, 80, 110}, 80));
  const FieldUpdate back = s.coupling->place(sphere);
  EXPECT_NE(elsewhere.changes.radiance, first.changes.radiance);
  EXPECT_EQ(back.changes.radiance, first.changes.radiance);
  EXPECT_EQ(back.changes.indirectIrradiance, first.changes.indirectIrradiance);
  EXPECT_EQ(back.lighting.radiance, first.lighting.radiance);
}

TEST(FieldUpdate, AnObjectOutsideTheSceneChangesNothing) {
  // Behind the back wall: the rays through it (lines go on past the scene)
  // carry nothing there, the outer sides of the walls being dark, and it is
  // in the way of no light.
  const Statics& s = cornell();
  const DynamicObject behind(makeSphere(), "sphere", at({278, 273, 1500}, 80));
  const FieldUpdate update = s.coupling->place(behind);
  EXPECT_GT(update.cutRays, 0u);
  // What reaches it is the static field's leak through the box's edges.
  const double scale = reflectedScale(s);
  EXPECT_LT(largestAbs(update.changes.radiance), 1e-6 * scale);
  EXPECT_LT(largestAbs(update.lighting.radiance), 1e-4 * scale);
  // Out of every ray and every shadow: nothing at all to do.
  const DynamicObject far(makeSphere(), "sphere", at({1e6, 1e6, 1e6}, 80));
  const FieldUpdate none = s.coupling->place(far);
  EXPECT_EQ(none.cutRays, 0u);
  EXPECT_TRUE(allZero(none.changes));
}

TEST(FieldUpdate, AnObjectInsideAStaticSolidChangesNothing) {
  // A closed solid box in the middle of a lit room, touching nothing: its
  // inner faces see only each other, in the dark.
  Scene room = scenes::squareEmitterOverFloor(0.25, 2.0, 1.0, 3.0);
  room.materials[0].reflectance = glm::dvec3(0.5);
  Scene solid = makeCube();
  for (glm::dvec3& p : solid.positions) p = p * 0.6 + glm::dvec3(0.0, 0.8, 0.0);
  const auto base = std::uint32_t(room.positions.size()), material = std::uint32_t(room.materials.size());
  room.materials.push_back({"solid", glm::dvec3(0.6), glm::dvec3(0.0)});
  room.positions.insert(room.positions.end(), solid.positions.begin(), solid.positions.end());
  for (const glm::uvec3& t : solid.triangles) {
    room.triangles.push_back(t + glm::uvec3(base));
    room.triangleMaterial.push_back(material);
  }
  FieldParameters p = furnaceParameters(16);
  p.tolerance = 1e-5;
  const Statics s(std::move(room), p);
  const DynamicObject inside(makeSphere(), "sphere", at({0.05, 0.8, -0.05}, 0.2));
  const FieldUpdate update = s.coupling->place(inside);
  EXPECT_GT(update.cutRays, 100u);
  // The same sphere beside the solid, for scale.
  const DynamicObject beside(makeSphere(), "sphere", at({0.7, 0.8, -0.05}, 0.2));
  const FieldUpdate outside = s.coupling->place(beside);
  // Up to the static field's own leak into the solid (its edges are crossed
  // by rays that meet one face only).
  EXPECT_LT(largestAbs(update.changes.radiance), 1e-3 * largestAbs(outside.changes.radiance));
  EXPECT_LT(largestAbs(update.lighting.radiance), 1e-2 * largestAbs(outside.lighting.radiance));
}

TEST(FieldUpdate, IndependentOfThreadCount) {
  const Statics& s = cornell();
  const DynamicObject cube(makeCube(), "cube", at({278, 450, 280}, 100));
  FieldUpdate one;
  {
    tbb::global_control single(tbb::global_control::max_allowed_parallelism, 1);
    one = s.coupling->place(cube);
  }
  const FieldUpdate many = s.coupling->place(cube);
  EXPECT_EQ(one.changes.radiance, many.changes.radiance);
  EXPECT_EQ(one.lighting.radiance, many.lighting.radiance);
}
