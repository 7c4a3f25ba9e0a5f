#pragma once
// What vlf bench's sweeps share: the machine they ran on, each build's own
// peak memory, and their section of a Markdown file.
#include "render/renderer.h"
#include "util/seconds.h"

#include <nlohmann/json.hpp>

#include <initializer_list>
#include <utility>

#include <cstdint>
#include <filesystem>
#include <string>

namespace vlf::cli {

// "3.02%" (two decimals below 10%, one from there on).
std::string percent(double value);

// --size (N or WIDTHxHEIGHT, each side 16..4096) and the render options of a
// sweep's views, made quiet; InputError naming the option otherwise.
std::pair<int, int> benchImageSize(const std::string& size);
RenderOptions quietRenderOptions(RenderOptions render);

// The sweep's outputs: the folder made, each of `names` in it writable, and,
// with --markdown, that file and the bench/ folder of its plots beside it.
void checkBenchOutputs(const std::string& output, const std::string& markdown, std::initializer_list<const char*> names);

// CPU, cores, memory, OS and compiler.
nlohmann::json machine();

// The peak resident memory of the process is reset before each build
// (/proc/self/clear_refs, "5"), so each point reports its own peak.
void resetPeakMemory();
std::uint64_t peakMemoryBytes();

// Replaces the text between the markers of section `name` in `file`, or
// appends it with them.
void replaceSection(const std::filesystem::path& file, const std::string& name, const std::string& text);

} // namespace vlf::cli
