// Fuzz target: vlf::loadLightField on a field file (.vdb), against the small
// fixed scene of field_fuzz.h, for which the seeds in corpus/field_file/ were
// built, so that mutations of a real file get past the scene check to the
// grids. Each input is loaded twice: as it is (the checksum and the header
// checks) and, when it has a checksum entry, resealed with its checksum made
// right (the decoding of what a checksum cannot stop: a file made on purpose).
// InputError is the expected outcome for bad input; a field that loads must
// be complete (checked below).
#include "fuzz_support.h"
#include "field_fuzz.h"

#include "util/error.h"
#include "io/field_file.h"

#include <tbb/global_control.h>

namespace {

using namespace vlf;

// Decodes the subfields and assembles the transport, which a loaded field
// defers until first use.
void checkField(const LightField& field) {
  if (field.subfields->size() != field.directions.pairCount()) fuzz::broken("not one subfield per direction pair");
  const std::size_t sides = 2 * field.elements.size();
  if (field.solution.radiance.size() != sides || field.solution.irradiance.size() != sides ||
      field.solution.directIrradiance.size() != sides)
    fuzz::broken("the solution does not have one value per element side");
  for (const Subfield& s : *field.subfields) {
    if (s.rayStart.size() != s.grid.cellCount() + 1 || s.rayStart.back() != s.crossings.size())
      fuzz::broken("a subfield's ray offsets do not match its crossings");
    for (std::uint32_t element : s.crossings)
      if (element >= field.elements.size()) fuzz::broken("a crossing names a missing element");
  }
  if (field.transport->sides() != sides) fuzz::broken("the transport does not have one row per element side");
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  // One thread: a finding replays the same way every time.
  static const tbb::global_control oneThread(tbb::global_control::max_allowed_parallelism, 1);
  static const Scene scene = fuzz::fieldFuzzScene();
  const std::filesystem::path path = fuzz::scratchFolder() / "field.vdb";
  const std::string_view input(reinterpret_cast<const char*>(data), size);
  const auto load = [&](std::string_view bytes) {
    fuzz::writeFile(path, bytes);
    try {
      checkField(loadLightField(path, scene));
    } catch (const InputError&) {
      // the expected outcome for bad input
    }
  };
  load(input);
  // Resealed, an input passes the checksum and reaches the structure walk
  // (vdb_walk.h) and OpenVDB's decoding, as a file made on purpose would.
  if (const std::optional<std::string> sealed = fuzz::resealed(input); sealed && *sealed != input) load(*sealed);
  return 0;
}
