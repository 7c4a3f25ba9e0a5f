#include "field/light_field.h"

#include "geometry/embree_scene.h"
#include "field/emitters.h"
#include "util/error.h"
#include "util/names.h"
#include "field/final_gather.h"
#include "util/seconds.h"

#include <tbb/parallel_for.h>
#include <sys/resource.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>
#include <type_traits>
#include <utility>
#include <variant>

namespace vlf {

namespace {

std::uint64_t peakResidentBytes() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return std::uint64_t(usage.ru_maxrss) * 1024;
}

std::uint64_t availableMemoryBytes() {
  std::ifstream meminfo("/proc/meminfo");
  std::string key;
  std::uint64_t value = 0;
  std::string unit;
  while (meminfo >> key >> value >> unit)
    if (key == "MemAvailable:") return value * 1024;
  return std::uint64_t(1) << 62;
}

// Shadow rays a side for each of an element's four quadrature points: the
// preset's `samples` on a triangle (or cluster) of at least half an
// element's area, fewer in proportion to the area on a smaller one (a facet
// of a finely tessellated surface left alone), at least one. The ratio
// estimator is exact wherever a point sees its emitters whole, so a few rays
// lose little, and the cost of the direct light follows the area, not the
// tessellation. The parts of a
// larger triangle cut along a contact keep them all: they lie at the foot of
// a shadow.
int samplesPerPoint(const Scene& scene, const ElementMesh& elements, std::size_t e, int samples) {
  const double covered = elements.clustered(e) ? elements.area(e) : scene.area(elements.parent(e));
  const double share = std::min(1.0, 2.0 * covered / elementArea(elements.elementSize()));
  return std::max(1, int(std::lround(samples / 4.0 * share)));
}

// Irradiance straight from the emitters on both sides of every element: the
// emitter samples split over the element's four quadrature points, seeds
// fixed per side so any thread count agrees. Across ranks, each samples its
// part of the elements and the parts are then shared.
DirectLight sampleDirectLight(const Scene& scene, const ElementMesh& elements, const EmbreeScene& embree, int samples,
                              Communicator& communicator, bool quiet, const Progress::Observer& observer) {
  const Emitters emitters(scene);
  DirectLight direct;
  direct.emittedPower = emitters.emittedPower();
  direct.irradiance.assign(2 * elements.size(), glm::dvec3(0.0));
  const std::vector<std::size_t> elementParts = parts(elements.size(), communicator.size());
  const std::size_t rank = std::size_t(communicator.rank());
  Progress progress("direct light", elementParts[rank + 1] - elementParts[rank], "elements", quiet, observer);
  tbb::parallel_for(elementParts[rank], elementParts[rank + 1], [&](std::size_t e) {
    const auto points = elements.quadrature(scene, e);
    const int perPoint = samplesPerPoint(scene, elements, e, samples);
    for (std::uint32_t side = 0; side < 2; ++side) {
      glm::dvec3 sum(0.0);
      for (int k = 0; k < 4; ++k)
        sum += points[k].weight * emitters.irradiance(embree, points[k].position,
                                                      side == Front ? points[k].normal : -points[k].normal, perPoint,
                                                      hashMix(2 * e + side, std::uint64_t(k)));
      direct.irradiance[2 * e + side] = sum;
    }
    progress.advance();
  });
  progress.finish();
  // Two sides of three doubles per element.
  communicator.share(std::span(&direct.irradiance[0].x, 3 * direct.irradiance.size()),
                     parts(elements.size(), communicator.size(), 6));
  return direct;
}

std::string formatBytes(double bytes) {
  std::ostringstream s;
  s.precision(3);
  if (bytes >= 1e9) s << bytes / 1e9 << " GB";
  else s << bytes / 1e6 << " MB";
  return s.str();
}
} // namespace

namespace {
constexpr Named<Quality> qualityNames[] = {{Quality::Draft, "draft"}, {Quality::Default, "default"}, {Quality::High, "high"}};
} // namespace

Quality parseQuality(const std::string& name) { return valueNamed(qualityNames, name, "quality", "preset"); }

const char* toString(Quality quality) { return nameIn(qualityNames, quality); }

FieldParameters FieldParameters::preset(Quality quality, const Scene& scene) {
  // Each step up halves the ray spacing and the element size, with 2.3-2.6
  // times the directions.
  struct Preset {
    int directions, resolution;
    double elementsPerRadius, tolerance;
  };
  static constexpr Preset draft{300, 64, 8.0, 1e-3}, standard{768, 128, 16.0, 1e-4}, high{1728, 256, 32.0, 1e-5};
  const Preset& chosen = quality == Quality::Draft ? draft : quality == Quality::Default ? standard : high;
  FieldParameters p;
  p.directions = chosen.directions;
  p.resolution = chosen.resolution;
  p.elementSize = scene.bounds().radius() / chosen.elementsPerRadius;
  p.tolerance = chosen.tolerance;
  return p;
}

void FieldParameters::validate() const {
  auto bad = [](const std::string& parameter, const std::string& value, const std::string& why) {
    throw ParameterError(parameter, value + ": " + why);
  };
  if (directions < 12 || directions > 200000)
    bad("directions", std::to_string(directions), "must be between 12 and 200000");
  if (resolution < 1 || resolution > 8192) bad("resolution", std::to_string(resolution), "must be between 1 and 8192");
  if (!(elementSize > 0.0) || !std::isfinite(elementSize))
    bad("elementSize", std::to_string(elementSize), "must be a positive length");
  if (!(tolerance > 0.0) || !(tolerance < 1.0)) bad("tolerance", std::to_string(tolerance), "must be in (0, 1)");
  if (directSamples < 0 || directSamples > 1 << 20)
    bad("directSamples", std::to_string(directSamples), "must be between 0 and 1048576");
  if (maxIterations < 1) bad("maxIterations", std::to_string(maxIterations), "must be at least 1");
}

nlohmann::json FieldParameters::toJson() const {
  return {{"directions", directions}, {"resolution", resolution}, {"element_size", elementSize},
          {"tolerance", tolerance}, {"max_iterations", maxIterations}, {"direct_samples", directSamples}};
}

double BuildStats::totalSeconds() const {
  return secondsElements + secondsAccelerator + secondsTrace + secondsTransport + secondsDirect + secondsPropagate;
}

void BuildStats::clearRunFigures() {
  secondsElements = secondsAccelerator = secondsTrace = secondsTransport = secondsDirect = secondsPropagate = 0.0;
  peakMemoryBytes = 0;
}

namespace {
// Where each statistic stands in the JSON (a JSON pointer): one table that
// writes and reads them, so the two cannot name a statistic differently.
using StatsMember = std::variant<std::uint64_t BuildStats::*, int BuildStats::*, bool BuildStats::*, double BuildStats::*>;
const std::pair<const char*, StatsMember> statsAt[] = {
    {"/rays", &BuildStats::rays},
    {"/skipped_cells", &BuildStats::skippedCells},
    {"/crossings", &BuildStats::crossings},
    {"/couplings", &BuildStats::couplings},
    {"/elements", &BuildStats::elements},
    {"/direct_shadow_rays", &BuildStats::directShadowRays},
    {"/unsubdivided_triangles", &BuildStats::unsubdividedTriangles},
    {"/iterations", &BuildStats::iterations},
    {"/converged", &BuildStats::converged},
    {"/seconds/elements", &BuildStats::secondsElements},
    {"/seconds/accelerator", &BuildStats::secondsAccelerator},
    {"/seconds/trace", &BuildStats::secondsTrace},
    {"/seconds/transport", &BuildStats::secondsTransport},
    {"/seconds/direct", &BuildStats::secondsDirect},
    {"/seconds/propagate", &BuildStats::secondsPropagate},
    {"/peak_memory_bytes", &BuildStats::peakMemoryBytes}};
} // namespace

nlohmann::json BuildStats::toJson() const {
  nlohmann::json j = nlohmann::json::object();
  for (const auto& [at, member] : statsAt) {
    const nlohmann::json::json_pointer pointer(at);
    std::visit([&](auto m) { j[pointer] = this->*m; }, member);
  }
  j["seconds"]["total"] = totalSeconds();
  return j;
}

BuildStats BuildStats::fromJson(const nlohmann::json& j) {
  BuildStats s;
  for (const auto& [at, member] : statsAt) {
    const nlohmann::json::json_pointer pointer(at);
    if (!j.contains(pointer)) continue;
    const nlohmann::json& value = j.at(pointer);
    std::visit(
        [&](auto m) {
          using Value = std::remove_reference_t<decltype(s.*m)>;
          // A time that was NaN is written as null.
          if constexpr (std::is_same_v<Value, double>)
            s.*m = value.is_null() ? std::numeric_limits<double>::quiet_NaN() : value.get<double>();
          else
            s.*m = value.get<Value>();
        },
        member);
  }
  return s;
}

nlohmann::json ledgerJson(const std::vector<LedgerEntry>& ledger) {
  nlohmann::json rows = nlohmann::json::array();
  auto rgb = [](const glm::dvec3& v) { return nlohmann::json::array({v.x, v.y, v.z}); };
  for (const LedgerEntry& e : ledger)
    rows.push_back({{"iteration", e.iteration}, {"emitted", rgb(e.emitted)}, {"absorbed", rgb(e.absorbed)},
                    {"escaped", rgb(e.escaped)}, {"unshot", rgb(e.unshot)}, {"quadrature", rgb(e.quadrature)},
                    {"residual", e.residual},
                    {"imbalance", e.imbalance()}});
  return rows;
}

SubfieldGrid subfieldGrid(const Bounds& sceneBounds, const DirectionSet& directions, std::size_t pair, int resolution) {
  return SubfieldGrid(directions.direction(directions.pairDirection(pair)), sceneBounds.centre(), sceneBounds.radius(),
                      resolution);
}

double fluxPerRay(const Scene& scene, const DirectionSet& directions, int resolution) {
  const double spacing = 2.0 * scene.bounds().radius() / resolution;
  return spacing * spacing * directions.solidAngle(0);
}

std::uint64_t estimateBuildMemory(const Scene& scene, const FieldParameters& parameters, int ranks) {
  double area = 0.0;
  for (std::size_t t = 0; t < scene.triangleCount(); ++t) area += scene.area(t);
  const double pairs = double(DirectionSet::withCount(parameters.directions).pairCount());
  const double spacing = 2.0 * scene.bounds().radius() / parameters.resolution;
  // A surface of area A is crossed by A |cos| / d^2 rays of a pair; |cos|
  // averages 1/2 over the sphere.
  const double crossings = pairs * area / (2.0 * spacing * spacing);
  const double cells = pairs * double(parameters.resolution) * parameters.resolution;
  const double elements = area / elementArea(parameters.elementSize) + scene.triangleCount();
  // Replicated at every rank: the scene, the elements and per-element arrays.
  const double replicated = elements * 400.0 + 64e6;
  // ids (4 B) and, during assembly, a key per segment (8 B) and merged
  // couplings (16 B, twice); ray offsets (4 B a cell). Split across ranks,
  // the segments are also copied once more (12 B) to the ranks of their rows.
  const double perCrossing = 4.0 + 8.0 + 2.0 * 16.0 / 4.0 + (ranks > 1 ? 12.0 : 0.0);
  const double part = (crossings * perCrossing + cells * 8.0) / ranks;
  // Rank 0 collects every subfield for the file once the transport is gone.
  const double collected = ranks == 1 ? 0.0 : crossings * 4.0 + cells * 4.0;
  return std::uint64_t(std::max(part, collected) + replicated);
}

namespace {
// Refuses a build estimated above the memory limit, saying what would fit.
void checkMemory(const Scene& scene, const FieldParameters& parameters, const BuildOptions& options, int ranks) {
  const std::uint64_t needed = estimateBuildMemory(scene, parameters, ranks);
  const std::uint64_t limit = options.memoryLimit ? *options.memoryLimit : availableMemoryBytes();
  if (needed <= limit) return;
  // The crossings grow like n^2 and the pairs like N: scale n down to fit.
  const double fit = parameters.resolution * std::sqrt(double(limit) / double(needed)) * 0.95;
  std::string split;
  for (int more = ranks + 1; more <= 64 && split.empty(); ++more)
    if (estimateBuildMemory(scene, parameters, more) <= limit) split = ", as would " + std::to_string(more) + " ranks";
  throw ParameterError("resolution", std::to_string(parameters.resolution) + ": the field needs about " +
                                         formatBytes(double(needed)) + (ranks > 1 ? " per rank" : "") + " at " +
                                         std::to_string(parameters.directions) + " directions but " +
                                         formatBytes(double(limit)) + " is available; " + std::to_string(int(fit)) +
                                         ", or fewer directions, would fit" + split);
}

// This rank's part of the direction pairs, traced (progress at rank 0 only).
std::vector<Subfield> traceSubfields(const EmbreeScene& embree, const Scene& scene, const LightField& field,
                                     std::size_t first, std::size_t last, const BuildOptions& options, bool quiet) {
  const int n = field.parameters.resolution;
  std::vector<Subfield> subfields(last - first);
  const Bounds bounds = scene.bounds();
  Progress progress("tracing subfields", subfields.size() * std::size_t(n) * std::size_t(n), "rays", quiet,
                    options.observer);
  tbb::parallel_for(first, last, [&](std::size_t p) {
    subfields[p - first] = traceSubfield(embree, scene, field.elements, subfieldGrid(bounds, field.directions, p, n));
    progress.advance(subfields[p - first].grid.cellCount());
  });
  return subfields;
}

// At rank 0, every rank's subfields in pair order; elsewhere none. Each is
// sent as its two counts (two words each), its ray offsets and its crossings,
// and freed at its rank once sent.
std::vector<Subfield> collectSubfields(std::vector<Subfield> mine, const Scene& scene, const LightField& field,
                                       Communicator& communicator) {
  if (communicator.size() == 1) return mine;
  const std::size_t pairs = field.directions.pairCount();
  const std::vector<std::size_t> pairParts = parts(pairs, communicator.size());
  const std::size_t first = pairParts[std::size_t(communicator.rank())];
  std::vector<Subfield> subfields(communicator.rank() == 0 ? pairs : 0);
  const Bounds bounds = scene.bounds();
  communicator.gatherAtRoot(
      pairParts,
      [&](std::size_t pair) {
        Subfield& s = mine[pair - first];
        std::vector<std::uint32_t> words;
        words.reserve(4 + s.rayStart.size() + s.crossings.size());
        for (std::uint64_t count : {s.tracedRays, s.skippedCells})
          words.insert(words.end(), {std::uint32_t(count), std::uint32_t(count >> 32)});
        words.insert(words.end(), s.rayStart.begin(), s.rayStart.end());
        words.insert(words.end(), s.crossings.begin(), s.crossings.end());
        s = Subfield{};
        return words;
      },
      [&](std::size_t pair, std::vector<std::uint32_t> words) {
        Subfield& s = subfields[pair];
        s.grid = subfieldGrid(bounds, field.directions, pair, field.parameters.resolution);
        const std::uint32_t* in = words.data();
        s.tracedRays = in[0] | std::uint64_t(in[1]) << 32;
        s.skippedCells = in[2] | std::uint64_t(in[3]) << 32;
        in += 4;
        s.rayStart.assign(in, in + s.grid.cellCount() + 1);
        in += s.rayStart.size();
        s.crossings.assign(in, in + s.rayStart.back());
      });
  return subfields;
}

// After the solve: the subfields to rank 0, which runs the final gather, and
// the transport the field keeps. One process keeps the
// matrix it built; across ranks each one's rows are its own, so rank 0
// assembles the whole again from the subfields if asked, the others none.
void completeAtRoot(const Scene& scene, LightField& field, std::vector<Subfield> subfields, TransportMatrix transport,
                    bool directSampled, bool quiet, Communicator& communicator) {
  if (communicator.size() == 1) {
    field.transport = std::move(transport);
    field.subfields = std::move(subfields);
    finalGather(scene, field, directSampled, quiet);
    return;
  }
  // The gather needs only the crossing counts: the rows go before the subfields come.
  TransportMatrix counted;
  counted.crossings = std::move(transport.crossings);
  transport = TransportMatrix{};
  field.transport = std::move(counted);
  field.subfields = collectSubfields(std::move(subfields), scene, field, communicator);
  if (communicator.rank() != 0) {
    field.transport = TransportMatrix{};
    return;
  }
  finalGather(scene, field, directSampled, quiet);
  field.transport = transportOnFirstUse(scene, field);
}
} // namespace

Deferred<TransportMatrix> transportOnFirstUse(const Scene& scene, const LightField& field) {
  return Deferred<TransportMatrix>::later(
      [scene, elements = field.elements, subfields = field.subfields,
       flux = fluxPerRay(scene, field.directions, field.parameters.resolution)] {
        return assembleTransport(scene, elements, *subfields, flux);
      });
}

void checkBuild(const Scene& scene, const FieldParameters& parameters, const BuildOptions& options) {
  parameters.validate();
  checkMemory(scene, parameters, options, options.communicator ? options.communicator->size() : 1);
}

LightField buildLightField(const Scene& scene, const FieldParameters& parameters, const BuildOptions& options) {
  checkBuild(scene, parameters, options);
  Communicator& communicator = options.communicator ? *options.communicator : oneProcess();
  const int rank = communicator.rank(), ranks = communicator.size();

  LightField field;
  field.parameters = parameters;
  field.sceneHash = scene.hash();
  field.directions = DirectionSet::withCount(parameters.directions);
  BuildStats& stats = field.stats;

  auto start = SteadyClock::now();
  const bool quiet = options.quiet || rank != 0;
  Progress elementProgress("cutting the scene into elements", ElementMesh::progressTotal(scene), "triangles", quiet,
                           options.observer);
  field.elements = ElementMesh(scene, parameters.elementSize, ElementUse::Field, &elementProgress);
  elementProgress.finish();
  stats.elements = field.elements.size();
  stats.unsubdividedTriangles = field.elements.unsubdividedTriangles();
  stats.secondsElements = secondsSince(start);

  start = SteadyClock::now();
  const EmbreeScene embree(scene);
  stats.secondsAccelerator = secondsSince(start);

  start = SteadyClock::now();
  const std::vector<std::size_t> pairParts = parts(field.directions.pairCount(), ranks);
  std::vector<Subfield> subfields = traceSubfields(embree, scene, field, pairParts[std::size_t(rank)],
                                                   pairParts[std::size_t(rank) + 1], options, quiet);
  std::uint64_t counts[4] = {0, 0, 0, 0}; // rays, skipped cells, crossings, couplings
  for (const Subfield& s : subfields) {
    counts[0] += s.tracedRays;
    counts[1] += s.skippedCells;
    counts[2] += s.crossings.size();
  }
  stats.secondsTrace = secondsSince(start);

  start = SteadyClock::now();
  TransportMatrix transport = assembleTransport(scene, field.elements, subfields,
                                                fluxPerRay(scene, field.directions, parameters.resolution), communicator);
  counts[3] = transport.nonZeros();
  communicator.sum(counts);
  stats.rays = counts[0];
  stats.skippedCells = counts[1];
  stats.crossings = counts[2];
  stats.couplings = counts[3];
  stats.secondsTransport = secondsSince(start);

  std::optional<DirectLight> direct;
  if (parameters.directSamples > 0) {
    start = SteadyClock::now();
    direct = sampleDirectLight(scene, field.elements, embree, parameters.directSamples, communicator, quiet,
                               options.observer);
    for (std::size_t e = 0; e < field.elements.size(); ++e)
      stats.directShadowRays += 2 * 4 * std::uint64_t(samplesPerPoint(scene, field.elements, e, parameters.directSamples));
    stats.secondsDirect = secondsSince(start);
  }

  start = SteadyClock::now();
  field.solution = propagate(scene, field.elements, transport,
                             {parameters.tolerance, parameters.maxIterations, quiet, options.observer},
                             direct ? &*direct : nullptr, communicator);
  completeAtRoot(scene, field, std::move(subfields), std::move(transport), direct.has_value(), options.quiet,
                 communicator);
  stats.iterations = field.solution.iterations;
  stats.converged = field.solution.converged;
  stats.secondsPropagate = secondsSince(start);
  stats.peakMemoryBytes = communicator.max(peakResidentBytes());
  return field;
}

} // namespace vlf
