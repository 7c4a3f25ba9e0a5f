// The field file on the Cornell box, per preset (issue 16): saving, loading
// what rendering reads, the parts a loaded field reads on first use (the
// subfields decoded, the transport assembled from them), and `vlf render
// --field` as a whole process against its own render time. Each runs five
// times: the minimum is the figure (this machine is shared; others only
// slow it down). Files are read warm, from the page cache.
#include "field/light_field.h"
#include "geometry/obj_loader.h"
#include "io/field_file.h"
#include "util/child_process.h"
#include "util/seconds.h"

#include <benchmark/benchmark.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <vector>

#include <unistd.h>

using namespace vlf;
namespace fs = std::filesystem;

namespace {

const char* const kScene = VLF_DATA_DIR "/scenes/cornell-box.obj";

const Scene& cornellBox() {
  static const Scene scene = loadObj(kScene, true);
  return scene;
}

fs::path folder() {
  static const fs::path path = [] {
    const fs::path p = fs::temp_directory_path() / ("vlf-bench-field-file-" + std::to_string(getpid()));
    fs::create_directories(p);
    return p;
  }();
  return path;
}

// Built and saved once per preset, for the whole run.
struct Stored {
  LightField field;
  fs::path file;
};

const Stored& stored(Quality quality) {
  static std::map<Quality, Stored> cache;
  auto found = cache.find(quality);
  if (found == cache.end()) {
    BuildOptions quiet;
    quiet.quiet = true;
    Stored s{buildLightField(cornellBox(), FieldParameters::preset(quality, cornellBox()), quiet),
             folder() / ("preset-" + std::to_string(int(quality)) + ".vdb")};
    saveLightField(s.field, cornellBox(), s.file);
    found = cache.emplace(quality, std::move(s)).first;
  }
  return found->second;
}

double minimum(const std::vector<double>& values) { return *std::min_element(values.begin(), values.end()); }

void SaveField(benchmark::State& state, Quality quality) {
  const Stored& s = stored(quality);
  const fs::path file = folder() / "saved.vdb";
  for (auto _ : state) saveLightField(s.field, cornellBox(), file);
  state.counters["file_MB"] = double(fs::file_size(file)) / 1e6;
}

// What loadLightField reads (metadata, solution, element mesh), then the
// deferred parts as the object in the field first asks for them.
void LoadField(benchmark::State& state, Quality quality) {
  const Stored& s = stored(quality);
  double decode = 0.0, transport = 0.0;
  for (auto _ : state) {
    const LightField loaded = loadLightField(s.file, cornellBox());
    state.PauseTiming();
    auto start = SteadyClock::now();
    benchmark::DoNotOptimize(loaded.subfields->size());
    decode = secondsSince(start);
    start = SteadyClock::now();
    benchmark::DoNotOptimize(loaded.transport->sides());
    transport = secondsSince(start);
    state.ResumeTiming();
  }
  state.counters["decode_subfields_s"] = decode;
  state.counters["assemble_transport_s"] = transport;
}

#ifdef VLF_EXECUTABLE
struct ProcessRun {
  double seconds = 0.0, peakMB = 0.0;
};

// The command run to its end under /usr/bin/time, its output discarded: its
// wall time and its peak resident memory, as /usr/bin/time -v reports it.
// (This process's own rusage of the child would not do: a child spawned from
// it starts in its address space, gigabytes of built fields, and the kernel
// counts that peak as the child's.)
ProcessRun runProcess(const std::vector<std::string>& command, const fs::path& peakFile) {
  std::vector<std::string> args = {"/usr/bin/time", "-f", "%M", "-o", peakFile.string()};
  args.insert(args.end(), command.begin(), command.end());
  const auto start = SteadyClock::now();
  const ChildExit exit = runChild(args, {.out = "/dev/null", .err = "/dev/null"});
  const double seconds = secondsSince(start);
  if (!exit.succeeded()) throw std::runtime_error(command[0] + " failed (" + exit.describe() + ")");
  double kilobytes = 0.0;
  std::ifstream(peakFile) >> kilobytes;
  return {seconds, kilobytes * 1024.0 / 1e6};
}

// `vlf render --field` at the view sizes: 512 x 512, 256 x 256 at high.
void RenderProcess(benchmark::State& state, Quality quality) {
  const Stored& s = stored(quality);
  const int size = quality == Quality::High ? 256 : 512;
  const fs::path image = folder() / "view.exr", report = folder() / "render.json", peak = folder() / "peak.txt";
  const std::vector<std::string> command = {VLF_EXECUTABLE, "render", kScene, "--field", s.file.string(),
                                            "--eye", "278,273,-800", "--at", "278,273,0", "--fov", "39.3077",
                                            "--size", std::to_string(size) + "x" + std::to_string(size),
                                            "-o", image.string(), "--report", report.string()};
  ProcessRun run;
  if (!fs::exists("/usr/bin/time")) return state.SkipWithError("/usr/bin/time is not installed (Debian: time)");
  for (auto _ : state) run = runProcess(command, peak);
  const nlohmann::json r = nlohmann::json::parse(std::ifstream(report));
  const double render = r.at("render_seconds").get<double>();
  state.counters["process_s"] = run.seconds;
  state.counters["render_s"] = render;
  state.counters["overhead_s"] = run.seconds - render;
  state.counters["load_s"] = r.at("field_file").at("load_seconds").get<double>();
  state.counters["peak_MB"] = run.peakMB;
}
#endif

void presets(void (*bench)(benchmark::State&, Quality), const char* name) {
  for (const auto& [quality, preset] : {std::pair{Quality::Draft, "draft"}, std::pair{Quality::Default, "default"},
                                        std::pair{Quality::High, "high"}})
    benchmark::RegisterBenchmark((std::string(name) + "/" + preset).c_str(), bench, quality)
        ->Unit(benchmark::kMillisecond)
        ->UseRealTime()
        ->Iterations(1)
        ->Repetitions(5)
        ->ComputeStatistics("min", minimum)
        ->ReportAggregatesOnly(true);
}

} // namespace

int main(int argc, char** argv) {
  presets(SaveField, "SaveField");
  presets(LoadField, "LoadField");
#ifdef VLF_EXECUTABLE
  presets(RenderProcess, "RenderProcess");
#endif
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  fs::remove_all(folder());
  return 0;
}
