#include "geometry/obj_loader.h"

#include "folder_for_tests.h"

#include "util/error.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <initializer_list>
#include <map>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;

namespace {

using vlf::LoadReport;
using vlf::loadObj;
using vlf::Scene;

const fs::path cornellBox = fs::path(VLF_DATA_DIR) / "scenes" / "cornell-box.obj";

// An emitting material and the triangle that uses it, the start of most files below.
const std::string lampMtl = "newmtl lamp\nKd 0.5 0.5 0.5\nKe 1 1 1\n";
const std::string lampTriangle = "mtllib lamp.mtl\nusemtl lamp\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";

void expectContains(const std::string& text, std::initializer_list<std::string> parts) {
  for (const std::string& part : parts) EXPECT_NE(text.find(part), std::string::npos) << "'" << part << "' not in: " << text;
}

class ObjLoader : public TestWithFolder {
protected:
  fs::path write(const std::string& name, const std::string& content) {
    const fs::path path = folder / name;
    std::ofstream(path, std::ios::binary) << content;
    return path;
  }

  // An OBJ file, with lamp.mtl beside it.
  fs::path writeObj(const std::string& content, const std::string& mtl = lampMtl) {
    write("lamp.mtl", mtl);
    return write("scene.obj", content);
  }

  // The message of the InputError that loading throws.
  static std::string loadError(const fs::path& path, bool requireEmitter = true) {
    try {
      loadObj(path, requireEmitter);
    } catch (const vlf::InputError& error) {
      return error.what();
    }
    ADD_FAILURE() << "loading " << path << " threw no InputError";
    return "";
  }

  // A file that loading refuses: what it has wrong, the lines that make it and
  // the message after the path of the file they are in.
  struct Refusal {
    const char* wrong;
    std::string lines, message;
  };

  // Each refusal's lines written by `writeScene` (which returns the OBJ file),
  // refused with its message after the OBJ's path, or lamp.mtl's with `inMtl`.
  void expectRefusals(const std::vector<Refusal>& refusals,
                      const std::function<fs::path(const std::string&)>& writeScene, bool inMtl = false) {
    for (const Refusal& r : refusals) {
      const fs::path path = writeScene(r.lines);
      EXPECT_EQ(loadError(path), (inMtl ? folder / "lamp.mtl" : path).string() + r.message) << r.wrong;
    }
  }
};

// ---- The file itself

TEST_F(ObjLoader, MissingFile) {
  const fs::path path = folder / "missing.obj";
  expectContains(loadError(path), {path.string() + ": cannot open OBJ file", "No such file"});
}

TEST_F(ObjLoader, DirectoryIsNotAFile) {
  expectContains(loadError(folder), {folder.string() + ": cannot read OBJ file: is a directory"});
}

TEST_F(ObjLoader, EmptyFile) {
  const fs::path path = write("empty.obj", "");
  EXPECT_EQ(loadError(path), path.string() + ": empty file (no faces)");
}

TEST_F(ObjLoader, NoFaces) {
  const fs::path path = writeObj("# vertices only\nmtllib lamp.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\n");
  EXPECT_EQ(loadError(path), path.string() + ": no faces (3 vertices, 0 faces)");
}

TEST_F(ObjLoader, BinaryFileIsNotObj) {
  // The start of a PNG file: signature, then the IHDR chunk's length.
  const fs::path path = write("image.obj", std::string("\x89PNG\r\n\x1a\n\0\0\0\x0dIHDR", 16));
  expectContains(loadError(path), {path.string() + ":3: NUL byte", "not a text OBJ file"});
}

TEST_F(ObjLoader, RandomTextIsNotObj) {
  const fs::path path = write("notes.obj", "Shopping list:\n  eggs\n  flour\nv 1 2 3\n");
  EXPECT_EQ(loadError(path), path.string() + ": not an OBJ file: 3 of 4 statements are unknown (line 1: 'Shopping')");
}

TEST_F(ObjLoader, FewUnknownStatementsAreIgnoredWithAWarning) {
  const fs::path path = writeObj("frobnicate 3\n" + lampTriangle);
  LoadReport report;
  EXPECT_EQ(loadObj(path, true, &report).triangleCount(), 1u);
  ASSERT_EQ(report.warnings.size(), 1u);
  expectContains(report.warnings[0], {path.string(), "1 unknown statements", "line 1: 'frobnicate'"});
}

TEST_F(ObjLoader, LineContinuationIsRejected) {
  const fs::path path = writeObj("mtllib lamp.mtl\nusemtl lamp\nv 0 0 \\\n0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
  expectContains(loadError(path), {path.string() + ":3: line continuation"});
}

// ---- Face indices

// Each row: what the case is, the lines after lampTriangle (which ends on
// line 6) and the message after the file's path.
TEST_F(ObjLoader, RefusesBadFaces) {
  expectRefusals(
      {
          {"index zero", "f 0 1 2\n", ":7: face vertex index 0 is out of range: OBJ indices start at 1"},
          {"index beyond the file", "f 1 2 9\n",
           ":7: face refers to vertex 9, which is out of range: the file has 3 vertices"},
          {"negative index before the first vertex", "f -1 -2 -4\n",
           ":7: face vertex index -4 is out of range: only 3 defined before this line"},
          {"two vertices", "f 1 2\n", ":7: face 2 has 2 vertices; a face needs at least 3"},
          {"index not an integer", "f 1 2 3.5\n", ":7: face vertex index '3.5' is not an integer index"},
          {"malformed corner", "f 1 2/ 3\n",
           ":7: face corner '2/' is not a vertex reference (v, v/vt, v//vn or v/vt/vn)"},
          {"normal index out of range", "vn 0 0 1\nf 1//1 2//1 3//2\n",
           ":8: face normal index 2 is out of range: only 1 defined before this line"},
      },
      [&](const std::string& lines) { return writeObj(lampTriangle + lines); });
}

// Progress counts both passes over the bytes: the validation and tinyobjloader's.
TEST_F(ObjLoader, ReadingShowsProgressOverBothPasses) {
  const fs::path path = writeObj(lampTriangle);
  testing::internal::CaptureStderr();
  loadObj(path, true, nullptr, /*quiet=*/false);
  const std::string shown = testing::internal::GetCapturedStderr();
  expectContains(shown, {"reading scene.obj: done, " + std::to_string(2 * lampTriangle.size()) + " bytes in "});
  testing::internal::CaptureStderr();
  loadObj(path, true);
  EXPECT_EQ(testing::internal::GetCapturedStderr(), "");
}

// tinyobjloader takes the text a megabyte at a time: lines that straddle a
// chunk's end must come through whole.
TEST_F(ObjLoader, ALargeFileReadsWholeAcrossChunks) {
  std::ostringstream text;
  text << "mtllib lamp.mtl\nusemtl lamp\n";
  constexpr int rows = 300, columns = 300;
  for (int y = 0; y <= rows; ++y)
    for (int x = 0; x <= columns; ++x) text << "v " << x << " " << y << " " << (x * y) % 7 << "\n";
  for (int y = 0; y < rows; ++y)
    for (int x = 0; x < columns; ++x) {
      const int a = y * (columns + 1) + x + 1;
      text << "f " << a << " " << a + 1 << " " << a + columns + 2 << " " << a + columns + 1 << "\n";
    }
  ASSERT_GT(text.str().size(), std::size_t(2) << 20);
  testing::internal::CaptureStderr();
  const Scene scene = loadObj(writeObj(text.str()), true, nullptr, /*quiet=*/false);
  expectContains(testing::internal::GetCapturedStderr(), {"reading scene.obj: done, "});
  ASSERT_EQ(scene.triangleCount(), std::size_t(2 * rows * columns));
  ASSERT_EQ(scene.positions.size(), std::size_t((rows + 1) * (columns + 1)));
  for (std::size_t i = 0; i < scene.positions.size(); ++i) {
    const int x = int(i % (columns + 1)), y = int(i / (columns + 1));
    ASSERT_EQ(scene.positions[i], glm::dvec3(x, y, (x * y) % 7)) << "vertex " << i;
  }
  const unsigned lastRow = rows * (columns + 1); // the first vertex of the top row
  EXPECT_EQ(scene.triangles.back(), glm::uvec3(lastRow - 2, lastRow + columns, lastRow + columns - 1));
}

TEST_F(ObjLoader, FaceReferringToALaterVertex) {
  const fs::path path = writeObj("mtllib lamp.mtl\nusemtl lamp\nv 0 0 0\nv 1 0 0\nf 1 2 3\nv 0 1 0\n");
  EXPECT_EQ(loadError(path), path.string() +
                                 ":5: face refers to vertex 3, which is defined after the face (only 2 vertices before "
                                 "this line)");
}

TEST_F(ObjLoader, NegativeIndicesCountBackFromTheLastVertex) {
  const fs::path path = writeObj("mtllib lamp.mtl\nusemtl lamp\nv 9 9 9\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf -3 -2 -1\n");
  const Scene scene = loadObj(path, true);
  ASSERT_EQ(scene.triangleCount(), 1u);
  EXPECT_EQ(scene.triangles[0], glm::uvec3(1, 2, 3));
}

TEST_F(ObjLoader, TextureAndNormalReferencesAreAccepted) {
  const fs::path path =
      writeObj("mtllib lamp.mtl\nusemtl lamp\nv 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nvn 0 0 1\nf 1/1/1 2//1 +3/1\n");
  EXPECT_EQ(loadObj(path, true).triangles.at(0), glm::uvec3(0, 1, 2));
}

// ---- Numbers in v lines

// Each row: what the case is, the three v lines of a one-triangle lamp file
// (lines 3 to 5) and the message after the file's path.
TEST_F(ObjLoader, RefusesBadCoordinates) {
  expectRefusals(
      {
          {"unparsable", "v 1.0 abc 2\nv 1 0 0\nv 0 1 0\n", ":3: vertex coordinate 'abc' is not a number"},
          {"trailing garbage", "v 1.0 2x 2\nv 1 0 0\nv 0 1 0\n", ":3: vertex coordinate '2x' is not a number"},
          {"NaN", "v 0 0 0\nv 1 nan 0\nv 0 1 0\n", ":4: vertex coordinate 'nan' is not a finite number"},
          {"infinite", "v 0 0 0\nv 1 0 0\nv 0 1 -inf\n", ":5: vertex coordinate '-inf' is not a finite number"},
          {"above 1e30", "v 0 0 0\nv 2e30 0 0\nv 0 1 0\n",
           ":4: vertex coordinate '2e30' exceeds 1e30 in magnitude (overflowing)"},
          {"beyond double", "v 0 0 0\nv 1 0 0\nv 0 1e400 0\n",
           ":5: vertex coordinate '1e400' is out of range (overflows)"},
          // 0, but tinyobjloader would read 0 * 10^400 as NaN.
          {"zero with an exponent beyond double", "v 0 0 0\nv 1 0 0\nv 0 1 0.E400\n",
           ":5: vertex coordinate '0.E400' has an exponent beyond 308 in magnitude"},
          {"two coordinates", "v 0 0 0\nv 1 0\nv 0 1 0\n", ":4: vertex needs 3 coordinates (x y z), found 2"},
      },
      [&](const std::string& lines) { return writeObj("mtllib lamp.mtl\nusemtl lamp\n" + lines + "f 1 2 3\n"); });
}

// ---- Materials

// Each row: what the case is, the lamp's Kd and Ke lines (lines 2 and 3 of
// lamp.mtl) and the message after the MTL file's path.
TEST_F(ObjLoader, RefusesBadColours) {
  expectRefusals(
      {
          {"unparsable reflectance", "Kd 0.5 x 0.5\nKe 1 1 1\n", ":2: material 'lamp': Kd: 'x' is not a number"},
          {"NaN reflectance", "Kd 0.5 0.5 NaN\nKe 1 1 1\n", ":2: material 'lamp': Kd: 'NaN' is not a finite number"},
          {"overflowing emission", "Kd 0.5 0.5 0.5\nKe 1 1e31 1\n",
           ":3: material 'lamp': Ke: '1e31' exceeds 1e30 in magnitude (overflowing)"},
          {"reflectance of one", "Kd 0.5 1 0.5\nKe 1 1 1\n",
           ":2: material 'lamp': reflectance must be in [0, 1) per channel, but green is 1"},
          {"negative reflectance", "Kd -0.1 0.5 0.5\nKe 1 1 1\n",
           ":2: material 'lamp': reflectance must be in [0, 1) per channel, but red is -0.1"},
          {"negative emission", "Kd 0.5 0.5 0.5\nKe 1 1 -2\n",
           ":3: material 'lamp': emitted radiance must be finite and not negative, but blue is -2"},
          {"NaN emission", "Kd 0.5 0.5 0.5\nKe nan 1 1\n", ":3: material 'lamp': Ke: 'nan' is not a finite number"},
          {"reflectance with one value", "Kd 0.5\nKe 1 1 1\n",
           ":2: material 'lamp': Kd needs 3 values (r g b), found 1"},
      },
      [&](const std::string& lines) { return writeObj(lampTriangle, "newmtl lamp\n" + lines); }, true);
}

TEST_F(ObjLoader, MaterialDefinedTwice) {
  const fs::path path = writeObj(lampTriangle, lampMtl + "\nnewmtl lamp\nKd 0.1 0.1 0.1\n");
  const std::string mtl = (folder / "lamp.mtl").string();
  EXPECT_EQ(loadError(path), mtl + ":5: material 'lamp': defined twice (first at " + mtl + ":1)");
}

TEST_F(ObjLoader, MissingMtlFile) {
  const fs::path path = write("scene.obj", lampTriangle);
  expectContains(loadError(path), {path.string() + ":1: mtllib: " + (folder / "lamp.mtl").string() +
                                       ": cannot open MTL file: No such file"});
}

TEST_F(ObjLoader, UndefinedMaterial) {
  const fs::path path = writeObj("mtllib lamp.mtl\nusemtl paint\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
  EXPECT_EQ(loadError(path), path.string() + ":2: usemtl 'paint': no such material in " + (folder / "lamp.mtl").string());
}

TEST_F(ObjLoader, MaterialWithoutMtllib) {
  const fs::path path = writeObj("usemtl lamp\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
  EXPECT_EQ(loadError(path), path.string() + ":1: usemtl 'lamp': no such material (no mtllib before this line)");
}

TEST_F(ObjLoader, SeveralFilesOnOneMtllibLine) {
  write("other.mtl", "newmtl other\nKd 0.1 0.2 0.3\n");
  const fs::path path = writeObj("mtllib lamp.mtl other.mtl\n" + lampTriangle);
  EXPECT_EQ(loadError(path), path.string() + ":1: mtllib names several files; give each its own mtllib line");
}

TEST_F(ObjLoader, MaterialsFromSeveralMtlFiles) {
  write("other.mtl", "newmtl other\nKd 0.1 0.2 0.3\n");
  const fs::path path = writeObj("mtllib other.mtl\n" + lampTriangle + "usemtl other\nv 0 0 1\nf 1 2 4\n");
  const Scene scene = loadObj(path, true);
  ASSERT_EQ(scene.triangleCount(), 2u);
  EXPECT_EQ(scene.material(0).name, "lamp");
  EXPECT_EQ(scene.material(1).name, "other");
  EXPECT_NEAR(scene.material(1).reflectance.b, 0.3, 1e-6);
}

TEST_F(ObjLoader, FaceWithoutMaterialInAStaticScene) {
  const fs::path path = writeObj("mtllib lamp.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\nusemtl lamp\nf 3 2 1\n");
  EXPECT_EQ(loadError(path), path.string() + ":5: face 1 has no material: no usemtl before it");
}

TEST_F(ObjLoader, FaceWithoutMaterialInAnObjectGetsTheDefault) {
  const fs::path path = write("object.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
  LoadReport report;
  const Scene scene = loadObj(path, false, &report);
  ASSERT_EQ(scene.triangleCount(), 1u);
  EXPECT_EQ(scene.material(0).name, "default");
  EXPECT_EQ(scene.material(0).reflectance, glm::dvec3(0.8));
  EXPECT_FALSE(scene.hasEmitter());
  ASSERT_EQ(report.warnings.size(), 1u);
  expectContains(report.warnings[0], {path.string(), "1 faces have no usemtl", "0.8"});
}

// ---- The scene as a whole

TEST_F(ObjLoader, DegenerateTrianglesAreDroppedAndCounted) {
  // A good triangle, a collinear one and one with a repeated corner.
  const fs::path path = writeObj(lampTriangle + "v 2 0 0\nf 1 2 4\nf 1 1 2\n");
  LoadReport report;
  const Scene scene = loadObj(path, true, &report);
  EXPECT_EQ(scene.triangleCount(), 1u);
  EXPECT_EQ(report.droppedDegenerate, 2u);
  ASSERT_EQ(report.warnings.size(), 1u);
  EXPECT_EQ(report.warnings[0], path.string() + ": dropped 2 degenerate (zero-area) triangles");
}

TEST_F(ObjLoader, AllTrianglesDegenerate) {
  const fs::path path = writeObj("mtllib lamp.mtl\nusemtl lamp\nv 0 0 0\nv 1 1 1\nv 2 2 2\nf 1 2 3\nf 3 2 1 2\n");
  EXPECT_EQ(loadError(path), path.string() + ": all 3 triangles are degenerate (zero area)");
}

TEST_F(ObjLoader, NoEmitter) {
  const fs::path path = writeObj(lampTriangle, "newmtl lamp\nKd 0.5 0.5 0.5\n");
  EXPECT_EQ(loadError(path), path.string() + ": no emitter: no material has Ke > 0");
  EXPECT_EQ(loadObj(path, false).triangleCount(), 1u); // an object need not emit
}

TEST_F(ObjLoader, WindowsLineEndingsKeepLineNumbers) {
  const fs::path path = writeObj("mtllib lamp.mtl\r\nusemtl lamp\r\nv 0 0 0\r\nv 1 0 0\r\nv 0 1 0\r\nf 1 2 3\r\n");
  EXPECT_EQ(loadObj(path, true).triangleCount(), 1u);
  const fs::path bad = writeObj("mtllib lamp.mtl\r\nusemtl lamp\r\nv 0 0 x\r\n");
  EXPECT_EQ(loadError(bad), bad.string() + ":3: vertex coordinate 'x' is not a number");
}

TEST_F(ObjLoader, ByteOrderMarksAreSkipped) {
  const std::string bom = "\xEF\xBB\xBF";
  const fs::path path = writeObj(bom + lampTriangle, bom + lampMtl);
  const Scene scene = loadObj(path, true);
  EXPECT_EQ(scene.triangleCount(), 1u);
  EXPECT_EQ(scene.material(0).name, "lamp");
}

TEST_F(ObjLoader, PolygonsAreFanTriangulatedKeepingTheirWinding) {
  // A convex pentagon, counter-clockwise seen from +z, and the same clockwise.
  const fs::path path = writeObj("mtllib lamp.mtl\nusemtl lamp\nv 0 0 0\nv 2 0 0\nv 3 1 0\nv 1 3 0\nv -1 1 0\n"
                                 "f 1 2 3 4 5\nf 5 4 3 2 1\n");
  const Scene scene = loadObj(path, true);
  ASSERT_EQ(scene.triangleCount(), 6u);
  EXPECT_EQ(scene.triangles[0], glm::uvec3(0, 1, 2));
  EXPECT_EQ(scene.triangles[2], glm::uvec3(0, 3, 4));
  double area = 0.0;
  for (std::size_t t = 0; t < 6; ++t) {
    EXPECT_NEAR(scene.normal(t).z, t < 3 ? 1.0 : -1.0, 1e-12) << "triangle " << t;
    area += scene.area(t);
  }
  // Shoelace: (0 + 2 + 8 + 4 + 0) / 2 = 7 for each of the two pentagons.
  EXPECT_NEAR(area, 14.0, 1e-9);
}

TEST_F(ObjLoader, PolygonOf100000VerticesLoads) {
  // A fan of equal triangles: the centre, then points on a half circle around
  // it, so that no fan triangle is a sliver that would be dropped.
  constexpr int corners = 100000;
  std::ostringstream obj;
  obj.precision(17);
  obj << "mtllib lamp.mtl\nusemtl lamp\nv 0 0 0\n";
  for (int i = 0; i < corners - 1; ++i) {
    const double angle = std::numbers::pi * i / (corners - 2);
    obj << "v " << std::cos(angle) << " " << std::sin(angle) << " 0\n";
  }
  obj << "f";
  for (int i = 1; i <= corners; ++i) obj << " " << i;
  obj << "\n";
  const Scene scene = loadObj(writeObj(obj.str()), true);
  ASSERT_EQ(scene.triangleCount(), 99998u);
  EXPECT_GT(scene.normal(0).z, 0.99);
  EXPECT_EQ(scene.triangles.back(), glm::uvec3(0, corners - 2, corners - 1));
}

// ---- The Cornell box

TEST(CornellBox, TrianglesAndMaterials) {
  const Scene scene = loadObj(cornellBox, true);
  // 16 quads: floor, ceiling, back, two side walls, the light and 5 faces of each block.
  EXPECT_EQ(scene.triangleCount(), 32u);
  std::map<std::string, const vlf::Material*> byName;
  int emitting = 0;
  for (const vlf::Material& material : scene.materials) {
    byName[material.name] = &material;
    emitting += material.emits();
  }
  ASSERT_EQ(byName.size(), 4u);
  EXPECT_EQ(emitting, 1);
  ASSERT_TRUE(byName.count("white") && byName.count("light"));
  const vlf::Material& white = *byName["white"];
  EXPECT_NEAR(white.reflectance.r, 0.725, 1e-6);
  EXPECT_NEAR(white.reflectance.g, 0.71, 1e-6);
  EXPECT_NEAR(white.reflectance.b, 0.68, 1e-6);
  EXPECT_FALSE(white.emits());
  const vlf::Material& light = *byName["light"];
  EXPECT_NEAR(light.emission.r, 17.0, 1e-6);
  EXPECT_NEAR(light.emission.g, 12.0, 1e-6);
  EXPECT_NEAR(light.emission.b, 4.0, 1e-6);
}

// Area per material straight from the file's quads, as half the cross product
// of their diagonals: independent of the loader and of its triangulation.
std::map<std::string, double> quadAreasByMaterial(const fs::path& path) {
  std::ifstream file(path);
  std::vector<glm::dvec3> vertices;
  std::map<std::string, double> areas;
  std::string line, material;
  while (std::getline(file, line)) {
    std::istringstream words(line);
    std::string keyword;
    words >> keyword;
    if (keyword == "v") {
      glm::dvec3 v;
      words >> v.x >> v.y >> v.z;
      vertices.push_back(v);
    } else if (keyword == "usemtl") {
      words >> material;
    } else if (keyword == "f") {
      std::size_t a, b, c, d;
      words >> a >> b >> c >> d;
      areas[material] += 0.5 * glm::length(glm::cross(vertices[c - 1] - vertices[a - 1], vertices[d - 1] - vertices[b - 1]));
    }
  }
  return areas;
}

TEST(CornellBox, AreaPerMaterial) {
  const Scene scene = loadObj(cornellBox, true);
  std::map<std::string, double> loaded;
  for (std::size_t t = 0; t < scene.triangleCount(); ++t) loaded[scene.material(t).name] += scene.area(t);
  const std::map<std::string, double> expected = quadAreasByMaterial(cornellBox);
  ASSERT_EQ(expected.size(), 4u);
  for (const auto& [name, area] : expected)
    // The red wall is slightly non-planar, so its diagonal area differs by 1e-5.
    EXPECT_NEAR(loaded[name], area, 2e-5 * area) << name;
  EXPECT_NEAR(loaded["light"], 130.0 * 105.0, 1e-2);
}

TEST(CornellBox, FloorFacesUpAndLightFacesDown) {
  const Scene scene = loadObj(cornellBox, true);
  double floorArea = 0.0, lightArea = 0.0;
  for (std::size_t t = 0; t < scene.triangleCount(); ++t) {
    const bool onFloor = scene.vertex(t, 0).y == 0.0 && scene.vertex(t, 1).y == 0.0 && scene.vertex(t, 2).y == 0.0;
    if (onFloor) {
      floorArea += scene.area(t);
      EXPECT_NEAR(scene.normal(t).y, 1.0, 1e-9) << "floor triangle " << t;
    }
    if (scene.material(t).emits()) {
      lightArea += scene.area(t);
      EXPECT_NEAR(scene.normal(t).y, -1.0, 1e-9) << "light triangle " << t;
    }
  }
  // The floor is a trapezoid: sides 552.8 and 549.6 along x, 559.2 apart in z.
  EXPECT_NEAR(floorArea, 0.5 * (552.8 + 549.6) * 559.2, 1e-6 * floorArea);
  EXPECT_NEAR(lightArea, 130.0 * 105.0, 1e-2);
}

TEST(CornellBox, LoadsWithoutWarnings) {
  LoadReport report;
  loadObj(cornellBox, true, &report);
  EXPECT_EQ(report.droppedDegenerate, 0u);
  EXPECT_TRUE(report.warnings.empty());
}

} // namespace
