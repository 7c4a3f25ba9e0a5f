#pragma once
// Small scenes with known answers, built in code.
#include "geometry/scene.h"
#include "geometry/shapes.h"

#include <glm/glm.hpp>

#include <numbers>

namespace vlf::scenes {

// Adds the quad a, b, c, d (counter-clockwise seen from its front) with material m.
inline void addQuad(Scene& s, glm::dvec3 a, glm::dvec3 b, glm::dvec3 c, glm::dvec3 d, std::uint32_t m) {
  const auto base = std::uint32_t(s.positions.size());
  s.positions.insert(s.positions.end(), {a, b, c, d});
  s.triangles.push_back({base, base + 1, base + 2});
  s.triangles.push_back({base, base + 2, base + 3});
  s.triangleMaterial.insert(s.triangleMaterial.end(), {m, m});
}

// A 2 x 2 floor at y = 0 (facing up, material 0, "floor") with a wall 1 high
// standing on it along x = wallX from z = -1 to z = 1 (facing -x, material 1,
// "wall"); both reflect 0.5 and nothing emits.
inline Scene wallOnFloor(double wallX) {
  Scene s;
  s.materials = {{"floor", glm::dvec3(0.5), glm::dvec3(0.0)}, {"wall", glm::dvec3(0.5), glm::dvec3(0.0)}};
  addQuad(s, {-1, 0, -1}, {-1, 0, 1}, {1, 0, 1}, {1, 0, -1}, 0);
  addQuad(s, {wallX, 0, -1}, {wallX, 0, 1}, {wallX, 1, 1}, {wallX, 1, -1}, 1);
  return s;
}

// Closed box [0, size]^3 whose six faces look inwards, all emitting Le and
// reflecting rho: the radiance inside is Le / (1 - rho) everywhere.
inline Scene furnaceBox(double rho, double Le, double size = 1.0) {
  Scene s;
  s.materials.push_back({"furnace", glm::dvec3(rho), glm::dvec3(Le)});
  const double L = size;
  for (int axis = 0; axis < 3; ++axis)
    for (double level : {0.0, L}) {
      // Corners of the face at `level` on `axis`, in a cycle around it.
      glm::dvec3 c[4];
      const int i = (axis + 1) % 3, j = (axis + 2) % 3;
      const double ui[4] = {0, L, L, 0}, vj[4] = {0, 0, L, L};
      for (int k = 0; k < 4; ++k) {
        c[k][axis] = level;
        c[k][i] = ui[k];
        c[k][j] = vj[k];
      }
      // Wind it so that its front looks into the box.
      const glm::dvec3 n = glm::cross(c[1] - c[0], c[2] - c[0]);
      const glm::dvec3 inwards = glm::dvec3(L / 2) - c[0];
      if (glm::dot(n, inwards) > 0) addQuad(s, c[0], c[1], c[2], c[3], 0);
      else addQuad(s, c[0], c[3], c[2], c[1], 0);
    }
  return s;
}

// The inside of a unit icosphere (1280 triangles facing inwards) reflecting
// rho, its cap above y = capLevel emitting Le. Inside a sphere the form
// factor from any point to a patch is the patch's share of the whole area,
// so the irradiance E is the same everywhere: E = pi (Le f + rho E / pi) with
// f the cap's share, and every bounce counts:
//     B = rho Le f / (1 - rho) (+ Le on the cap).
inline Scene integratingSphere(glm::dvec3 rho, double Le, double capLevel) {
  Scene s = makeSphere(3);
  s.materials = {{"wall", rho, glm::dvec3(0.0)}, {"cap", rho, glm::dvec3(Le)}};
  for (std::size_t t = 0; t < s.triangleCount(); ++t) {
    std::swap(s.triangles[t][1], s.triangles[t][2]);
    const glm::dvec3 centroid = (s.vertex(t, 0) + s.vertex(t, 1) + s.vertex(t, 2)) / 3.0;
    s.triangleMaterial[t] = centroid.y > capLevel ? 1 : 0;
  }
  return s;
}

inline double totalArea(const Scene& s) {
  double area = 0.0;
  for (std::size_t t = 0; t < s.triangleCount(); ++t) area += s.area(t);
  return area;
}

inline double emittingAreaShare(const Scene& s) {
  double emitting = 0.0, total = 0.0;
  for (std::size_t t = 0; t < s.triangleCount(); ++t) {
    total += s.area(t);
    if (s.material(t).emits()) emitting += s.area(t);
  }
  return emitting / total;
}

// A square emitter of half side s at height h above the origin, facing down,
// over a black floor of half side floorHalf at y = 0. Nothing reflects.
inline Scene squareEmitterOverFloor(double s, double h, double L, double floorHalf) {
  Scene scene;
  scene.materials.push_back({"floor", glm::dvec3(0.0), glm::dvec3(0.0)});
  scene.materials.push_back({"light", glm::dvec3(0.0), glm::dvec3(L)});
  const double f = floorHalf;
  addQuad(scene, {-f, 0, -f}, {-f, 0, f}, {f, 0, f}, {f, 0, -f}, 0);      // normal +y
  addQuad(scene, {-s, h, -s}, {s, h, -s}, {s, h, s}, {-s, h, s}, 1);      // normal -y
  return scene;
}

// A grey floor [-1, 1]^2 at y = 0 in k x k squares with shared corners
// (2 k^2 triangles facing up, one plane), under a lamp of half side 0.1 at
// height 1 facing down: a field with elements larger than the tiles groups
// them into clusters.
inline Scene tiledFloorUnderLamp(int k) {
  Scene scene;
  scene.materials = {{"floor", glm::dvec3(0.5), glm::dvec3(0.0)}, {"light", glm::dvec3(0.0), glm::dvec3(1.0)}};
  for (int j = 0; j <= k; ++j)
    for (int i = 0; i <= k; ++i) scene.positions.push_back({-1.0 + 2.0 * i / k, 0.0, -1.0 + 2.0 * j / k});
  const auto at = [&](int i, int j) { return std::uint32_t(j * (k + 1) + i); };
  for (int j = 0; j < k; ++j)
    for (int i = 0; i < k; ++i) {
      scene.triangles.push_back({at(i, j), at(i, j + 1), at(i + 1, j + 1)});
      scene.triangles.push_back({at(i, j), at(i + 1, j + 1), at(i + 1, j)});
      scene.triangleMaterial.insert(scene.triangleMaterial.end(), {0u, 0u});
    }
  addQuad(scene, {-0.1, 1.0, -0.1}, {0.1, 1.0, -0.1}, {0.1, 1.0, 0.1}, {-0.1, 1.0, 0.1}, 1);
  return scene;
}

// squareEmitterOverFloor (the floor of half side 1) with a second, equal
// lamp beyond a wall: at x = 5, the wall standing at x = 2.5 between it and
// the origin, 3 high, black like the floor. At the origin the far lamp gives
// about a thousandth of the near one's light unoccluded, and none through
// the wall.
inline Scene emitterBehindAWall(double s, double h, double L) {
  Scene scene = squareEmitterOverFloor(s, h, L, 1.0);
  const double x = 5.0;
  addQuad(scene, {x - s, h, -s}, {x + s, h, -s}, {x + s, h, s}, {x - s, h, s}, 1); // normal -y
  addQuad(scene, {2.5, 0, -3}, {2.5, 3, -3}, {2.5, 3, 3}, {2.5, 0, 3}, 0);
  return scene;
}

// Irradiance at a point below the centre of a square emitter of half side s
// at height h and radiance L: pi L F, F summed over the four corner form
// factors of an s x s rectangle seen from its corner at distance h.
inline double squareEmitterIrradiance(double s, double h, double L) {
  const double X = s / h, Y = s / h;
  const double a = std::sqrt(1 + X * X), b = std::sqrt(1 + Y * Y);
  const double corner = (X / a * std::atan(Y / a) + Y / b * std::atan(X / b)) / (2 * std::numbers::pi);
  return std::numbers::pi * L * 4.0 * corner;
}

} // namespace vlf::scenes
