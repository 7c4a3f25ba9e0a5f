// pipelines/make_building.py, the scaling study's scene generator (issue 14):
// the triangles it says it writes, the same bytes for the same arguments, a
// building that leaks no light, and bad arguments refused with status 2 and
// nothing written.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <regex>
#include <string>

namespace fs = std::filesystem;

namespace {

const fs::path kScript = fs::path(VLF_SOURCE_DIR) / "pipelines" / "make_building.py";

std::string readText(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// A fresh folder of this test's own.
struct Folder {
  fs::path path;
  explicit Folder(const std::string& name)
      : path(fs::temp_directory_path() / ("vlf-building-" + name + "-" + std::to_string(getpid()))) {
    fs::remove_all(path);
    fs::create_directories(path);
  }
  ~Folder() { fs::remove_all(path); }
};

// Runs `command` in `folder`; its exit status, with stdout and stderr in out.txt.
int run(const fs::path& folder, const std::string& command) {
  const std::string line = "cd '" + folder.string() + "' && " + command + " > out.txt 2>&1";
  const int status = std::system(line.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

std::string generate(const std::string& arguments) { return "python3 '" + kScript.string() + "' " + arguments; }

// `vlf bench --scaling` at the draft preset in the folder, writing to out/:
// its table, or an empty one if it failed.
nlohmann::json scalingTable(const Folder& folder, const std::string& options) {
  const int status = run(folder.path, "'" VLF_EXECUTABLE "' bench --scaling --scaling-presets draft " + options + " -o out");
  EXPECT_EQ(status, 0) << readText(folder.path / "out.txt");
  return status == 0 ? nlohmann::json::parse(readText(folder.path / "out" / "scaling.json")) : nlohmann::json::object();
}

} // namespace

TEST(MakeBuilding, WritesTheTrianglesItCountsAndTheSameBytesTwice) {
  const Folder one("one"), two("two");
  ASSERT_EQ(run(one.path, generate("-o b.obj --rooms 2 --blocks 4 --level 2")), 0) << readText(one.path / "out.txt");
  ASSERT_EQ(run(two.path, generate("-o b.obj --rooms 2 --blocks 4 --level 2")), 0);
  const std::string obj = readText(one.path / "b.obj");
  std::size_t faces = 0;
  for (std::size_t at = 0; (at = obj.find("\nf ", at)) != std::string::npos; ++at) ++faces;
  // Slabs 4, walls 2 (8 + 12), lit rooms 2 x 2, blocks 4 x 4 x 10, pedestals 4 x 10, spheres 4 x 20 x 4^2.
  EXPECT_EQ(faces, 4u + 40u + 4u + 160u + 40u + 1280u);
  EXPECT_NE(readText(one.path / "out.txt").find(std::to_string(faces) + " triangles"), std::string::npos);
  EXPECT_EQ(obj, readText(two.path / "b.obj"));
  EXPECT_EQ(readText(one.path / "b.mtl"), readText(two.path / "b.mtl"));
  EXPECT_NE(readText(one.path / "b.mtl").find("Ke "), std::string::npos);
  // Ordinary files, as any other program would make them under the same umask.
  std::ofstream(one.path / "plain.txt") << "x";
  for (const char* name : {"b.obj", "b.mtl"})
    EXPECT_EQ(fs::status(one.path / name).permissions(), fs::status(one.path / "plain.txt").permissions()) << name;
}

TEST(MakeBuilding, ItsRoomsLeakNoLight) {
  const Folder folder("closed");
  ASSERT_EQ(run(folder.path, generate("-o b.obj --rooms 2 --blocks 2 --level 1")), 0);
  ASSERT_EQ(run(folder.path, "'" VLF_EXECUTABLE "' build b.obj --quality draft -o b.vdb --report r.json"), 0)
      << readText(folder.path / "out.txt");
  const nlohmann::json report = nlohmann::json::parse(readText(folder.path / "r.json"));
  const nlohmann::json& last = report["ledger"].back();
  for (int c = 0; c < 3; ++c) {
    const double emitted = last["emitted"][c].get<double>();
    EXPECT_GT(emitted, 0.0);
    // The slabs and the outer walls close the building; only rays that slip
    // through its edges escape (none at draft).
    EXPECT_LE(last["escaped"][c].get<double>(), 1e-5 * emitted) << "channel " << c;
  }
}

TEST(MakeBuilding, RefusesBadArgumentsWithStatusTwoAndWritesNothing) {
  const Folder folder("bad");
  for (const auto& [arguments, named] : {std::pair{"-o b.obj --rooms 0", "--rooms 0"},
                                         std::pair{"-o b.obj --level 9", "--level 9"},
                                         std::pair{"-o b.obj --blocks 9", "--blocks 9"},
                                         std::pair{"-o b.txt", "--output b.txt"},
                                         std::pair{"-o missing/b.obj", "--output missing/b.obj"}}) {
    SCOPED_TRACE(arguments);
    EXPECT_EQ(run(folder.path, generate(arguments)), 2);
    EXPECT_NE(readText(folder.path / "out.txt").find(named), std::string::npos) << readText(folder.path / "out.txt");
    std::size_t written = 0;
    for (const fs::directory_entry& entry : fs::directory_iterator(folder.path))
      if (entry.path().filename() != "out.txt") ++written;
    EXPECT_EQ(written, 0u);
  }
}

// --bunny reads the npm bunny package's index.js (a tetrahedron here in its
// format) and stands the mesh on the floor in place of each sphere.
TEST(MakeBuilding, AScannedMeshTakesTheSpheresPlace) {
  const Folder folder("bunny");
  std::ofstream(folder.path / "index.js") << "exports.positions=[[0,0,0],[1,0,0],[0,0,1],[0,2,0]];\n"
                                             "exports.cells=[[0,1,2],[0,3,1],[0,2,3],[1,3,2]];\n";
  ASSERT_EQ(run(folder.path, generate("-o b.obj --rooms 1 --blocks 0 --bunny index.js")), 0)
      << readText(folder.path / "out.txt");
  const std::string obj = readText(folder.path / "b.obj");
  // Slabs 4, four outer walls 8, the lamp 2 and the tetrahedron 4: no pedestal, no sphere.
  EXPECT_NE(obj.find("; 18 triangles"), std::string::npos) << obj.substr(0, 200);
  // 1.2 m tall on the floor.
  EXPECT_NE(obj.find(" 1200 "), std::string::npos);
  std::ofstream(folder.path / "other.js") << "module.exports = 42;\n";
  EXPECT_EQ(run(folder.path, generate("-o c.obj --rooms 1 --bunny other.js")), 2);
  EXPECT_NE(readText(folder.path / "out.txt").find("--bunny other.js: not the bunny package's index.js"),
            std::string::npos);
  EXPECT_FALSE(fs::exists(folder.path / "c.obj"));
}

// One size: a row, and plots of one point each, but no growth to fit.
TEST(MakeBuilding, AScalingStudyOfOneSizePlotsItsPoints) {
  const Folder folder("scaling-one");
  nlohmann::json table = scalingTable(folder, "--scaling-sizes 1:1 --size 16 --reference-spp 16");
  ASSERT_EQ(table["rows"].size(), 1u);
  for (const char* plot : {"scaling-time-draft.png", "scaling-memory-draft.png", "scaling-accuracy-draft.png"})
    EXPECT_GT(fs::file_size(folder.path / "out" / plot), 1000u) << plot;
  EXPECT_EQ(readText(folder.path / "out" / "scaling.md").find("- draft: build n^"), std::string::npos);
}

// `vlf bench --scaling` over two of its buildings, relative paths from the
// caller's folder: a row per building that grows with it, its view against
// the path tracer, the table, the plots, and the generated scenes removed.
TEST(MakeBuilding, TheScalingStudyMeasuresEachBuilding) {
  const Folder folder("scaling");
  nlohmann::json table = scalingTable(folder, "--scaling-sizes 1:1,2:2 --size 32 --reference-spp 64");
  const nlohmann::json& rows = table["rows"];
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_GT(rows[1]["triangles"].get<int>(), rows[0]["triangles"].get<int>());
  // Four rooms have more surface than one: more elements, more rays crossing them.
  EXPECT_GT(rows[1]["build"]["elements"].get<int>(), rows[0]["build"]["elements"].get<int>());
  EXPECT_GT(rows[1]["build"]["crossings"].get<double>(), rows[0]["build"]["crossings"].get<double>());
  for (const nlohmann::json& row : rows) {
    EXPECT_EQ(row["preset"], "draft");
    EXPECT_GT(row["file_bytes"].get<double>(), 1e5);
    EXPECT_GT(row["peak_memory_bytes"].get<double>(), 1e7);
    // The first view loads the stored field and sets the object up before the render a further view is.
    EXPECT_GT(row["seconds"]["first_view"].get<double>(), row["seconds"]["load"].get<double>());
    EXPECT_GT(row["seconds"]["move"].get<double>(), 0.0);
    // Draft's error is within the noise of 64 paths a pixel (about 1% and 2%
    // a block for the two).
    const nlohmann::json& accuracy = row["against_path_tracer"];
    const double noise = accuracy["reference_block_noise"].get<double>();
    EXPECT_GT(noise, 0.002);
    EXPECT_LT(noise, 0.05);
    EXPECT_GT(accuracy["mean_block_error"].get<double>(), 0.0);
    EXPECT_LT(accuracy["mean_block_error"].get<double>(), 1.5 * noise);
    EXPECT_GE(accuracy["worst_block_error"].get<double>(), accuracy["mean_block_error"].get<double>());
  }
  const std::string md = readText(folder.path / "out" / "scaling.md");
  EXPECT_NE(md.find("| 1:1 | " + std::to_string(rows[0]["triangles"].get<int>()) + " | draft |"), std::string::npos)
      << md;
  EXPECT_NE(md.find("- draft: build n^"), std::string::npos) << md;
  EXPECT_NE(md.find("against 64 paths a pixel"), std::string::npos) << md;
  for (const char* truth : {"reference-scaling-1-1.exr", "reference-scaling-2-2.exr"})
    EXPECT_TRUE(fs::exists(folder.path / "out" / truth)) << truth << ", kept for the next run";
  for (const char* plot : {"scaling-time-draft.png", "scaling-memory-draft.png", "scaling-accuracy-draft.png"})
    EXPECT_GT(fs::file_size(folder.path / "out" / plot), 1000u) << plot;
  EXPECT_FALSE(fs::exists(folder.path / "out" / "scaling-scenes"));

  EXPECT_EQ(run(folder.path, "'" VLF_EXECUTABLE "' bench --scaling --scaling-sizes 2-4 -o out"), 2);
  EXPECT_NE(readText(folder.path / "out.txt").find("--scaling-sizes 2-4: '2-4' is not ROOMS:LEVEL"),
            std::string::npos)
      << readText(folder.path / "out.txt");
}
