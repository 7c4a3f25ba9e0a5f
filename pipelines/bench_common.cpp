#include "bench_common.h"

#include "commands.h"
#include "io/atomic_file.h"
#include "io/text_file.h"
#include "util/error.h"

#include <malloc.h>

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <iomanip>
#include <iterator>
#include <sstream>
#include <thread>

namespace vlf::cli {

namespace fs = std::filesystem;
using nlohmann::json;

std::string percent(double value) {
  std::ostringstream s;
  s << std::fixed << std::setprecision(value < 0.1 ? 2 : 1) << 100.0 * value << "%";
  return s.str();
}

std::pair<int, int> benchImageSize(const std::string& size) {
  const auto [width, height] = parseSize(size);
  if (std::min(width, height) < 16 || std::max(width, height) > 4096)
    throw InputError("--size " + size + ": each side must be 16..4096 pixels");
  return {width, height};
}

RenderOptions quietRenderOptions(RenderOptions render) {
  render.quiet = true;
  render.validate();
  return render;
}

void checkBenchOutputs(const std::string& output, const std::string& markdown, std::initializer_list<const char*> names) {
  if (!markdown.empty()) {
    checkWritable(markdown);
    createOutputFolder("--markdown", fs::path(markdown).parent_path() / "bench");
  }
  createOutputFolder("--output-dir", output);
  for (const char* name : names) checkWritable(fs::path(output) / name);
}

// The peak resident memory of the process is reset before each build
// (/proc/self/clear_refs, "5"), so each point reports its own peak; the heap's
// free pages go back to the system first, or the last build's would count.
void resetPeakMemory() {
  malloc_trim(0);
  std::ofstream("/proc/self/clear_refs") << "5";
}
std::uint64_t peakMemoryBytes() {
  std::ifstream status("/proc/self/status");
  for (std::string line; std::getline(status, line);)
    if (line.rfind("VmHWM:", 0) == 0) return std::stoull(line.substr(6)) * 1024;
  return 0;
}

namespace {
std::string firstLineWith(const std::string& file, const std::string& key) {
  std::ifstream in(file);
  for (std::string line; std::getline(in, line);)
    if (line.rfind(key, 0) == 0) {
      std::string value = line.substr(line.find_first_of(":=") + 1);
      value.erase(0, value.find_first_not_of(" \t\""));
      value.erase(value.find_last_not_of(" \t\"") + 1);
      return value;
    }
  return "unknown";
}

// "24683612 kB" -> "23.5 GiB"
std::string memoryText(const std::string& meminfo) {
  std::ostringstream s;
  s << std::fixed << std::setprecision(1) << std::atof(meminfo.c_str()) / 1048576.0 << " GiB";
  return s.str();
}

} // namespace

json machine() {
  return {{"cpu", firstLineWith("/proc/cpuinfo", "model name")},
          {"cores", std::thread::hardware_concurrency()},
          {"memory", memoryText(firstLineWith("/proc/meminfo", "MemTotal"))},
          {"os", firstLineWith("/etc/os-release", "PRETTY_NAME")},
          {"compiler", std::string("g++ ") + __VERSION__}};
}

// Replaces the text between the markers in `file`, or appends it with them.
void replaceSection(const fs::path& file, const std::string& name, const std::string& text) {
  const std::string begin = "<!-- vlf bench " + name + ": begin (written by vlf bench, do not edit) -->";
  const std::string end = "<!-- vlf bench " + name + ": end -->";
  std::string content;
  if (fs::exists(file)) {
    std::ifstream in(file);
    content.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }
  const std::string section = begin + "\n" + text + end + "\n";
  const std::size_t a = content.find(begin), b = content.find(end);
  if (a != std::string::npos && b != std::string::npos && b > a)
    content.replace(a, b + end.size() + 1 - a, section);
  else
    content += (content.empty() || content.back() == '\n' ? "\n" : "\n\n") + section;
  writeTextFile(file, content);
}

} // namespace vlf::cli
