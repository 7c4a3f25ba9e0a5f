// The vtp_scene seeds stay what they are meant to be: real scenes, each the
// OBJ it was converted from, so that mutations of them reach the conversion
// past VTK's reader. Rewrite them with make_vtp_seeds (README.md).
#include "geometry/obj_loader.h"
#include "scene_vtk.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

namespace fs = std::filesystem;
using namespace vlf;

TEST(VtpSeeds, EachLoadsAsTheSceneItWasWrittenFrom) {
  const fs::path corpus = fs::path(VLF_FUZZ_DIR) / "corpus" / "vtp_scene";
  const std::pair<const char*, fs::path> sources[] = {
      {"cornell-box", fs::path(VLF_DATA_DIR) / "scenes" / "cornell-box.obj"},
      {"scene", fs::path(VLF_FUZZ_DIR) / "field_seed" / "scene.obj"}};
  int seeds = 0;
  for (const auto& [stem, obj] : sources) {
    const Scene expected = loadObj(obj, true);
    for (const char* mode : {"ascii", "binary", "appended"}) {
      const fs::path seed = corpus / (std::string(stem) + "-" + mode + ".vtp");
      const Scene scene = cli::loadSceneFile(seed.string());
      EXPECT_EQ(scene.triangleCount(), expected.triangleCount()) << seed;
      EXPECT_EQ(scene.materials.size(), expected.materials.size()) << seed;
      ++seeds;
    }
  }
  EXPECT_EQ(seeds, 6);
}
