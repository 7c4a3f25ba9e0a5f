// The vtp_scene seeds stay what they are meant to be: real scenes, each the
// OBJ it was converted from, so that mutations of them reach the conversion
// past VTK's reader. Rewrite them with make_vtp_seeds (README.md). And the
// reader's helper process: a damaged file, or no helper, is a clear error.
#include "geometry/obj_loader.h"
#include "scene_vtk.h"
#include "util/error.h"
#include "vtkVLFSceneFile.h"

#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

namespace fs = std::filesystem;
using namespace vlf;

#if defined(__SANITIZE_ADDRESS__)
#define VLF_UNDER_ASAN 1
#else
#define VLF_UNDER_ASAN 0
#endif

namespace {

const fs::path corpus = fs::path(VLF_FUZZ_DIR) / "corpus" / "vtp_scene";

struct Outcome {
  int status = -1;
  std::string output;
};

Outcome run(const std::string& command) {
  Outcome outcome;
  FILE* pipe = popen((command + " 2>&1").c_str(), "r");
  char buffer[4096];
  for (std::size_t got; (got = fread(buffer, 1, sizeof buffer, pipe)) > 0;) outcome.output.append(buffer, got);
  const int status = pclose(pipe);
  outcome.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return outcome;
}

// The InputError readSceneFile gives for `path`; empty when it reads.
std::string readError(const fs::path& path) {
  try {
    readSceneFile(path, false);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

} // namespace

TEST(VtpSeeds, EachLoadsAsTheSceneItWasWrittenFrom) {
  const std::pair<const char*, fs::path> sources[] = {
      {"cornell-box", fs::path(VLF_DATA_DIR) / "scenes" / "cornell-box.obj"},
      {"scene", fs::path(VLF_FUZZ_DIR) / "field_seed" / "scene.obj"}};
  int seeds = 0;
  for (const auto& [stem, obj] : sources) {
    const Scene expected = loadObj(obj, true);
    for (const char* mode : {"ascii", "binary", "appended"}) {
      const fs::path seed = corpus / (std::string(stem) + "-" + mode + ".vtp");
      const Scene scene = cli::loadSceneFile(seed.string());
      // Geometry and materials, bit for bit (Scene::hash), and the names beside.
      EXPECT_EQ(scene.hash(), expected.hash()) << seed;
      ASSERT_EQ(scene.materials.size(), expected.materials.size()) << seed;
      for (std::size_t m = 0; m < scene.materials.size(); ++m)
        EXPECT_EQ(scene.materials[m].name, expected.materials[m].name) << seed;
      ++seeds;
    }
  }
  EXPECT_EQ(seeds, 6);
}

// A seed cut short, and one that crashes VTK's reader: errors naming the file
// and saying what is wrong, from the helper process.
TEST(VtpReader, DamagedFilesAreErrorsNamingThem) {
  const fs::path folder = fs::temp_directory_path() / ("vlf-vtp-damaged-" + std::to_string(getpid()));
  fs::create_directories(folder);
  const fs::path truncated = folder / "truncated.vtp";
  {
    std::ifstream in(corpus / "cornell-box-binary.vtp", std::ios::binary);
    const std::string text{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
    std::ofstream(truncated, std::ios::binary) << text.substr(0, text.size() / 2);
  }
  const std::string cut = readError(truncated);
  EXPECT_EQ(cut.rfind(truncated.string() + ": cannot read the VTK XML PolyData: ", 0), 0u) << cut;

#if !VLF_UNDER_ASAN
  // VTK's reader (not instrumented) crashes on this file with the system's
  // allocator; with ASan's, whose heap is laid out otherwise, it reads the
  // file without crashing, so the crash is checked in plain builds only.
  const fs::path crashing = fs::path(VLF_FUZZ_DIR) / "regressions" / "vtp_scene" / "vtk-reader-segfault";
  fs::copy_file(crashing, folder / "crashing.vtp");
  const std::string crash = readError(folder / "crashing.vtp");
  EXPECT_EQ(crash.rfind((folder / "crashing.vtp").string() + ": VTK's XML reader ", 0), 0u) << crash;
  EXPECT_NE(crash.find("the file is damaged or not VTK PolyData"), std::string::npos) << crash;
#endif
  fs::remove_all(folder);
}

// read_scene_file reads a seed in place; a copy of it away from the build
// folder has no libexec/vlf-read-vtp beside it and says which file is missing.
TEST(VtpReader, AbsentHelperIsAnErrorNamingIt) {
  const fs::path seed = corpus / "cornell-box-ascii.vtp";
  const Outcome inPlace = run(std::string(VLF_READ_SCENE_FILE) + " " + seed.string());
  EXPECT_EQ(inPlace.status, 0) << inPlace.output;
  EXPECT_EQ(inPlace.output, std::to_string(loadObj(fs::path(VLF_DATA_DIR) / "scenes" / "cornell-box.obj", true).hash()) + "\n");

  const fs::path folder = fs::temp_directory_path() / ("vlf-vtp-helper-" + std::to_string(getpid()));
  fs::create_directories(folder / "bin");
  const fs::path copy = folder / "bin" / "read_scene_file";
  fs::copy_file(VLF_READ_SCENE_FILE, copy);
  const Outcome copied = run(copy.string() + " " + seed.string());
  EXPECT_EQ(copied.status, 1) << copied.output;
  EXPECT_EQ(copied.output, seed.string() + ": cannot read .vtp scenes: cannot run " +
                               (fs::canonical(folder) / "libexec" / "vlf-read-vtp").string() +
                               ": No such file or directory\n");
  fs::remove_all(folder);
}
