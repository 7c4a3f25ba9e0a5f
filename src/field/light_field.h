#pragma once
// The virtual light field of a static scene: directions, one subfield per
// antipodal pair, surface elements, the transport they imply and the solved
// radiance. Built once; never rebuilt when a dynamic object moves.
#include "field/communicator.h"
#include "field/directions.h"
#include "geometry/elements.h"
#include "util/progress.h"
#include "field/propagation.h"
#include "geometry/scene.h"
#include "field/subfield.h"
#include "field/transport.h"
#include "util/deferred.h"

#include <nlohmann/json.hpp>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace vlf {

enum class Quality { Draft, Default, High };
Quality parseQuality(const std::string& name); // InputError for an unknown name
const char* toString(Quality quality);

struct FieldParameters {
  std::size_t directions = 768; // rounded to the nearest HEALPix count, 12 nside^2
  int resolution = 128;         // rays per side of each subfield
  double elementSize = 0.0;     // scene units
  double tolerance = 1e-4;      // on the residual power, relative to the emitted power
  int maxIterations = 5000;
  // Shadow rays per element side for the light straight from the emitters
  // (on a triangle under half an element's area, fewer in proportion);
  // 0 lets the field carry it too, as the original method did.
  int directSamples = 64;

  // Presets scale with the scene: element size is a fraction of its bounding radius.
  static FieldParameters preset(Quality quality, const Scene& scene);
  // InputError naming the option for any value that is not positive and finite.
  void validate() const;
  nlohmann::json toJson() const;
  // Member by member, so that a member added later is compared too.
  bool operator==(const FieldParameters&) const = default;
};

struct BuildStats {
  std::uint64_t rays = 0, skippedCells = 0, crossings = 0, couplings = 0;
  std::uint64_t elements = 0, unsubdividedTriangles = 0;
  int iterations = 0;
  bool converged = false;
  std::uint64_t directShadowRays = 0;
  double secondsElements = 0, secondsAccelerator = 0, secondsTrace = 0, secondsTransport = 0, secondsDirect = 0,
         secondsPropagate = 0;
  std::uint64_t peakMemoryBytes = 0; // resident set high-water mark of the process
  double totalSeconds() const;
  // Zeroes what differs from one run to the next (the times, the peak
  // memory), so that a file written from these statistics is reproducible.
  void clearRunFigures();
  nlohmann::json toJson() const;
  // The inverse of toJson (the total is derived, so not read). The
  // statistics only inform, so an entry the JSON lacks (written before that
  // statistic existed) stays zero; one of the wrong type throws
  // nlohmann::json::exception.
  static BuildStats fromJson(const nlohmann::json& j);
};

// Memory the build will need at the rank that needs most, from the scene's
// area and the parameters (each crossing costs its id plus its share of the
// transport assembly), when it is split across `ranks` processes.
std::uint64_t estimateBuildMemory(const Scene& scene, const FieldParameters& parameters, int ranks = 1);

struct LightField {
  FieldParameters parameters;
  std::uint64_t sceneHash = 0;
  DirectionSet directions{1};
  ElementMesh elements;
  // (*subfields)[p] belongs to directions.pairDirection(p). A built field
  // has both at once; a loaded one decodes its subfields from the file and
  // assembles its transport from them on first use (rendering needs neither,
  // the object in the field both), so either can throw InputError naming the
  // file then.
  Deferred<std::vector<Subfield>> subfields;
  Deferred<TransportMatrix> transport;
  Radiosity solution;
  BuildStats stats;

  // Radiance leaving element side sideIndex(element, side).
  const glm::dvec3& radiance(std::uint32_t element, Side side) const { return solution.radiance[sideIndex(element, side)]; }
};

struct BuildOptions {
  bool quiet = false;                 // no progress on the terminal
  Progress::Observer observer = {};   // fraction of the build done
  std::optional<std::uint64_t> memoryLimit; // per rank: refuse above this estimate (default: available memory)
  // The processes the build is split across (default: this one alone).
  Communicator* communicator = nullptr;
};

// The transport of the field's subfields, assembled on first use from copies
// of the scene and the mesh: the field may outlive the caller's scene, and it
// moves, so it cannot point at its own mesh.
Deferred<TransportMatrix> transportOnFirstUse(const Scene& scene, const LightField& field);

// What buildLightField refuses before any work: a ParameterError for a bad
// parameter, or for a field estimated above the memory limit of a rank.
void checkBuild(const Scene& scene, const FieldParameters& parameters, const BuildOptions& options);

// Split across ranks, each traces a contiguous part of the direction pairs,
// assembles its part of the transport's rows and multiplies by them; rank 0
// returns the whole field, the same bit for bit for any number of ranks, and
// the others a field without subfields or transport (docs/ARCHITECTURE.md,
// "Distributed build"). Only rank 0 shows progress.
LightField buildLightField(const Scene& scene, const FieldParameters& parameters, const BuildOptions& options = {});

// The grid of the subfield of pair p: its direction, the scene's bounding
// sphere (of sceneBounds, computed once by the caller: it is a pass over the
// scene), n.
SubfieldGrid subfieldGrid(const Bounds& sceneBounds, const DirectionSet& directions, std::size_t pair, int resolution);
// a * Omega: every ray tube of the field has this measure.
double fluxPerRay(const Scene& scene, const DirectionSet& directions, int resolution);

nlohmann::json ledgerJson(const std::vector<LedgerEntry>& ledger);

} // namespace vlf
