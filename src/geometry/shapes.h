#pragma once
// Built-in shapes for the dynamic object.
#include "geometry/scene.h"

#include <optional>
#include <string>

namespace vlf {

Scene makeCube();                    // unit cube centred at the origin, 12 triangles, normals outwards
Scene makeSphere(int subdivisions = 3); // unit icosphere centred at the origin: 20 * 4^subdivisions triangles
// "cube" or "sphere"; nothing for any other name.
std::optional<Scene> builtinShape(const std::string& name);

} // namespace vlf
