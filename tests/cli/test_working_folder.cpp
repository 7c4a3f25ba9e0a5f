// The commands as a user runs them: through the ./vlf script (VLF_SCRIPT),
// from a folder of their own, with relative paths. Inputs are found there,
// outputs written there and nowhere else, and the source tree is left as it
// was (source_listing.h).
#include "source_listing.h"
#include "util/child_process.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include <unistd.h>

namespace {

namespace fs = std::filesystem;

const fs::path kScript = VLF_SCRIPT, kSource = VLF_SOURCE_DIR, kBuild = VLF_BUILD_DIR;

std::string readText(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// Every file under `folder`, relative to it.
std::set<std::string> filesIn(const fs::path& folder) {
  std::set<std::string> files;
  for (const fs::directory_entry& entry : fs::recursive_directory_iterator(folder))
    if (entry.is_regular_file()) files.insert(fs::relative(entry.path(), folder).string());
  return files;
}

struct Outcome {
  int status = -1; // exit status; -1 when killed
  std::string out, err;
};

std::ostream& operator<<(std::ostream& s, const Outcome& o) {
  return s << "exit status " << o.status << "; stderr:\n" << o.err << "stdout:\n" << o.out;
}

class WorkingFolder : public ::testing::Test {
protected:
  void SetUp() override {
    const auto* test = ::testing::UnitTest::GetInstance()->current_test_info();
    folder_ = fs::temp_directory_path() / ("vlf-folder-" + std::to_string(getpid()) + "-" + test->name());
    fs::remove_all(folder_);
    fs::create_directories(folder_ / "scenes");
    for (const char* name : {"cornell-box.obj", "cornell-box.mtl"})
      fs::copy_file(kSource / "data" / "scenes" / name, folder_ / "scenes" / name);
    before_ = vlf::test::sourceListing();
  }
  void TearDown() override {
    vlf::test::expectSourceUnchanged(before_);
    fs::remove_all(folder_);
  }

  // ./vlf ARGS run from the test's folder; output captured in files outside it.
  Outcome run(const std::vector<std::string>& args) const {
    const fs::path out = fs::path(folder_.string() + ".stdout"), err = fs::path(folder_.string() + ".stderr");
    std::vector<std::string> argv{kScript.string()}, environment{"VLF_BUILD_DIR=" + kBuild.string()};
    argv.insert(argv.end(), args.begin(), args.end());
    for (char** v = environ; *v; ++v)
      if (!std::string_view(*v).starts_with("VLF_BUILD_DIR=")) environment.push_back(*v);
    const vlf::ChildExit exit = vlf::runChild(
        argv, {.in = "/dev/null", .out = out, .err = err, .environment = environment, .workingFolder = folder_});
    Outcome outcome;
    outcome.status = exit.exited ? exit.status : -1;
    outcome.out = readText(out);
    outcome.err = readText(err);
    fs::remove(out);
    fs::remove(err);
    return outcome;
  }

  // The files the test's folder must hold: the scene and `outputs`.
  void expectFiles(std::set<std::string> outputs) const {
    outputs.insert({"scenes/cornell-box.obj", "scenes/cornell-box.mtl"});
    EXPECT_EQ(filesIn(folder_), outputs);
  }

  // vlf build of a field that takes a fraction of a second.
  Outcome buildTinyField(const std::string& output, std::vector<std::string> more = {}) const {
    std::vector<std::string> args{"build", "scenes/cornell-box.obj", "-o", output};
    args.insert(args.end(), kTinyField.begin(), kTinyField.end());
    args.insert(args.end(), more.begin(), more.end());
    return run(args);
  }

  static inline const std::vector<std::string> kTinyField{"--directions", "12", "--resolution", "8",
                                                          "--element-size", "200", "--threads", "1"};
  fs::path folder_;
  std::map<std::string, std::string> before_;
};

TEST_F(WorkingFolder, BuildReadsAndWritesHere) {
  const Outcome outcome = buildTinyField("field.vdb", {"--report", "build.json"});
  ASSERT_EQ(outcome.status, 0) << outcome;
  EXPECT_NE(outcome.out.find("wrote field.vdb"), std::string::npos) << outcome;
  expectFiles({"field.vdb", "build.json"});
  const nlohmann::json report = nlohmann::json::parse(readText(folder_ / "build.json"));
  const nlohmann::json units = report.value("units", nlohmann::json::object());
  EXPECT_EQ(units.value("length", "").rfind("scene units", 0), 0u) << units;
  EXPECT_TRUE(units.contains("power")) << units;
}

TEST_F(WorkingFolder, RenderWithTheDefaultCamera) {
  ASSERT_EQ(buildTinyField("field.vdb").status, 0);
  const Outcome outcome = run({"render", "scenes/cornell-box.obj", "--field", "field.vdb", "--size", "24x16", "-o",
                               "view.exr", "--png", "view.png", "--report", "render.json"});
  ASSERT_EQ(outcome.status, 0) << outcome;
  expectFiles({"field.vdb", "view.exr", "view.png", "render.json"});
  const nlohmann::json report = nlohmann::json::parse(readText(folder_ / "render.json"));
  // The box framed from in front of its open side, along +z (render/framing.h).
  const nlohmann::json& camera = report.at("camera");
  EXPECT_NEAR(camera["eye"][2].get<double>(), -800.0, 60.0) << camera;
  EXPECT_NEAR(camera["at"][0].get<double>(), 278.0, 1.0) << camera;
  EXPECT_TRUE(report.value("units", nlohmann::json::object()).contains("radiance")) << report;
}

TEST_F(WorkingFolder, RenderFromACameraFile) {
  ASSERT_EQ(buildTinyField("field.vdb").status, 0);
  std::ofstream(folder_ / "camera.json") << R"({"eye": [100, 300, -500], "at": [278, 273, 280], "fov": 55})";
  const Outcome outcome = run({"render", "scenes/cornell-box.obj", "--field", "field.vdb", "--size", "16",
                               "--camera", "camera.json", "--up", "0,1,0.1", "-o", "view.exr", "--report", "render.json"});
  ASSERT_EQ(outcome.status, 0) << outcome;
  expectFiles({"field.vdb", "camera.json", "view.exr", "render.json"});
  const nlohmann::json camera = nlohmann::json::parse(readText(folder_ / "render.json"))["camera"];
  EXPECT_EQ(camera["eye"], nlohmann::json::parse("[100, 300, -500]")) << camera;
  EXPECT_EQ(camera["fov"], 55.0) << camera;
  EXPECT_EQ(camera["up"], nlohmann::json::parse("[0, 1, 0.1]")) << "the option over the file's default";
}

TEST_F(WorkingFolder, BadCameraFileNamesItself) {
  std::ofstream(folder_ / "camera.json") << R"({"eye": [100, 300], "at": [278, 273, 280]})";
  const Outcome outcome = run({"render", "scenes/cornell-box.obj", "--size", "16", "--camera", "camera.json", "-o",
                               "view.exr"});
  EXPECT_EQ(outcome.status, 2) << outcome;
  EXPECT_NE(outcome.err.find("--camera camera.json eye"), std::string::npos) << outcome;
  expectFiles({"camera.json"});
}

TEST_F(WorkingFolder, DemoWritesOutHere) {
  std::vector<std::string> args{"demo", "--size", "16"};
  args.insert(args.end(), kTinyField.begin(), kTinyField.end());
  const Outcome outcome = run(args);
  ASSERT_EQ(outcome.status, 0) << outcome;
  expectFiles({"out/demo.exr", "out/demo.png"});
}

TEST_F(WorkingFolder, InspectReadsAndWritesHere) {
  ASSERT_EQ(buildTinyField("field.vdb").status, 0);
  const Outcome energy = run({"inspect", "field.vdb", "--scene", "scenes/cornell-box.obj", "--energy", "-o", "energy.csv"});
  ASSERT_EQ(energy.status, 0) << energy;
  const Outcome slice =
      run({"inspect", "field.vdb", "--scene", "scenes/cornell-box.obj", "--direction", "0", "-o", "slice.vti"});
  ASSERT_EQ(slice.status, 0) << slice;
  expectFiles({"field.vdb", "energy.csv", "slice.vti"});
}

TEST_F(WorkingFolder, BenchWritesNothingUnlessTold) {
  // Without -o it refuses at once, writing nothing (the bench_quick test runs it with -o).
  const Outcome outcome = run({"bench", "--quick"});
  EXPECT_EQ(outcome.status, 2) << outcome;
  EXPECT_NE(outcome.err.find("--output-dir"), std::string::npos) << outcome;
  expectFiles({});
}

TEST_F(WorkingFolder, PythonScriptGetsItsArguments) {
  std::ofstream(folder_ / "args.py") << "import sys\nprint('script got', sys.argv[1:])\n";
  const Outcome outcome = run({"python", "args.py", "--help", "-o", "x"});
  ASSERT_EQ(outcome.status, 0) << outcome;
  EXPECT_NE(outcome.out.find("script got ['--help', '-o', 'x']"), std::string::npos) << outcome;
  expectFiles({"args.py"});
}

#if VLF_WITH_PARAVIEW
// A script found in the caller's folder, its arguments its own, the plugin
// loaded; outputs where it writes them (the caller's folder).
TEST_F(WorkingFolder, ParaViewScriptsRunHereWithThePlugin) {
  std::ofstream(folder_ / "plugin.py") << "import sys\nfrom paraview import simple\n"
                                          "open(sys.argv[1], 'w').write(str(hasattr(simple, 'VLFFieldReader')))\n";
  for (const std::string program : {"pvpython", "pvbatch"}) {
    const Outcome outcome = run({program, "plugin.py", program + ".txt"});
    ASSERT_EQ(outcome.status, 0) << outcome;
    EXPECT_EQ(readText(folder_ / (program + ".txt")), "True") << program;
  }
  expectFiles({"plugin.py", "pvpython.txt", "pvbatch.txt"});
}

TEST_F(WorkingFolder, ParaViewCommandsNameWhatIsMissing) {
  const std::vector<std::pair<std::vector<std::string>, std::string>> cases = {
      {{"pvpython", "missing.py"}, "missing.py: no such script"},
      {{"pvbatch"}, "pvbatch: expected a script"},
      {{"paraview", "missing.vdb"}, "missing.vdb: no such file"}};
  for (const auto& [args, message] : cases) {
    const Outcome outcome = run(args);
    EXPECT_EQ(outcome.status, 2) << outcome;
    EXPECT_NE(outcome.err.find(message), std::string::npos) << outcome;
  }
  expectFiles({});
}
#endif

TEST_F(WorkingFolder, HelpListsEverySubcommandAsVlf) {
  const Outcome outcome = run({"--help"});
  ASSERT_EQ(outcome.status, 0) << outcome;
  EXPECT_EQ(outcome.out.find("build/bin"), std::string::npos) << outcome;
  EXPECT_NE(outcome.out.find("Usage: vlf "), std::string::npos) << outcome;
  for (const char* sub : {"build", "demo", "render", "view", "inspect", "python", "paraview", "pvpython", "pvbatch",
                          "reference", "bench", "test", "fuzz"})
    EXPECT_NE(outcome.out.find("\n  " + std::string(sub) + " "), std::string::npos) << sub << "\n" << outcome;
  // One --size syntax wherever there is a size.
  for (const char* sub : {"demo", "render", "view", "reference", "bench"}) {
    const Outcome help = run({sub, "--help"});
    EXPECT_EQ(help.status, 0) << help;
    EXPECT_NE(help.out.find("N (square) or WIDTHxHEIGHT"), std::string::npos) << sub << "\n" << help;
    EXPECT_NE(help.out.find("Usage: vlf " + std::string(sub)), std::string::npos) << sub << "\n" << help;
  }
  expectFiles({});
}

} // namespace
