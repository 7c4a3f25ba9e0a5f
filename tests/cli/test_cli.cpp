// Bad command-line input, end to end: each test runs the built vlf executable
// (VLF_EXECUTABLE) as a child process and checks what a user sees: exit
// status 2, a message naming the input and the problem, and the output left
// alone: no file where there was none, the same bytes where there was one, no
// temporary beside it. SIGTERM during a build must leave the same state.
#include "util/child_process.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <chrono>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include <fcntl.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;
using std::chrono::duration;

const fs::path kVlf = VLF_EXECUTABLE;
const fs::path kCornellBox = fs::path(VLF_DATA_DIR) / "scenes" / "cornell-box.obj";
// A child that runs longer than this is killed and the test fails: no case
// here should take more than a few seconds.
constexpr double kChildTimeLimit = 120.0;

std::string readBytes(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void writeBytes(const fs::path& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary).write(bytes.data(), std::streamsize(bytes.size()));
}

// How vlf ended, and what it printed.
struct Outcome : vlf::ChildExit {
  std::string out, err;
  double seconds = 0.0; // wall time
};

std::ostream& operator<<(std::ostream& s, const Outcome& o) {
  return s << o.describe() << " after " << o.seconds << " s; stderr:\n" << o.err << "stdout:\n" << o.out;
}

// When to send SIGTERM to the child: as soon as `reached` holds of it (polled
// every millisecond), with its standard error `errorFd` (a file when -1).
struct Interrupt {
  std::function<bool(pid_t)> reached;
  int errorFd = -1;
};

// Whether a thread of process `pid` is blocked writing to its standard error
// (/proc/PID/task/TID/syscall: "1 0x2 ..." is write(2, ...)).
bool blockedWritingToStderr(pid_t pid) {
  std::error_code error;
  for (const fs::directory_entry& task : fs::directory_iterator("/proc/" + std::to_string(pid) + "/task", error))
    if (readBytes(task.path() / "syscall").starts_with("1 0x2 ")) return true;
  return false;
}

// A pipe whose buffer is full: a process given its write end blocks at its
// first write. `filler` is how many bytes fill it.
struct FullPipe {
  int read = -1, write = -1;
  std::size_t filler = 0;
  FullPipe() {
    int ends[2];
    if (pipe2(ends, O_CLOEXEC) != 0) throw std::runtime_error("pipe2 failed");
    read = ends[0];
    write = ends[1];
    fcntl(write, F_SETFL, O_NONBLOCK);
    const std::string block(4096, 'x');
    for (ssize_t n; (n = ::write(write, block.data(), block.size())) > 0;) filler += std::size_t(n);
    fcntl(write, F_SETFL, 0);
  }
  // Takes the filler out again: the writer goes on.
  void drainFiller() {
    std::string buffer(filler, '\0');
    for (std::size_t got = 0; got < filler;) {
      const ssize_t n = ::read(read, buffer.data(), filler - got);
      if (n <= 0) throw std::runtime_error("the full pipe closed");
      got += std::size_t(n);
    }
  }
  ~FullPipe() {
    close(read);
    close(write);
  }
};

class Cli : public ::testing::Test {
protected:
  void SetUp() override {
    ASSERT_TRUE(fs::exists(kVlf)) << kVlf;
    const auto* test = ::testing::UnitTest::GetInstance()->current_test_info();
    folder_ = fs::temp_directory_path() /
              ("vlf-cli-" + std::to_string(getpid()) + "-" + test->test_suite_name() + "-" + test->name());
    fs::remove_all(folder_);
    fs::create_directories(folder_);
  }
  void TearDown() override {
    std::error_code ignored;
    fs::permissions(folder_, fs::perms::owner_all, fs::perm_options::add, ignored);
    fs::remove_all(folder_, ignored);
  }

  // A path in the test's own folder (never the working directory).
  fs::path file(const std::string& name) const {
    if (folder_.empty()) throw std::logic_error("Cli::file before SetUp");
    return folder_ / name;
  }

  fs::path writeFile(const std::string& name, const std::string& text) const {
    writeBytes(file(name), text);
    return file(name);
  }

  // vlf ARGS, its output captured in files (no pipes to keep drained, except
  // an interrupt's standard error), with every signal at its default action
  // (SIGINT and SIGTERM among them) whatever ours are.
  Outcome run(const std::vector<std::string>& args, const std::optional<Interrupt>& interrupt = {}) const {
    const fs::path out = file(".stdout"), err = file(".stderr");
    std::vector<std::string> argv{kVlf.string()};
    argv.insert(argv.end(), args.begin(), args.end());
    vlf::ChildOptions options{.in = "/dev/null", .out = out, .err = err, .defaultSignals = true};
    if (interrupt && interrupt->errorFd >= 0) options.err = interrupt->errorFd;

    const auto start = Clock::now();
    pid_t pid = 0;
    try {
      pid = vlf::startChild(argv, options);
    } catch (const std::runtime_error& error) {
      ADD_FAILURE() << error.what();
      return {};
    }
    const auto elapsed = [&] { return duration<double>(Clock::now() - start).count(); };
    bool interrupted = false, timedOut = false;
    int wstatus = 0;
    while (true) {
      const pid_t done = waitpid(pid, &wstatus, WNOHANG);
      if (done == pid) break;
      if (done < 0) {
        ADD_FAILURE() << "waitpid: " << std::strerror(errno);
        return {};
      }
      if (interrupt && !interrupted && interrupt->reached(pid)) {
        kill(pid, SIGTERM);
        interrupted = true;
      }
      if (!timedOut && elapsed() > kChildTimeLimit) {
        kill(pid, SIGKILL);
        timedOut = true;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
    const Outcome outcome{vlf::ChildExit::fromWaitStatus(wstatus), readBytes(out), readBytes(err), elapsed()};
    fs::remove(out);
    fs::remove(err);
    EXPECT_FALSE(timedOut) << "vlf ran over " << kChildTimeLimit << " s and was killed";
    return outcome;
  }

  // The temporaries AtomicFile leaves beside `target` (".NAME.tmp-PID-N").
  static std::vector<fs::path> temporariesOf(const fs::path& target) {
    std::vector<fs::path> found;
    std::error_code error;
    std::string prefix = "."; // not "." + name: GCC 12 warns about that wrongly (-Wrestrict)
    prefix += target.filename().string();
    prefix += ".tmp-";
    for (const fs::directory_entry& entry : fs::directory_iterator(target.parent_path(), error))
      if (entry.path().filename().string().starts_with(prefix)) found.push_back(entry.path());
    return found;
  }

  // `vlf ARGS` writing `output` must be refused with exit status 2 and a
  // message holding every one of `expected`, and must leave `output` as it
  // was: run once without the file (none afterwards) and, when `output` can
  // exist, once with a file there (the same bytes afterwards).
  void expectRefused(const std::vector<std::string>& args, const fs::path& output,
                     const std::vector<std::string>& expected, bool outputCanExist = true) const {
    for (const bool existing : {false, true}) {
      if (existing && !outputCanExist) continue;
      SCOPED_TRACE(existing ? "with an existing output file" : "without an output file");
      const std::string previous = std::string("a field written earlier\n\x00\x01\xff", 27);
      if (existing) writeBytes(output, previous);
      const Outcome outcome = run(args);
      EXPECT_TRUE(outcome.exited) << outcome;
      EXPECT_EQ(outcome.status, 2) << outcome;
      for (const std::string& part : expected)
        EXPECT_NE(outcome.err.find(part), std::string::npos) << "the message lacks \"" << part << "\"; " << outcome;
      EXPECT_EQ(outcome.out.find("wrote"), std::string::npos) << outcome;
      if (existing) {
        EXPECT_EQ(readBytes(output), previous) << output << " was changed";
        fs::remove(output);
      } else {
        EXPECT_FALSE(fs::exists(output)) << output << " was written";
      }
      EXPECT_TRUE(temporariesOf(output).empty()) << "a temporary was left beside " << output;
    }
  }

  std::vector<std::string> build(const fs::path& scene, const fs::path& output, std::vector<std::string> more = {}) const {
    std::vector<std::string> args{"build", scene.string(), "-o", output.string()};
    args.insert(args.end(), more.begin(), more.end());
    return args;
  }

  fs::path folder_;
};

// Field parameters that build the Cornell box's field in a fraction of a second.
const std::vector<std::string> kTinyField{"--directions", "12", "--resolution", "8", "--element-size", "200",
                                          "--threads", "1"};

// A one-triangle scene whose material `light` the test defines in scene.mtl.
constexpr const char* kTriangleObj =
    "mtllib scene.mtl\nusemtl light\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";

// ------------------------------------------------------------------ scenes

TEST_F(Cli, BuildMissingSceneFile) {
  const fs::path missing = file("no-such-scene.obj");
  expectRefused(build(missing, file("field.vdb")), file("field.vdb"), {missing.string(), "cannot open"});
}

TEST_F(Cli, BuildSceneThatIsNotObj) {
  const fs::path notObj = writeFile("notes.obj", "Dear diary,\nToday I rendered a box.\nIt was red.\n");
  expectRefused(build(notObj, file("field.vdb")), file("field.vdb"), {notObj.string(), "not an OBJ file"});
}

TEST_F(Cli, BuildBinarySceneFile) {
  const fs::path binary = writeFile("image.obj", std::string("\x89PNG\r\n\x1a\n\0\0\0\rIHDR", 16));
  expectRefused(build(binary, file("field.vdb")), file("field.vdb"), {binary.string(), "binary"});
}

TEST_F(Cli, BuildFaceIndexOutOfRange) {
  writeFile("scene.mtl", "newmtl light\nKd 0.5 0.5 0.5\nKe 1 1 1\n");
  const fs::path scene = writeFile("scene.obj", std::string(kTriangleObj) + "f 1 2 7\n");
  // file:line of the face, and what is wrong with it.
  expectRefused(build(scene, file("field.vdb")), file("field.vdb"), {scene.string() + ":7:", "vertex 7", "out of range"});
}

TEST_F(Cli, BuildSceneWithoutEmitter) {
  writeFile("scene.mtl", "newmtl light\nKd 0.5 0.5 0.5\n");
  const fs::path scene = writeFile("scene.obj", kTriangleObj);
  expectRefused(build(scene, file("field.vdb")), file("field.vdb"), {scene.string(), "no emitter"});
}

TEST_F(Cli, BuildMissingMtlFile) {
  const fs::path scene = writeFile("scene.obj", kTriangleObj);
  expectRefused(build(scene, file("field.vdb")), file("field.vdb"), {(folder_ / "scene.mtl").string(), "cannot open"});
}

// ------------------------------------------------------------------ values

// Each row: the options after the scene and the output, and what the
// message must say.
TEST_F(Cli, BuildRefusesBadValues) {
  const struct {
    std::vector<std::string> options, expected;
  } cases[] = {
      {{"--resolution", "0"}, {"--resolution 0", "between 1 and"}},
      {{"--directions", "0"}, {"--directions 0", "between 12 and"}},
      {{"--element-size", "-1"}, {"--element-size -1", "positive"}},
      {{"--tolerance", "0"}, {"--tolerance 0", "(0, 1)"}},
      {{"--quality", "ultra"}, {"--quality ultra", "draft, default or high"}},
      {{"--max-memory", "1M"}, {"needs about", "1 MB is available"}},
      {{"--max-memory", "lots"}, {"--max-memory lots"}},
      {{"--frobnicate"}, {"--frobnicate"}},
      {{"--resolution", "many"}, {"--resolution", "many"}},
  };
  for (const auto& c : cases) {
    std::string options;
    for (const std::string& option : c.options) options += " " + option;
    SCOPED_TRACE("options" + options);
    expectRefused(build(kCornellBox, file("field.vdb"), c.options), file("field.vdb"), c.expected);
  }
}

TEST_F(Cli, BuildResolutionHuge) {
  // Refused before any work: the range check comes first, the memory guard
  // (next test) for what passes it. Well under the time a build would take,
  // which the child time limit bounds generously.
  expectRefused(build(kCornellBox, file("field.vdb"), {"--resolution", "1000000000"}), file("field.vdb"),
                {"--resolution 1000000000"});
}

TEST_F(Cli, BuildLargestParametersRefusedByMemoryGuard) {
  // The largest values the range checks let through need far more memory
  // than any machine here has: the guard refuses with its estimate at once.
  expectRefused(build(kCornellBox, file("field.vdb"), {"--resolution", "8192", "--directions", "200000"}),
                file("field.vdb"), {"needs about", "GB", "--resolution 8192", "would fit"});
}

TEST_F(Cli, RunningOutOfMemorySaysSoAndLeavesNoFile) {
  // An address space far below the 1.3 GB the high preset takes, with the
  // estimate's guard lifted: the build itself runs out.
  const fs::path output = file("field.vdb"), err = file("err.txt");
  const std::string line = "ulimit -v 700000 && '" + kVlf.string() + "' build '" + kCornellBox.string() +
                           "' --quality high --max-memory 100G -o '" + output.string() + "' 2> '" + err.string() +
                           "' > /dev/null";
  const int status = std::system(line.c_str());
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 1) << readBytes(err);
  EXPECT_NE(readBytes(err).find("vlf: error: out of memory. Only a build can be split"), std::string::npos)
      << readBytes(err);
  EXPECT_FALSE(fs::exists(output));
  EXPECT_TRUE(temporariesOf(output).empty());
}

TEST_F(Cli, UnknownSubcommand) {
  const Outcome outcome = run({"frobnicate"});
  EXPECT_EQ(outcome.status, 2) << outcome;
  EXPECT_NE(outcome.err.find("frobnicate"), std::string::npos) << outcome;
}

// ------------------------------------------------------------------ outputs

TEST_F(Cli, BuildIntoMissingFolder) {
  const fs::path output = file("no-such-folder") / "field.vdb";
  expectRefused(build(kCornellBox, output), output, {output.string(), "does not exist"}, /*outputCanExist=*/false);
  EXPECT_FALSE(fs::exists(output.parent_path()));
}

TEST_F(Cli, BuildUnderARegularFile) {
  // Not a permission test: root ignores permissions, but not a file in the way.
  const fs::path regular = writeFile("somefile", "not a folder\n");
  const fs::path output = regular / "x.vdb";
  expectRefused(build(kCornellBox, output), output, {output.string(), "not a folder"}, /*outputCanExist=*/false);
  EXPECT_EQ(readBytes(regular), "not a folder\n");
}

TEST_F(Cli, BuildOntoAFolder) {
  const fs::path output = file("field.vdb");
  fs::create_directories(output);
  const Outcome outcome = run(build(kCornellBox, output));
  EXPECT_EQ(outcome.status, 2) << outcome;
  EXPECT_NE(outcome.err.find(output.string()), std::string::npos) << outcome;
  EXPECT_NE(outcome.err.find("folder"), std::string::npos) << outcome;
  EXPECT_TRUE(fs::is_directory(output));
}

TEST_F(Cli, BuildReportIntoMissingFolder) {
  // The report is checked before the build, so the field is not written either.
  const fs::path report = file("no-such-folder") / "report.json";
  expectRefused(build(kCornellBox, file("field.vdb"), {"--report", report.string()}), file("field.vdb"),
                {report.string(), "does not exist"});
}

// ------------------------------------------------------------------ a good build

// The control for the refusals above: the same command line with good
// values writes the field, replacing one that was there, and no temporary.
TEST_F(Cli, BuildTinyFieldWritesIt) {
  const fs::path output = file("field.vdb");
  writeBytes(output, "an older field\n");
  const Outcome outcome = run(build(kCornellBox, output, kTinyField));
  EXPECT_TRUE(outcome.exited && outcome.status == 0) << outcome;
  EXPECT_NE(outcome.out.find("wrote " + output.string()), std::string::npos) << outcome;
  EXPECT_GT(fs::file_size(output), 1000u);
  EXPECT_TRUE(temporariesOf(output).empty());
}

// ------------------------------------------------------------------ vlf render

class CliRender : public Cli {
protected:
  // vlf render of the Cornell box from its usual camera to `exr`, a tiny
  // field built on the way; `options` replace or add options (an empty value
  // drops the option), `flags` are appended as they are.
  std::vector<std::string> render(const fs::path& exr, const std::map<std::string, std::string>& options = {},
                                  const std::vector<std::string>& flags = {}) const {
    std::map<std::string, std::string> all{{"--eye", "278,273,-800"}, {"--at", "278,273,0"}, {"--size", "16x16"},
                                           {"-o", exr.string()}, {"--directions", "12"}, {"--resolution", "8"},
                                           {"--element-size", "200"}, {"--threads", "1"}};
    for (const auto& [option, value] : options) all[option] = value;
    std::vector<std::string> args{"render", kCornellBox.string()};
    for (const auto& [option, value] : all)
      if (!value.empty()) args.insert(args.end(), {option, value});
    args.insert(args.end(), flags.begin(), flags.end());
    return args;
  }
  fs::path exr_; // in the test's folder, which SetUp makes

  void SetUp() override {
    Cli::SetUp();
    exr_ = file("view.exr");
  }
};

TEST_F(CliRender, FieldOfView190) { expectRefused(render(exr_, {{"--fov", "190"}}), exr_, {"--fov 190", "(0, 180)"}); }

TEST_F(CliRender, SizeZeroWidth) { expectRefused(render(exr_, {{"--size", "0x10"}}), exr_, {"--size 0x10", "WIDTHxHEIGHT"}); }

TEST_F(CliRender, SizeWithoutHeight) { expectRefused(render(exr_, {{"--size", "64x"}}), exr_, {"--size 64x", "WIDTHxHEIGHT"}); }

TEST_F(CliRender, SizeNegative) { expectRefused(render(exr_, {{"--size", "-8"}}), exr_, {"--size -8", "N (square)"}); }

TEST_F(CliRender, EyeEqualsTarget) {
  expectRefused(render(exr_, {{"--at", "278,273,-800"}}), exr_, {"--at 278", "must differ", "(eye 278"});
}

TEST_F(CliRender, UpParallelToView) {
  expectRefused(render(exr_, {{"--up", "0,0,-3"}}), exr_, {"--up 0", "parallel"});
}

TEST_F(CliRender, UpZero) { expectRefused(render(exr_, {{"--up", "0,0,0"}}), exr_, {"--up 0", "zero"}); }

TEST_F(CliRender, EyeNotAVector) { expectRefused(render(exr_, {{"--eye", "1,2"}}), exr_, {"--eye 1,2", "three numbers"}); }

TEST_F(CliRender, UnknownShadingMode) {
  expectRefused(render(exr_, {{"--shading", "phong"}}), exr_, {"--shading", "phong"});
}

TEST_F(CliRender, ZeroSamplesPerPixel) { expectRefused(render(exr_, {{"--spp", "0"}}), exr_, {"--spp 0", "at least 1"}); }

TEST_F(CliRender, NegativeLightSamples) {
  expectRefused(render(exr_, {{"--light-samples", "-5"}}), exr_, {"--light-samples -5", "at least 1"});
}

TEST_F(CliRender, OutputIntoMissingFolder) {
  const fs::path output = file("no-such-folder") / "view.exr";
  expectRefused(render(output), output, {output.string(), "does not exist"}, /*outputCanExist=*/false);
}

TEST_F(CliRender, PngUnderARegularFile) {
  // The PNG is checked before anything is rendered, so the EXR is not written either.
  const fs::path png = writeFile("somefile", "not a folder\n") / "view.png";
  expectRefused(render(exr_, {{"--png", png.string()}}), exr_, {png.string(), "not a folder"});
}

TEST_F(CliRender, MissingFieldFile) {
  const fs::path missing = file("no-such-field.vdb");
  expectRefused(render(exr_, {{"--field", missing.string()}, {"--directions", ""}, {"--resolution", ""},
                              {"--element-size", ""}}),
                exr_, {missing.string(), "no such file"});
}

TEST_F(CliRender, FieldWithBuildOptions) {
  const fs::path field = writeFile("field.vdb", "not read: the options are refused first\n");
  expectRefused(render(exr_, {{"--field", field.string()}}), exr_, {"--field " + field.string(), "sets how a field is built"});
}

TEST_F(CliRender, FieldOfAnotherScene) {
  writeFile("scene.mtl", "newmtl light\nKd 0.5 0.5 0.5\nKe 1 1 1\n");
  const fs::path other = writeFile("scene.obj", kTriangleObj), field = file("other.vdb");
  const Outcome built = run(build(other, field, kTinyField));
  ASSERT_TRUE(built.exited && built.status == 0) << built;
  expectRefused(render(exr_, {{"--field", field.string()}, {"--directions", ""}, {"--resolution", ""},
                              {"--element-size", ""}}),
                exr_, {field.string(), "another scene"});
}

// A damaged field is refused before anything is rendered, whether or not
// the render would read the damaged part.
TEST_F(CliRender, DamagedFieldFile) {
  const fs::path field = file("field.vdb");
  const Outcome built = run(build(kCornellBox, field, kTinyField));
  ASSERT_TRUE(built.exited && built.status == 0) << built;
  const std::string bytes = readBytes(field);
  std::string flipped = bytes;
  flipped[bytes.size() * 3 / 4] = char(flipped[bytes.size() * 3 / 4] ^ 0x10);
  const fs::path damaged = writeFile("damaged.vdb", flipped), truncated = writeFile("truncated.vdb", bytes.substr(0, bytes.size() - 100));
  for (const fs::path& bad : {damaged, truncated})
    expectRefused(render(exr_, {{"--field", bad.string()}, {"--directions", ""}, {"--resolution", ""}, {"--element-size", ""}}),
                  exr_, {bad.string(), "do not match its checksum"});
}

// --report gives what saving and loading the field file took, and its size.
TEST_F(CliRender, BuildAndRenderReportTheFieldFile) {
  const fs::path field = file("field.vdb"), built = file("build.json"), rendered = file("render.json");
  std::vector<std::string> options = kTinyField;
  options.insert(options.end(), {"--report", built.string()});
  const Outcome build_ = run(build(kCornellBox, field, options));
  ASSERT_TRUE(build_.exited && build_.status == 0) << build_;
  const Outcome render_ = run(render(exr_, {{"--field", field.string()}, {"--directions", ""}, {"--resolution", ""},
                                            {"--element-size", ""}, {"--report", rendered.string()}}));
  ASSERT_TRUE(render_.exited && render_.status == 0) << render_;
  const nlohmann::json saving = nlohmann::json::parse(readBytes(built)).at("field_file");
  const nlohmann::json loading = nlohmann::json::parse(readBytes(rendered)).at("field_file");
  EXPECT_EQ(saving.at("bytes").get<std::uintmax_t>(), fs::file_size(field));
  EXPECT_EQ(loading.at("bytes").get<std::uintmax_t>(), fs::file_size(field));
  EXPECT_GT(saving.at("save_seconds").get<double>(), 0.0);
  EXPECT_GT(loading.at("load_seconds").get<double>(), 0.0);
  // A field built in the same process was not read from a file.
  const fs::path inProcess = file("in-process.json");
  const Outcome direct = run(render(exr_, {{"--report", inProcess.string()}}));
  ASSERT_TRUE(direct.exited && direct.status == 0) << direct;
  EXPECT_FALSE(nlohmann::json::parse(readBytes(inProcess)).contains("field_file"));
}

TEST_F(CliRender, RendersWithGoodValues) {
  // The control for the refusals above.
  const Outcome outcome = run(render(exr_));
  EXPECT_TRUE(outcome.exited && outcome.status == 0) << outcome;
  EXPECT_TRUE(fs::exists(exr_));
  EXPECT_TRUE(temporariesOf(exr_).empty());
}

// ------------------------------------------------------------------ vlf view

// What `vlf view` checks before it needs a display or a field.
TEST_F(Cli, ViewSizeZeroWidth) {
  const fs::path output = file("view.png");
  expectRefused({"view", kCornellBox.string(), "--offscreen", "-o", output.string(), "--size", "0x10"}, output,
                {"--size 0x10", "WIDTHxHEIGHT"});
}

TEST_F(Cli, ViewSizeNotASize) {
  const fs::path output = file("view.png");
  expectRefused({"view", kCornellBox.string(), "--offscreen", "-o", output.string(), "--size", "large"}, output,
                {"--size large", "WIDTHxHEIGHT"});
}

TEST_F(Cli, ViewOffscreenWithoutOutput) {
  const Outcome outcome = run({"view", kCornellBox.string(), "--offscreen"});
  EXPECT_EQ(outcome.status, 2) << outcome;
  EXPECT_NE(outcome.err.find("--output"), std::string::npos) << outcome;
}

TEST_F(Cli, ViewOutputUnderARegularFile) {
  const fs::path output = writeFile("somefile", "not a folder\n") / "view.png";
  expectRefused({"view", kCornellBox.string(), "--offscreen", "-o", output.string()}, output,
                {output.string(), "not a folder"}, /*outputCanExist=*/false);
}

// The interactive window needs an X display; the frame off screen does not.
TEST_F(Cli, ViewWindowWithoutADisplay) {
  // Whatever display the test was started on: the refusal is what is tested.
  unsetenv("DISPLAY");
  const Outcome outcome = run({"view", kCornellBox.string()});
  EXPECT_TRUE(outcome.exited && outcome.status == 2) << outcome;
  EXPECT_NE(outcome.err.find("DISPLAY"), std::string::npos) << outcome;
  EXPECT_NE(outcome.err.find("--offscreen"), std::string::npos) << outcome;
}

// The camera is checked once the scene is loaded, before anything needs a display.
class CliView : public Cli {
protected:
  void expectViewRefused(std::vector<std::string> camera, const std::vector<std::string>& expected) const {
    const fs::path output = file("view.png");
    std::vector<std::string> args{"view", kCornellBox.string(), "--offscreen", "-o", output.string()};
    args.insert(args.end(), camera.begin(), camera.end());
    args.insert(args.end(), kTinyField.begin(), kTinyField.end());
    expectRefused(args, output, expected);
  }
};

TEST_F(CliView, FieldOfView190) { expectViewRefused({"--fov", "190"}, {"--fov 190", "(0, 180)"}); }

TEST_F(CliView, FieldOfViewZero) { expectViewRefused({"--fov", "0"}, {"--fov 0", "(0, 180)"}); }

TEST_F(CliView, EyeEqualsTarget) {
  expectViewRefused({"--eye", "278,273,-800", "--at", "278,273,-800"}, {"--at 278", "must differ", "(eye 278"});
}

TEST_F(CliView, UpParallelToView) {
  expectViewRefused({"--eye", "278,273,-800", "--at", "278,273,0", "--up", "0,0,2"}, {"--up 0", "parallel"});
}

TEST_F(CliView, EyeNotAVector) { expectViewRefused({"--eye", "1,2"}, {"--eye 1,2", "three numbers"}); }

TEST_F(CliView, EyeNotFinite) { expectViewRefused({"--eye", "1,inf,2"}, {"--eye 1,inf,2", "finite"}); }

// ------------------------------------------------------------------ vlf inspect

class CliInspect : public Cli {
protected:
  void SetUp() override {
    Cli::SetUp();
    if (IsSkipped() || HasFatalFailure()) return;
    field_ = file("field.vdb");
    const Outcome built = run(build(kCornellBox, field_, kTinyField));
    ASSERT_TRUE(built.exited && built.status == 0) << built;
  }
  std::vector<std::string> inspect(const fs::path& field, const fs::path& scene, const fs::path& output,
                                   std::vector<std::string> what = {"--energy"}) const {
    std::vector<std::string> args{"inspect", field.string(), "--scene", scene.string(), "-o", output.string()};
    args.insert(args.end(), what.begin(), what.end());
    return args;
  }
  fs::path field_; // built by SetUp
};

TEST_F(CliInspect, MissingFieldFile) {
  const fs::path missing = file("no-such-field.vdb"), output = file("energy.csv");
  expectRefused(inspect(missing, kCornellBox, output), output, {missing.string(), "no such file"});
}

TEST_F(CliInspect, FieldFileThatIsNotVdb) {
  const fs::path notVdb = writeFile("notes.vdb", "these are not the voxels you are looking for\n");
  const fs::path output = file("energy.csv");
  expectRefused(inspect(notVdb, kCornellBox, output), output, {notVdb.string(), "not a VDB file"});
}

TEST_F(CliInspect, TruncatedFieldFile) {
  const std::string bytes = readBytes(field_);
  const fs::path truncated = writeFile("truncated.vdb", bytes.substr(0, bytes.size() / 2));
  const fs::path output = file("energy.csv");
  expectRefused(inspect(truncated, kCornellBox, output), output, {truncated.string()});
}

TEST_F(CliInspect, FieldOfAnotherScene) {
  writeFile("scene.mtl", "newmtl light\nKd 0.5 0.5 0.5\nKe 1 1 1\n");
  const fs::path other = writeFile("scene.obj", kTriangleObj);
  const fs::path output = file("energy.csv");
  expectRefused(inspect(field_, other, output), output, {field_.string(), "another scene"});
}

TEST_F(CliInspect, NothingToInspect) {
  const fs::path output = file("energy.csv");
  expectRefused(inspect(field_, kCornellBox, output, {}), output, {"nothing to inspect"});
}

TEST_F(CliInspect, WrongOutputKind) {
  const fs::path output = file("energy.vti");
  expectRefused(inspect(field_, kCornellBox, output), output, {"-o " + output.string(), ".png or .csv"});
}

TEST_F(CliInspect, DirectionOutOfRange) {
  const fs::path output = file("slice.vti");
  expectRefused(inspect(field_, kCornellBox, output, {"--direction", "99999"}), output,
                {"--direction 99999", "the field has 12 directions"});
}

TEST_F(CliInspect, ZeroDirection) {
  const fs::path output = file("slice.vti");
  expectRefused(inspect(field_, kCornellBox, output, {"--direction-near", "0,0,0"}), output,
                {"--direction-near 0,0,0", "not a direction"});
}

TEST_F(CliInspect, ProbeNotAVector) {
  const fs::path output = file("probe.vtp");
  expectRefused(inspect(field_, kCornellBox, output, {"--probe", "1,2,x"}), output, {"--probe 1,2,x", "'x'"});
}

TEST_F(CliInspect, ExclusiveDiagnostics) {
  const fs::path output = file("energy.csv");
  expectRefused(inspect(field_, kCornellBox, output, {"--energy", "--direction", "0"}), output, {"--energy", "--direction"});
}

// ------------------------------------------------------------------ signals

// SIGTERM while the field is being built: vlf dies by it (its handler removes
// the temporaries, then re-raises it), and neither the field nor a temporary
// of it is left; a
// field that was there keeps its bytes. The signal is sent at a point the
// child is held at, not after a time: during the build, its standard error
// is a full pipe, so that its first progress line (tracing the subfields,
// before anything is saved) blocks it.
class CliInterrupt : public Cli {
protected:
  void expectInterruptedCleanly(const Outcome& outcome) const {
    EXPECT_TRUE(!outcome.exited && outcome.signal == SIGTERM) << outcome;
  }
  Outcome buildHeldAtItsFirstMessage(const fs::path& output) const {
    FullPipe errors;
    return run(build(kCornellBox, output, {"--quality", "draft"}), Interrupt{blockedWritingToStderr, errors.write});
  }
};

TEST_F(CliInterrupt, SigtermDuringBuildLeavesNoField) {
  const fs::path output = file("FIELD.vdb");
  expectInterruptedCleanly(buildHeldAtItsFirstMessage(output));
  EXPECT_FALSE(fs::exists(output));
  EXPECT_TRUE(temporariesOf(output).empty());
}

TEST_F(CliInterrupt, SigtermDuringBuildKeepsExistingField) {
  const fs::path output = file("FIELD.vdb");
  const std::string previous = "the field of an earlier build\n";
  writeBytes(output, previous);
  expectInterruptedCleanly(buildHeldAtItsFirstMessage(output));
  EXPECT_EQ(readBytes(output), previous);
  EXPECT_TRUE(temporariesOf(output).empty());
}

TEST_F(CliInterrupt, SigtermWhileWritingRemovesTemporary) {
  // The child is held at its first progress line (nothing saved yet) while
  // its field's temporary (AtomicFile's first name, ".FIELD.vdb.tmp-PID-0")
  // is made a FIFO; released, it opens that and writes into it until the
  // pipe is full, where it stays: SIGTERM comes once its bytes are there.
  // The signal handler, not a destructor, has to remove the temporary.
  const fs::path output = file("FIELD.vdb");
  const std::string previous = "the field of an earlier build\n";
  writeBytes(output, previous);
  FullPipe errors;
  int temporary = -1;
  const auto writingTheTemporary = [&](pid_t pid) {
    if (temporary < 0) {
      if (!blockedWritingToStderr(pid)) return false;
      const fs::path fifo = file(".FIELD.vdb.tmp-" + std::to_string(pid) + "-0");
      if (mkfifo(fifo.c_str(), 0600) != 0) throw std::runtime_error("mkfifo " + fifo.string() + " failed");
      temporary = open(fifo.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
      errors.drainFiller();
    }
    char byte;
    return read(temporary, &byte, 1) == 1;
  };
  const Outcome outcome = run(build(kCornellBox, output, {"--quality", "draft", "--no-compress"}),
                              Interrupt{writingTheTemporary, errors.write});
  ASSERT_GE(temporary, 0) << outcome;
  close(temporary);
  expectInterruptedCleanly(outcome);
  EXPECT_TRUE(temporariesOf(output).empty());
  EXPECT_EQ(readBytes(output), previous);
}

// ---------------------------------------------------------------- reference

class CliReference : public Cli {
protected:
  std::vector<std::string> reference(const fs::path& exr, const std::map<std::string, std::string>& options = {}) const {
    std::map<std::string, std::string> all{{"--eye", "278,273,-800"}, {"--at", "278,273,0"}, {"--size", "8x8"},
                                           {"-o", exr.string()}, {"--spp", "4"}, {"--threads", "1"}};
    for (const auto& [option, value] : options) all[option] = value;
    std::vector<std::string> args{"reference", kCornellBox.string()};
    for (const auto& [option, value] : all)
      if (!value.empty()) args.insert(args.end(), {option, value});
    return args;
  }
};

TEST_F(CliReference, WritesTheImageAndItsVarianceBesideIt) {
  const fs::path exr = file("truth.exr"), report = file("truth.json");
  const Outcome outcome = run(reference(exr, {{"--report", report.string()}}));
  ASSERT_TRUE(outcome.exited && outcome.status == 0) << outcome;
  EXPECT_TRUE(fs::exists(exr));
  EXPECT_TRUE(fs::exists(file("truth.variance.exr")));
  const std::string json = readBytes(report);
  EXPECT_NE(json.find("\"samples_per_pixel\": 4"), std::string::npos) << json;
  EXPECT_NE(json.find("\"rays\""), std::string::npos) << json;
}

TEST_F(CliReference, OneSampleCannotEstimateTheVariance) {
  const fs::path exr = file("truth.exr");
  expectRefused(reference(exr, {{"--spp", "1"}}), exr, {"--spp 1", "variance"});
}

// The core names minBounces; the command names its flag.
TEST_F(CliReference, NoBounceBeforeRussianRoulette) {
  const fs::path exr = file("truth.exr");
  expectRefused(reference(exr, {{"--min-bounces", "0"}}), exr, {"--min-bounces 0: must be at least 1"});
}

TEST_F(CliReference, ABadCameraFileNamesTheFileAndTheFlag) {
  const fs::path exr = file("truth.exr"), camera = file("camera.json");
  std::ofstream(camera) << R"({"eye": [278, 273, 0], "at": [278, 273, 0], "up": [0, 1, 0], "fov": 40})";
  expectRefused(reference(exr, {{"--camera", camera.string()}, {"--eye", ""}, {"--at", ""}}), exr,
                {"--camera " + camera.string() + ": --at 278,273,0: the target must differ"});
}

TEST_F(CliReference, VarianceOverTheImage) {
  const fs::path exr = file("truth.exr");
  expectRefused(reference(exr, {{"--variance", exr.string()}}), exr, {"--variance", "the output image itself"});
}

TEST_F(CliReference, FieldOptionsDoNotApply) {
  // The path tracer has no object modes: the option is unknown to it.
  const fs::path exr = file("truth.exr");
  expectRefused(reference(exr, {{"--object", "sphere"}, {"--object-shading", "full"}}), exr, {"--object-shading"});
}

TEST_F(CliReference, BadCamera) {
  const fs::path exr = file("truth.exr");
  expectRefused(reference(exr, {{"--fov", "0"}}), exr, {"--fov 0", "(0, 180)"});
}

// -------------------------------------------------------------------- bench

TEST_F(Cli, BenchSizeTooSmall) {
  const fs::path folder = file("bench");
  const Outcome outcome = run({"bench", "--quick", "--size", "4", "--output-dir", folder.string()});
  EXPECT_TRUE(outcome.exited && outcome.status == 2) << outcome;
  EXPECT_NE(outcome.err.find("--size 4"), std::string::npos) << outcome;
  EXPECT_FALSE(fs::exists(folder / "bench.json"));
}

TEST_F(Cli, BenchReferenceTooShort) {
  const fs::path folder = file("bench");
  const Outcome outcome =
      run({"bench", "--quick", "--reference-spp", "8", "--output-dir", folder.string()});
  EXPECT_TRUE(outcome.exited && outcome.status == 2) << outcome;
  EXPECT_NE(outcome.err.find("--reference-spp 8"), std::string::npos) << outcome;
  EXPECT_FALSE(fs::exists(folder / "bench.json"));
}

} // namespace
