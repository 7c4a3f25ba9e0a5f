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
