// Colour-camera exposure and noise on a rendered BGR8 image.
//
// Per channel value V (sRGB-encoded, 0..255):
//  1. exposure: decode to linear intensity, multiply by exposure_gain, re-encode (clipping at
//     255, as an over-exposed sensor does);
//  2. noise, output-referred (as a camera's processed 8-bit image shows it, not raw sensor
//     counts): V' = V + N(0, sigma^2), sigma^2 = read_noise_sigma^2 + shot_noise_scale * V,
//     both in 8-bit units, independent per channel and pixel;
//  3. rounding to the nearest integer and clipping to 0..255.
// Output-referred noise keeps the parameters readable ("2 grey levels of noise in the darks")
// and avoids the 13x gain that sRGB's curve would give raw-domain noise in the blacks.
//
// All randomness comes from the caller's common::Random stream (64 bits per frame seed a
// SplitMix64 sequence, see sim/sensors/fast_normal.h) in a fixed order (row-major, B, G, R):
// the same stream state and image give byte-identical output.
#pragma once

#include <string>

#include <opencv2/core.hpp>

#include "algorithms/common/random.h"

namespace posebench::sim {

struct RgbNoiseOptions {
  bool enabled = true;            ///< false: the image is left untouched
  double exposure_gain = 1.0;     ///< multiplies linear intensity (2 = one stop brighter)
  double read_noise_sigma = 1.5;  ///< signal-independent noise, 8-bit units
  double shot_noise_scale = 0.04; ///< signal-dependent variance per grey level (8-bit units)

  bool IsValid(std::string* error) const;
};

/// Applies exposure and noise in place; bgr must be CV_8UC3 (asserted). Allocates nothing.
void ApplyRgbNoise(const RgbNoiseOptions& options, common::Random* rng, cv::Mat* bgr);

/// The noise standard deviation (8-bit units) the model adds to a value that is v after
/// exposure.
double RgbNoiseSigma(const RgbNoiseOptions& options, double v);

}  // namespace posebench::sim
