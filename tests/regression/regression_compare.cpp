// Image regression tests through the built `vlf` executable (label regression).
//
//   regression_compare run CASE --vlf VLF --out DIR [--update] [--threads N]
//       renders CASE with `vlf render` into DIR and compares it with
//       data/baselines/CASE.exr; --update writes the baseline instead (the
//       only way baselines change: `cmake --build B --target regression_update_baselines`).
//   regression_compare truth CASE --vlf VLF --out DIR [--threads N]
//       data/baselines/CASE.exr against the path tracer's image of the same
//       view (the furnace's: against its analytic value), within the draft
//       field's measured error: the baseline is right, not only ours.
//   regression_compare vtk --vlf VLF --out DIR
//       the Cornell box through `vlf view --offscreen` and `vlf render
//       --shading elements --png`, same field, camera, size and exposure:
//       the two 8-bit sRGB images agree.
//   regression_compare window --vlf VLF --out DIR
//       with an X display (label window): the Cornell box's `vlf view
//       --offscreen` frame and `vlf inspect --energy` chart drawn in VTK's
//       own X window and through EGL (DISPLAY removed) are the same pixels.
//   regression_compare paraview --vlf VLF --out DIR
//       with an X display (label window): ParaView's window opening the
//       Cornell box's field (`vlf paraview FIELD`), its render view against
//       the CPU render of the same view, as `vtk` compares the VTK window.
//   regression_compare exr BASELINE.exr IMAGE.exr [--diff D.png]   compare two files
//   regression_compare png BASELINE.png IMAGE.png --diff D.png      two 8-bit pictures, as `vtk` compares
//   regression_compare list                                         the case names
//
// Metric (linear radiance, per channel): the image is cut into 8x8 blocks and
// each block's mean compared with the baseline's.
//   relative mean error = sum |m - m0| / sum m0 over all blocks and channels  < 0.25%
//   max block error     = max |m - m0| / max(m0, 5% of the baseline mean)     < 1%
// Renders are deterministic (fixed seeds, independent of the thread count), so
// these bounds only have to absorb float differences across machines and
// compilers, plus the half-float rounding of the stored baselines (< 0.05%):
// measured 0.003% and 0.014% on this machine, so a change of a quarter of a
// percent of the image, or of 1% of one block, is caught.
// On failure the difference image DIR/CASE-diff.png is written (white: 10%
// of the baseline mean) and the metric printed. Exit status 0 pass, 1 fail,
// 2 usage or I/O error.
#include "util/child_process.h"
#include "util/error.h"
#include "io/image.h"
#include "render/image_metrics.h"

#include <png.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

extern char** environ;

namespace fs = std::filesystem;

namespace {

constexpr int blockSize = 8;
constexpr double meanTolerance = 0.0025; // relative mean error of the block means
constexpr double blockTolerance = 0.01;  // largest relative error of one block mean
constexpr double blockFloor = 0.05;     // dark blocks: error relative to this fraction of the image mean
constexpr double furnaceValue = 2.0, furnaceTolerance = 0.005;
constexpr double srgbTolerance = 6.0;   // mean |difference| per channel, 8-bit levels
constexpr int srgbBlack = 8;
constexpr int truthPaths = 64, truthBlockSize = 16;            // a pixel is "black" when all its channels are at most this

struct Case {
  const char* name;
  const char* scene; // relative to VLF_DATA_DIR
  std::vector<std::string> arguments;
  bool furnace = false; // also: every pixel is 2.0 within 0.5%, the baseline's as well (its truth)
  // Otherwise the baseline's truth: against the path tracer, the image mean, the relative mean error of
  // 16x16 block means and the worst block's (relative tolerances).
  double truthMeanTolerance = 0.0, truthBlockMeanTolerance = 0.0, truthBlockTolerance = 0.0;
};

const std::vector<Case>& cases() {
  static const std::vector<Case> all = {
      // Against the path tracer, measured: mean 0.39%, blocks 1.0%, worst 39% (a dark block by the short
      // block's foot, 22% off in itself); the reference's noise alone: 0.1%, 0.46%, 7.9%.
      {"cornell", "scenes/cornell-box.obj",
       {"--eye", "278,273,-800", "--at", "278,273,0", "--up", "0,1,0", "--fov", "39.3077", "--size", "200x200",
        "--spp", "2", "--light-samples", "2"},
       false, 0.01, 0.015, 0.5},
      {"furnace", "scenes/furnace.obj",
       {"--eye", "0.5,0.5,0.3", "--at", "0.6,0.45,1", "--up", "0,1,0", "--fov", "100", "--size", "96x96", "--spp",
        "2"},
       true},
      // Measured: mean 0.02%, blocks 1.3%, worst 13%.
      {"pillar-room", "scenes/pillar-room.obj",
       {"--eye", "0.3,2.0,3.7", "--at", "3.0,0.9,2.2", "--up", "0,1,0", "--fov", "70", "--size", "240x180",
        "--spp", "2", "--light-samples", "2"},
       false, 0.01, 0.02, 0.2},
  };
  return all;
}

struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Runs argv[0] with argv, inheriting stdout and stderr, in `environment`
// (NAME=VALUE entries; this process's own when unset); its exit status, or
// 128 + the signal that killed it, as a shell reports it.
int runProgram(const std::vector<std::string>& argv, const std::optional<std::vector<std::string>>& environment = {}) {
  std::cout << "$";
  for (const std::string& a : argv) std::cout << " " << a;
  std::cout << std::endl;
  const vlf::ChildExit exit = vlf::runChild(argv, {.environment = environment});
  return exit.exited ? exit.status : 128 + exit.signal;
}

void mustRun(const std::vector<std::string>& argv, const std::optional<std::vector<std::string>>& environment = {}) {
  const int status = runProgram(argv, environment);
  if (status != 0) throw std::runtime_error(argv[0] + " " + argv[1] + " failed with status " + std::to_string(status));
}

// ---- linear comparison ------------------------------------------------------

// |image - baseline| per channel, scaled so that 10% of the baseline mean is white.
void writeLinearDiff(const vlf::Image& baseline, const vlf::Image& image, const fs::path& path) {
  double mean = 0.0;
  for (const glm::vec3& p : baseline.pixels) mean += (p.x + p.y + p.z) / 3.0;
  mean /= double(baseline.pixels.size());
  const float scale = mean > 0.0 ? float(1.0 / (0.1 * mean)) : 1.0f;
  vlf::Image diff(image.width, image.height);
  for (std::size_t i = 0; i < diff.pixels.size(); ++i)
    diff.pixels[i] = glm::min(glm::abs(image.pixels[i] - baseline.pixels[i]) * scale, glm::vec3(1.0f));
  vlf::writePng(diff, path);
  std::cout << "difference image: " << path.string() << "\n";
}

// Prints the metric; true when within both thresholds.
bool compareExr(const fs::path& baselinePath, const fs::path& imagePath, const std::optional<fs::path>& diffPath) {
  if (!fs::exists(baselinePath)) {
    std::cout << "FAIL: no baseline " << baselinePath.string()
              << " (create it deliberately: regression_compare run CASE ... --update, or the "
                 "regression_update_baselines target)\n";
    return false;
  }
  const vlf::Image baseline = vlf::readExr(baselinePath), image = vlf::readExr(imagePath);
  if (baseline.width != image.width || baseline.height != image.height) {
    std::cout << "FAIL: " << imagePath.string() << " is " << image.width << "x" << image.height << ", the baseline "
              << baseline.width << "x" << baseline.height << "\n";
    return false;
  }
  const vlf::BlockError metric = vlf::blockError(baseline, image, blockSize, blockFloor);
  const bool finite = vlf::allFinite(image);
  const bool pass = finite && metric.relativeMeanError < meanTolerance && metric.maxBlockError < blockTolerance;
  std::printf("%s: %s vs %s: relative mean error of %dx%d block means %.3g%% (< %.3g%%), max block error "
              "%.3g%% (< %.3g%%) at pixel %d,%d%s\n",
              pass ? "PASS" : "FAIL", imagePath.string().c_str(), baselinePath.string().c_str(), blockSize,
              blockSize, 100.0 * metric.relativeMeanError, 100.0 * meanTolerance, 100.0 * metric.maxBlockError,
              100.0 * blockTolerance, metric.worstX, metric.worstY, finite ? "" : ", NOT FINITE pixels");
  std::fflush(stdout);
  if (!pass && diffPath) writeLinearDiff(baseline, image, *diffPath);
  return pass;
}

// Every pixel within the relative tolerance of value.
bool checkConstant(const fs::path& imagePath, double value, double tolerance) {
  const vlf::Image image = vlf::readExr(imagePath);
  double worst = 0.0, sum = 0.0;
  for (const glm::vec3& p : image.pixels)
    for (int c = 0; c < 3; ++c) {
      sum += p[c];
      const double relative = std::abs(p[c] - value) / value;
      if (!(relative <= worst)) worst = relative;
    }
  const bool pass = worst < tolerance;
  std::printf("%s: %s: every pixel %g within %.3g%%: largest deviation %.3g%%, mean %.6g\n", pass ? "PASS" : "FAIL",
              imagePath.string().c_str(), value, 100.0 * tolerance, 100.0 * worst,
              sum / (3.0 * double(image.pixels.size())));
  return pass;
}

// ---- sRGB comparison --------------------------------------------------------

struct Rgb8 {
  int width = 0, height = 0;
  std::vector<unsigned char> bytes; // RGB, row 0 at the top
};

Rgb8 readPng(const fs::path& path) {
  png_image image;
  std::memset(&image, 0, sizeof image);
  image.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_file(&image, path.c_str()))
    throw std::runtime_error("cannot read " + path.string() + ": " + image.message);
  image.format = PNG_FORMAT_RGB;
  Rgb8 result;
  result.width = int(image.width);
  result.height = int(image.height);
  result.bytes.resize(PNG_IMAGE_SIZE(image));
  if (!png_image_finish_read(&image, nullptr, result.bytes.data(), 0, nullptr))
    throw std::runtime_error("cannot read " + path.string() + ": " + image.message);
  return result;
}

void writePng8(const Rgb8& rgb, const fs::path& path) {
  png_image image;
  std::memset(&image, 0, sizeof image);
  image.version = PNG_IMAGE_VERSION;
  image.width = png_uint_32(rgb.width);
  image.height = png_uint_32(rgb.height);
  image.format = PNG_FORMAT_RGB;
  if (!png_image_write_to_file(&image, path.c_str(), 0, rgb.bytes.data(), 0, nullptr))
    throw std::runtime_error("cannot write " + path.string() + ": " + image.message);
}

// Whether two pictures have one size; prints the sizes if not.
bool sameSize(const Rgb8& a, const Rgb8& b, const fs::path& aPath, const fs::path& bPath) {
  if (a.width == b.width && a.height == b.height) return true;
  std::cout << "FAIL: " << aPath.string() << " is " << a.width << "x" << a.height << ", " << bPath.string() << " "
            << b.width << "x" << b.height << "\n";
  return false;
}

// Mean |a - b| per channel over the pixels non-black in both; prints it.
bool compareSrgb(const fs::path& aPath, const fs::path& bPath, const fs::path& diffPath) {
  const Rgb8 a = readPng(aPath), b = readPng(bPath);
  if (!sameSize(a, b, aPath, bPath)) return false;
  Rgb8 diff{a.width, a.height, std::vector<unsigned char>(a.bytes.size(), 0)};
  double sum[3] = {0, 0, 0};
  int largest = 0;
  std::size_t count = 0, pixels = std::size_t(a.width) * a.height;
  auto black = [](const unsigned char* p) { return p[0] <= srgbBlack && p[1] <= srgbBlack && p[2] <= srgbBlack; };
  for (std::size_t i = 0; i < pixels; ++i) {
    const unsigned char *p = &a.bytes[3 * i], *q = &b.bytes[3 * i];
    for (int c = 0; c < 3; ++c) diff.bytes[3 * i + c] = (unsigned char)std::min(255, 8 * std::abs(p[c] - q[c]));
    if (black(p) || black(q)) continue;
    ++count;
    for (int c = 0; c < 3; ++c) {
      sum[c] += std::abs(int(p[c]) - int(q[c]));
      largest = std::max(largest, std::abs(int(p[c]) - int(q[c])));
    }
  }
  if (count == 0) {
    std::cout << "FAIL: no pixel is non-black in both images\n";
    return false;
  }
  double worst = 0.0;
  for (double& s : sum) worst = std::max(worst, s /= double(count));
  const bool pass = worst < srgbTolerance && count > pixels / 4;
  std::printf("%s: %s vs %s: mean |difference| per channel over %zu of %zu pixels non-black in both: "
              "R %.3f G %.3f B %.3f levels (< %.3g); largest single difference %d\n",
              pass ? "PASS" : "FAIL", aPath.string().c_str(), bPath.string().c_str(), count, pixels, sum[0], sum[1],
              sum[2], srgbTolerance, largest);
  std::fflush(stdout);
  if (!pass) {
    writePng8(diff, diffPath);
    std::cout << "difference image (x8): " << diffPath.string() << "\n";
  }
  return pass;
}

// Pixel for pixel; prints how many differ and by how much.
bool compareIdentical(const fs::path& aPath, const fs::path& bPath, const fs::path& diffPath) {
  const Rgb8 a = readPng(aPath), b = readPng(bPath);
  if (!sameSize(a, b, aPath, bPath)) return false;
  Rgb8 diff{a.width, a.height, std::vector<unsigned char>(a.bytes.size(), 0)};
  std::size_t differing = 0;
  int largest = 0;
  for (std::size_t i = 0; i < a.bytes.size(); i += 3) {
    int pixelLargest = 0;
    for (int c = 0; c < 3; ++c) {
      const int d = std::abs(int(a.bytes[i + c]) - int(b.bytes[i + c]));
      diff.bytes[i + c] = (unsigned char)std::min(255, 8 * d);
      pixelLargest = std::max(pixelLargest, d);
    }
    differing += pixelLargest > 0;
    largest = std::max(largest, pixelLargest);
  }
  const bool pass = differing == 0;
  std::printf("%s: %s vs %s: %zu of %zu pixels differ, by at most %d levels\n", pass ? "PASS" : "FAIL",
              aPath.string().c_str(), bPath.string().c_str(), differing, a.bytes.size() / 3, largest);
  std::fflush(stdout);
  if (!pass) {
    writePng8(diff, diffPath);
    std::cout << "difference image (x8): " << diffPath.string() << "\n";
  }
  return pass;
}

// ---- commands ---------------------------------------------------------------

struct Arguments {
  std::vector<std::string> positional;
  std::string vlf, out, diff, threads;
  bool update = false;
};

Arguments parse(int argc, char** argv) {
  Arguments a;
  for (int i = 2; i < argc; ++i) {
    const std::string arg = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) throw UsageError(arg + " needs a value");
      return argv[++i];
    };
    if (arg == "--vlf") a.vlf = value();
    else if (arg == "--out") a.out = value();
    else if (arg == "--diff") a.diff = value();
    else if (arg == "--threads") a.threads = value();
    else if (arg == "--update") a.update = true;
    else if (arg.starts_with("--")) throw UsageError("unknown option " + arg);
    else a.positional.push_back(arg);
  }
  return a;
}

void requireRunOptions(const Arguments& a) {
  if (a.vlf.empty() || a.out.empty()) throw UsageError("--vlf VLF and --out DIR are required");
  fs::create_directories(a.out);
}

// The case the one positional argument names.
const Case& caseNamed(const Arguments& a, const std::string& command) {
  if (a.positional.size() != 1) throw UsageError(command + " CASE: one case name (see `list`)");
  const auto found = std::find_if(cases().begin(), cases().end(),
                                  [&](const Case& c) { return a.positional[0] == c.name; });
  if (found == cases().end()) throw UsageError("unknown case " + a.positional[0]);
  return *found;
}

// What `run` and `truth` know of the case their one argument names: the
// files named after it and how to run vlf for it.
struct CaseRun {
  const Arguments& a;
  const Case& c;

  // Written by the run into --out: the case's name, then `suffix`.
  fs::path output(const std::string& suffix) const { return fs::path(a.out) / (std::string(c.name) + suffix); }
  fs::path baseline() const { return fs::path(VLF_DATA_DIR) / "baselines" / (std::string(c.name) + ".exr"); }
  std::string scene() const { return (fs::path(VLF_DATA_DIR) / c.scene).string(); }
  // vlf with `arguments`, on --threads threads when given.
  void vlf(std::vector<std::string> arguments) const {
    arguments.insert(arguments.begin(), a.vlf);
    if (!a.threads.empty()) arguments.insert(arguments.end(), {"--threads", a.threads});
    mustRun(arguments);
  }
};

CaseRun caseRun(const Arguments& a, const std::string& command) {
  requireRunOptions(a);
  return {a, caseNamed(a, command)};
}

int runCase(const Arguments& a) {
  const CaseRun run = caseRun(a, "run");
  const Case& c = run.c;
  const fs::path image = run.output(".exr"), baseline = run.baseline();
  std::vector<std::string> arguments = {"render", run.scene(), "--quality", "draft", "-o", image.string(),
                                        "--png", run.output(".png").string()};
  arguments.insert(arguments.end(), c.arguments.begin(), c.arguments.end());
  run.vlf(arguments);
  bool pass = true;
  if (c.furnace) pass = checkConstant(image, furnaceValue, furnaceTolerance) && pass;
  if (a.update) {
    if (!pass) {
      std::cout << "not updating " << baseline.string() << ": the render fails its own checks\n";
      return 1;
    }
    vlf::writeExr(vlf::readExr(image), baseline, /*halfFloat=*/true);
    std::cout << "updated baseline " << baseline.string() << " (" << fs::file_size(baseline) << " bytes)\n";
    // What the baseline stores is what later runs compare with: show the half-float rounding.
    return compareExr(baseline, image, std::nullopt) ? 0 : 1;
  }
  pass = compareExr(baseline, image, run.output("-diff.png")) && pass;
  return pass ? 0 : 1;
}

// The baseline against the unbiased path tracer (`vlf reference`, fixed
// seed) of the same view: a check that the baseline is right, not only what
// an earlier build rendered. The draft field's own error and the reference's
// noise bound it: per 16x16 block (about 1% noise at 64 paths per pixel) and
// over the whole image. The furnace's baseline is checked against its
// analytic value instead.
int runTruth(const Arguments& a) {
  const CaseRun run = caseRun(a, "truth");
  const Case& c = run.c;
  const fs::path reference = run.output("-reference.exr"), baselinePath = run.baseline();
  if (c.furnace) return checkConstant(baselinePath, furnaceValue, furnaceTolerance) ? 0 : 1;
  std::vector<std::string> arguments = {"reference", run.scene(), "--spp", std::to_string(truthPaths),
                                        "--seed", "1", "-o", reference.string()};
  // The view, without the field renderer's own sampling options.
  for (std::size_t i = 0; i + 1 < c.arguments.size(); i += 2)
    if (c.arguments[i] != "--spp" && c.arguments[i] != "--light-samples")
      arguments.insert(arguments.end(), {c.arguments[i], c.arguments[i + 1]});
  run.vlf(arguments);
  const vlf::Image truth = vlf::readExr(reference), baseline = vlf::readExr(baselinePath);
  const vlf::BlockError blocks = vlf::blockError(truth, baseline, truthBlockSize, blockFloor);
  const double meanError = std::abs(vlf::meanValue(baseline) / vlf::meanValue(truth) - 1.0);
  const bool pass = meanError < c.truthMeanTolerance && blocks.relativeMeanError < c.truthBlockMeanTolerance &&
                    blocks.maxBlockError < c.truthBlockTolerance;
  std::printf("%s: %s vs the path tracer (%d paths per pixel): image mean %.3g%% off (< %.3g%%), relative mean "
              "error of %dx%d block means %.3g%% (< %.3g%%), max block error %.3g%% (< %.3g%%) at pixel %d,%d\n",
              pass ? "PASS" : "FAIL", baselinePath.string().c_str(), truthPaths, 100.0 * meanError,
              100.0 * c.truthMeanTolerance, truthBlockSize, truthBlockSize, 100.0 * blocks.relativeMeanError,
              100.0 * c.truthBlockMeanTolerance, 100.0 * blocks.maxBlockError, 100.0 * c.truthBlockTolerance,
              blocks.worstX, blocks.worstY);
  std::fflush(stdout);
  if (!pass) writeLinearDiff(truth, baseline, run.output("-truth-diff.png"));
  return pass ? 0 : 1;
}

// The Cornell box's canonical view at 200x200, exposure 0: the pictures that
// the VTK window and ParaView draw of a field, and the CPU render they are
// compared with.
const std::vector<std::string> pictureView = {"--eye", "278,273,-800", "--at", "278,273,0", "--up", "0,1,0",
                                              "--fov", "39.3077", "--size", "200x200", "--exposure", "0"};

// The Cornell box's draft field saved as `field`, and its CPU render in that
// view with element shading (as the VTK window shades) as `png`.
void renderCornellElements(const Arguments& a, const std::string& scene, const fs::path& field, const fs::path& png) {
  mustRun({a.vlf, "build", scene, "--quality", "draft", "-o", field.string()});
  std::vector<std::string> render = {a.vlf, "render", scene, "--field", field.string(), "--shading", "elements",
                                     "--spp", "4", "-o", fs::path(png).replace_extension(".exr").string(),
                                     "--png", png.string()};
  render.insert(render.end(), pictureView.begin(), pictureView.end());
  mustRun(render);
}

int runVtk(const Arguments& a) {
  requireRunOptions(a);
  const fs::path data = VLF_DATA_DIR, out = a.out;
  const std::string scene = (data / "scenes/cornell-box.obj").string(), field = (out / "cornell-draft.vdb").string();
  renderCornellElements(a, scene, field, out / "vtk-cpu.png");
  std::vector<std::string> window = {a.vlf, "view", scene, "--field", field, "--offscreen",
                                     "-o", (out / "vtk-window.png").string()};
  window.insert(window.end(), pictureView.begin(), pictureView.end());
  mustRun(window);
  return compareSrgb(out / "vtk-cpu.png", out / "vtk-window.png", out / "vtk-diff.png") ? 0 : 1;
}

// With an X display (label window): ParaView's window with the plugin,
// `vlf paraview FIELD` opening the Cornell box's field from the command line
// (its scene beside it), and its render view's screenshot in the canonical
// view (VLF_PARAVIEW_GUI_SCRIPT) against the CPU render, as the VTK window.
int runParaView(const Arguments& a) {
  requireRunOptions(a);
  if (const char* display = std::getenv("DISPLAY"); !display || !*display) {
    std::cout << "SKIP: no X display for ParaView's window (ctest -L window under xvfb-run)\n";
    return 77;
  }
  const fs::path data = VLF_DATA_DIR, out = fs::path(a.out) / "paraview-gui";
  fs::create_directories(out);
  for (const char* file : {"cornell-box.obj", "cornell-box.mtl"})
    fs::copy_file(data / "scenes" / file, out / file, fs::copy_options::overwrite_existing);
  const fs::path field = out / "cornell-box.vdb", screenshot = out / "paraview-window.png";
  renderCornellElements(a, (out / "cornell-box.obj").string(), field, out / "paraview-cpu.png");
  fs::remove(screenshot);
  std::vector<std::string> environment;
  for (char** v = environ; *v; ++v) environment.push_back(*v);
  environment.push_back("VLF_SCREENSHOT=" + screenshot.string());
  const int status = runProgram({a.vlf, "paraview", field.string(), "--dr", VLF_PARAVIEW_GUI_SCRIPT}, environment);
  if (status != 0) throw std::runtime_error("vlf paraview failed with status " + std::to_string(status));
  if (!fs::exists(screenshot)) {
    std::cout << "FAIL: ParaView wrote no screenshot " << screenshot.string() << "\n";
    return 1;
  }
  return compareSrgb(out / "paraview-cpu.png", screenshot, out / "paraview-diff.png") ? 0 : 1;
}

// This process's environment for a child drawing on Mesa's llvmpipe (so that
// a GPU's X server is not compared with a software EGL context), with or
// without the X display.
std::vector<std::string> softwareEnvironment(bool withDisplay) {
  std::vector<std::string> environment;
  for (char** v = environ; *v; ++v) {
    const std::string entry = *v;
    if (entry.starts_with("LIBGL_ALWAYS_SOFTWARE=") || (!withDisplay && entry.starts_with("DISPLAY="))) continue;
    environment.push_back(entry);
  }
  environment.push_back("LIBGL_ALWAYS_SOFTWARE=1");
  return environment;
}

// The view and the chart drawn by VTK's X window (the DISPLAY given) and by
// the EGL window (DISPLAY removed): the same pixels.
int runWindow(const Arguments& a) {
  requireRunOptions(a);
  if (const char* display = std::getenv("DISPLAY"); !display || !*display) {
    std::cout << "SKIP: no X display to compare the EGL window with (ctest -L window under xvfb-run)\n";
    return 77; // ctest SKIP_RETURN_CODE
  }
  const fs::path data = VLF_DATA_DIR, out = a.out;
  const std::string scene = (data / "scenes/cornell-box.obj").string(), field = (out / "window-cornell.vdb").string();
  mustRun({a.vlf, "build", scene, "--quality", "draft", "-o", field});
  for (const std::string way : {"x", "egl"}) {
    const std::vector<std::string> environment = softwareEnvironment(way == "x");
    mustRun({a.vlf, "view", scene, "--field", field, "--eye", "278,273,-800", "--at", "278,273,0", "--up", "0,1,0",
             "--fov", "39.3077", "--size", "256x256", "--offscreen", "-o",
             (out / ("window-view-" + way + ".png")).string()},
            environment);
    mustRun({a.vlf, "inspect", field, "--scene", scene, "--energy", "-o",
             (out / ("window-chart-" + way + ".png")).string()},
            environment);
  }
  bool pass = true;
  for (const std::string picture : {"view", "chart"})
    pass = compareIdentical(out / ("window-" + picture + "-x.png"), out / ("window-" + picture + "-egl.png"),
                            out / ("window-" + picture + "-diff.png")) &&
           pass;
  return pass ? 0 : 1;
}

} // namespace

int main(int argc, char** argv) {
  try {
    const std::string command = argc > 1 ? argv[1] : "";
    const Arguments a = parse(argc, argv);
    if (command == "run") return runCase(a);
    if (command == "truth") return runTruth(a);
    if (command == "vtk") return runVtk(a);
    if (command == "window") return runWindow(a);
    if (command == "paraview") return runParaView(a);
    if (command == "list") {
      for (const Case& c : cases()) std::cout << c.name << "\n";
      return 0;
    }
    if (command == "exr") {
      if (a.positional.size() != 2) throw UsageError("exr BASELINE.exr IMAGE.exr [--diff D.png]");
      return compareExr(a.positional[0], a.positional[1],
                        a.diff.empty() ? std::nullopt : std::optional<fs::path>(a.diff))
                 ? 0
                 : 1;
    }
    if (command == "png") {
      if (a.positional.size() != 2 || a.diff.empty()) throw UsageError("png BASELINE.png IMAGE.png --diff D.png");
      return compareSrgb(a.positional[0], a.positional[1], a.diff) ? 0 : 1;
    }
    throw UsageError("expected a command: run CASE, truth CASE, vtk, window, paraview, exr, png, list");
  } catch (const UsageError& e) {
    std::cerr << "regression_compare: " << e.what() << "\n"
              << "usage: regression_compare run CASE --vlf VLF --out DIR [--update] [--threads N]\n"
                 "       regression_compare truth CASE --vlf VLF --out DIR [--threads N]\n"
                 "       regression_compare vtk --vlf VLF --out DIR\n"
                 "       regression_compare window --vlf VLF --out DIR\n"
                 "       regression_compare paraview --vlf VLF --out DIR\n"
                 "       regression_compare exr BASELINE.exr IMAGE.exr [--diff D.png]\n"
                 "       regression_compare png BASELINE.png IMAGE.png --diff D.png\n"
                 "       regression_compare list\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "regression_compare: " << e.what() << "\n";
    return 2;
  }
}
