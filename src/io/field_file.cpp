#include "io/field_file.h"

#include "io/atomic_file.h"
#include "util/error.h"
#include "io/vdb_walk.h"
#include "util/progress.h"

#include <openvdb/openvdb.h>

#include <nlohmann/json.hpp>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_pipeline.h>
#include <tbb/task_arena.h>

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <bit>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <limits>
#include <map>
#include <memory>
#include <new>
#include <numeric>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string_view>

namespace vlf {

namespace {

namespace fs = std::filesystem;
using openvdb::Coord;

constexpr int kFormatVersion = 3;
const std::string kSolutionGrids[3] = {"radiance", "irradiance", "direct_irradiance"};

using PairLeaf = openvdb::Int32Tree::LeafNodeType;
using SolutionGrid = openvdb::Vec3DGrid;
using SolutionLeaf = SolutionGrid::TreeType::LeafNodeType;
constexpr int kNoElement = -1; // background of the pair grids

void initialiseOpenVdb() {
  static const bool initialised = [] {
    openvdb::initialize();
    return true;
  }();
  (void)initialised;
}

std::string pairGridName(std::size_t pair) {
  char name[32];
  std::snprintf(name, sizeof name, "pair_%05zu", pair);
  return name;
}

std::string hex(std::uint64_t value) {
  char text[17];
  std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(value));
  return text;
}

// Not cryptographic: it detects damage, not forgery. Each step is a
// bijection of the state and of the word, so any single changed word changes
// the result; the rotation carries high bits down, which FNV's multiply alone
// would not.
class Checksum {
public:
  void add(std::uint64_t word) { state_ = (std::rotl(state_, 27) ^ word) * 0x9e3779b97f4a7c15ull; }
  std::uint64_t value() const { return state_; }

private:
  std::uint64_t state_ = 0xcbf29ce484222325ull;
};

// The subdivision of every triangle, the cells cut along contacts and the
// triangles' clusters fix the element numbering.
std::uint64_t elementMeshChecksum(const Scene& scene, const ElementMesh& elements) {
  Checksum checksum;
  for (std::size_t t = 0; t < scene.triangleCount(); ++t) checksum.add(elements.subdivision(t));
  checksum.add(elements.cutCells());
  for (std::size_t e = elements.latticeCells(); e < elements.size(); ++e) checksum.add(elements.cell(e));
  if (elements.clusters() > 0) { // so that files of scenes without a cluster still load
    checksum.add(elements.clusters());
    for (std::size_t t = 0; t < scene.triangleCount(); ++t)
      if (elements.subdivision(t) == 1) checksum.add(elements.firstElement(t));
  }
  return checksum.value();
}

// The file checksum (field_file.h): written as '0's, computed that way, then
// patched in; verified before OpenVDB decodes anything.
const std::string kFileChecksum = "vlf_file_checksum";
const std::string kFormatVersionName = "vlf_format_version";
constexpr std::size_t kChecksumDigits = 16;
// File metadata comes right after OpenVDB's fixed header, and the entries this
// vlf finds itself (the version and the checksum) sort before the long ledger.
constexpr std::size_t kHeadBytes = std::size_t(1) << 20;
static_assert(std::endian::native == std::endian::little, "the file checksum reads little-endian words");

// The file checksum of bytes as they come, in pieces of any length: 8-byte
// little-endian words from the file's start, the bytes after the last whole
// word one by one, then the length. The writer feeds it what it writes (the
// digits are '0's then), the reader the file with its digits read as '0's.
class FileChecksum {
public:
  void add(std::string_view bytes) {
    length_ += bytes.size();
    if (pending_ > 0) {
      const std::size_t take = std::min(sizeof partial_ - pending_, bytes.size());
      std::memcpy(partial_ + pending_, bytes.data(), take);
      pending_ += take;
      bytes.remove_prefix(take);
      if (pending_ < sizeof partial_) return;
      checksum_.add(word(partial_));
      pending_ = 0;
    }
    std::size_t at = 0;
    for (; at + 8 <= bytes.size(); at += 8) checksum_.add(word(bytes.data() + at));
    std::memcpy(partial_, bytes.data() + at, bytes.size() - at);
    pending_ = bytes.size() - at;
  }
  std::uint64_t value() const {
    Checksum last = checksum_;
    for (std::size_t i = 0; i < pending_; ++i) last.add(static_cast<unsigned char>(partial_[i]));
    last.add(length_);
    return last.value();
  }

private:
  static std::uint64_t word(const char* bytes) {
    std::uint64_t w;
    std::memcpy(&w, bytes, 8);
    return w;
  }
  Checksum checksum_;
  char partial_[8] = {};
  std::size_t pending_ = 0;
  std::uint64_t length_ = 0;
};

std::uint64_t fileChecksum(std::string_view file, std::size_t digitsAt) {
  FileChecksum checksum;
  checksum.add(file.substr(0, digitsAt));
  checksum.add(std::string(kChecksumDigits, '0'));
  checksum.add(file.substr(digitsAt + kChecksumDigits));
  return checksum.value();
}

// Where OpenVDB put the value of file metadata entry `name`: it writes an
// entry as [u32 length][name][u32 length][type name][u32 size][value].
std::optional<std::size_t> metadataValueAt(std::string_view head, std::string_view name, std::string_view type,
                                           std::uint32_t size) {
  std::string entry;
  auto append = [&](std::uint32_t word) { entry.append(reinterpret_cast<const char*>(&word), 4); };
  append(std::uint32_t(name.size()));
  entry += name;
  append(std::uint32_t(type.size()));
  entry += type;
  append(size);
  const std::size_t at = head.find(entry);
  if (at == std::string_view::npos || at + entry.size() + size > head.size()) return std::nullopt;
  return at + entry.size();
}

openvdb::Vec3d toVdb(const glm::dvec3& v) { return {v.x, v.y, v.z}; }
glm::dvec3 toGlm(const openvdb::Vec3d& v) { return {v.x(), v.y(), v.z()}; }

// ---------------------------------------------------------------- writing

void checkSavable(const LightField& field, const Scene& scene) {
  auto invalid = [](const std::string& why) { throw std::invalid_argument("saveLightField: " + why); };
  if (field.sceneHash != scene.hash()) invalid("the field was built for another scene");
  if (field.directions.size() != DirectionSet::withCount(field.parameters.directions).size())
    invalid("the direction set does not match the parameters");
  if (field.subfields->size() != field.directions.pairCount()) invalid("one subfield per direction pair is needed");
  for (const Subfield& s : *field.subfields)
    if (s.grid.resolution != field.parameters.resolution || s.rayStart.size() != s.grid.cellCount() + 1 ||
        s.rayStart.back() != s.crossings.size())
      invalid("a subfield does not match the resolution or its own ray offsets");
  if (field.elements.size() > std::size_t(std::numeric_limits<std::int32_t>::max()))
    invalid("element ids do not fit the Int32 grids");
  const std::size_t sides = 2 * field.elements.size();
  if (field.solution.radiance.size() != sides || field.solution.irradiance.size() != sides ||
      field.solution.directIrradiance.size() != sides)
    invalid("the solution does not have one value per element side");
}

// world = (i, j, k, 1) M, OpenVDB's row-vector convention: voxel (i, j, 0)
// sits on the entry point of ray (i, j) and k steps one spacing along w.
openvdb::math::Transform::Ptr pairTransform(const SubfieldGrid& grid) {
  const double d = grid.spacing();
  const glm::dvec3 origin = grid.rayOrigin(0, 0);
  // clang-format off
  const openvdb::math::Mat4d m(d * grid.u.x, d * grid.u.y, d * grid.u.z, 0.0,
                               d * grid.v.x, d * grid.v.y, d * grid.v.z, 0.0,
                               d * grid.w.x, d * grid.w.y, d * grid.w.z, 0.0,
                               origin.x, origin.y, origin.z, 1.0);
  // clang-format on
  return std::make_shared<openvdb::math::Transform>(std::make_shared<openvdb::math::AffineMap>(m));
}

// Leaf by leaf: each 8 x 8 tile of rays gets as many leaves along k as its
// deepest ray needs, filled directly rather than voxel by voxel through the tree.
void fillCrossings(openvdb::Int32Tree& tree, const Subfield& subfield) {
  const int n = subfield.grid.resolution;
  constexpr int dim = int(PairLeaf::DIM);
  for (int tj = 0; tj < n; tj += dim)
    for (int ti = 0; ti < n; ti += dim) {
      const int iEnd = std::min(ti + dim, n), jEnd = std::min(tj + dim, n);
      std::uint32_t depth = 0;
      for (int j = tj; j < jEnd; ++j)
        for (int i = ti; i < iEnd; ++i) {
          const std::size_t c = std::size_t(j) * n + i;
          depth = std::max(depth, subfield.rayStart[c + 1] - subfield.rayStart[c]);
        }
      for (int tk = 0; tk < int(depth); tk += dim) {
        auto leaf = std::make_unique<PairLeaf>(Coord(ti, tj, tk), kNoElement, false);
        for (int j = tj; j < jEnd; ++j)
          for (int i = ti; i < iEnd; ++i) {
            const std::size_t c = std::size_t(j) * n + i;
            const int count = int(subfield.rayStart[c + 1] - subfield.rayStart[c]);
            for (int k = tk; k < std::min(tk + dim, count); ++k)
              leaf->setValueOn(PairLeaf::coordToOffset(Coord(i, j, k)),
                               std::int32_t(subfield.crossings[subfield.rayStart[c] + k]));
          }
        tree.addLeaf(leaf.release());
      }
    }
}

openvdb::GridBase::Ptr pairGrid(const LightField& field, std::size_t pair) {
  const Subfield& subfield = (*field.subfields)[pair];
  const SubfieldGrid& g = subfield.grid;
  const std::size_t direction = field.directions.pairDirection(pair);
  auto grid = openvdb::Int32Grid::create(kNoElement);
  fillCrossings(grid->tree(), subfield);
  grid->setName(pairGridName(pair));
  grid->setCreator("vlf");
  grid->setTransform(pairTransform(g));
  grid->insertMeta("vlf_pair", openvdb::Int64Metadata(std::int64_t(pair)));
  grid->insertMeta("vlf_direction_index", openvdb::Int64Metadata(std::int64_t(direction)));
  grid->insertMeta("vlf_antipode_index", openvdb::Int64Metadata(std::int64_t(field.directions.antipode(direction))));
  grid->insertMeta("vlf_frame_u", openvdb::Vec3DMetadata(toVdb(g.u)));
  grid->insertMeta("vlf_frame_v", openvdb::Vec3DMetadata(toVdb(g.v)));
  grid->insertMeta("vlf_frame_w", openvdb::Vec3DMetadata(toVdb(g.w)));
  grid->insertMeta("vlf_window_centre", openvdb::Vec3DMetadata(toVdb(g.centre)));
  grid->insertMeta("vlf_window_radius", openvdb::DoubleMetadata(g.radius));
  grid->insertMeta("vlf_resolution", openvdb::Int32Metadata(g.resolution));
  grid->insertMeta("vlf_spacing", openvdb::DoubleMetadata(g.spacing()));
  grid->insertMeta("vlf_solid_angle", openvdb::DoubleMetadata(field.directions.solidAngle(direction)));
  grid->insertMeta("vlf_traced_rays", openvdb::Int64Metadata(std::int64_t(subfield.tracedRays)));
  grid->insertMeta("vlf_skipped_cells", openvdb::Int64Metadata(std::int64_t(subfield.skippedCells)));
  return grid;
}

// Element side x at voxel (x / 64, x / 8 % 8, x % 8): leaf x / 512 holds 512
// sides at offsets x % 512, every voxel of it in use.
Coord solutionVoxel(std::size_t side) { return Coord(int(side >> 6), int((side >> 3) & 7), int(side & 7)); }

openvdb::GridBase::Ptr solutionGrid(const std::string& name, const std::vector<glm::dvec3>& perSide, bool halfFloat) {
  auto grid = SolutionGrid::create(openvdb::Vec3d(0.0));
  for (std::size_t first = 0; first < perSide.size(); first += SolutionLeaf::SIZE) {
    auto leaf = std::make_unique<SolutionLeaf>(solutionVoxel(first), openvdb::Vec3d(0.0), false);
    for (std::size_t x = first; x < std::min(first + SolutionLeaf::SIZE, perSide.size()); ++x)
      leaf->setValueOn(x - first, toVdb(perSide[x]));
    grid->tree().addLeaf(leaf.release());
  }
  grid->setName(name);
  grid->setCreator("vlf");
  grid->setSaveFloatAsHalf(halfFloat);
  return grid;
}

openvdb::MetaMap fileMetadata(const LightField& field, const Scene& scene) {
  const FieldParameters& p = field.parameters;
  openvdb::MetaMap meta;
  meta.insertMeta(kFormatVersionName, openvdb::Int32Metadata(kFormatVersion));
  meta.insertMeta("vlf_scene_hash", openvdb::StringMetadata(hex(field.sceneHash)));
  meta.insertMeta("vlf_directions", openvdb::Int64Metadata(std::int64_t(p.directions)));
  meta.insertMeta("vlf_resolution", openvdb::Int32Metadata(p.resolution));
  meta.insertMeta("vlf_element_size", openvdb::DoubleMetadata(p.elementSize));
  meta.insertMeta("vlf_tolerance", openvdb::DoubleMetadata(p.tolerance));
  meta.insertMeta("vlf_max_iterations", openvdb::Int32Metadata(p.maxIterations));
  meta.insertMeta("vlf_direct_samples", openvdb::Int32Metadata(p.directSamples));
  meta.insertMeta("vlf_elements", openvdb::Int64Metadata(std::int64_t(field.elements.size())));
  meta.insertMeta("vlf_element_mesh_checksum",
                  openvdb::StringMetadata(hex(elementMeshChecksum(scene, field.elements))));
  meta.insertMeta("vlf_iterations", openvdb::Int32Metadata(field.solution.iterations));
  meta.insertMeta("vlf_converged", openvdb::BoolMetadata(field.solution.converged));
  meta.insertMeta("vlf_build_stats", openvdb::StringMetadata(field.stats.toJson().dump()));
  meta.insertMeta("vlf_ledger", openvdb::StringMetadata(ledgerJson(field.solution.ledger).dump()));
  meta.insertMeta(kFileChecksum, openvdb::StringMetadata(std::string(kChecksumDigits, '0')));
  return meta;
}

// The active-mask scheme only drops inactive background voxels: lossless and
// nearly free, so it stays on even without compression.
std::uint32_t compressionFlags(bool compress) {
  std::uint32_t flags = openvdb::io::COMPRESS_ACTIVE_MASK;
  if (compress)
    flags |= openvdb::io::Archive::hasBloscCompression() ? openvdb::io::COMPRESS_BLOSC : openvdb::io::COMPRESS_ZIP;
  return flags;
}

// ---------------------------------------------------------------- reading

[[noreturn]] void refuse(const fs::path& path, const std::string& problem) {
  throw InputError(path.string() + ": " + problem);
}

// Typed metadata of the file or of one grid. Read only once the checksum has
// passed, so anything missing or of another type, like every check below, is
// "inconsistent": the file is as it was written, but not by a correct vlf.
class MetadataReader {
public:
  MetadataReader(const openvdb::MetaMap& meta, const fs::path& path, std::string owner)
      : meta_(meta), path_(path), owner_(std::move(owner)) {}

  template <typename T> T get(const std::string& name) const {
    const auto item = meta_.getMetadata<openvdb::TypedMetadata<T>>(name);
    if (!item)
      refuse(path_, "inconsistent: " + owner_ + " has no " + name + " metadata of type " +
                        openvdb::TypedMetadata<T>::staticTypeName());
    return item->value();
  }
  std::uint64_t hexValue(const std::string& name) const {
    const std::string text = get<std::string>(name);
    char* end = nullptr;
    errno = 0;
    const unsigned long long value = std::strtoull(text.c_str(), &end, 16);
    if (text.empty() || *end != '\0' || errno != 0)
      refuse(path_, "inconsistent: " + owner_ + " " + name + " \"" + text + "\" is not hexadecimal");
    return value;
  }
  std::size_t index(const std::string& name) const {
    const std::int64_t value = get<std::int64_t>(name);
    if (value < 0) refuse(path_, "inconsistent: " + owner_ + " " + name + " is negative");
    return std::size_t(value);
  }
  nlohmann::json json(const std::string& name) const {
    try {
      return nlohmann::json::parse(get<std::string>(name));
    } catch (const nlohmann::json::exception& e) {
      refuse(path_, "inconsistent: " + owner_ + " " + name + " is not JSON (" + e.what() + ")");
    }
  }

private:
  const openvdb::MetaMap& meta_;
  const fs::path& path_;
  std::string owner_;
};

// JSON writes non-finite numbers as null.
double number(const nlohmann::json& value) {
  return value.is_null() ? std::numeric_limits<double>::quiet_NaN() : value.get<double>();
}

glm::dvec3 rgb(const nlohmann::json& value) {
  if (!value.is_array() || value.size() != 3) throw std::runtime_error("expected three channels");
  return {number(value[0]), number(value[1]), number(value[2])};
}

// The inverse of ledgerJson (imbalance is derived, so not read).
std::vector<LedgerEntry> ledgerFromJson(const nlohmann::json& rows) {
  std::vector<LedgerEntry> ledger;
  for (const nlohmann::json& row : rows) {
    LedgerEntry e;
    e.iteration = row.at("iteration").get<int>();
    e.emitted = rgb(row.at("emitted"));
    e.absorbed = rgb(row.at("absorbed"));
    e.escaped = rgb(row.at("escaped"));
    e.unshot = rgb(row.at("unshot"));
    e.quadrature = rgb(row.at("quadrature"));
    e.residual = number(row.at("residual"));
    ledger.push_back(e);
  }
  return ledger;
}

// Runs `body`, turning whatever OpenVDB or the standard library throws while
// reading into an InputError naming the file.
template <typename Body> auto reporting(const fs::path& path, Body&& body) {
  // A crafted file can make OpenVDB's message quote a gigabyte-long name.
  const auto brief = [](const char* what) {
    const std::string text(what, strnlen(what, 201));
    return text.size() > 200 ? text.substr(0, 200) + "..." : text;
  };
  try {
    return body();
  } catch (const InputError&) {
    throw;
  } catch (const openvdb::Exception& e) {
    refuse(path, "not a VDB file, or a damaged one (" + brief(e.what()) + ")");
  } catch (const std::bad_alloc&) {
    refuse(path, "ran out of memory while reading: damaged sizes, or a field larger than this machine's memory");
  } catch (const std::exception& e) {
    refuse(path, "damaged (" + brief(e.what()) + ")");
  }
}

// The file as opened once. Every later read (the checksum, OpenVDB's readers,
// one per thread) goes through /proc/self/fd, so they all see the bytes that
// were verified, even if the path is replaced meanwhile.
class PinnedFile {
public:
  explicit PinnedFile(const fs::path& path) : path_(path), fd_(::open(path.c_str(), O_RDONLY | O_CLOEXEC)) {
    if (fd_ < 0)
      refuse(path, errno == ENOENT ? "no such file" : std::string("cannot open (") + std::strerror(errno) + ")");
    struct stat status {};
    if (fstat(fd_, &status) == 0 && S_ISDIR(status.st_mode)) {
      ::close(fd_);
      refuse(path, "is a folder, not a field file");
    }
    pinned_ = "/proc/self/fd/" + std::to_string(fd_);
    if (!std::ifstream(pinned_, std::ios::binary)) {
      ::close(fd_);
      refuse(path, "cannot reopen it through " + pinned_ + " (is /proc mounted?)");
    }
  }
  ~PinnedFile() { ::close(fd_); }
  PinnedFile(const PinnedFile&) = delete;
  PinnedFile& operator=(const PinnedFile&) = delete;

  const fs::path& path() const { return path_; }

  // The pinned bytes, mapped for the checks that read all of them (the
  // checksum, the structure walk): no copy, as reading through a stream makes.
  class Mapping {
  public:
    explicit Mapping(const PinnedFile& file) {
      struct stat status {};
      if (fstat(file.fd_, &status) != 0) refuse(file.path_, std::string("cannot read (") + std::strerror(errno) + ")");
      size_ = std::size_t(status.st_size);
      if (size_ == 0) return;
      at_ = mmap(nullptr, size_, PROT_READ, MAP_PRIVATE | MAP_POPULATE, file.fd_, 0);
      if (at_ == MAP_FAILED) refuse(file.path_, std::string("cannot map (") + std::strerror(errno) + ")");
    }
    ~Mapping() {
      if (size_ > 0) munmap(at_, size_);
    }
    Mapping(const Mapping&) = delete;
    Mapping& operator=(const Mapping&) = delete;
    std::string_view bytes() const { return size_ > 0 ? std::string_view(static_cast<const char*>(at_), size_) : ""; }

  private:
    void* at_ = nullptr;
    std::size_t size_ = 0;
  };
  std::unique_ptr<openvdb::io::File> openVdb() const {
    auto file = std::make_unique<openvdb::io::File>(pinned_);
    // Delayed loading would map the file and read voxels later, outside the
    // error handling here.
    file->open(/*delayLoad=*/false);
    return file;
  }

private:
  fs::path path_;
  int fd_;
  std::string pinned_;
};

void checkFormatVersion(const fs::path& path, std::int32_t version) {
  if (version != kFormatVersion)
    refuse(path, "written by format version " + std::to_string(version) + ", this vlf reads version " +
                     std::to_string(kFormatVersion));
}

// Refuses a foreign, out-of-version or damaged file before OpenVDB decodes
// any of it: the version and the checksum are found in the bytes directly.
void checkIntact(const fs::path& path, std::string_view file) {
  const std::string_view head = file.substr(0, kHeadBytes);
  const auto versionAt = metadataValueAt(head, kFormatVersionName, "int32", 4);
  const auto checksumAt = metadataValueAt(head, kFileChecksum, "string", kChecksumDigits);
  if (!versionAt) {
    // Decided from the bytes alone: OpenVDB's own metadata reader allocates
    // whatever length a damaged file claims (a fuzzer found 7 GB in 163 bytes).
    static const std::string vdbMagic("\x20\x42\x44\x56", 4); // OpenVDB's 0x56444220, little-endian
    if (!head.starts_with(vdbMagic)) refuse(path, "not a VDB file");
    refuse(path, "a VDB file, but not a vlf light field (it has no " + kFormatVersionName + " metadata)");
  }
  if (!checksumAt) {
    std::int32_t version = 0;
    std::memcpy(&version, head.data() + *versionAt, 4);
    checkFormatVersion(path, version);
    refuse(path, "damaged: it has no " + kFileChecksum + " metadata");
  }
  std::int32_t version = 0;
  std::memcpy(&version, head.data() + *versionAt, 4);
  checkFormatVersion(path, version);
  if (hex(fileChecksum(file, *checksumAt)) != head.substr(*checksumAt, kChecksumDigits))
    refuse(path, "damaged: its bytes do not match its checksum (changed or cut short since it was written)");
}

glm::dmat4 indexToWorld(const openvdb::math::Transform& transform) {
  // OpenVDB's row-vector matrix has glm's column-vector layout.
  const openvdb::math::Mat4d m = transform.baseMap()->getAffineMap()->getMat4();
  glm::dmat4 g;
  for (int row = 0; row < 4; ++row)
    for (int column = 0; column < 4; ++column) g[row][column] = m(row, column);
  return g;
}

PairGridInfo pairInfo(const openvdb::GridBase& grid, std::size_t pair, const DirectionSet& directions,
                      const FieldParameters& parameters, const fs::path& path) {
  PairGridInfo info;
  info.name = grid.getName();
  const MetadataReader meta(grid, path, "grid " + info.name);
  if (!grid.isType<openvdb::Int32Grid>())
    refuse(path, "inconsistent: grid " + info.name + " is a " + grid.type() + ", not an Int32 grid");
  info.pair = meta.index("vlf_pair");
  info.direction = meta.index("vlf_direction_index");
  info.antipode = meta.index("vlf_antipode_index");
  if (info.pair != pair || info.direction != directions.pairDirection(pair) ||
      info.antipode != directions.antipode(info.direction))
    refuse(path, "inconsistent: grid " + info.name + " is labelled pair " + std::to_string(info.pair) +
                     ", directions " + std::to_string(info.direction) + " and " + std::to_string(info.antipode));
  info.grid.u = toGlm(meta.get<openvdb::Vec3d>("vlf_frame_u"));
  info.grid.v = toGlm(meta.get<openvdb::Vec3d>("vlf_frame_v"));
  info.grid.w = toGlm(meta.get<openvdb::Vec3d>("vlf_frame_w"));
  info.grid.centre = toGlm(meta.get<openvdb::Vec3d>("vlf_window_centre"));
  info.grid.radius = meta.get<double>("vlf_window_radius");
  info.grid.resolution = meta.get<std::int32_t>("vlf_resolution");
  if (info.grid.resolution != parameters.resolution)
    refuse(path, "inconsistent: grid " + info.name + " has resolution " + std::to_string(info.grid.resolution) +
                     ", the file's parameters say " + std::to_string(parameters.resolution));
  info.spacing = meta.get<double>("vlf_spacing");
  info.solidAngle = meta.get<double>("vlf_solid_angle");
  info.tracedRays = meta.index("vlf_traced_rays");
  info.skippedCells = meta.index("vlf_skipped_cells");
  // Written by OpenVDB itself (grid statistics).
  if (const auto count = grid.getMetadata<openvdb::Int64Metadata>(openvdb::GridBase::META_FILE_VOXEL_COUNT))
    info.crossings = std::uint64_t(count->value());
  info.indexToWorld = indexToWorld(grid.constTransform());
  return info;
}

struct OpenedField {
  std::shared_ptr<const PinnedFile> pinned; // shared with the deferred decoding of the subfields
  std::unique_ptr<openvdb::io::File> file;
  FieldFileInfo info;
};

// Verified, then header, metadata and the grid list: everything but the
// voxels, checked against each other (not against a scene).
OpenedField openField(const fs::path& path) {
  initialiseOpenVdb();
  OpenedField opened{std::make_shared<const PinnedFile>(path), nullptr, {}};
  {
    const PinnedFile::Mapping mapped(*opened.pinned);
    checkIntact(path, mapped.bytes());
    // OpenVDB trusts every size it reads: a file made on purpose, with a valid
    // checksum, is stopped here before it does.
    walkVdbStructure(mapped.bytes(), path.string());
  }
  opened.file = opened.pinned->openVdb();
  FieldFileInfo& info = opened.info;
  const openvdb::MetaMap::Ptr fileMeta = opened.file->getMetadata();
  const MetadataReader meta(*fileMeta, path, "the file");
  info.formatVersion = meta.get<std::int32_t>(kFormatVersionName);
  info.sceneHash = meta.hexValue("vlf_scene_hash");
  FieldParameters& p = info.parameters;
  p.directions = meta.index("vlf_directions");
  p.resolution = meta.get<std::int32_t>("vlf_resolution");
  p.elementSize = meta.get<double>("vlf_element_size");
  p.tolerance = meta.get<double>("vlf_tolerance");
  p.maxIterations = meta.get<std::int32_t>("vlf_max_iterations");
  p.directSamples = meta.get<std::int32_t>("vlf_direct_samples");
  try {
    p.validate();
  } catch (const InputError& e) {
    refuse(path, std::string("inconsistent build parameters (") + e.what() + ")");
  }
  info.elements = meta.index("vlf_elements");
  info.elementMeshChecksum = meta.hexValue("vlf_element_mesh_checksum");
  info.iterations = meta.get<std::int32_t>("vlf_iterations");
  info.converged = meta.get<bool>("vlf_converged");
  try {
    info.stats = BuildStats::fromJson(meta.json("vlf_build_stats"));
  } catch (const nlohmann::json::exception& e) {
    refuse(path, std::string("inconsistent: vlf_build_stats has an entry of the wrong type (") + e.what() + ")");
  }
  try {
    info.ledger = ledgerFromJson(meta.json("vlf_ledger"));
  } catch (const std::exception& e) {
    refuse(path, std::string("inconsistent: vlf_ledger is not a ledger (") + e.what() + ")");
  }

  const openvdb::GridPtrVecPtr grids = opened.file->readAllGridMetadata();
  info.grids = grids->size();
  std::map<std::string, openvdb::GridBase::ConstPtr> byName;
  for (const openvdb::GridBase::Ptr& grid : *grids) byName[grid->getName()] = grid;
  const DirectionSet directions = DirectionSet::withCount(p.directions);
  const std::size_t expected = directions.pairCount() + std::size(kSolutionGrids);
  if (info.grids != expected || byName.size() != expected)
    refuse(path, "inconsistent: " + std::to_string(info.grids) + " grids, but " + std::to_string(directions.size()) +
                     " directions need " + std::to_string(directions.pairCount()) + " pair grids and " +
                     std::to_string(std::size(kSolutionGrids)) + " solution grids");
  auto grid = [&](const std::string& name) -> const openvdb::GridBase& {
    const auto found = byName.find(name);
    if (found == byName.end()) refuse(path, "inconsistent: no grid " + name);
    return *found->second;
  };
  for (std::size_t pair = 0; pair < directions.pairCount(); ++pair)
    info.pairs.push_back(pairInfo(grid(pairGridName(pair)), pair, directions, p, path));
  for (const std::string& name : kSolutionGrids)
    if (!grid(name).isType<SolutionGrid>())
      refuse(path, "inconsistent: grid " + name + " is a " + grid(name).type() + ", not a Vec3D grid");
  const openvdb::GridBase& radiance = grid(kSolutionGrids[0]);
  info.halfFloat = radiance.saveFloatAsHalf();
  if (const auto compression = radiance.getMetadata<openvdb::StringMetadata>(openvdb::GridBase::META_FILE_COMPRESSION))
    info.compression = compression->value();
  return opened;
}

bool near(const glm::dvec3& a, const glm::dvec3& b, double tolerance) { return glm::length(a - b) <= tolerance; }

// Stored and recomputed windows agree to rounding, or the file is not of this scene's field.
void checkWindow(const PairGridInfo& stored, const SubfieldGrid& expected, const fs::path& path) {
  const double scale = 1e-9 * (expected.radius + glm::length(expected.centre));
  const bool same = near(stored.grid.u, expected.u, 1e-9) && near(stored.grid.v, expected.v, 1e-9) &&
                    near(stored.grid.w, expected.w, 1e-9) && near(stored.grid.centre, expected.centre, scale) &&
                    std::abs(stored.grid.radius - expected.radius) <= scale &&
                    std::abs(stored.spacing - expected.spacing()) <= scale;
  if (!same)
    refuse(path,
           "inconsistent: the frame or window of grid " + stored.name + " is not that of its direction in this scene");
}

// Leaf by leaf, ray by ray: voxel (i, j, k) is offset (i & 7) << 6 | (j & 7)
// << 3 | (k & 7) of the leaf at (i & ~7, j & ~7, k & ~7), so the 8 voxels of a
// ray in a leaf are one byte of its value mask (byte j & 7 of word i & 7).
Subfield subfieldFromGrid(const openvdb::Int32Grid& grid, const PairGridInfo& stored, std::size_t elements,
                          const fs::path& path) {
  const int n = stored.grid.resolution;
  const std::string& name = stored.name;
  const openvdb::Int32Tree& tree = grid.tree();
  if (tree.activeTileCount() != 0) refuse(path, "inconsistent: grid " + name + " has active tiles, not only crossings");
  std::vector<const PairLeaf*> leaves;
  leaves.reserve(tree.leafCount());
  tree.getNodes(leaves);
  // visit(ray, first k, the ray's voxels in the leaf as bits k - first, the offset of its k = first)
  auto raysOf = [&](const PairLeaf& leaf, auto&& visit) {
    const Coord origin = leaf.origin();
    const auto& mask = leaf.getValueMask();
    for (int x = 0; x < 8; ++x) {
      const std::uint64_t word = mask.getWord<std::uint64_t>(openvdb::Index(x));
      for (int y = 0; y < 8; ++y) {
        const auto bits = std::uint8_t(word >> (8 * y));
        if (bits == 0) continue;
        const int i = origin.x() + x, j = origin.y() + y;
        if (i < 0 || i >= n || j < 0 || j >= n || origin.z() < 0)
          refuse(path, "inconsistent: grid " + name + " has a crossing at (" + std::to_string(i) + ", " +
                           std::to_string(j) + ", " + std::to_string(origin.z() + std::countr_zero(bits)) +
                           "), outside its " + std::to_string(n) + " x " + std::to_string(n) + " rays");
        visit(std::size_t(j) * n + i, std::uint32_t(origin.z()), bits, openvdb::Index(x << 6 | y << 3));
      }
    }
  };

  // Count each ray's voxels and check that its k run from 0 without gaps,
  // then place each id at rayStart + k.
  std::vector<std::uint32_t> count(stored.grid.cellCount(), 0), depth(stored.grid.cellCount(), 0);
  for (const PairLeaf* leaf : leaves)
    raysOf(*leaf, [&](std::size_t ray, std::uint32_t first, std::uint8_t bits, openvdb::Index) {
      count[ray] += std::uint32_t(std::popcount(bits));
      depth[ray] = std::max(depth[ray], first + std::uint32_t(std::bit_width(bits)));
    });
  Subfield subfield;
  subfield.grid = stored.grid;
  subfield.tracedRays = stored.tracedRays;
  subfield.skippedCells = stored.skippedCells;
  subfield.rayStart.assign(stored.grid.cellCount() + 1, 0);
  std::uint64_t total = 0;
  for (std::size_t ray = 0; ray < count.size(); ++ray) {
    if (count[ray] != depth[ray])
      refuse(path, "inconsistent: grid " + name + " ray (" + std::to_string(ray % n) + ", " + std::to_string(ray / n) +
                       ") has gaps in its crossings");
    total += count[ray];
    if (total > std::numeric_limits<std::uint32_t>::max())
      refuse(path, "inconsistent: grid " + name + " has more than 2^32 crossings");
    subfield.rayStart[ray + 1] = std::uint32_t(total);
  }
  subfield.crossings.resize(total);
  for (const PairLeaf* leaf : leaves)
    raysOf(*leaf, [&, values = leaf->buffer().data()](std::size_t ray, std::uint32_t first, std::uint8_t bits,
                                                      openvdb::Index offset) {
      // No gaps: bits are 0 .. popcount - 1.
      for (int k = 0; k < std::popcount(bits); ++k) {
        const std::int32_t element = values[offset + openvdb::Index(k)];
        if (element < 0 || std::size_t(element) >= elements)
          refuse(path, "inconsistent: grid " + name + " names element " + std::to_string(element) +
                           ", but the mesh has " + std::to_string(elements));
        subfield.crossings[subfield.rayStart[ray] + first + std::uint32_t(k)] = std::uint32_t(element);
      }
    });
  return subfield;
}

std::vector<glm::dvec3> solutionFromGrid(const openvdb::GridBase::Ptr& base, std::size_t elements,
                                         const fs::path& path) {
  const std::string name = base->getName();
  const auto grid = openvdb::gridPtrCast<SolutionGrid>(base);
  if (!grid) refuse(path, "inconsistent: grid " + name + " is not a Vec3D grid");
  const SolutionGrid::TreeType& tree = grid->tree();
  if (tree.activeTileCount() != 0) refuse(path, "inconsistent: grid " + name + " has active tiles");
  std::vector<glm::dvec3> perSide(2 * elements);
  std::size_t seen = 0;
  for (auto leaf = tree.cbeginLeaf(); leaf; ++leaf)
    for (auto voxel = leaf->cbeginValueOn(); voxel; ++voxel) {
      const Coord c = voxel.getCoord();
      const bool onTheLattice = c.x() >= 0 && c.y() >= 0 && c.y() < 8 && c.z() >= 0 && c.z() < 8;
      const std::size_t side = onTheLattice ? (std::size_t(c.x()) << 6) + std::size_t(c.y() << 3) + std::size_t(c.z()) : 0;
      if (!onTheLattice || side >= perSide.size())
        refuse(path, "inconsistent: grid " + name + " has a value at (" + std::to_string(c.x()) + ", " +
                         std::to_string(c.y()) + ", " + std::to_string(c.z()) + "), not an element side of the " +
                         std::to_string(elements) + " elements");
      perSide[side] = toGlm(*voxel);
      ++seen;
    }
  // Voxels are unique and all in range, so the count proves every side is there.
  if (seen != perSide.size())
    refuse(path, "inconsistent: grid " + name + " has " + std::to_string(seen) + " values for " +
                     std::to_string(perSide.size()) + " element sides");
  return perSide;
}

// The pair grids, in parallel: io::File reads through one stream, so one per thread.
std::vector<Subfield> decodeSubfields(const PinnedFile& pinned, const std::vector<PairGridInfo>& pairs,
                                      std::size_t elements) {
  std::vector<Subfield> subfields(pairs.size());
  tbb::enumerable_thread_specific<std::unique_ptr<openvdb::io::File>> readers;
  tbb::parallel_for(std::size_t(0), pairs.size(), [&](std::size_t pair) {
    std::unique_ptr<openvdb::io::File>& reader = readers.local();
    if (!reader) reader = pinned.openVdb();
    const PairGridInfo& stored = pairs[pair];
    const auto grid = openvdb::gridPtrCast<openvdb::Int32Grid>(reader->readGrid(stored.name));
    if (!grid) refuse(pinned.path(), "inconsistent: grid " + stored.name + " is not an Int32 grid");
    subfields[pair] = subfieldFromGrid(*grid, stored, elements, pinned.path());
  });
  return subfields;
}

// Archive::write's layout (io::File::write's, random access through grid
// offsets), a part at a time: the grids encoded in parallel, each into its own
// buffer as if it began the file, then moved to where it lands.
class GridEncoder : public openvdb::io::Archive {
public:
  explicit GridEncoder(bool compress) { setCompression(compressionFlags(compress)); }

  // OpenVDB's header, the file metadata and the grid count.
  std::string head(const openvdb::MetaMap& meta, std::int32_t grids) const {
    Stream stream(*this);
    writeHeader(stream.out, /*seekable=*/true);
    meta.writeMeta(stream.out);
    stream.out.write(reinterpret_cast<const char*>(&grids), sizeof grids);
    std::string bytes = std::move(stream.out).str();
    deriveUuid(bytes);
    return bytes;
  }

  struct Encoded {
    std::string bytes;
    std::size_t positionsAt = 0; // of the descriptor's grid, block and end positions
    // The positions are absolute: those of a grid that starts the file, until moved.
    void moveTo(std::uint64_t at) {
      for (int k = 0; k < 3; ++k) {
        std::int64_t position;
        std::memcpy(&position, bytes.data() + positionsAt + 8 * k, 8);
        position += std::int64_t(at);
        std::memcpy(bytes.data() + positionsAt + 8 * k, &position, 8);
      }
    }
  };

  // The grid's descriptor and the grid (Archive::writeGrid).
  Encoded grid(const openvdb::GridBase::ConstPtr& grid) const {
    Stream stream(*this);
    openvdb::io::GridDescriptor descriptor(grid->getName(), grid->type(), grid->saveFloatAsHalf());
    writeGrid(descriptor, grid, stream.out, /*seekable=*/true);
    Encoded encoded{std::move(stream.out).str(), std::size_t(descriptor.getGridPos()) - 3 * sizeof(std::int64_t)};
    const std::int64_t expected[3] = {descriptor.getGridPos(), descriptor.getBlockPos(), descriptor.getEndPos()};
    if (std::size_t(descriptor.getEndPos()) != encoded.bytes.size() ||
        std::memcmp(encoded.bytes.data() + encoded.positionsAt, expected, sizeof expected) != 0)
      throw std::logic_error("saveLightField: OpenVDB did not write grid " + grid->getName() + "'s positions where expected");
    return encoded;
  }

private:
  // OpenVDB draws the header's UUID at random. It names the file's contents
  // (for OpenVDB's caches), so it is derived from the metadata after it
  // instead: the same field is then the same bytes.
  static void deriveUuid(std::string& head) {
    constexpr std::size_t at = 8 + 4 + 4 + 4 + 1, length = 36; // magic, versions, offsets flag
    const std::string_view after = std::string_view(head).substr(at + length);
    FileChecksum first, second;
    first.add(after);
    second.add("uuid");
    second.add(after);
    const std::string digits = hex(first.value()) + hex(second.value());
    const std::string uuid = digits.substr(0, 8) + "-" + digits.substr(8, 4) + "-" + digits.substr(12, 4) + "-" +
                             digits.substr(16, 4) + "-" + digits.substr(20, 12);
    head.replace(at, length, uuid);
  }

  // A stream in memory with the state Archive::write gives its stream, which
  // OpenVDB reaches through a pointer to `metadata`: so both live together.
  struct Stream {
    explicit Stream(const GridEncoder& encoder) {
      openvdb::io::setStreamMetadataPtr(out, metadata, /*transfer=*/false);
      openvdb::io::setDataCompression(out, encoder.compression());
      openvdb::io::setWriteGridStatsMetadata(out, encoder.isGridStatsMetadataEnabled());
    }
    openvdb::io::StreamMetadata::Ptr metadata = std::make_shared<openvdb::io::StreamMetadata>();
    std::ostringstream out{std::ios::binary};
  };
};

// The file as it is written, part after part, each fed to the checksum on
// the way (no second pass), every write checked: io::File ignores write
// errors, so a full disk would leave a short file.
class FieldWriter {
public:
  FieldWriter(const fs::path& file, const fs::path& target)
      : target_(target), out_(file, std::ios::binary | std::ios::trunc) {
    if (!out_) cannotWrite(std::strerror(errno));
  }
  std::uint64_t position() const { return position_; }
  void append(std::string_view bytes) {
    out_.write(bytes.data(), std::streamsize(bytes.size()));
    if (!out_) cannotWrite("writing failed (is the disk full?)");
    checksum_.add(bytes);
    position_ += bytes.size();
  }
  // The checksum's digits, written as '0's at `digitsAt`.
  void finish(std::size_t digitsAt) {
    const std::string digits = hex(checksum_.value());
    out_.seekp(std::streamoff(digitsAt));
    out_.write(digits.data(), std::streamsize(digits.size()));
    out_.close();
    if (!out_) cannotWrite("writing the checksum failed");
  }

private:
  [[noreturn]] void cannotWrite(const std::string& why) const {
    throw InputError("cannot write " + target_.string() + ": " + why);
  }
  fs::path target_;
  std::ofstream out_;
  FileChecksum checksum_;
  std::uint64_t position_ = 0;
};

} // namespace

void saveLightField(const LightField& field, const Scene& scene, const fs::path& path,
                    const FieldFileOptions& options) {
  checkSavable(field, scene);
  initialiseOpenVdb();
  const std::size_t pairs = field.subfields->size(), grids = pairs + std::size(kSolutionGrids);
  const std::vector<glm::dvec3>* solution[3] = {&field.solution.radiance, &field.solution.irradiance,
                                                &field.solution.directIrradiance};
  const GridEncoder encoder(options.compress);
  AtomicFile out(path);
  FieldWriter writer(out.temporary(), path);
  const std::string head = encoder.head(fileMetadata(field, scene), std::int32_t(grids));
  const std::optional<std::size_t> digitsAt = metadataValueAt(head, kFileChecksum, "string", kChecksumDigits);
  if (!digitsAt) throw std::logic_error("saveLightField: OpenVDB did not write " + kFileChecksum + " where expected");
  writer.append(head);
  // The progress counts each grid's values: a pair's ray starts and
  // crossings, a solution grid's element sides.
  std::vector<std::size_t> values(grids);
  for (std::size_t g = 0; g < grids; ++g) {
    const Subfield* pair = g < pairs ? &(*field.subfields)[g] : nullptr;
    values[g] = pair ? pair->rayStart.size() + pair->crossings.size() : solution[g - pairs]->size();
  }
  Progress progress("writing " + path.filename().string(), std::accumulate(values.begin(), values.end(), std::size_t(0)),
                    "values", options.quiet);
  // Grids made and encoded in parallel, written in order as they come: a few
  // in memory at a time rather than every one.
  std::size_t next = 0, written = 0;
  tbb::parallel_pipeline(
      std::size_t(2 * tbb::this_task_arena::max_concurrency()),
      tbb::make_filter<void, std::size_t>(tbb::filter_mode::serial_in_order,
                                          [&](tbb::flow_control& control) {
                                            if (next == grids) control.stop();
                                            return next++;
                                          }) &
          tbb::make_filter<std::size_t, GridEncoder::Encoded>(
              tbb::filter_mode::parallel,
              [&](std::size_t g) {
                return encoder.grid(g < pairs ? pairGrid(field, g)
                                              : solutionGrid(kSolutionGrids[g - pairs], *solution[g - pairs],
                                                             options.halfFloat));
              }) &
          tbb::make_filter<GridEncoder::Encoded, void>(tbb::filter_mode::serial_in_order,
                                                      [&](GridEncoder::Encoded encoded) {
                                                        encoded.moveTo(writer.position());
                                                        writer.append(encoded.bytes);
                                                        progress.advance(values[written++]);
                                                      }));
  writer.finish(*digitsAt);
  out.commit();
  progress.finish();
}

FieldFileInfo readFieldFileInfo(const fs::path& path) {
  return reporting(path, [&] { return openField(path).info; });
}

LightField loadLightField(const fs::path& path, const Scene& scene, bool quiet) {
  return reporting(path, [&] {
    OpenedField opened = openField(path);
    const FieldFileInfo& info = opened.info;
    if (info.sceneHash != scene.hash())
      refuse(path, "built for another scene (hash " + hex(info.sceneHash) + "), not this one (hash " +
                       hex(scene.hash()) + ")");

    LightField field;
    field.parameters = info.parameters;
    field.sceneHash = info.sceneHash;
    field.directions = DirectionSet::withCount(info.parameters.directions);
    Progress progress("cutting the scene into elements", ElementMesh::progressTotal(scene), "triangles", quiet);
    field.elements = ElementMesh(scene, info.parameters.elementSize, ElementUse::Field, &progress);
    progress.finish();
    if (field.elements.size() != info.elements ||
        elementMeshChecksum(scene, field.elements) != info.elementMeshChecksum)
      refuse(
          path,
          "its " + std::to_string(info.elements) + " elements are not the " + std::to_string(field.elements.size()) +
              " this vlf cuts the scene into (written by a vlf that subdivides differently?): build the field again");
    const std::size_t pairs = field.directions.pairCount();
    const Bounds bounds = scene.bounds();
    for (std::size_t pair = 0; pair < pairs; ++pair)
      checkWindow(info.pairs[pair], subfieldGrid(bounds, field.directions, pair, info.parameters.resolution), path);

    Radiosity& solution = field.solution;
    std::vector<glm::dvec3>* values[3] = {&solution.radiance, &solution.irradiance, &solution.directIrradiance};
    for (std::size_t s = 0; s < std::size(kSolutionGrids); ++s)
      *values[s] = solutionFromGrid(opened.file->readGrid(kSolutionGrids[s]), field.elements.size(), path);
    solution.ledger = info.ledger;
    solution.iterations = info.iterations;
    solution.converged = info.converged;
    field.stats = info.stats;

    // Decoded when first needed, from the bytes verified above (the file stays open until then).
    field.subfields = Deferred<std::vector<Subfield>>::later(
        [pinned = opened.pinned, pairs = info.pairs, elements = field.elements.size()] {
          return reporting(pinned->path(), [&] { return decodeSubfields(*pinned, pairs, elements); });
        });
    field.transport = transportOnFirstUse(scene, field);
    return field;
  });
}

} // namespace vlf
