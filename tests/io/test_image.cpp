#include "io/image.h"

#include "folder_for_tests.h"
#include "util/error.h"

#include <gtest/gtest.h>
#include <png.h>

#include <cmath>
#include <fstream>
#include <limits>
#include <numbers>
#include <string>

namespace fs = std::filesystem;

namespace {

using ImageTest = TestWithFolder;

// Values that half floats cannot hold exactly, to tell float from half files.
vlf::Image gradient(int width, int height) {
  vlf::Image image(width, height);
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x)
      image.at(x, y) = glm::vec3(0.1f + 0.37f * x, 1.0f / (3.0f + y), float(std::numbers::pi) * (x + 1) * (y + 2));
  return image;
}

void expectInputErrorNaming(const fs::path& path) {
  try {
    vlf::readExr(path);
    ADD_FAILURE() << "no InputError for " << path;
  } catch (const vlf::InputError& error) {
    EXPECT_NE(std::string(error.what()).find(path.string()), std::string::npos) << error.what();
  }
}

struct Rgb8 {
  png_uint_32 width = 0, height = 0;
  std::vector<unsigned char> pixels;
};

Rgb8 readPng(const fs::path& path) {
  png_image png{};
  png.version = PNG_IMAGE_VERSION;
  EXPECT_TRUE(png_image_begin_read_from_file(&png, path.c_str())) << png.message;
  Rgb8 result;
  result.width = png.width;
  result.height = png.height;
  png.format = PNG_FORMAT_RGB;
  result.pixels.resize(PNG_IMAGE_SIZE(png));
  EXPECT_TRUE(png_image_finish_read(&png, nullptr, result.pixels.data(), 0, nullptr)) << png.message;
  return result;
}

TEST_F(ImageTest, FloatExrRoundTripIsExact) {
  const vlf::Image image = gradient(7, 5);
  const fs::path path = folder / "float.exr";
  vlf::writeExr(image, path);
  const vlf::Image back = vlf::readExr(path);
  ASSERT_EQ(back.width, 7);
  ASSERT_EQ(back.height, 5);
  EXPECT_EQ(back.pixels, image.pixels);
}

TEST_F(ImageTest, HalfExrRoundTripIsWithinHalfPrecision) {
  const vlf::Image image = gradient(6, 4);
  const fs::path path = folder / "half.exr";
  vlf::writeExr(image, path, true);
  const vlf::Image back = vlf::readExr(path);
  ASSERT_EQ(back.pixels.size(), image.pixels.size());
  bool anyRounded = false;
  for (std::size_t i = 0; i < image.pixels.size(); ++i)
    for (int c = 0; c < 3; ++c) {
      const float original = image.pixels[i][c], stored = back.pixels[i][c];
      EXPECT_NEAR(stored, original, std::abs(original) * 0x1p-11f) << "pixel " << i << " channel " << c;
      anyRounded = anyRounded || stored != original;
    }
  EXPECT_TRUE(anyRounded) << "the file kept full float precision";
}

TEST_F(ImageTest, RowZeroIsTheTopInExrAndPng) {
  vlf::Image image(4, 3);
  for (int x = 0; x < 4; ++x) image.at(x, 0) = glm::vec3(1.0f);
  vlf::writeExr(image, folder / "top.exr");
  const vlf::Image back = vlf::readExr(folder / "top.exr");
  EXPECT_EQ(back.at(2, 0), glm::vec3(1.0f));
  EXPECT_EQ(back.at(2, 2), glm::vec3(0.0f));

  vlf::writePng(image, folder / "top.png");
  const Rgb8 png = readPng(folder / "top.png");
  ASSERT_EQ(png.pixels.size(), 4u * 3u * 3u);
  EXPECT_EQ(png.pixels[0], 255); // first row in the file
  EXPECT_EQ(png.pixels[2 * 4 * 3], 0);
}

TEST_F(ImageTest, ReadingAMissingFileNamesIt) { expectInputErrorNaming(folder / "missing.exr"); }

TEST_F(ImageTest, ReadingATextFileNamesIt) {
  const fs::path path = folder / "notes.exr";
  std::ofstream(path) << "this is not an image\n";
  expectInputErrorNaming(path);
}

TEST_F(ImageTest, ReadingATruncatedExrNamesIt) {
  const fs::path path = folder / "cut.exr";
  vlf::writeExr(gradient(64, 64), path);
  fs::resize_file(path, fs::file_size(path) / 2);
  expectInputErrorNaming(path);
}

TEST_F(ImageTest, ReadingAnExrCutInsideTheHeaderNamesIt) {
  const fs::path path = folder / "header.exr";
  vlf::writeExr(gradient(8, 8), path);
  fs::resize_file(path, 40);
  expectInputErrorNaming(path);
}

TEST_F(ImageTest, PngStoresSrgbOfExposedRadiance) {
  vlf::Image image(2, 1);
  image.at(0, 0) = glm::vec3(0.5f, 0.0f, 2.0f);
  image.at(1, 0) = glm::vec3(0.25f, -1.0f, std::numeric_limits<float>::quiet_NaN());
  const fs::path path = folder / "out.png";
  vlf::writePng(image, path);
  const Rgb8 png = readPng(path);
  ASSERT_EQ(png.width, 2u);
  ASSERT_EQ(png.height, 1u);
  EXPECT_EQ(png.pixels[0], 188);
  EXPECT_EQ(png.pixels[1], 0);
  EXPECT_EQ(png.pixels[2], 255);
  EXPECT_EQ(png.pixels[4], 0);
  EXPECT_EQ(png.pixels[5], 0);

  vlf::writePng(image, path, 1.0); // one stop brighter: 0.25 shows as 0.5
  EXPECT_EQ(readPng(path).pixels[3], 188);
}

TEST_F(ImageTest, PngIntoAMissingFolderIsAnInputError) {
  EXPECT_THROW(vlf::writePng(vlf::Image(1, 1), folder / "missing" / "out.png"), vlf::InputError);
  EXPECT_THROW(vlf::writeExr(vlf::Image(1, 1), folder / "missing" / "out.exr"), vlf::InputError);
}

TEST(ToSrgb8, MatchesTheSrgbTransferFunction) {
  const auto expected = [](double v) {
    const double s = v <= 0.0031308 ? 12.92 * v : 1.055 * std::pow(v, 1.0 / 2.4) - 0.055;
    return int(std::lround(s * 255.0));
  };
  for (float v : {0.0f, 0.0031308f, 0.5f, 1.0f}) EXPECT_EQ(vlf::toSrgb8(v, 0.0), expected(v)) << v;
  EXPECT_EQ(vlf::toSrgb8(0.0031308f, 0.0), 10);
  EXPECT_EQ(vlf::toSrgb8(0.5f, 0.0), 188);
  EXPECT_EQ(vlf::toSrgb8(1.0f, 0.0), 255);
  EXPECT_EQ(vlf::toSrgb8(7.0f, 0.0), 255);
  EXPECT_EQ(vlf::toSrgb8(std::numeric_limits<float>::infinity(), 0.0), 255);
  EXPECT_EQ(vlf::toSrgb8(-0.5f, 0.0), 0);
  EXPECT_EQ(vlf::toSrgb8(1.0f, -1.0), 188);
}

} // namespace
