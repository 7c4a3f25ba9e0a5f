// The fuzz seeds stay what they are meant to be. The field seeds must load
// against the field-file target's scene: were they stale (a format change, a
// scene change), every mutation of them would stop at the first check and the
// fuzzer would no longer reach the grids. Rebuild them with
// tests/fuzz/make_field_seeds.sh.
#include "field_fuzz.h"

#include "util/error.h"
#include "io/field_file.h"
#include "geometry/obj_loader.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <optional>
#include <string>

#include <unistd.h>

namespace fs = std::filesystem;
using namespace vlf;

namespace {
const fs::path kFuzzDir = VLF_FUZZ_DIR;

std::string readBytes(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}
} // namespace

TEST(FuzzSeeds, FieldSeedSceneIsTheTargetScene) {
  const Scene fromObj = loadObj(kFuzzDir / "field_seed" / "scene.obj", true);
  EXPECT_EQ(fromObj.hash(), fuzz::fieldFuzzScene().hash())
      << "tests/fuzz/field_seed/scene.obj and field_fuzz.h describe different scenes";
}

TEST(FuzzSeeds, FieldSeedsLoad) {
  const Scene scene = fuzz::fieldFuzzScene();
  int seeds = 0;
  for (const fs::directory_entry& entry : fs::directory_iterator(kFuzzDir / "corpus" / "field_file")) {
    if (entry.path().extension() != ".vdb") continue;
    ++seeds;
    SCOPED_TRACE(entry.path().string());
    try {
      const LightField field = loadLightField(entry.path(), scene);
      EXPECT_GT(field.elements.size(), 0u);
      EXPECT_EQ(field.subfields->size(), field.directions.pairCount());
    } catch (const InputError& e) {
      ADD_FAILURE() << "a stale seed (rebuild with tests/fuzz/make_field_seeds.sh): " << e.what();
    }
  }
  EXPECT_GE(seeds, 1) << "no .vdb seed in tests/fuzz/corpus/field_file";
}

TEST(FuzzSeeds, ResealReproducesTheChecksums) {
  // The target's copy of the file checksum agrees with field_file.cpp's: a
  // seed resealed is the seed. Were they to drift apart, every resealed input
  // would be refused at the checksum and the decoding no longer fuzzed.
  int seeds = 0;
  for (const fs::directory_entry& entry : fs::directory_iterator(kFuzzDir / "corpus" / "field_file")) {
    if (entry.path().extension() != ".vdb") continue;
    ++seeds;
    SCOPED_TRACE(entry.path().string());
    const std::string seed = readBytes(entry.path());
    const std::optional<std::string> sealed = fuzz::resealed(seed);
    ASSERT_TRUE(sealed.has_value()) << "no vlf_file_checksum entry where field_fuzz.h looks for it";
    EXPECT_TRUE(*sealed == seed) << "field_fuzz.h computes another checksum than field_file.cpp";
  }
  EXPECT_GE(seeds, 1);
}

TEST(FuzzSeeds, CornellBoxSeedLoads) {
  // The OBJ target's main seed is the Cornell box with its MTL appended after
  // the "#@mtl" separator, so that both parts are fuzzed from a real scene.
  const std::string seed = readBytes(kFuzzDir / "corpus" / "obj_loader" / "cornell-box");
  const std::size_t separator = seed.find("#@mtl\n");
  ASSERT_NE(separator, std::string::npos);
  const fs::path folder = fs::temp_directory_path() / ("vlf-fuzz-seed-" + std::to_string(getpid()));
  fs::create_directories(folder);
  std::ofstream(folder / "scene.obj", std::ios::binary) << seed.substr(0, separator);
  std::ofstream(folder / "scene.mtl", std::ios::binary) << seed.substr(separator + 6);
  EXPECT_NO_THROW({
    const Scene scene = loadObj(folder / "scene.obj", true);
    EXPECT_TRUE(scene.hasEmitter());
    EXPECT_EQ(scene.materials.size(), 4u);
  });
  fs::remove_all(folder);
}
