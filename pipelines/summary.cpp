#include "summary.h"

#include <cstdio>
#include <string>

namespace vlf::cli {

namespace {
std::string format(const char* pattern, auto... values) {
  char buffer[256];
  std::snprintf(buffer, sizeof buffer, pattern, values...);
  return buffer;
}
} // namespace

void printFieldSummary(const LightField& field, std::ostream& out) {
  const BuildStats& s = field.stats;
  const FieldParameters& p = field.parameters;
  out << format("field: %zu directions (%zu pairs) x %d^2 rays, element size %g, %llu elements\n",
                field.directions.size(), field.directions.pairCount(), p.resolution, p.elementSize,
                (unsigned long long)s.elements);
  out << format("  rays traced %.3g, cells skipped %.3g (%.0f%%), crossings %.3g, couplings %.3g\n", double(s.rays),
                double(s.skippedCells), 100.0 * double(s.skippedCells) / double(s.rays + s.skippedCells),
                double(s.crossings), double(s.couplings));
  out << format("  time: elements %.2fs, accelerator %.2fs, trace %.2fs (%.1f Mrays/s), transport %.2fs, direct %.2fs,"
                " propagate %.2fs (%d iterations%s), total %.2fs\n",
                s.secondsElements, s.secondsAccelerator, s.secondsTrace, double(s.rays) / s.secondsTrace / 1e6,
                s.secondsTransport, s.secondsDirect, s.secondsPropagate, s.iterations, s.converged ? "" : ", NOT converged",
                s.totalSeconds());
  out << format("  peak memory %.0f MB\n", double(s.peakMemoryBytes) / 1e6);
  if (!field.solution.ledger.empty()) {
    const LedgerEntry& e = field.solution.ledger.back();
    const glm::dvec3 emitted = e.emitted;
    auto share = [&](const glm::dvec3& v) { return 100.0 * (v.x + v.y + v.z) / (emitted.x + emitted.y + emitted.z); };
    out << format("  energy (Ke x scene unit^2 x sr): emitted %.4g, absorbed %.2f%%, escaped %.2f%%, unshot %.2g%%,"
                  " quadrature %.2f%%, imbalance %.1e\n",
                  emitted.x + emitted.y + emitted.z, share(e.absorbed), share(e.escaped), share(e.unshot),
                  share(e.quadrature), e.imbalance());
  }
}

nlohmann::json unitsJson() {
  return {{"length", "scene units (the Cornell box: millimetres)"},
          {"radiance", "the emitters' Ke: W sr^-1 m^-2"},
          {"power", "radiance x sr x scene unit^2 (emitted: pi x area x Ke): 1e-6 W for a scene in millimetres, W in metres"},
          {"time", "s"},
          {"memory", "bytes"}};
}

} // namespace vlf::cli
