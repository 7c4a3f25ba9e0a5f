#include "io/field_file.h"

#include "folder_for_tests.h"

#include "geometry/embree_scene.h"
#include "geometry/obj_loader.h"
#include "geometry/shapes.h"
#include "io/made_field_file.h"
#include "object/object_view.h"
#include "render/field_shading.h"
#include "render/renderer.h"
#include "fields_for_tests.h"
#include "scenes_for_tests.h"
#include "util/error.h"

#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <numbers>
#include <optional>
#include <string>

using namespace vlf;
namespace fs = std::filesystem;

// How gtest shows the values compared below (found by argument-dependent lookup).
namespace vlf {
void PrintTo(const FieldParameters& parameters, std::ostream* out) { *out << parameters.toJson().dump(); }
void PrintTo(const LedgerEntry& entry, std::ostream* out) { *out << ledgerJson({entry})[0].dump(); }
} // namespace vlf

namespace {

// The Cornell box rather than a furnace: a furnace's radiance is the same
// everywhere, which would hide a mix-up of elements or sides.
const Scene& cornellBox() {
  static const Scene scene = loadObj(VLF_DATA_DIR "/scenes/cornell-box.obj", true);
  return scene;
}

// Small and built once: tracing dominates the test's time.
const LightField& builtField() {
  static const LightField field = [] {
    FieldParameters p = FieldParameters::preset(Quality::Draft, cornellBox());
    p.directions = 108;
    p.resolution = 32;
    return fields::build(cornellBox(), p);
  }();
  return field;
}

class FieldFile : public TestWithFolder {
protected:
  fs::path file(const std::string& name) const { return folder / name; }

  fs::path saved(const std::string& name, const FieldFileOptions& options = {}) const {
    const fs::path path = file(name);
    saveLightField(builtField(), cornellBox(), path, options);
    return path;
  }
};

std::string readBytes(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void writeBytes(const fs::path& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary).write(bytes.data(), std::streamsize(bytes.size()));
}

// The message of the InputError that loading `path` throws ("" if none).
// The message of the InputError `action` throws; a sentence no test expects
// when it throws none.
template <typename Action> std::string inputError(Action&& action) {
  try {
    action();
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no InputError was thrown)";
}

std::string loadError(const fs::path& path, const Scene& scene = cornellBox()) {
  return inputError([&] { loadLightField(path, scene); });
}

std::string infoError(const fs::path& path) {
  return inputError([&] { readFieldFileInfo(path); });
}

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

// OpenVDB writes a metadata entry as [u32 length][name][u32 length][type name]
// [u32 size][value] (MetaMap::writeMeta): returns the offset of the value of
// entry `name` of type `type`, or npos.
std::size_t metadataValueOffset(const std::string& bytes, const std::string& name, const std::string& type) {
  auto lengthPrefixed = [](const std::string& text) {
    std::string prefixed(4, '\0');
    const auto length = std::uint32_t(text.size());
    std::memcpy(prefixed.data(), &length, 4);
    return prefixed + text;
  };
  const std::string entry = lengthPrefixed(name) + lengthPrefixed(type);
  const std::size_t at = bytes.find(entry);
  return at == std::string::npos ? at : at + entry.size() + 4;
}

void expectSameTransport(const TransportMatrix& a, const TransportMatrix& b) {
  EXPECT_EQ(a.rowStart, b.rowStart);
  EXPECT_EQ(a.column, b.column);
  EXPECT_EQ(a.count, b.count);
  EXPECT_EQ(a.crossings, b.crossings);
  EXPECT_EQ(a.escapes, b.escapes);
  EXPECT_EQ(a.fluxPerRay, b.fluxPerRay);
}

void expectSameSubfields(const LightField& a, const LightField& b) {
  ASSERT_EQ(a.subfields->size(), b.subfields->size());
  for (std::size_t p = 0; p < a.subfields->size(); ++p) {
    const Subfield &x = (*a.subfields)[p], &y = (*b.subfields)[p];
    EXPECT_EQ(x.grid.u, y.grid.u) << p;
    EXPECT_EQ(x.grid.v, y.grid.v) << p;
    EXPECT_EQ(x.grid.w, y.grid.w) << p;
    EXPECT_EQ(x.grid.centre, y.grid.centre) << p;
    EXPECT_EQ(x.grid.radius, y.grid.radius) << p;
    EXPECT_EQ(x.grid.resolution, y.grid.resolution) << p;
    ASSERT_EQ(x.rayStart, y.rayStart) << p;
    ASSERT_EQ(x.crossings, y.crossings) << p;
    EXPECT_EQ(x.tracedRays, y.tracedRays) << p;
    EXPECT_EQ(x.skippedCells, y.skippedCells) << p;
  }
}

Image renderField(const LightField& field, FieldShading::Mode mode) {
  const EmbreeScene embree(cornellBox());
  const FieldShading shading(cornellBox(), field);
  RenderOptions options;
  options.mode = mode;
  options.quiet = true;
  return render(cornellBox(), embree, shading, cornellBoxCamera(40, 40), options);
}

void expectSameImage(const Image& a, const Image& b) {
  ASSERT_EQ(a.pixels.size(), b.pixels.size());
  for (std::size_t p = 0; p < a.pixels.size(); ++p) ASSERT_EQ(a.pixels[p], b.pixels[p]) << "pixel " << p;
}

// a and b element for element; a failure names the first element that differs.
template <typename T>
::testing::AssertionResult sameElements(const std::vector<T>& a, const std::vector<T>& b) {
  if (a.size() != b.size()) return ::testing::AssertionFailure() << a.size() << " elements against " << b.size();
  for (std::size_t i = 0; i < a.size(); ++i)
    if (!(a[i] == b[i]))
      return ::testing::AssertionFailure() << "element " << i << ": " << ::testing::PrintToString(a[i]) << " against "
                                           << ::testing::PrintToString(b[i]);
  return ::testing::AssertionSuccess();
}

// Within half a half-precision step: 11 significant bits, or 2^-25 absolute
// among the subnormals.
::testing::AssertionResult isNearestHalf(const glm::dvec3& loaded, const glm::dvec3& original) {
  for (int c = 0; c < 3; ++c)
    if (std::abs(loaded[c] - original[c]) > std::max(std::ldexp(std::abs(original[c]), -11), std::ldexp(1.0, -25)))
      return ::testing::AssertionFailure() << "channel " << c << ": " << loaded[c] << " for " << original[c];
  return ::testing::AssertionSuccess();
}

} // namespace

TEST_F(FieldFile, RoundTripRestoresTheFieldWithoutRebuildingIt) {
  const LightField& field = builtField();
  const LightField loaded = loadLightField(saved("field.vdb"), cornellBox());

  EXPECT_EQ(loaded.parameters, field.parameters);
  EXPECT_EQ(loaded.sceneHash, field.sceneHash);
  EXPECT_EQ(loaded.directions.size(), field.directions.size());
  EXPECT_EQ(loaded.elements.size(), field.elements.size());
  expectSameSubfields(loaded, field);
  expectSameTransport(*loaded.transport, *field.transport);
  EXPECT_TRUE(sameElements(loaded.solution.ledger, field.solution.ledger));
  EXPECT_EQ(loaded.solution.iterations, field.solution.iterations);
  EXPECT_EQ(loaded.solution.converged, field.solution.converged);
  EXPECT_EQ(loaded.stats.toJson(), field.stats.toJson());

  // What rendering reads, bit for bit.
  EXPECT_EQ(loaded.solution.radiance, field.solution.radiance);
  EXPECT_EQ(loaded.solution.irradiance, field.solution.irradiance);
  EXPECT_EQ(loaded.solution.directIrradiance, field.solution.directIrradiance);
}

// Whether the field carries the emitters' first bounce decides what the
// object in it solves for (object/field_update.h), so the file keeps it.
TEST_F(FieldFile, KeepsWhetherTheDirectLightWasSampledApart) {
  FieldParameters p = FieldParameters::preset(Quality::Draft, cornellBox());
  p.directions = 48;
  p.resolution = 16;
  p.directSamples = 0;
  const LightField carried = fields::build(cornellBox(), p);
  const fs::path path = file("carried.vdb");
  saveLightField(carried, cornellBox(), path);
  EXPECT_EQ(readFieldFileInfo(path).parameters.directSamples, 0);
  EXPECT_EQ(loadLightField(path, cornellBox()).parameters, p);
}

TEST_F(FieldFile, HalfFloatsKeepTheSolutionToHalfPrecisionInASmallerFile) {
  const LightField& field = builtField();
  FieldFileOptions half;
  half.halfFloat = true;
  const fs::path halfPath = saved("half.vdb", half);
  const LightField loaded = loadLightField(halfPath, cornellBox());
  expectSameSubfields(loaded, field);
  ASSERT_EQ(loaded.solution.radiance.size(), field.solution.radiance.size());
  for (std::size_t x = 0; x < field.solution.radiance.size(); ++x) {
    ASSERT_TRUE(isNearestHalf(loaded.solution.radiance[x], field.solution.radiance[x])) << x;
    ASSERT_TRUE(isNearestHalf(loaded.solution.irradiance[x], field.solution.irradiance[x])) << x;
    ASSERT_TRUE(isNearestHalf(loaded.solution.directIrradiance[x], field.solution.directIrradiance[x])) << x;
  }
  EXPECT_TRUE(readFieldFileInfo(halfPath).halfFloat);
  EXPECT_FALSE(readFieldFileInfo(saved("double.vdb")).halfFloat);
  // Compared uncompressed: what Blosc makes of the values depends on them.
  FieldFileOptions rawHalf, rawDouble;
  rawHalf.halfFloat = true;
  rawHalf.compress = rawDouble.compress = false;
  const std::uintmax_t halfSize = fs::file_size(saved("raw-half.vdb", rawHalf));
  const std::uintmax_t doubleSize = fs::file_size(saved("raw-double.vdb", rawDouble));
  // Three grids, two sides per element, three channels, six bytes saved each
  // (less the few bytes by which OpenVDB's type names mark half grids).
  EXPECT_NEAR(double(doubleSize) - double(halfSize), double(3 * 2 * field.elements.size() * 3 * 6), 64.0);
}

TEST_F(FieldFile, UncompressedFilesAreLargerAndLoadTheSame) {
  FieldFileOptions raw;
  raw.compress = false;
  const fs::path rawPath = saved("raw.vdb", raw), packed = saved("packed.vdb");
  EXPECT_GT(fs::file_size(rawPath), fs::file_size(packed));
  const LightField loaded = loadLightField(rawPath, cornellBox());
  expectSameSubfields(loaded, builtField());
  EXPECT_EQ(loaded.solution.radiance, loadLightField(packed, cornellBox()).solution.radiance);
  EXPECT_NE(readFieldFileInfo(rawPath).compression, readFieldFileInfo(packed).compression);
}

// Writing shows progress, counting every grid's values (each pair's ray
// starts and crossings, the three solution grids' sides) to the end, and
// the same bytes as quietly.
TEST_F(FieldFile, WritingShowsProgressToTheEnd) {
  FieldFileOptions shown;
  shown.quiet = false;
  testing::internal::CaptureStderr();
  const fs::path loud = saved("loud.vdb", shown);
  const std::string progress = testing::internal::GetCapturedStderr();
  EXPECT_NE(progress.find("writing loud.vdb: done, "), std::string::npos) << progress;
  testing::internal::CaptureStderr();
  const fs::path quiet = saved("quiet.vdb");
  EXPECT_EQ(testing::internal::GetCapturedStderr(), "");
  EXPECT_EQ(readBytes(loud), readBytes(quiet));
}

TEST_F(FieldFile, InfoDescribesEveryGridWithoutReadingVoxels) {
  const LightField& field = builtField();
  const FieldFileInfo info = readFieldFileInfo(saved("field.vdb"));
  EXPECT_EQ(info.formatVersion, 3);
  EXPECT_EQ(info.sceneHash, cornellBox().hash());
  EXPECT_EQ(info.parameters, field.parameters);
  EXPECT_EQ(info.elements, field.elements.size());
  EXPECT_EQ(info.iterations, field.solution.iterations);
  EXPECT_EQ(info.converged, field.solution.converged);
  EXPECT_EQ(info.stats.toJson(), field.stats.toJson());
  EXPECT_TRUE(sameElements(info.ledger, field.solution.ledger));
  EXPECT_FALSE(info.compression.empty());

  const std::size_t pairs = field.directions.pairCount();
  EXPECT_EQ(info.grids, pairs + 3);
  ASSERT_EQ(info.pairs.size(), pairs);
  for (std::size_t p = 0; p < pairs; ++p) {
    const PairGridInfo& pair = info.pairs[p];
    const SubfieldGrid& grid = (*field.subfields)[p].grid;
    char name[32];
    std::snprintf(name, sizeof name, "pair_%05zu", p);
    EXPECT_EQ(pair.name, name);
    EXPECT_EQ(pair.pair, p);
    EXPECT_EQ(pair.direction, field.directions.pairDirection(p));
    EXPECT_EQ(pair.antipode, field.directions.antipode(pair.direction));
    EXPECT_EQ(pair.grid.w, grid.w);
    EXPECT_LT(glm::length(pair.grid.w - field.directions.direction(pair.direction)), 1e-15);
    EXPECT_EQ(pair.grid.u, grid.u);
    EXPECT_EQ(pair.grid.v, grid.v);
    EXPECT_EQ(pair.grid.centre, grid.centre);
    EXPECT_EQ(pair.grid.radius, grid.radius);
    EXPECT_EQ(pair.grid.resolution, 32);
    EXPECT_EQ(pair.spacing, grid.spacing());
    EXPECT_DOUBLE_EQ(pair.solidAngle, 4.0 * std::numbers::pi / double(field.directions.size()));
    EXPECT_EQ(pair.crossings, (*field.subfields)[p].crossings.size());
    EXPECT_EQ(pair.tracedRays, (*field.subfields)[p].tracedRays);

    // Voxel (i, j, 0) sits on ray (i, j)'s entry point; k steps one spacing along w.
    for (const auto& [i, j, k] :
         {std::array{0, 0, 0}, std::array{31, 0, 0}, std::array{5, 17, 0}, std::array{9, 30, 3}}) {
      const glm::dvec3 world(pair.indexToWorld * glm::dvec4(i, j, k, 1.0));
      const glm::dvec3 expected = grid.rayOrigin(i, j) + double(k) * grid.spacing() * grid.w;
      EXPECT_LT(glm::length(world - expected), 1e-12) << p << " (" << i << ", " << j << ", " << k << ")";
    }
  }
}

TEST_F(FieldFile, NeitherSavingNorLoadingDependsOnTheThreadCount) {
  auto withThreads = [](int threads, auto&& work) {
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism, std::size_t(threads));
    return work();
  };
  withThreads(1, [&] { return saved("one.vdb"); });
  withThreads(2, [&] { return saved("two.vdb"); });
  const LightField a = withThreads(2, [&] { return loadLightField(file("one.vdb"), cornellBox()); });
  const LightField b = withThreads(1, [&] { return loadLightField(file("two.vdb"), cornellBox()); });
  expectSameSubfields(a, b);
  expectSameTransport(*a.transport, *b.transport);
  EXPECT_EQ(a.solution.radiance, b.solution.radiance);
}

TEST_F(FieldFile, VdbPrintReadsTheFile) {
  if (!fs::exists("/usr/bin/vdb_print")) GTEST_SKIP() << "vdb_print is not installed (Debian: libopenvdb-tools)";
  const fs::path path = saved("field.vdb");
  const fs::path listing = file("listing.txt");
  const std::string command = "/usr/bin/vdb_print -l '" + path.string() + "' > '" + listing.string() + "' 2>&1";
  const int status = std::system(command.c_str());
  const std::string output = readBytes(listing);
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << output;
  EXPECT_TRUE(contains(output, "pair_00000")) << output;
  EXPECT_TRUE(contains(output, "radiance")) << output;
  EXPECT_TRUE(contains(output, "vlf_format_version")) << output;
}

TEST_F(FieldFile, SavingLeavesOnlyTheFieldAndFailsCleanlyInAMissingFolder) {
  saved("field.vdb");
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(folder)) names.push_back(entry.path().filename().string());
  EXPECT_EQ(names, std::vector<std::string>{"field.vdb"});

  const fs::path missing = file("no-such-folder") / "field.vdb";
  const std::string error = inputError([&] { saveLightField(builtField(), cornellBox(), missing); });
  EXPECT_TRUE(contains(error, missing.string())) << error;
  EXPECT_FALSE(fs::exists(missing.parent_path()));
}

TEST_F(FieldFile, RefusesAMissingFile) {
  const fs::path path = file("missing.vdb");
  const std::string error = loadError(path);
  EXPECT_TRUE(contains(error, path.string()) && contains(error, "no such file")) << error;
  EXPECT_TRUE(contains(infoError(path), "no such file")) << infoError(path);
}

TEST_F(FieldFile, RefusesATextFileNamedVdb) {
  const fs::path path = file("notes.vdb");
  writeBytes(path, "these are notes, not a light field\n");
  const std::string error = loadError(path);
  EXPECT_TRUE(contains(error, path.string()) && contains(error, "not a VDB file")) << error;
}

TEST_F(FieldFile, RefusesATruncatedFile) {
  const std::string bytes = readBytes(saved("field.vdb"));
  const fs::path path = file("truncated.vdb");
  writeBytes(path, bytes.substr(0, bytes.size() / 2));
  const std::string error = loadError(path);
  EXPECT_TRUE(contains(error, path.string()) && !contains(error, "no such file")) << error;
}

// The whole file is checksummed, so damage anywhere is refused before OpenVDB
// decodes it (OpenVDB 10 itself can overrun a buffer on a damaged size).
TEST_F(FieldFile, RefusesAFlippedByteAnywhere) {
  const std::string bytes = readBytes(saved("field.vdb"));
  const fs::path path = file("damaged.vdb");
  const int trials = 200;
  for (int trial = 0; trial < trials; ++trial) {
    std::string damaged = bytes;
    const std::size_t at = bytes.size() * std::size_t(trial) / trials + std::size_t(trial) % 7;
    damaged[at] = char(damaged[at] ^ (1 << (trial % 8)));
    writeBytes(path, damaged);
    const std::string error = loadError(path);
    EXPECT_TRUE(contains(error, path.string())) << "byte " << at << ": " << error;
  }
  std::string damaged = bytes;
  for (std::size_t at = bytes.size() / 2; at < bytes.size() / 2 + 16; ++at) damaged[at] = char(~damaged[at]);
  writeBytes(path, damaged);
  EXPECT_TRUE(contains(loadError(path), "damaged: its bytes do not match its checksum")) << loadError(path);
  EXPECT_TRUE(contains(infoError(path), "checksum")) << "readFieldFileInfo: " << infoError(path);
}

TEST_F(FieldFile, RefusesAFieldOfAnotherScene) {
  const fs::path path = saved("field.vdb");
  const Scene other = scenes::furnaceBox(0.5, 1.0);
  const std::string error = loadError(path, other);
  EXPECT_TRUE(contains(error, path.string()) && contains(error, "another scene")) << error;
  char hash[17];
  std::snprintf(hash, sizeof hash, "%016llx", static_cast<unsigned long long>(other.hash()));
  EXPECT_TRUE(contains(error, hash)) << error;
}

TEST_F(FieldFile, RefusesAnotherFormatVersion) {
  std::string bytes = readBytes(saved("field.vdb"));
  const std::size_t at = metadataValueOffset(bytes, "vlf_format_version", "int32");
  ASSERT_NE(at, std::string::npos);
  const std::int32_t future = 7;
  std::memcpy(bytes.data() + at, &future, 4);
  const fs::path path = file("future.vdb");
  writeBytes(path, bytes);
  const std::string error = loadError(path);
  EXPECT_TRUE(contains(error, path.string()) &&
              contains(error, "written by format version 7, this vlf reads version 3"))
      << error;
}

TEST_F(FieldFile, RefusesAVdbFileThatIsNotAField) {
  // Renaming the version entry leaves a valid VDB file without vlf's marker.
  std::string bytes = readBytes(saved("field.vdb"));
  const std::size_t at = bytes.find("vlf_format_version");
  ASSERT_NE(at, std::string::npos);
  bytes.replace(at, 18, "xyz_format_version");
  const fs::path path = file("foreign.vdb");
  writeBytes(path, bytes);
  const std::string error = loadError(path);
  EXPECT_TRUE(contains(error, path.string()) && contains(error, "not a vlf light field")) << error;
}

TEST_F(FieldFile, RefusesChangedParameters) {
  // A plausible edit is damage too: the tolerance is checked against nothing else.
  std::string bytes = readBytes(saved("field.vdb"));
  const std::size_t at = metadataValueOffset(bytes, "vlf_tolerance", "double");
  ASSERT_NE(at, std::string::npos);
  const double tolerance = builtField().parameters.tolerance * 2;
  std::memcpy(bytes.data() + at, &tolerance, 8);
  const fs::path path = file("edited.vdb");
  writeBytes(path, bytes);
  const std::string error = loadError(path);
  EXPECT_TRUE(contains(error, path.string()) && contains(error, "do not match its checksum")) << error;
}

TEST_F(FieldFile, LoadingLeavesTheSubfieldsAndTheTransportInTheFileUntilFirstUse) {
  const LightField loaded = loadLightField(saved("field.vdb"), cornellBox());
  EXPECT_EQ(loaded.subfields.ifMade(), nullptr);
  EXPECT_EQ(loaded.transport.ifMade(), nullptr);
  // Rendering needs neither.
  renderField(loaded, FieldShading::Mode::Hybrid);
  EXPECT_EQ(loaded.subfields.ifMade(), nullptr);
  EXPECT_EQ(loaded.transport.ifMade(), nullptr);
  // The transport is assembled from the subfields, which are decoded for it.
  expectSameTransport(*loaded.transport, *builtField().transport);
  EXPECT_NE(loaded.subfields.ifMade(), nullptr);
  expectSameSubfields(loaded, builtField());
}

// What the checksum cannot stop (a file made on purpose, or by a faulty
// vlf) is still refused, once the pair grids are decoded: here a crossing of
// an element that does not exist, with the checksum made right.
TEST_F(FieldFile, ACrossingOfAMissingElementIsRefusedWhenTheSubfieldsAreDecoded) {
  FieldFileOptions raw;
  raw.compress = false;
  const std::int32_t missing = std::int32_t(builtField().elements.size()) + 5;
  const std::optional<std::string> made = tests::withACrossingOf(missing, readBytes(saved("raw.vdb", raw)), builtField());
  ASSERT_TRUE(made) << "the first leaf of pair_00000 is not where OpenVDB 10 writes it";
  const fs::path path = file("made.vdb");
  writeBytes(path, *made);

  const LightField loaded = loadLightField(path, cornellBox());
  const std::string error = inputError([&] { (void)loaded.subfields->size(); });
  const std::string expected = "inconsistent: grid pair_00000 names element " + std::to_string(missing);
  EXPECT_TRUE(contains(error, path.string()) && contains(error, expected)) << error;
  EXPECT_THROW((void)loaded.transport->sides(), InputError);
}

// What rendering reads comes back bit for bit, so the pictures are the same
// in every shading mode (lookup reads the subfields too).
TEST_F(FieldFile, ARenderFromTheLoadedFieldIsTheRenderFromTheBuiltOne) {
  const LightField loaded = loadLightField(saved("field.vdb"), cornellBox());
  for (const FieldShading::Mode mode :
       {FieldShading::Mode::Hybrid, FieldShading::Mode::Elements, FieldShading::Mode::Lookup}) {
    SCOPED_TRACE(int(mode));
    expectSameImage(renderField(loaded, mode), renderField(builtField(), mode));
  }
}

// The object in the field reads the subfields and the transport, and the
// build's direct-light setting (whether the field carries the emitters' first bounce).
TEST_F(FieldFile, TheObjectInTheLoadedFieldIsTheObjectInTheBuiltOne) {
  const LightField loaded = loadLightField(saved("field.vdb"), cornellBox());
  ObjectTransform where;
  where.scale = 80.0;
  where.translation = {370.0, 80.0, 110.0};
  const DynamicObject sphere(makeSphere(2), "sphere", where);
  RenderOptions options;
  options.quiet = true;
  auto view = [&](const LightField& field) {
    return renderObjectView(cornellBox(), field, cornellBoxCamera(32, 32), options, sphere, {}, {});
  };
  const ObjectView fromFile = view(loaded), fromBuild = view(builtField());
  expectSameImage(fromFile.image, fromBuild.image);
  ASSERT_TRUE(fromFile.placement.update && fromBuild.placement.update);
  EXPECT_EQ(fieldUpdateJson(*fromFile.placement.update)["ledger"], fieldUpdateJson(*fromBuild.placement.update)["ledger"]);
}
