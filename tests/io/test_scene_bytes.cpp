#include "io/scene_bytes.h"
#include "geometry/obj_loader.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <stdexcept>

namespace fs = std::filesystem;
using namespace vlf;

namespace {

Scene cornellBox() { return loadObj(fs::path(VLF_DATA_DIR) / "scenes" / "cornell-box.obj", true); }

} // namespace

TEST(SceneBytes, ComeBackAsTheSceneAndReport) {
  const Scene scene = cornellBox();
  const LoadReport report{3, {"first warning", "second"}};
  LoadReport back;
  const Scene decoded = sceneFromBytes(sceneToBytes(scene, report), &back);
  EXPECT_EQ(decoded.hash(), scene.hash());
  ASSERT_EQ(decoded.materials.size(), scene.materials.size());
  for (std::size_t m = 0; m < scene.materials.size(); ++m) EXPECT_EQ(decoded.materials[m].name, scene.materials[m].name);
  EXPECT_EQ(back.droppedDegenerate, 3u);
  EXPECT_EQ(back.warnings, report.warnings);
}

TEST(SceneBytes, CutShortOrWithBytesLeftOverAreRefused) {
  const std::string bytes = sceneToBytes(cornellBox(), LoadReport{0, {"a warning"}});
  for (std::size_t size = 0; size < bytes.size(); ++size) {
    EXPECT_THROW(sceneFromBytes(std::string_view(bytes).substr(0, size)), std::runtime_error) << size;
  }
  EXPECT_THROW(sceneFromBytes(bytes + '\0'), std::runtime_error);
}
