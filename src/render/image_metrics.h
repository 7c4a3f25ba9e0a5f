#pragma once
// How far an image is from a reference, two ways, because they measure
// different things (issue #8):
//   - blockError: the means of 8x8 blocks compared. Averaging a block removes
//     most Monte Carlo noise, so this measures bias.
//   - relativeRmse: per pixel, what a viewer sees: noise and bias together.
// Both in linear radiance, per channel.
#include "io/image.h"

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

// Per-pixel relative RMSE: sqrt(mean over pixels and channels of
// (x - r)^2 / (r^2 + floor^2)), floor = floorFraction * the reference's mean,
// so that black and near-black pixels do not dominate. When the reference is
// itself an estimate with known per-pixel variance v (pathTrace's), v is
// subtracted from each squared difference, since E[(x - r)^2] = (x - mu)^2 + v:
// the result then estimates the error against the exact image, not against a
// noisy one. Clamped at zero when the subtraction overshoots.
double relativeRmse(const Image& reference, const Image& image, const Image* referenceVariance = nullptr,
                    double floorFraction = 0.05);

// Mean of the image's channel values: a scene's brightness in one number.
double meanValue(const Image& image);
// Whether every channel of every pixel is a finite number.
bool allFinite(const Image& image);

} // namespace vlf
