#pragma once
// What the field-file fuzz target and its seed test share.
//
// The scene the inputs are loaded against: a floor and an emitting ceiling
// above it, built in code. tests/fuzz/field_seed/scene.obj is the same scene
// as an OBJ (only numbers that tinyobjloader reads exactly, so that the hashes
// agree: it reads 0.75 one ulp off). The seed fields in corpus/field_file/ are
// built from that OBJ by make_field_seeds.sh, and test_fuzz_seeds checks that
// they still load against this scene.
//
// resealed(): a field file carries a checksum of all its bytes, checked
// before OpenVDB decodes anything, so nearly every mutation of a seed would
// stop there. The target therefore also loads each input with its checksum
// recomputed, which takes the mutations on to the decoding: what a file made
// on purpose, or written by a faulty vlf, would reach. This repeats
// field_file.cpp's checksum (which is private to it); test_fuzz_seeds checks
// that it reproduces the seeds' checksums, so that the two cannot drift apart
// unnoticed.
#include "geometry/scene.h"

#include <bit>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <optional>
#include <string>
#include <string_view>

namespace vlf::fuzz {

inline Scene fieldFuzzScene() {
  Scene s;
  s.positions = {{1, 0, 0}, {0, 0, 0}, {0, 0, 1}, {1, 0, 1},   // floor, front +y
                 {0, 1, 0}, {1, 1, 0}, {1, 1, 1}, {0, 1, 1}};  // ceiling, front -y
  s.triangles = {{0, 1, 2}, {0, 2, 3}, {4, 5, 6}, {4, 6, 7}};
  s.triangleMaterial = {0, 0, 1, 1};
  s.materials = {{"floor", glm::dvec3(0.5), glm::dvec3(0.0)}, {"light", glm::dvec3(0.25), glm::dvec3(1.0, 0.5, 0.25)}};
  return s;
}

// Where the 16 hex digits of the file checksum are: after OpenVDB's entry
// header [u32 length]["vlf_file_checksum"][u32 length]["string"][u32 16],
// within the first MiB, as field_file.cpp looks for them.
inline std::optional<std::size_t> checksumDigitsAt(std::string_view file) {
  constexpr std::size_t kHead = std::size_t(1) << 20, kDigits = 16;
  std::string entry;
  const auto word = [&](std::uint32_t w) { entry.append(reinterpret_cast<const char*>(&w), 4); };
  word(17);
  entry += "vlf_file_checksum";
  word(6);
  entry += "string";
  word(kDigits);
  const std::string_view head = file.substr(0, kHead);
  const std::size_t at = head.find(entry);
  if (at == std::string_view::npos || at + entry.size() + kDigits > head.size()) return std::nullopt;
  return at + entry.size();
}

// The checksum of `file` with its digits read as '0's: 8-byte little-endian
// words, the bytes after the last whole word one by one, then the length.
inline std::string fileChecksum(std::string file, std::size_t digitsAt) {
  std::memset(file.data() + digitsAt, '0', 16);
  std::uint64_t state = 0xcbf29ce484222325ull;
  const auto add = [&](std::uint64_t w) { state = (std::rotl(state, 27) ^ w) * 0x9e3779b97f4a7c15ull; };
  std::size_t at = 0;
  for (; at + 8 <= file.size(); at += 8) {
    std::uint64_t w;
    std::memcpy(&w, file.data() + at, 8);
    add(w);
  }
  for (; at < file.size(); ++at) add(static_cast<unsigned char>(file[at]));
  add(file.size());
  char digits[17];
  std::snprintf(digits, sizeof digits, "%016llx", static_cast<unsigned long long>(state));
  return std::string(digits, 16);
}

// `file` with its checksum made right; nullopt when it has no checksum entry.
inline std::optional<std::string> resealed(std::string_view file) {
  const std::optional<std::size_t> at = checksumDigitsAt(file);
  if (!at) return std::nullopt;
  std::string sealed(file);
  sealed.replace(*at, 16, fileChecksum(sealed, *at));
  return sealed;
}

} // namespace vlf::fuzz
