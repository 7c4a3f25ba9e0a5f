#include "huge_pages.h"

#include <unistd.h>

#include <cstdlib>
#include <fstream>
#include <string>

namespace vlf::cli {

void reexecWithHugePages(char** argv) {
  constexpr const char* tunable = "glibc.malloc.hugetlb=1";
  const char* tunables = std::getenv("GLIBC_TUNABLES");
  const std::string current = tunables ? tunables : "";
  if (current.find("glibc.malloc.hugetlb") != std::string::npos) return;
  std::string mode;
  std::getline(std::ifstream("/sys/kernel/mm/transparent_hugepage/enabled"), mode);
  if (mode.find("[madvise]") == std::string::npos) return;
  const std::string value = current.empty() ? tunable : current + ":" + tunable;
  if (setenv("GLIBC_TUNABLES", value.c_str(), 1) != 0) return;
  execv("/proc/self/exe", argv);
  // exec failed: go on as we are, without the tunable in the environment of children.
  if (tunables) setenv("GLIBC_TUNABLES", current.c_str(), 1);
  else unsetenv("GLIBC_TUNABLES");
}

} // namespace vlf::cli
