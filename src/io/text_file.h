#pragma once
// Small text outputs (JSON reports, CSV tables), written atomically.
#include <filesystem>
#include <string_view>

namespace vlf {

void writeTextFile(const std::filesystem::path& path, std::string_view content);

} // namespace vlf
