#include "io/image.h"

#include "io/atomic_file.h"
#include "util/error.h"

#include <OpenEXR/ImfChannelList.h>
#include <OpenEXR/ImfFrameBuffer.h>
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfInputFile.h>
#include <OpenEXR/ImfOutputFile.h>
#include <OpenEXR/ImfTestFile.h>
#include <Imath/half.h>
#include <png.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <exception>
#include <stdexcept>
#include <string>
#include <vector>

namespace vlf {

namespace {

static_assert(sizeof(glm::vec3) == 3 * sizeof(float), "Image pixels are read and written as interleaved floats");

constexpr std::array<const char*, 3> channelNames{"R", "G", "B"};

// R, G, B slices of interleaved pixels, the first at the top-left corner of
// `dataWindow` (EXR rows, like ours, run top to bottom).
template <typename Channel>
Imf::FrameBuffer rgbSlices(Imf::PixelType type, Channel* firstPixel, const Imath::Box2i& dataWindow) {
  Imf::FrameBuffer frameBuffer;
  const std::size_t width = std::size_t(dataWindow.max.x - dataWindow.min.x + 1);
  const std::size_t pixelSize = channelNames.size() * sizeof(Channel);
  for (std::size_t channel = 0; channel < channelNames.size(); ++channel)
    frameBuffer.insert(channelNames[channel],
                       Imf::Slice::Make(type, firstPixel + channel, dataWindow, pixelSize, pixelSize * width));
  return frameBuffer;
}

void checkNotEmpty(const Image& image, const std::filesystem::path& path) {
  if (image.width <= 0 || image.height <= 0 || image.pixels.size() != std::size_t(image.width) * image.height)
    throw std::invalid_argument("cannot write " + path.string() + ": the image is empty or inconsistent");
}

} // namespace

void writeExr(const Image& image, const std::filesystem::path& path, bool halfFloat) {
  checkNotEmpty(image, path);
  AtomicFile file(path);
  try {
    Imf::Header header(image.width, image.height);
    header.compression() = Imf::ZIP_COMPRESSION;
    const Imf::PixelType type = halfFloat ? Imf::HALF : Imf::FLOAT;
    for (const char* name : channelNames) header.channels().insert(name, Imf::Channel(type));
    Imf::OutputFile output(file.temporary().c_str(), header);
    // OpenEXR does not convert pixel types when writing: halves need their own buffer.
    std::vector<half> halves;
    if (halfFloat) {
      halves.reserve(image.pixels.size() * 3);
      for (const glm::vec3& pixel : image.pixels)
        for (int channel = 0; channel < 3; ++channel) halves.emplace_back(pixel[channel]);
      output.setFrameBuffer(rgbSlices(type, halves.data(), header.dataWindow()));
    } else {
      // OpenEXR only reads the frame buffer when writing; the cast is for its API.
      output.setFrameBuffer(rgbSlices(type, const_cast<float*>(&image.pixels[0].x), header.dataWindow()));
    }
    output.writePixels(image.height);
  } catch (const std::exception& error) {
    throw InputError("cannot write " + path.string() + ": " + error.what());
  }
  file.commit();
}

Image readExr(const std::filesystem::path& path) {
  const auto fail = [&](const std::string& problem) {
    return InputError("cannot read " + path.string() + ": " + problem);
  };
  std::error_code error;
  if (!std::filesystem::exists(path, error)) throw fail("the file does not exist");
  if (!std::filesystem::is_regular_file(path, error)) throw fail("it is not a regular file");
  if (!Imf::isOpenExrFile(path.c_str())) throw fail("it is not an OpenEXR file");
  try {
    Imf::InputFile input(path.c_str());
    for (const char* name : channelNames)
      if (!input.header().channels().findChannel(name)) throw fail(std::string("it has no ") + name + " channel");
    if (!input.isComplete()) throw fail("it is incomplete (truncated?)");
    const Imath::Box2i dataWindow = input.header().dataWindow();
    Image image(dataWindow.max.x - dataWindow.min.x + 1, dataWindow.max.y - dataWindow.min.y + 1);
    input.setFrameBuffer(rgbSlices(Imf::FLOAT, &image.pixels[0].x, dataWindow));
    input.readPixels(dataWindow.min.y, dataWindow.max.y);
    return image;
  } catch (const InputError&) {
    throw;
  } catch (const std::exception& exrError) {
    throw fail(exrError.what());
  }
}

unsigned char toSrgb8(float linear, double exposureEV) {
  const double scaled = double(linear) * std::exp2(exposureEV);
  if (!(scaled > 0.0)) return 0; // also NaN
  const double value = std::min(scaled, 1.0);
  const double encoded = value <= 0.0031308 ? 12.92 * value : 1.055 * std::pow(value, 1.0 / 2.4) - 0.055;
  return static_cast<unsigned char>(std::lround(encoded * 255.0));
}

void writePng(const Image& image, const std::filesystem::path& path, double exposureEV) {
  checkNotEmpty(image, path);
  AtomicFile file(path);
  std::vector<unsigned char> rgb;
  rgb.reserve(image.pixels.size() * 3);
  for (const glm::vec3& pixel : image.pixels)
    for (int channel = 0; channel < 3; ++channel) rgb.push_back(toSrgb8(pixel[channel], exposureEV));

  png_image png{};
  png.version = PNG_IMAGE_VERSION;
  png.width = png_uint_32(image.width);
  png.height = png_uint_32(image.height);
  png.format = PNG_FORMAT_RGB;
  if (!png_image_write_to_file(&png, file.temporary().c_str(), 0, rgb.data(), 0, nullptr))
    throw InputError("cannot write " + path.string() + ": " + png.message);
  file.commit();
}

} // namespace vlf
