#pragma once
// The source tree as the CLI tests compare it before and after a command:
// every file and folder of VLF_SOURCE_DIR (the ignored ones too, such as
// out/) with its size and modification time, but for .git and build trees
// (folders with a CMakeCache.txt, and VLF_BUILD_DIR), which builds and tests
// write to. Works from a tarball without .git as well.
#include <gtest/gtest.h>

#include <filesystem>
#include <map>
#include <string>

namespace vlf::test {

inline std::map<std::string, std::string> sourceListing() {
  namespace fs = std::filesystem;
  const fs::path source = VLF_SOURCE_DIR, build = VLF_BUILD_DIR;
  std::map<std::string, std::string> listing;
  for (fs::recursive_directory_iterator it(source), end; it != end; ++it) {
    const fs::path& path = it->path();
    if (it->is_directory() &&
        (path.filename() == ".git" || fs::exists(path / "CMakeCache.txt") || fs::equivalent(path, build))) {
      it.disable_recursion_pending();
      continue;
    }
    const auto time = fs::last_write_time(path).time_since_epoch().count();
    listing[fs::relative(path, source).string()] =
        (it->is_regular_file() ? std::to_string(it->file_size()) : "folder") + " " + std::to_string(time);
  }
  return listing;
}

// Fails the test for each file written, changed or removed since `before`.
inline void expectSourceUnchanged(const std::map<std::string, std::string>& before) {
  const std::filesystem::path source = VLF_SOURCE_DIR;
  const std::map<std::string, std::string> after = sourceListing();
  for (const auto& [path, entry] : after) {
    const auto was = before.find(path);
    if (was == before.end()) ADD_FAILURE() << "written into the source tree: " << (source / path);
    else EXPECT_EQ(entry, was->second) << "changed in the source tree: " << (source / path);
  }
  for (const auto& [path, entry] : before)
    EXPECT_TRUE(after.contains(path)) << "removed from the source tree: " << (source / path);
}

} // namespace vlf::test
