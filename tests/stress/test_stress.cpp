// Numerical stress suite (issue #8): geometry and emitters at the edges of
// what the field is meant for. Each case is compared with the same scene
// without the stress, or with an analytic value, and every output is checked
// for NaN and Inf. (Albedo 0.999, scale, translation and thread count are
// stressed in test_propagation and test_light_field.)
#include "field/light_field.h"

#include "geometry/embree_scene.h"
#include "field/emitters.h"
#include "render/renderer.h"
#include "fields_for_tests.h"
#include "scenes_for_tests.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <sstream>
#include <string>
#include <utility>

using namespace vlf;

namespace {

constexpr std::uint32_t wallMaterial = 0, lightMaterial = 1;
const glm::dvec3 up(0, 1, 0);

// Adds the quad a, b, c, d (a cycle) with its front towards `facing`.
void addQuadFacing(Scene& s, glm::dvec3 a, glm::dvec3 b, glm::dvec3 c, glm::dvec3 d, glm::dvec3 facing,
                   std::uint32_t m) {
  if (glm::dot(glm::cross(b - a, c - a), facing) > 0) scenes::addQuad(s, a, b, c, d, m);
  else scenes::addQuad(s, a, d, c, b, m);
}

// Adds the triangle (x, z) a, b, c on the plane y = 0, its front up.
void addFloorTriangle(Scene& s, glm::dvec2 a, glm::dvec2 b, glm::dvec2 c) {
  const auto base = std::uint32_t(s.positions.size());
  s.positions.insert(s.positions.end(), {{a.x, 0, a.y}, {b.x, 0, b.y}, {c.x, 0, c.y}});
  const glm::dvec3 n = glm::cross(s.positions[base + 1] - s.positions[base], s.positions[base + 2] - s.positions[base]);
  if (n.y > 0) s.triangles.push_back({base, base + 1, base + 2});
  else s.triangles.push_back({base, base + 2, base + 1});
  s.triangleMaterial.push_back(wallMaterial);
}

// The rectangle [x0, x1] x [z0, z1] on the floor plane, its front up or down.
void addFloorQuad(Scene& s, double x0, double z0, double x1, double z1, bool frontUp = true) {
  addQuadFacing(s, {x0, 0, z0}, {x1, 0, z0}, {x1, 0, z1}, {x0, 0, z1}, frontUp ? up : -up, wallMaterial);
}

// The closed room [0, 1]^3 without its floor: ceiling and walls look inwards
// and reflect a different albedo per channel; a square light of half side
// `lightHalf` hangs 0.02 below the ceiling's centre, facing down. Each case
// adds its floor last, so every other element keeps its index and can be
// compared one to one with the reference.
Scene roomWithoutFloor(double Le, double lightHalf = 0.15) {
  Scene s;
  s.materials.push_back({"wall", glm::dvec3(0.7, 0.5, 0.3), glm::dvec3(0.0)});
  s.materials.push_back({"light", glm::dvec3(0.0), glm::dvec3(Le)});
  const glm::dvec3 centre(0.5);
  addQuadFacing(s, {0, 1, 0}, {1, 1, 0}, {1, 1, 1}, {0, 1, 1}, -up, wallMaterial);
  for (int axis : {0, 2})
    for (double level : {0.0, 1.0}) {
      glm::dvec3 c[4];
      const double a[4] = {0, 1, 1, 0}, b[4] = {0, 0, 1, 1};
      for (int k = 0; k < 4; ++k) {
        c[k][axis] = level;
        c[k][1] = a[k];
        c[k][2 - axis] = b[k];
      }
      addQuadFacing(s, c[0], c[1], c[2], c[3], centre - c[0], wallMaterial);
    }
  const double lo = 0.5 - lightHalf, hi = 0.5 + lightHalf, y = 0.98;
  addQuadFacing(s, {lo, y, lo}, {hi, y, lo}, {hi, y, hi}, {lo, y, hi}, -up, lightMaterial);
  return s;
}

const std::size_t floorFirstTriangle = roomWithoutFloor(1.0).triangleCount();

Scene room(double Le) {
  Scene s = roomWithoutFloor(Le);
  addFloorQuad(s, 0, 0, 1, 1);
  return s;
}

// Small enough to keep the file fast, fine enough that the room's faces are
// cut into 81 elements per triangle.
FieldParameters stressParameters() {
  FieldParameters p;
  p.directions = 300;
  p.resolution = 48;
  p.elementSize = 0.125;
  p.tolerance = 1e-6;
  p.directSamples = 16;
  return p;
}

LightField build(const Scene& scene, const FieldParameters& p = stressParameters()) {
  return fields::build(scene, p);
}

bool finite(const glm::dvec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

// The side of triangle t's elements that faces up (the floor's lit side).
Side upwardSide(const Scene& scene, std::size_t t) { return scene.normal(t).y > 0 ? Front : Back; }

// Area-weighted mean radiance leaving triangles [first, last) on the side
// facing `towards`.
glm::dvec3 meanRadiance(const Scene& scene, const LightField& field, std::size_t first, std::size_t last,
                        glm::dvec3 towards) {
  glm::dvec3 sum(0.0);
  double area = 0.0;
  for (std::uint32_t e = 0; e < field.elements.size(); ++e) {
    const std::uint32_t t = field.elements.parent(e);
    if (t < first || t >= last) continue;
    const Side side = glm::dot(scene.normal(t), towards) >= 0 ? Front : Back;
    sum += field.elements.area(e) * field.radiance(e, side);
    area += field.elements.area(e);
  }
  return sum / area;
}

// Crossing-weighted mean of the floor's upward radiance: the flux it sends up
// per unit of discrete projected area, which does not count a surface twice
// where two copies coincide (each ray crosses one of them).
glm::dvec3 floorProjectedRadiance(const Scene& scene, const LightField& field) {
  glm::dvec3 sum(0.0);
  double crossings = 0.0;
  for (std::uint32_t e = 0; e < field.elements.size(); ++e) {
    const std::uint32_t t = field.elements.parent(e);
    if (t < floorFirstTriangle) continue;
    const double C = field.transport->crossings[e];
    sum += C * field.radiance(e, upwardSide(scene, t));
    crossings += C;
  }
  return sum / crossings;
}

double floorCrossings(const LightField& field) {
  double sum = 0.0;
  for (std::uint32_t e = 0; e < field.elements.size(); ++e)
    if (field.elements.parent(e) >= floorFirstTriangle) sum += field.transport->crossings[e];
  return sum;
}

double maxRelative(const glm::dvec3& a, const glm::dvec3& reference) {
  double worst = 0.0;
  for (int c = 0; c < 3; ++c) worst = std::max(worst, std::abs(a[c] - reference[c]) / reference[c]);
  return worst;
}

// Largest relative deviation of the room's elements before the floor (walls,
// ceiling, light) from the reference's, over the sides whose reference
// radiance is above 1e-3 (the lit sides are about 0.03; the outer sides are dark).
double worstRoomElementDeviation(const LightField& field, const LightField& reference) {
  double worst = 0.0;
  for (std::uint32_t e = 0; e < reference.elements.size(); ++e) {
    if (reference.elements.parent(e) >= floorFirstTriangle) break;
    for (Side side : {Front, Back})
      for (int c = 0; c < 3; ++c) {
        const double a = reference.radiance(e, side)[c], b = field.radiance(e, side)[c];
        if (a > 1e-3) worst = std::max(worst, std::abs(b - a) / a);
      }
  }
  return worst;
}

// Largest relative deviation of the area-weighted mean radiance of the room's
// faces before the floor (walls, ceiling, light; their inner sides).
double worstRoomFaceDeviation(const Scene& scene, const LightField& field, const Scene& referenceScene,
                              const LightField& reference) {
  double worst = 0.0;
  for (std::size_t t = 0; t < floorFirstTriangle; t += 2) {
    const glm::dvec3 inwards = glm::dvec3(0.5) - scene.vertex(t, 0);
    worst = std::max(worst, maxRelative(meanRadiance(scene, field, t, t + 2, inwards),
                                        meanRadiance(referenceScene, reference, t, t + 2, inwards)));
  }
  return worst;
}

void expectFiniteJson(const nlohmann::json& value, const std::string& path) {
  if (value.is_number_float()) {
    EXPECT_TRUE(std::isfinite(value.get<double>())) << path;
  }
  for (auto it = value.begin(); value.is_structured() && it != value.end(); ++it)
    expectFiniteJson(*it, path + "/" + (value.is_object() ? it.key() : std::to_string(std::distance(value.begin(), it))));
}

Camera roomCamera() {
  Camera c;
  c.eye = {0.5, 0.6, 0.95};
  c.at = {0.4, 0.2, 0.0};
  c.fovDegrees = 100; // floor, walls, ceiling and the light in view
  c.width = c.height = 24;
  return c;
}

struct Images {
  Image hybrid, elements, lookup;
};

// Every output of the field: its solution on every side, the build report
// (as `vlf build --report` writes it) and an image in every shading mode.
Images expectFiniteOutputs(const Scene& scene, const LightField& field) {
  const Radiosity& s = field.solution;
  std::size_t nonFinite = 0, negative = 0;
  for (std::size_t x = 0; x < s.radiance.size(); ++x) {
    if (!finite(s.radiance[x]) || !finite(s.irradiance[x]) || !finite(s.directIrradiance[x])) ++nonFinite;
    if (glm::min(s.radiance[x].x, glm::min(s.radiance[x].y, s.radiance[x].z)) < 0.0) ++negative;
  }
  EXPECT_EQ(nonFinite, 0u) << "element sides with a non-finite radiance, irradiance or direct irradiance";
  EXPECT_EQ(negative, 0u) << "element sides with a negative radiance";
  const nlohmann::json report = {{"parameters", field.parameters.toJson()}, {"stats", field.stats.toJson()},
                                 {"ledger", ledgerJson(s.ledger)}};
  expectFiniteJson(report, "");
  EXPECT_EQ(report.dump().find("null"), std::string::npos); // what a non-finite number is written as

  const FieldShading shading(scene, field);
  const EmbreeScene embree(scene);
  Images images;
  for (FieldMode mode : {FieldMode::Hybrid, FieldMode::Elements, FieldMode::Lookup}) {
    RenderOptions options;
    options.mode = mode;
    options.samplesPerPixel = 2;
    options.lightSamples = 2;
    options.quiet = true;
    Image image = render(scene, embree, shading, roomCamera(), options);
    double sum = 0.0;
    for (const glm::vec3& p : image.pixels) {
      EXPECT_TRUE(std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z)) << "mode " << int(mode);
      sum += p.x + p.y + p.z;
    }
    EXPECT_GT(sum, 0.0) << "mode " << int(mode); // the room is lit, so a black image is wrong too
    (mode == FieldMode::Hybrid ? images.hybrid : mode == FieldMode::Elements ? images.elements : images.lookup) =
        std::move(image);
  }
  return images;
}

// Mean of |a - b| over pixels and channels, relative to the mean of b.
double imageDifference(const Image& a, const Image& b) {
  double difference = 0.0, total = 0.0;
  for (std::size_t i = 0; i < a.pixels.size(); ++i)
    for (int c = 0; c < 3; ++c) {
      difference += std::abs(a.pixels[i][c] - b.pixels[i][c]);
      total += b.pixels[i][c];
    }
  return difference / total;
}

void expectLedgerBalances(const LightField& field) {
  ASSERT_FALSE(field.solution.ledger.empty());
  for (const LedgerEntry& e : field.solution.ledger) EXPECT_LT(e.imbalance(), 1e-9) << "iteration " << e.iteration;
  const LedgerEntry& last = field.solution.ledger.back();
  for (int c = 0; c < 3; ++c)
    EXPECT_NEAR(last.absorbed[c] + last.escaped[c] + last.quadrature[c], last.emitted[c], 1e-5 * last.emitted[c])
        << "channel " << c;
}

std::string text(double value) {
  std::ostringstream out;
  out.precision(4);
  out << value;
  return out.str();
}

// The measured figure, in the XML report (--gtest_output=xml).
void record(const std::string& key, double value) { ::testing::Test::RecordProperty(key, text(value)); }

// Every shading mode's image within 1% of the reference's (mean relative
// difference), each recorded as "<prefix><mode> image".
void expectImagesMatch(const Images& images, const Images& reference, const std::string& prefix) {
  const std::pair<const char*, Image Images::*> modes[] = {
      {"hybrid", &Images::hybrid}, {"elements", &Images::elements}, {"lookup", &Images::lookup}};
  for (const auto& [mode, image] : modes) {
    const double difference = imageDifference(images.*image, reference.*image);
    EXPECT_LT(difference, 0.01) << prefix << mode << " image";
    record(prefix + mode + " image", difference);
  }
}

const LightField& referenceRoom() {
  static const LightField field = build(room(1.0));
  return field;
}

} // namespace

// A floor given twice: the same triangles with the same or the opposite
// winding, or two rectangles overlapping over a fifth of the room. It is one
// surface, so the room must come out as with a single floor.
TEST(Stress, CoincidentAndOverlappingFloorsLightTheRoomAsOneFloor) {
  const Scene referenceScene = room(1.0);
  const LightField& reference = referenceRoom();
  const Images referenceImages = expectFiniteOutputs(referenceScene, reference);
  struct Case {
    std::string name;
    void (*addFloor)(Scene&);
    bool wholeCopies; // each quad is the whole floor
  };
  const Case cases[] = {
      {"same winding", [](Scene& s) { addFloorQuad(s, 0, 0, 1, 1); addFloorQuad(s, 0, 0, 1, 1); }, true},
      {"opposite winding", [](Scene& s) { addFloorQuad(s, 0, 0, 1, 1); addFloorQuad(s, 0, 0, 1, 1, false); }, true},
      {"overlapping", [](Scene& s) { addFloorQuad(s, 0, 0, 0.6, 1); addFloorQuad(s, 0.4, 0, 1, 1); }, false},
  };
  const glm::dvec3 referenceFloor =
      meanRadiance(referenceScene, reference, floorFirstTriangle, referenceScene.triangleCount(), up);
  for (const Case& c : cases) {
    SCOPED_TRACE(c.name);
    Scene scene = roomWithoutFloor(1.0);
    c.addFloor(scene);
    const LightField field = build(scene);
    EXPECT_TRUE(field.solution.converged);
    const Images images = expectFiniteOutputs(scene, field);
    expectLedgerBalances(field);
    // Each ray crosses one of the coinciding copies: together they have the
    // projected area of the single floor.
    const double crossingRatio = floorCrossings(field) / floorCrossings(reference);
    EXPECT_NEAR(crossingRatio, 1.0, 1e-4);
    const double floorDeviation =
        maxRelative(floorProjectedRadiance(scene, field), floorProjectedRadiance(referenceScene, reference));
    EXPECT_LT(floorDeviation, 0.005);
    const double worstFace = worstRoomFaceDeviation(scene, field, referenceScene, reference);
    EXPECT_LT(worstFace, 0.005);
    const double worstElement = worstRoomElementDeviation(field, reference);
    EXPECT_LT(worstElement, 0.02);
    // A primary ray may meet either copy, so each copy must show the floor's
    // radiance, also the one that no field ray crosses (its twin takes them
    // all), which gathers its light after the solve.
    double worstCopy = 0.0;
    for (std::size_t copy = 0; c.wholeCopies && copy < 2; ++copy) {
      const std::size_t first = floorFirstTriangle + 2 * copy;
      worstCopy = std::max(worstCopy, maxRelative(meanRadiance(scene, field, first, first + 2, up), referenceFloor));
    }
    EXPECT_LT(worstCopy, 0.02);
    expectImagesMatch(images, referenceImages, c.name + " ");
    record(c.name + " crossing ratio", crossingRatio);
    record(c.name + " floor", floorDeviation);
    record(c.name + " face", worstFace);
    record(c.name + " element", worstElement);
    if (c.wholeCopies) record(c.name + " copy", worstCopy);
  }
}

// The floor cut into slivers of aspect 1e4 to 1e6 along its edge and across
// its middle, and a corner triangle a millionth the size of its neighbours,
// with a sliver and a tiny triangle floating in the room. The floor is the
// same surface and the debris has almost no area, so the room must come out
// as the reference does.
TEST(Stress, SliversAndTinyTrianglesChangeNothingButTheirOwnElements) {
  Scene scene = roomWithoutFloor(1.0);
  const double tiny = 1e-6;
  // (x, z) on the floor.
  const glm::dvec2 A(0, 0), B(1, 0), C(1, 1), D(0, 1);
  // A fan from D over points on the edge AB that leave slivers 1e-6, 1e-5
  // and 1e-4 wide and 1 long.
  const glm::dvec2 P1(1e-6, 0), P2(P1.x + 1e-5, 0), P3(P2.x + 1e-4, 0);
  addFloorTriangle(scene, D, A, P1);
  addFloorTriangle(scene, D, P1, P2);
  addFloorTriangle(scene, D, P2, P3);
  addFloorTriangle(scene, D, P3, B);
  // The rest split at Q, 1e-6 off the diagonal DB (a sliver across the middle),
  // and its corner C cut off by a triangle with legs of 1e-6, which leaves a
  // sliver from the corner to Q.
  const glm::dvec2 Q = 0.5 * (D + B) + tiny * glm::normalize(C - A), C1(1 - tiny, 1), C2(1, 1 - tiny);
  addFloorTriangle(scene, D, B, Q);
  addFloorTriangle(scene, B, C2, Q);
  addFloorTriangle(scene, C2, C1, Q);
  addFloorTriangle(scene, C1, D, Q);
  addFloorTriangle(scene, C2, C, C1);
  const std::size_t floorLast = scene.triangleCount();
  // Debris in the air: a sliver 0.5 long and 1e-6 wide, a triangle 1e-6 across.
  const auto base = std::uint32_t(scene.positions.size());
  scene.positions.insert(scene.positions.end(), {{0.2, 0.5, 0.3}, {0.7, 0.5, 0.3}, {0.2, 0.5 + 1e-6, 0.3},
                                                 {0.6, 0.3, 0.6}, {0.6 + tiny, 0.3, 0.6}, {0.6, 0.3 + tiny, 0.6}});
  scene.triangles.push_back({base, base + 1, base + 2});
  scene.triangles.push_back({base + 3, base + 4, base + 5});
  scene.triangleMaterial.insert(scene.triangleMaterial.end(), {wallMaterial, wallMaterial});

  const Scene referenceScene = room(1.0);
  const LightField& reference = referenceRoom();
  const LightField field = build(scene);
  EXPECT_TRUE(field.solution.converged);
  const Images images = expectFiniteOutputs(scene, field);
  expectLedgerBalances(field);

  // Elements are cut by area: a triangle smaller than one element stays whole,
  // so the count grows by at most one element per added triangle.
  const double elementArea = std::sqrt(3.0) / 4.0 * field.parameters.elementSize * field.parameters.elementSize;
  std::size_t small = 0;
  for (std::size_t t = floorFirstTriangle; t < scene.triangleCount(); ++t)
    if (scene.area(t) < elementArea) {
      ++small;
      EXPECT_EQ(field.elements.subdivision(t), 1u) << "triangle " << t;
    }
  EXPECT_EQ(small, scene.triangleCount() - floorFirstTriangle - 3); // all but the three large floor triangles
  // The floor is the same area cut differently; the small triangles add one element each.
  EXPECT_LT(double(field.elements.size()), 1.05 * double(reference.elements.size()));
  record("elements", double(field.elements.size()));
  record("reference elements", double(reference.elements.size()));

  const double floorDeviation = maxRelative(meanRadiance(scene, field, floorFirstTriangle, floorLast, up),
                                            meanRadiance(referenceScene, reference, floorFirstTriangle,
                                                         referenceScene.triangleCount(), up));
  EXPECT_LT(floorDeviation, 0.005);
  const double worstFace = worstRoomFaceDeviation(scene, field, referenceScene, reference);
  EXPECT_LT(worstFace, 0.005);
  // The fan's lattices differ from the single floor's, so its light on the
  // walls is distributed a little differently element by element.
  const double worstElement = worstRoomElementDeviation(field, reference);
  EXPECT_LT(worstElement, 0.02);
  // A sliver is one element along its whole length, crossed by few rays or
  // none, so its own radiance is coarse; but it is too thin to be seen, and
  // the image must not change beyond what the floor's other lattices change.
  const Images referenceImages = expectFiniteOutputs(referenceScene, reference);
  expectImagesMatch(images, referenceImages, "");
  record("floor", floorDeviation);
  record("face", worstFace);
  record("element", worstElement);
}

// Radiance is linear in the emission: a room lit a million times more or less
// than the reference gives the reference's solution and images scaled.
TEST(Stress, TheSolutionAndImagesScaleLinearlyWithTheEmittersRadiance) {
  const Scene referenceScene = room(1.0);
  const LightField& reference = referenceRoom();
  const Images referenceImages = expectFiniteOutputs(referenceScene, reference);
  for (const double Le : {1e-6, 1e6}) {
    SCOPED_TRACE("Le " + text(Le));
    const Scene scene = room(Le);
    const LightField field = build(scene);
    const Images images = expectFiniteOutputs(scene, field);
    EXPECT_EQ(field.solution.iterations, reference.solution.iterations);
    double worstSolution = 0.0;
    auto compare = [&](const std::vector<glm::dvec3>& scaled, const std::vector<glm::dvec3>& unit) {
      ASSERT_EQ(scaled.size(), unit.size());
      for (std::size_t x = 0; x < unit.size(); ++x)
        for (int c = 0; c < 3; ++c) {
          if (unit[x][c] == 0.0) EXPECT_EQ(scaled[x][c], 0.0) << "side " << x;
          else worstSolution = std::max(worstSolution, std::abs(scaled[x][c] / Le - unit[x][c]) / unit[x][c]);
        }
    };
    compare(field.solution.radiance, reference.solution.radiance);
    compare(field.solution.irradiance, reference.solution.irradiance);
    compare(field.solution.directIrradiance, reference.solution.directIrradiance);
    EXPECT_LT(worstSolution, 1e-9);
    // Images are float: a few units in the last place.
    double worstPixel = 0.0;
    for (const auto& [scaled, unit] : {std::pair{&images.hybrid, &referenceImages.hybrid},
                                       std::pair{&images.elements, &referenceImages.elements},
                                       std::pair{&images.lookup, &referenceImages.lookup}})
      for (std::size_t i = 0; i < unit->pixels.size(); ++i)
        for (int c = 0; c < 3; ++c) {
          const double a = unit->pixels[i][c], b = scaled->pixels[i][c] / Le;
          if (a > 0.0) worstPixel = std::max(worstPixel, std::abs(b - a) / a);
          else EXPECT_EQ(b, 0.0);
        }
    EXPECT_LT(worstPixel, 1e-5);
    const LedgerEntry &last = field.solution.ledger.back(), &unitLast = reference.solution.ledger.back();
    EXPECT_NEAR(last.emitted.x / Le, unitLast.emitted.x, 1e-12 * unitLast.emitted.x);
    record("Le " + text(Le) + " solution", worstSolution);
    record("Le " + text(Le) + " pixel", worstPixel);
  }
}

// An emitter a millionth of the room across, with a radiance that gives it
// the power of an ordinary light: seen from the floor it is a point source,
// E = Le A cos_receiver cos_emitter / r^2.
TEST(Stress, ATinyEmitterLightsTheFloorAsAPointSource) {
  const double half = 0.5e-6, Le = 1e12, area = 4 * half * half, height = 0.98;
  Scene scene = roomWithoutFloor(Le, half);
  addFloorQuad(scene, 0, 0, 1, 1);
  const glm::dvec3 light(0.5, height, 0.5);
  auto pointSource = [&](const glm::dvec3& x) {
    const glm::dvec3 d = light - x;
    const double r2 = glm::dot(d, d), cosine = d.y / std::sqrt(r2); // the same at both ends: both face along y
    return Le * area * cosine * cosine / r2;
  };
  const Emitters emitters(scene);
  const EmbreeScene embree(scene);
  double worstPoint = 0.0;
  for (const glm::dvec3& x : {glm::dvec3(0.5, 0, 0.5), glm::dvec3(0.2, 0, 0.7), glm::dvec3(0.95, 0, 0.05)}) {
    const double expected = pointSource(x);
    worstPoint = std::max(worstPoint, std::abs(emitters.irradiance(embree, x, up, 4, 7).x - expected) / expected);
  }
  // The finite square differs from a point by (size / distance)^2 = 1e-12
  // (Emitters takes so small an emitter as a point: Lambert's formula would
  // lose 1e-5 of it to rounding).
  EXPECT_LT(worstPoint, 1e-9);

  const LightField field = build(scene);
  EXPECT_TRUE(field.solution.converged);
  expectFiniteOutputs(scene, field);
  expectLedgerBalances(field);
  EXPECT_NEAR(field.solution.ledger.back().emitted.x, std::numbers::pi * area * Le, 1e-9 * std::numbers::pi * area * Le);
  // Each floor element's direct irradiance against the point source's mean
  // over the element (a 16 x 16 lattice of its barycentric sub-triangles' centroids).
  double worstElement = 0.0;
  for (std::uint32_t e = 0; e < field.elements.size(); ++e) {
    if (field.elements.parent(e) < floorFirstTriangle) continue;
    const std::vector<glm::dvec3> c = field.elements.corners(scene, e);
    ASSERT_EQ(c.size(), 3u); // nothing stands on this floor to cut it
    const int n = 16;
    double sum = 0.0;
    for (int b = 0; b < n; ++b)
      for (int a = 0; a + b < n; ++a) {
        sum += pointSource(c[0] + (a + 1.0 / 3) / n * (c[1] - c[0]) + (b + 1.0 / 3) / n * (c[2] - c[0]));
        if (a + b + 1 < n) sum += pointSource(c[0] + (a + 2.0 / 3) / n * (c[1] - c[0]) + (b + 2.0 / 3) / n * (c[2] - c[0]));
      }
    const double expected = sum / (n * n);
    worstElement = std::max(worstElement, std::abs(field.solution.directIrradiance[sideIndex(e, Front)].x - expected) / expected);
  }
  EXPECT_LT(worstElement, 0.005);
  record("point", worstPoint);
  record("element", worstElement);
}
