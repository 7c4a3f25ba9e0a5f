#include "io/vdb_walk.h"

#include "util/error.h"

#include <algorithm>
#include <bit>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <initializer_list>
#include <limits>
#include <optional>
#include <set>
#include <tuple>
#include <vector>

namespace vlf {

namespace {

static_assert(std::endian::native == std::endian::little, "OpenVDB writes native (little-endian) words");

// The layout OpenVDB 10.0.1 writes (io/Archive, io/Compression.h, Metadata.h,
// tree/RootNode.h, InternalNode.h, LeafNode.h). File versions from 222 on
// keep the compression per grid and the node-mask compression walked here.
constexpr std::uint64_t kVdbMagic = 0x56444220;
constexpr std::uint32_t kOldestFileVersion = 222, kNewestFileVersion = 224;
constexpr std::size_t kUuidLength = 36; // ASCII 8-4-4-4-12 hex digits
constexpr std::uint32_t kCompressZip = 0x1, kCompressActiveMask = 0x2, kCompressBlosc = 0x4;
constexpr std::size_t kBloscHeaderBytes = 16; // also Blosc's most overhead on incompressible data
constexpr std::uint64_t kStreamBloscPadding = 128;
// readCompressedValues' per-block flag: which inactive values and whether a
// selection mask follow; from 6 on, every value is stored.
enum class BlockLayout : std::uint8_t {
  noMaskOrInactiveValues,
  noMaskAndMinusBackground,
  noMaskAndOneInactiveValue,
  maskAndNoInactiveValues,
  maskAndOneInactiveValue,
  maskAndTwoInactiveValues,
  allValues,
};
// Names and type names vlf writes are short; ledgers and statistics (values) are not.
constexpr std::size_t kLongestName = 256;

struct ValueKind {
  std::size_t bytes;     // in memory and in root tiles
  std::size_t halfBytes; // in blocks of a grid saved as half floats (0: never half)
};
constexpr ValueKind kInt32{4, 0};
constexpr ValueKind kVec3d{24, 6};

// Tree_<value>_5_4_3: root, internal nodes of 32^3 and 16^3, leaves of 8^3.
constexpr int kLog2Dims[3] = {5, 4, 3};
constexpr std::int32_t kRootChildSpan = 1 << (5 + 4 + 3);

// What is being read, for a message: its pieces are joined only when
// something is wrong, so that walking a node allocates nothing (a large
// field has hundreds of thousands of leaves).
class What {
public:
  What(const char* text) : text_(text) {}
  What(const std::string& text) : text_(text) {} // which outlives the What
  What(std::string_view prefix, const What& of) : text_(prefix), of_(&of) {}
  What(std::string_view prefix, std::uint64_t number, std::string_view middle, const What& of)
      : text_(prefix), middle_(middle), number_(number), of_(&of) {}

  std::string str() const {
    std::string text(text_);
    if (number_) text += std::to_string(*number_);
    text += middle_;
    if (of_) text += of_->str();
    return text;
  }

private:
  std::string_view text_, middle_;
  std::optional<std::uint64_t> number_;
  const What* of_ = nullptr;
};

std::uint64_t word(std::string_view bytes, std::size_t index) {
  std::uint64_t value;
  std::memcpy(&value, bytes.data() + 8 * index, 8);
  return value;
}

std::uint64_t bitsSet(std::string_view mask) {
  std::uint64_t count = 0;
  for (std::size_t w = 0; w < mask.size() / 8; ++w) count += std::uint64_t(std::popcount(word(mask, w)));
  return count;
}

class Walker {
public:
  Walker(std::string_view file, const std::string& fileName) : file_(file), fileName_(fileName) {}

  void walk() {
    header();
    metadata("the file", /*delayedLoadCount=*/nullptr);
    grids();
    if (at_ != file_.size()) fail(std::to_string(file_.size() - at_) + " bytes follow the last grid");
  }

private:
  std::string_view file_;
  const std::string& fileName_;
  std::size_t at_ = 0;

  [[noreturn]] void fail(const std::string& problem) const {
    throw InputError(fileName_ + ": inconsistent: " + problem + " (at byte " + std::to_string(at_) + ")");
  }
  std::size_t left() const { return file_.size() - at_; }
  void need(std::uint64_t bytes, const What& what) const {
    if (bytes > left())
      fail(what.str() + " needs " + std::to_string(bytes) + " bytes, but only " + std::to_string(left()) + " are left");
  }
  void skip(std::uint64_t bytes, const What& what) {
    need(bytes, what);
    at_ += std::size_t(bytes);
  }
  template <typename T> T read(const What& what) {
    need(sizeof(T), what);
    T value;
    std::memcpy(&value, file_.data() + at_, sizeof(T));
    at_ += sizeof(T);
    return value;
  }
  bool boolean(const What& what) {
    const auto byte = read<std::uint8_t>(what);
    if (byte > 1) fail(what.str() + " is the byte " + std::to_string(byte) + ", not a bool (0 or 1)");
    return byte == 1;
  }
  // OpenVDB's strings: [u32 length][bytes].
  std::string_view string(const What& what, std::size_t longest) {
    const auto length = read<std::uint32_t>(What("the length of ", what));
    if (length > longest)
      fail(what.str() + " is " + std::to_string(length) + " bytes long, vlf writes at most " + std::to_string(longest));
    need(length, what);
    const std::string_view text = file_.substr(at_, length);
    at_ += length;
    return text;
  }
  double finite(const What& what) {
    const auto value = read<double>(what);
    if (!std::isfinite(value)) fail(what.str() + " is not a finite number");
    return value;
  }

  void header() {
    if (read<std::uint64_t>("the VDB magic number") != kVdbMagic) fail("not a VDB file (no magic number)");
    const auto version = read<std::uint32_t>("the file format version");
    if (version < kOldestFileVersion || version > kNewestFileVersion)
      fail("VDB file format version " + std::to_string(version) + ", vlf reads " +
           std::to_string(kOldestFileVersion) + " to " + std::to_string(kNewestFileVersion));
    skip(2 * sizeof(std::uint32_t), "the library version");
    if (!boolean("the grid offsets flag")) fail("the file has no grid offsets, vlf writes them");
    // Read by OpenVDB as formatted input, which would skip leading spaces.
    need(kUuidLength, "the file's UUID");
    for (std::size_t i = 0; i < kUuidLength; ++i) {
      const char c = file_[at_ + i];
      const bool dash = i == 8 || i == 13 || i == 18 || i == 23;
      if (dash ? c != '-' : !std::isxdigit(static_cast<unsigned char>(c))) fail("the file's UUID is malformed");
    }
    at_ += kUuidLength;
  }

  // A MetaMap: [u32 count] then [name][type name][u32 size][value] each. The
  // value's reader reads as many bytes as its type has, whatever the size
  // says, so the size must be exactly that. `delayedLoadCount` receives the
  // leaf count of a grid's delayed-load entry (nullptr: none allowed).
  void metadata(const std::string& owner, std::optional<std::uint32_t>* delayedLoadCount) {
    constexpr std::size_t kSmallestEntry = 3 * sizeof(std::uint32_t);
    const auto count = read<std::uint32_t>("the metadata count of " + owner);
    if (count > left() / kSmallestEntry)
      fail(owner + " claims " + std::to_string(count) + " metadata entries, more than its bytes can hold");
    for (std::uint32_t entry = 0; entry < count; ++entry) {
      const std::string name(string("the name of metadata entry " + std::to_string(entry) + " of " + owner, kLongestName));
      const std::string what = "metadata " + name + " of " + owner;
      const std::string type(string("the type name of " + what, kLongestName));
      const auto size = read<std::uint32_t>("the size of " + what);
      if (type == "string") {
        skip(size, what);
      } else if (type == "__delayedload" && delayedLoadCount) {
        *delayedLoadCount = delayedLoad(what, size);
      } else {
        const std::uint32_t bytes = type == "bool"                       ? 1
                                    : type == "int32"                    ? 4
                                    : type == "int64" || type == "double" ? 8
                                    : type == "vec3i"                    ? 12
                                    : type == "vec3d"                    ? 24
                                                                         : 0;
        if (bytes == 0) fail(what + " has type " + type + ", which vlf does not write");
        if (size != bytes)
          fail(what + " (" + type + ") has size " + std::to_string(size) + ", not " + std::to_string(bytes));
        if (type == "bool")
          boolean(what);
        else
          skip(bytes, what);
      }
    }
  }

  // io::DelayedLoadMetadata: [u32 leaves][u32 bytes][mask: Blosc block of
  // `bytes`, or one byte per leaf if 0][u32 bytes][per-leaf compressed sizes:
  // Blosc block, eight bytes per leaf if 0, nothing if ~0]. OpenVDB sizes its
  // buffers by the leaf count and Blosc's header, so both must agree.
  // An empty entry (size 0) is read as nothing.
  std::optional<std::uint32_t> delayedLoad(const std::string& what, std::uint32_t size) {
    if (size == 0) return std::nullopt;
    const std::size_t start = at_;
    need(size, what);
    const auto leaves = read<std::uint32_t>("the leaf count of " + what);
    const auto part = [&](std::uint64_t itemBytes, const std::string& name, bool mayBeAbsent) {
      const auto bytes = read<std::uint32_t>("the size of " + name);
      if (mayBeAbsent && bytes == std::numeric_limits<std::uint32_t>::max()) return;
      // Compressed through points/StreamCompression, which pads what is
      // shorter than 128 bytes to 128 first.
      if (bytes == 0)
        skip(leaves * itemBytes, name);
      else
        bloscBlock(bytes, std::max<std::uint64_t>(leaves * itemBytes, kStreamBloscPadding), name);
    };
    part(1, "the leaf masks of " + what, false);
    part(8, "the compressed sizes of " + what, true);
    if (at_ - start != size)
      fail(what + " has size " + std::to_string(size) + ", but its parts take " + std::to_string(at_ - start));
    return leaves;
  }

  // A Blosc block of `bytes` that must decode to `expected` bytes: Blosc
  // trusts its own header (sizes in bytes 4-7 and 12-15) over the caller's.
  void bloscBlock(std::uint64_t bytes, std::uint64_t expected, const What& what) {
    if (bytes < kBloscHeaderBytes || bytes > expected + kBloscHeaderBytes)
      fail(what.str() + " is a Blosc block of " + std::to_string(bytes) + " bytes, but holds " + std::to_string(expected) +
           " (at most " + std::to_string(expected + kBloscHeaderBytes) + " compressed)");
    need(bytes, what);
    std::uint32_t decoded, compressed;
    std::memcpy(&decoded, file_.data() + at_ + 4, 4);
    std::memcpy(&compressed, file_.data() + at_ + 12, 4);
    if (decoded != expected || compressed != bytes)
      fail(what.str() + ": its Blosc header says " + std::to_string(compressed) + " bytes decoding to " +
           std::to_string(decoded) + ", not " + std::to_string(bytes) + " to " + std::to_string(expected));
    at_ += std::size_t(bytes);
  }

  // io::readData's block: [i64 size] then compressed bytes, or -size raw
  // bytes when not positive, which OpenVDB reads before checking the size.
  void block(std::uint64_t expected, std::uint32_t compression, const What& what) {
    if (!(compression & (kCompressBlosc | kCompressZip))) {
      skip(expected, what);
      return;
    }
    const auto size = read<std::int64_t>(What("the size of ", what));
    if (size <= 0) {
      const std::uint64_t raw = std::uint64_t(0) - std::uint64_t(size); // -size, without overflow at its minimum
      if (raw != expected)
        fail(what.str() + " is stored uncompressed as " + std::to_string(raw) + " bytes, but holds " +
             std::to_string(expected));
      skip(expected, what);
    } else if (compression & kCompressBlosc) {
      bloscBlock(std::uint64_t(size), expected, what);
    } else {
      // zlib's compressBound: what compress2 may take at most.
      const std::uint64_t bound = expected + (expected >> 12) + (expected >> 14) + (expected >> 25) + 13;
      if (std::uint64_t(size) > bound)
        fail(what.str() + " is a zip block of " + std::to_string(size) + " bytes, but holds " + std::to_string(expected) +
             " (at most " + std::to_string(bound) + " compressed)");
      skip(std::uint64_t(size), what);
    }
  }

  // io::readCompressedValues for a node whose value mask is `mask` (its bytes in the file).
  void compressedValues(std::string_view mask, const ValueKind& kind, bool half, std::uint32_t compression,
                        const What& what) {
    const auto layout = read<std::uint8_t>(What("the value layout of ", what));
    if (layout > std::uint8_t(BlockLayout::allValues))
      fail(what.str() + " has value layout " + std::to_string(layout) + ", OpenVDB writes 0 to 6");
    const auto has = [&](std::initializer_list<BlockLayout> layouts) {
      for (BlockLayout l : layouts)
        if (layout == std::uint8_t(l)) return true;
      return false;
    };
    using enum BlockLayout;
    if (has({noMaskAndOneInactiveValue, maskAndOneInactiveValue}))
      skip(kind.bytes, What("the inactive value of ", what));
    if (has({maskAndTwoInactiveValues})) skip(2 * kind.bytes, What("the inactive values of ", what));
    if (has({maskAndNoInactiveValues, maskAndOneInactiveValue, maskAndTwoInactiveValues}))
      skip(mask.size(), What("the selection mask of ", what));
    const std::uint64_t count =
        (compression & kCompressActiveMask) && layout != std::uint8_t(allValues) ? bitsSet(mask) : mask.size() * 8;
    // io::HalfReader reads no block at all, not even its size, for no values.
    if (half && count == 0) return;
    block(count * (half ? kind.halfBytes : kind.bytes), compression, What("the values of ", what));
  }

  // A node's mask: its bytes in the file.
  std::string_view nodeMask(int log2Dim, const What& what) {
    const std::size_t bytes = (std::size_t(1) << (3 * log2Dim)) / 8;
    need(bytes, what);
    const std::string_view mask = file_.substr(at_, bytes);
    at_ += bytes;
    return mask;
  }

  struct Tree {
    ValueKind kind;
    bool half;
    std::uint32_t compression;
    std::vector<std::string_view> leafMasks; // in the order their buffers follow
  };

  // InternalNode::readTopology (level 0: 32^3, 1: 16^3), LeafNode::readTopology (level 2).
  void nodeTopology(Tree& tree, int level, const What& what) {
    if (level == 2) {
      tree.leafMasks.push_back(nodeMask(kLog2Dims[2], What("the value mask of a leaf of ", what)));
      return;
    }
    const std::string_view children = nodeMask(kLog2Dims[level], What("the child mask of a node of ", what));
    const std::string_view values = nodeMask(kLog2Dims[level], What("the value mask of a node of ", what));
    compressedValues(values, tree.kind, tree.half, tree.compression, What("a node of ", what));
    const std::uint64_t childCount = bitsSet(children);
    if (childCount == 0) fail("a node of " + what.str() + " has no children, vlf's trees have none such");
    for (std::uint64_t child = 0; child < childCount; ++child) nodeTopology(tree, level + 1, what);
  }

  // Tree::readTopology, then RootNode::readTopology: [i32 buffer count]
  // [background][u32 tiles][u32 children], tiles as [3 x i32 origin][value]
  // [bool active], children as [3 x i32 origin] and the node. OpenVDB keys
  // both by origin and reads the children's buffers in key order, so the
  // origins must be aligned, unique and ascending as OpenVDB writes them.
  void topology(Tree& tree, const std::string& what) {
    if (read<std::int32_t>("the buffer count of " + what) != 1) fail(what + " does not have one buffer per node");
    skip(tree.kind.bytes, "the background of " + what);
    const auto tiles = read<std::uint32_t>("the tile count of " + what);
    const auto children = read<std::uint32_t>("the child count of " + what);
    const std::size_t tileBytes = 3 * sizeof(std::int32_t) + tree.kind.bytes + 1;
    if (tiles > left() / tileBytes || children > left() / (3 * sizeof(std::int32_t)))
      fail(what + " claims " + std::to_string(tiles) + " tiles and " + std::to_string(children) +
           " children at its root, more than its bytes can hold");
    using Origin = std::tuple<std::int32_t, std::int32_t, std::int32_t>;
    std::set<Origin> origins; // of tiles and children together
    std::optional<Origin> previous;
    const auto origin = [&](const std::string& item, const std::string& items) {
      std::int32_t xyz[3];
      for (std::int32_t& c : xyz) {
        c = read<std::int32_t>("the origin of " + item);
        if (c % kRootChildSpan != 0) fail("the origin of " + item + " is not on the root's grid of 4096");
      }
      const Origin key{xyz[0], xyz[1], xyz[2]};
      if (previous && key <= *previous) fail("the " + items + " of " + what + " are not in ascending order");
      if (!origins.insert(key).second) fail("the origin of " + item + " is also that of a tile");
      previous = key;
    };
    for (std::uint32_t t = 0; t < tiles; ++t) {
      const std::string item = "root tile " + std::to_string(t) + " of " + what;
      origin(item, "root tiles");
      skip(tree.kind.bytes, "the value of " + item);
      boolean("the active flag of " + item);
    }
    previous.reset();
    for (std::uint32_t c = 0; c < children; ++c) {
      origin("root child " + std::to_string(c) + " of " + what, "root children");
      nodeTopology(tree, 0, what);
    }
  }

  // LeafNode::readBuffers: [value mask again][compressed values], leaf by leaf.
  void buffers(const Tree& tree, const What& what) {
    for (std::size_t leaf = 0; leaf < tree.leafMasks.size(); ++leaf) {
      const What item("leaf ", leaf, " of ", what);
      const std::string_view mask = nodeMask(kLog2Dims[2], What("the value mask of ", item));
      if (mask != tree.leafMasks[leaf]) fail("the value mask of " + item.str() + " differs from its topology's");
      compressedValues(mask, tree.kind, tree.half, tree.compression, item);
    }
  }

  // Transform::read: [map type name][the map's doubles].
  void transform(const std::string& what) {
    const std::string_view type = string("the map type of " + what, kLongestName);
    std::size_t doubles = 0;
    if (type == "AffineMap")
      doubles = 16; // the 4 x 4 matrix
    else if (type == "UniformScaleMap")
      doubles = 15; // scale, voxel size, inverse, inverse squared, half inverse
    else
      fail("the map of " + what + " is a " + std::string(type) + ", vlf writes AffineMap or UniformScaleMap");
    for (std::size_t d = 0; d < doubles; ++d) finite("a number of the map of " + what);
  }

  // Archive::readGrid: [u32 compression][metadata][transform][topology], up
  // to the block position; then the leaf buffers up to the end position.
  void grid(const std::string& what, const ValueKind& kind, bool half, std::uint64_t blockAt, std::uint64_t endAt) {
    Tree tree{kind, half, read<std::uint32_t>("the compression of " + what), {}};
    if (tree.compression & ~(kCompressZip | kCompressActiveMask | kCompressBlosc))
      fail(what + " has compression flags " + std::to_string(tree.compression) + ", OpenVDB knows 1, 2 and 4");
    std::optional<std::uint32_t> delayedLoadCount;
    metadata(what, &delayedLoadCount);
    transform(what);
    topology(tree, what);
    if (at_ != blockAt)
      fail("the topology of " + what + " ends at byte " + std::to_string(at_) + ", its descriptor says " +
           std::to_string(blockAt));
    if (delayedLoadCount && *delayedLoadCount != tree.leafMasks.size())
      fail("the delayed-load metadata of " + what + " counts " + std::to_string(*delayedLoadCount) +
           " leaves, its tree has " + std::to_string(tree.leafMasks.size()));
    buffers(tree, what);
    if (at_ != endAt)
      fail("the buffers of " + what + " end at byte " + std::to_string(at_) + ", its descriptor says " +
           std::to_string(endAt));
  }

  // File::readGridDescriptors: [i32 count], then per grid [unique name][type
  // name][instance parent name][i64 grid, block and end positions] right
  // before the grid itself; the next descriptor starts at the end position.
  void grids() {
    constexpr std::size_t kSmallestGrid = 3 * sizeof(std::uint32_t) + 3 * sizeof(std::int64_t);
    const auto count = read<std::int32_t>("the grid count");
    if (count < 0 || std::size_t(count) > left() / kSmallestGrid)
      fail("the file claims " + std::to_string(count) + " grids, more than its bytes can hold");
    for (std::int32_t g = 0; g < count; ++g) {
      const std::string name(string("the name of grid " + std::to_string(g), kLongestName));
      const std::string what = "grid " + name;
      const std::string_view type = string("the type of " + what, kLongestName);
      constexpr std::string_view kHalfSuffix = "_HalfFloat";
      const bool half = type.ends_with(kHalfSuffix);
      const std::string_view valueType = half ? type.substr(0, type.size() - kHalfSuffix.size()) : type;
      const ValueKind* kind = valueType == "Tree_int32_5_4_3" ? &kInt32 : valueType == "Tree_vec3d_5_4_3" ? &kVec3d : nullptr;
      if (!kind || (half && kind->halfBytes == 0))
        fail(what + " has type " + std::string(type) + ", vlf writes Int32 and Vec3D grids");
      if (!string("the instance parent of " + what, kLongestName).empty())
        fail(what + " is an instance of another grid, vlf writes none");
      const auto gridAt = read<std::int64_t>("the grid position of " + what);
      const auto blockAt = read<std::int64_t>("the block position of " + what);
      const auto endAt = read<std::int64_t>("the end position of " + what);
      if (gridAt != std::int64_t(at_) || blockAt < gridAt || endAt < blockAt || std::uint64_t(endAt) > file_.size())
        fail("the positions of " + what + " (" + std::to_string(gridAt) + ", " + std::to_string(blockAt) + ", " +
             std::to_string(endAt) + ") are not in order right after its descriptor and within the file");
      grid(what, *kind, half, std::uint64_t(blockAt), std::uint64_t(endAt));
    }
  }
};

} // namespace

void walkVdbStructure(std::string_view file, const std::string& fileName) { Walker(file, fileName).walk(); }

} // namespace vlf
