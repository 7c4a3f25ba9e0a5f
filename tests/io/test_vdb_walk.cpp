#include "io/vdb_walk.h"

#include "util/error.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <map>
#include <string>

using namespace vlf;
namespace fs = std::filesystem;

namespace {

// A VDB file written byte by byte, as OpenVDB 10 lays it out, small enough
// to see whole: one bool of file metadata and one Int32 grid whose tree has
// an inactive root tile and one path root child -> node -> node -> leaf with
// one active voxel, Blosc-flagged with every block stored raw. `at` names the
// offsets the tests damage.
struct TinyVdb {
  std::string bytes;
  std::map<std::string, std::size_t> at;

  template <typename T> void put(T value) { bytes.append(reinterpret_cast<const char*>(&value), sizeof(T)); }
  void text(const std::string& s) {
    put(std::uint32_t(s.size()));
    bytes += s;
  }
  void mark(const std::string& name) { at[name] = bytes.size(); }
  template <typename T> void patch(const std::string& name, T value) {
    std::memcpy(bytes.data() + at.at(name), &value, sizeof(T));
  }
  // An internal node of 2^(3 log2Dim) values with only its first child, no active tiles.
  void internalNode(int log2Dim) {
    std::string mask((std::size_t(1) << (3 * log2Dim)) / 8, '\0');
    mask[0] = 1;
    bytes += mask;                                      // children
    bytes += std::string(mask.size(), '\0');            // active values
    put(std::uint8_t(0));                               // layout: no inactive values to store
    put(std::int64_t(0));                               // no active values: an empty raw block
  }

  // withDelayedLoad: the grid's delayed-load entry as OpenVDB writes it for
  // one leaf: the leaf mask in a Blosc block padded to 128 bytes (only its
  // header is real: the walk decodes nothing), no compressed sizes.
  explicit TinyVdb(bool withDelayedLoad = false) {
    put(std::uint64_t(0x56444220));
    mark("version");
    put(std::uint32_t(224));
    put(std::uint32_t(10));
    put(std::uint32_t(0));
    mark("grid offsets");
    put(std::uint8_t(1));
    bytes += "0123abcd-0000-4000-8000-00000000cafe";
    put(std::uint32_t(1));
    text("vlf_converged");
    text("bool");
    mark("bool size");
    put(std::uint32_t(1));
    mark("bool value");
    put(std::uint8_t(1));

    put(std::int32_t(1));
    mark("grid name");
    text("pair_00000");
    text("Tree_int32_5_4_3");
    text("");
    mark("positions");
    put(std::int64_t(0));
    put(std::int64_t(0));
    put(std::int64_t(0));
    const std::size_t gridAt = bytes.size();
    put(std::uint32_t(0x4 | 0x2)); // Blosc, active values only
    mark("grid metadata");
    put(std::uint32_t(withDelayedLoad ? 1 : 0));
    if (withDelayedLoad) {
      constexpr std::uint32_t kBlosc = 24;
      text("file_delayed_load");
      text("__delayedload");
      put(std::uint32_t(4 + 4 + kBlosc + 4));
      mark("delayed-load leaves");
      put(std::uint32_t(1));
      put(kBlosc);
      bytes += std::string(4, '\x02');
      mark("delayed-load decoded bytes");
      put(std::uint32_t(128));
      put(std::uint32_t(128));
      put(kBlosc);
      bytes += std::string(kBlosc - 16, '\0');
      put(std::uint32_t(0xffffffff));
    }
    text("UniformScaleMap");
    for (int d = 0; d < 15; ++d) put(1.0);
    put(std::int32_t(1));  // buffer count
    put(std::int32_t(-1)); // background
    put(std::uint32_t(1)); // tiles
    put(std::uint32_t(1)); // children
    mark("tile origin");
    put(std::int32_t(-4096));
    put(std::int32_t(0));
    put(std::int32_t(0));
    put(std::int32_t(-1));
    mark("tile active");
    put(std::uint8_t(0));
    mark("child origin");
    for (int c = 0; c < 3; ++c) put(std::int32_t(0));
    internalNode(5);
    internalNode(4);
    std::string leafMask(64, '\0');
    leafMask[0] = 1;
    bytes += leafMask;
    const std::size_t blockAt = bytes.size();
    bytes += leafMask;
    mark("leaf layout");
    put(std::uint8_t(0));
    mark("leaf block size");
    put(std::int64_t(-4)); // one active Int32, raw
    put(std::int32_t(7));
    const std::size_t endAt = bytes.size();
    std::memcpy(bytes.data() + at["positions"], &gridAt, 8);
    std::memcpy(bytes.data() + at["positions"] + 8, &blockAt, 8);
    std::memcpy(bytes.data() + at["positions"] + 16, &endAt, 8);
  }
};

// The message of the InputError the walk throws ("" if none).
std::string walkError(const std::string& bytes) {
  try {
    walkVdbStructure(bytes, "field.vdb");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

std::string readBytes(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// TinyVdb's bytes with `value` written over the item marked `offset`.
template <typename T> std::string patched(const std::string& offset, T value, bool withDelayedLoad = false) {
  TinyVdb vdb(withDelayedLoad);
  vdb.patch(offset, value);
  return vdb.bytes;
}

#define EXPECT_REFUSED(bytes, problem)                                                                                \
  do {                                                                                                                 \
    const std::string message = walkError(bytes);                                                                      \
    EXPECT_EQ(message.rfind("field.vdb: inconsistent: ", 0), 0u) << message;                                           \
    EXPECT_NE(message.find(problem), std::string::npos) << message;                                                    \
  } while (false)

} // namespace

// Fields saved by vlf (the fuzz seeds: Blosc, half floats, uncompressed) pass.
TEST(VdbWalk, RealFieldFilesPass) {
  int seeds = 0;
  for (const auto& entry : fs::directory_iterator(VLF_TEST_DIR "/fuzz/corpus/field_file")) {
    EXPECT_EQ(walkError(readBytes(entry.path())), "") << entry.path();
    ++seeds;
  }
  EXPECT_GE(seeds, 3);
}

TEST(VdbWalk, TheHandWrittenFilePasses) { EXPECT_EQ(walkError(TinyVdb().bytes), ""); }

TEST(VdbWalk, DelayedLoadMetadataMustCountTheLeaves) {
  EXPECT_EQ(walkError(TinyVdb(true).bytes), "");
  EXPECT_REFUSED(patched("delayed-load leaves", std::uint32_t(2), true),
                 "the delayed-load metadata of grid pair_00000 counts 2 leaves, its tree has 1");
  // Blosc's header sizes OpenVDB's buffer, so it cannot say more than the count.
  EXPECT_REFUSED(patched("delayed-load leaves", std::uint32_t(1u << 31), true),
                 "its Blosc header says 24 bytes decoding to 128, not 24 to 2147483648");
  EXPECT_REFUSED(patched("delayed-load decoded bytes", std::uint32_t(1u << 30), true),
                 "its Blosc header says 24 bytes decoding to 1073741824, not 24 to 128");
}

// Every cut of a real field is refused, at the item that runs out.
TEST(VdbWalk, RefusesEveryTruncation) {
  const std::string whole = readBytes(VLF_TEST_DIR "/fuzz/corpus/field_file/tiny.vdb");
  ASSERT_FALSE(whole.empty());
  for (std::size_t cut = 0; cut < whole.size(); cut += 1 + cut / 8)
    EXPECT_NE(walkError(whole.substr(0, cut)), "") << "cut at " << cut;
  EXPECT_REFUSED(whole.substr(0, 10), "the file format version needs 4 bytes, but only 2 are left");
  const std::string tiny = TinyVdb().bytes;
  EXPECT_REFUSED(tiny.substr(0, tiny.size() - 1), "the positions of grid pair_00000 (157, 9647, 9724) are not in order "
                                                 "right after its descriptor and within the file");
  EXPECT_REFUSED(tiny + "x", "1 bytes follow the last grid");
}

TEST(VdbWalk, RefusesOutOfRangeLengthsCountsAndOffsets) {
  EXPECT_REFUSED(patched("grid name", std::uint32_t(0xffffffff)),
                 "the name of grid 0 is 4294967295 bytes long, vlf writes at most 256");
  EXPECT_REFUSED(patched("bool size", std::uint32_t(1u << 30)),
                 "metadata vlf_converged of the file (bool) has size 1073741824, not 1");
  EXPECT_REFUSED(patched("grid metadata", std::uint32_t(0x7fffffff)),
                 "grid pair_00000 claims 2147483647 metadata entries, more than its bytes can hold");
  EXPECT_REFUSED(patched("positions", std::int64_t(1) << 40), "the positions of grid pair_00000 (1099511627776,");
  EXPECT_REFUSED(patched("version", std::uint32_t(225)), "VDB file format version 225, vlf reads 222 to 224");
  EXPECT_REFUSED(patched("child origin", std::int32_t(8)),
                 "the origin of root child 0 of grid pair_00000 is not on the root's grid of 4096");
}

TEST(VdbWalk, RefusesBadBools) {
  EXPECT_REFUSED(patched("tile active", std::uint8_t(2)),
                 "the active flag of root tile 0 of grid pair_00000 is the byte 2, not a bool");
  EXPECT_REFUSED(patched("bool value", std::uint8_t(255)),
                 "metadata vlf_converged of the file is the byte 255, not a bool");
  EXPECT_REFUSED(patched("grid offsets", std::uint8_t(0)), "the file has no grid offsets");
}

TEST(VdbWalk, RefusesOversizedBlocks) {
  EXPECT_REFUSED(patched("leaf block size", std::int64_t(1) << 40),
                 "the values of leaf 0 of grid pair_00000 is a Blosc block of 1099511627776 bytes, "
                 "but holds 4 (at most 20 compressed)");
  // Stored raw, OpenVDB would read 8 bytes into the leaf's 4 before comparing.
  EXPECT_REFUSED(patched("leaf block size", std::int64_t(-8)), "is stored uncompressed as 8 bytes, but holds 4");
  EXPECT_REFUSED(patched("leaf block size", std::numeric_limits<std::int64_t>::min()),
                 "is stored uncompressed as 9223372036854775808 bytes, but holds 4");
  EXPECT_REFUSED(patched("leaf layout", std::uint8_t(7)),
                 "leaf 0 of grid pair_00000 has value layout 7, OpenVDB writes 0 to 6");
}

// The inputs that made OpenVDB allocate gigabytes or read an invalid bool
// once resealed (tests/fuzz/regressions/field_file/) stop at the walk, each
// at the first thing its mutation broke.
TEST(VdbWalk, RefusesTheFuzzFindings) {
  int findings = 0;
  for (const auto& entry : fs::directory_iterator(VLF_TEST_DIR "/fuzz/regressions/field_file")) {
    EXPECT_EQ(walkError(readBytes(entry.path())).rfind("field.vdb: inconsistent: ", 0), 0u) << entry.path();
    ++findings;
  }
  EXPECT_GE(findings, 9);
}
