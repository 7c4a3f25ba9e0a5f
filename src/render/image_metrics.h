#pragma once
// How far an image is from a reference, two ways, because they measure
// different things (issue #8):
//   - blockError: the means of 8x8 blocks compared. Averaging a block removes
//     most Monte Carlo noise, so this measures bias.
//   - relativeRmse: per pixel, what a viewer sees: noise and bias together.
// Both in linear radiance, per channel.
#include "io/image.h"

#include <vector>

namespace vlf {

struct BlockError {
  double relativeMeanError = 0.0; // sum |m - m0| / sum m0 over blocks and channels
  // max |m - m0| / max(m0, floorFraction * mean block value): dark blocks
  // count relative to a fraction of the image's mean, not to their own tiny value.
  double maxBlockError = 0.0;
  int worstX = 0, worstY = 0; // the worst block's top-left pixel
};
// Both images of one size (std::invalid_argument otherwise).
BlockError blockError(const Image& reference, const Image& image, int blockSize = 8, double floorFraction = 0.05);
// The scale of what a path-traced reference's own noise adds to blockError's
// mean: sum over blocks and channels of the block mean's standard deviation
// (from the reference's per-pixel variance), over the sum of the block
// means. A mean block error not well above it is within the noise.
double blockNoise(const Image& reference, const Image& variance, int blockSize = 8);

// Per-pixel relative RMSE: sqrt(mean over pixels and channels of
// (x - r)^2 / (r^2 + floor^2)), floor = floorFraction * the reference's mean,
// so that black and near-black pixels do not dominate. When the reference is
// itself an estimate with known per-pixel variance v (pathTrace's), v is
// subtracted from each squared difference, since E[(x - r)^2] = (x - mu)^2 + v:
// the result then estimates the error against the exact image, not against a
// noisy one. Clamped at zero when the subtraction overshoots. With a mask
// (one entry per pixel), the mean is over the pixels it holds (a region such
// as a penumbra); the floor is still the whole reference's mean, so a region's
// figure is comparable to the whole image's. Zero for an empty mask.
double relativeRmse(const Image& reference, const Image& image, const Image* referenceVariance = nullptr,
                    double floorFraction = 0.05, const std::vector<bool>* mask = nullptr);

// What a dynamic object changes, against the reference's change (issue #12):
// per 8x8 block and channel, Delta = mean(with the object) - mean(without),
//     error = sum |Delta - Delta_ref| / sum |Delta_ref|.
// An effect that is 1% of the image can be 50% wrong; this measures that.
// The reference's own noise would inflate both sums, so each block's
// variance of Delta_ref (the two variance images over the block's pixels,
// squared block size) is taken out of each squared term before the square
// root, as relativeRmse does per pixel: the result estimates the error
// against the exact change. `noiseFloor` is what the reference's noise alone
// would show: sum sigma / sum |Delta_ref|.
struct DeltaError {
  double relativeError = 0.0;
  double noiseFloor = 0.0;
  double referenceChange = 0.0; // sum |Delta_ref| / sum of the reference's block means: the change's size
};
DeltaError deltaError(const Image& referenceWith, const Image& referenceWithout, const Image& varianceWith,
                      const Image& varianceWithout, const Image& with, const Image& without, int blockSize = 8);

// Mean of the image's channel values: a scene's brightness in one number.
double meanValue(const Image& image);
// Whether every channel of every pixel is a finite number.
bool allFinite(const Image& image);

} // namespace vlf
