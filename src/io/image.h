#pragma once
// Linear RGB images: OpenEXR for radiance, PNG (exposure + sRGB) for people.
#include <glm/glm.hpp>

#include <filesystem>
#include <vector>

namespace vlf {

struct Image {
  int width = 0, height = 0;
  std::vector<glm::vec3> pixels; // row-major, row 0 is the top of the view
  Image() = default;
  Image(int w, int h) : width(w), height(h), pixels(std::size_t(w) * std::size_t(h), glm::vec3(0.0f)) {}
  glm::vec3& at(int x, int y) { return pixels[std::size_t(y) * width + x]; }
  const glm::vec3& at(int x, int y) const { return pixels[std::size_t(y) * width + x]; }
};

// Both writers go through AtomicFile: the target appears complete or not at all.
void writeExr(const Image& image, const std::filesystem::path& path, bool halfFloat = false);
Image readExr(const std::filesystem::path& path); // InputError naming the file on failure
// Radiance times 2^exposure, then the sRGB transfer curve, clipped to [0, 1], 8 bits.
void writePng(const Image& image, const std::filesystem::path& path, double exposureEV = 0.0);
// The 8-bit sRGB value writePng stores for one linear channel value.
unsigned char toSrgb8(float linear, double exposureEV);

} // namespace vlf
