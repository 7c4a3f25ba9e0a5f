#include "render/image_metrics.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

namespace vlf {

namespace {

void checkSameSize(const Image& a, const Image& b) {
  if (a.width != b.width || a.height != b.height)
    throw std::invalid_argument("images of different sizes: " + std::to_string(a.width) + "x" +
                                std::to_string(a.height) + " and " + std::to_string(b.width) + "x" +
                                std::to_string(b.height));
}

// Pixels per block: blockSize^2 but in the last column and row.
std::vector<int> blockCounts(const Image& image, int blockSize, int columns) {
  std::vector<int> counts(std::size_t(columns) * ((image.height + blockSize - 1) / blockSize), 0);
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) ++counts[std::size_t(y / blockSize) * columns + x / blockSize];
  return counts;
}

std::vector<glm::dvec3> blockMeans(const Image& image, int blockSize, int columns, int rows) {
  std::vector<glm::dvec3> sums(std::size_t(columns) * rows, glm::dvec3(0.0));
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x)
      sums[std::size_t(y / blockSize) * columns + x / blockSize] += glm::dvec3(image.at(x, y));
  const std::vector<int> counts = blockCounts(image, blockSize, columns);
  for (std::size_t b = 0; b < sums.size(); ++b) sums[b] /= double(counts[b]);
  return sums;
}

} // namespace

BlockError blockError(const Image& reference, const Image& image, int blockSize, double floorFraction) {
  checkSameSize(reference, image);
  const int columns = (image.width + blockSize - 1) / blockSize, rows = (image.height + blockSize - 1) / blockSize;
  const std::vector<glm::dvec3> m0 = blockMeans(reference, blockSize, columns, rows),
                                m = blockMeans(image, blockSize, columns, rows);
  double total = 0.0, error = 0.0;
  for (const glm::dvec3& b : m0) total += b.x + b.y + b.z;
  const double floor = floorFraction * total / (3.0 * double(m0.size()));
  BlockError result;
  for (std::size_t b = 0; b < m0.size(); ++b)
    for (int c = 0; c < 3; ++c) {
      const double d = std::abs(m[b][c] - m0[b][c]);
      error += d;
      const double relative = d / std::max(m0[b][c], floor);
      if (!(relative <= result.maxBlockError)) { // a NaN is the worst block
        result.maxBlockError = relative;
        result.worstX = int(b % columns) * blockSize;
        result.worstY = int(b / columns) * blockSize;
      }
    }
  result.relativeMeanError =
      total > 0.0 ? error / total : (error > 0.0 ? std::numeric_limits<double>::infinity() : 0.0);
  return result;
}

double blockNoise(const Image& reference, const Image& variance, int blockSize) {
  checkSameSize(reference, variance);
  const int columns = (reference.width + blockSize - 1) / blockSize, rows = (reference.height + blockSize - 1) / blockSize;
  const std::vector<glm::dvec3> m0 = blockMeans(reference, blockSize, columns, rows),
                                v = blockMeans(variance, blockSize, columns, rows);
  const std::vector<int> counts = blockCounts(reference, blockSize, columns);
  double noise = 0.0, total = 0.0;
  for (std::size_t b = 0; b < m0.size(); ++b)
    for (int c = 0; c < 3; ++c) {
      noise += std::sqrt(v[b][c] / counts[b]); // a block mean's variance: the pixels' mean over their count
      total += m0[b][c];
    }
  return total > 0.0 ? noise / total : std::numeric_limits<double>::infinity();
}

DeltaError deltaError(const Image& referenceWith, const Image& referenceWithout, const Image& varianceWith,
                      const Image& varianceWithout, const Image& with, const Image& without, int blockSize) {
  for (const Image* other : {&referenceWithout, &varianceWith, &varianceWithout, &with, &without})
    checkSameSize(referenceWith, *other);
  const int columns = (with.width + blockSize - 1) / blockSize, rows = (with.height + blockSize - 1) / blockSize;
  const auto rw = blockMeans(referenceWith, blockSize, columns, rows), ro = blockMeans(referenceWithout, blockSize, columns, rows);
  const auto w = blockMeans(with, blockSize, columns, rows), o = blockMeans(without, blockSize, columns, rows);
  // The variance of a block mean is the pixels' mean variance over their count.
  const auto vw = blockMeans(varianceWith, blockSize, columns, rows), vo = blockMeans(varianceWithout, blockSize, columns, rows);
  const std::vector<int> counts = blockCounts(with, blockSize, columns);
  double error = 0.0, change = 0.0, noise = 0.0, brightness = 0.0;
  for (std::size_t b = 0; b < rw.size(); ++b)
    for (int c = 0; c < 3; ++c) {
      const double variance = (vw[b][c] + vo[b][c]) / counts[b];
      const double referenceDelta = rw[b][c] - ro[b][c], delta = w[b][c] - o[b][c];
      const double d = delta - referenceDelta;
      error += std::sqrt(std::max(0.0, d * d - variance));
      change += std::sqrt(std::max(0.0, referenceDelta * referenceDelta - variance));
      noise += std::sqrt(variance);
      brightness += ro[b][c];
    }
  DeltaError result;
  const double inf = std::numeric_limits<double>::infinity();
  result.relativeError = change > 0.0 ? error / change : (error > 0.0 ? inf : 0.0);
  result.noiseFloor = change > 0.0 ? noise / change : inf;
  result.referenceChange = brightness > 0.0 ? change / brightness : 0.0;
  return result;
}

double relativeRmse(const Image& reference, const Image& image, const Image* referenceVariance, double floorFraction,
                    const std::vector<bool>* mask) {
  checkSameSize(reference, image);
  if (referenceVariance) checkSameSize(reference, *referenceVariance);
  if (mask && mask->size() != image.pixels.size())
    throw std::invalid_argument("relativeRmse: a mask of " + std::to_string(mask->size()) + " entries for " +
                                std::to_string(image.pixels.size()) + " pixels");
  const double floor = floorFraction * meanValue(reference);
  double sum = 0.0;
  std::size_t count = 0;
  for (std::size_t i = 0; i < image.pixels.size(); ++i) {
    if (mask && !(*mask)[i]) continue;
    ++count;
    for (int c = 0; c < 3; ++c) {
      const double r = reference.pixels[i][c], d = double(image.pixels[i][c]) - r;
      double squared = d * d;
      if (referenceVariance) squared -= referenceVariance->pixels[i][c];
      const double scale = r * r + floor * floor;
      if (scale > 0.0) sum += squared / scale;
    }
  }
  return count == 0 ? 0.0 : std::sqrt(std::max(0.0, sum / (3.0 * double(count))));
}

double meanValue(const Image& image) {
  double sum = 0.0;
  for (const glm::vec3& p : image.pixels) sum += double(p.x) + p.y + p.z;
  return image.pixels.empty() ? 0.0 : sum / (3.0 * double(image.pixels.size()));
}

bool allFinite(const Image& image) {
  return std::all_of(image.pixels.begin(), image.pixels.end(), [](const glm::vec3& p) {
    return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z);
  });
}

} // namespace vlf
