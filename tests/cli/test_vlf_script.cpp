// The ./vlf script's stamps, on a copy of it at the top of a small CMake
// project of its own (a bin/vlf that prints a word from a header): the first
// run configures and builds; a run with nothing changed neither builds nor
// asks dpkg anything; a changed, added or removed source file builds again;
// a changed package list asks dpkg again.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include <unistd.h>

namespace {

namespace fs = std::filesystem;

std::string readText(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void writeText(const fs::path& path, const std::string& text) { std::ofstream(path, std::ios::binary) << text; }

class VlfScript : public ::testing::Test {
protected:
  void SetUp() override {
    // The tree, and beside it (not in it: that would be a change) the test's own files.
    work_ = fs::temp_directory_path() / ("vlf-script-" + std::to_string(getpid()));
    tree_ = work_ / "tree";
    fs::remove_all(work_);
    fs::create_directories(tree_ / "src");
    fs::create_directories(work_ / "fake");
    fs::copy_file(VLF_SCRIPT, tree_ / "vlf");
    writeText(tree_ / "CMakeLists.txt",
              "cmake_minimum_required(VERSION 3.20)\nproject(probe C)\n"
              "file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/*.c)\n"
              "add_executable(vlf ${sources})\n"
              "set_target_properties(vlf PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)\n");
    writeText(tree_ / "src" / "main.c", "#include \"word.h\"\n#include <stdio.h>\nint main(void) { puts(WORD); return 0; }\n");
    writeText(tree_ / "src" / "word.h", "#define WORD \"one\"\n");
    // dpkg-query, counted: each call adds a line to dpkg.log.
    writeText(work_ / "fake" / "dpkg-query",
              "#!/bin/sh\necho \"$@\" >>" + (work_ / "dpkg.log").string() + "\nexec /usr/bin/dpkg-query \"$@\"\n");
    fs::permissions(work_ / "fake" / "dpkg-query", fs::perms::owner_all);
  }
  void TearDown() override {
    if (!HasFailure()) fs::remove_all(work_);
  }

  // ./vlf word from outside the tree; its standard output (the build's progress, then the word).
  std::string run() const {
    const std::string command = "cd / && env -u VLF_BUILD_DIR PATH=" + (work_ / "fake").string() + ":$PATH " +
                                (tree_ / "vlf").string() + " word > " + (work_ / "out.txt").string() + " 2>&1";
    EXPECT_EQ(std::system(command.c_str()), 0) << readText(work_ / "out.txt");
    return readText(work_ / "out.txt");
  }
  std::size_t dpkgCalls() const {
    const std::string log = readText(work_ / "dpkg.log");
    return std::size_t(std::count(log.begin(), log.end(), '\n'));
  }

  fs::path work_, tree_;
};

TEST_F(VlfScript, BuildsOnlyWhenASourceChanged) {
  EXPECT_NE(run().find("one"), std::string::npos);
  EXPECT_TRUE(fs::exists(tree_ / "build" / "bin" / "vlf"));
  const std::size_t asked = dpkgCalls();
  EXPECT_GT(asked, 10u) << "the first run checks every package";

  EXPECT_EQ(run(), "one\n") << "nothing changed: no build, not even a check";
  EXPECT_EQ(dpkgCalls(), asked) << "the package stamp holds";

  writeText(tree_ / "src" / "word.h", "#define WORD \"two\"\n");
  const std::string edited = run();
  EXPECT_NE(edited.find("Building C object"), std::string::npos) << edited;
  EXPECT_NE(edited.find("two"), std::string::npos) << edited;
  EXPECT_EQ(run(), "two\n");

  writeText(tree_ / "src" / "extra.c", "int extra(void) { return 1; }\n");
  const std::string added = run();
  EXPECT_NE(added.find("extra.c"), std::string::npos) << added;
  EXPECT_EQ(run(), "two\n");

  fs::remove(tree_ / "src" / "extra.c");
  const std::string removed = run();
  EXPECT_NE(removed.find("Linking C executable"), std::string::npos) << removed;
  EXPECT_EQ(run(), "two\n");

  writeText(tree_ / "CMakeLists.txt", readText(tree_ / "CMakeLists.txt") + "add_compile_definitions(UNUSED=1)\n");
  const std::string configured = run();
  EXPECT_NE(configured.find("Building C object"), std::string::npos) << configured;
  EXPECT_EQ(dpkgCalls(), asked) << "sources changed, packages did not";
}

TEST_F(VlfScript, ChecksThePackagesAgainWhenTheListChanges) {
  run();
  const std::size_t asked = dpkgCalls();
  run();
  EXPECT_EQ(dpkgCalls(), asked);
  std::string script = readText(tree_ / "vlf");
  const std::size_t list = script.find("packages=(");
  ASSERT_NE(list, std::string::npos);
  script.insert(list + std::string("packages=(").size(), "bash ");
  writeText(tree_ / "vlf", script);
  EXPECT_NE(run().find("one"), std::string::npos);
  EXPECT_EQ(dpkgCalls(), 2 * asked + 1) << "every package again, and the new one";
}

} // namespace
