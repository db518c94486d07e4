#include "sim/sensors/rgb_noise.h"

#include <algorithm>
#include <array>
#include <cassert>
#include <cmath>
#include <cstdint>

#include "sim/sensors/fast_normal.h"
#include "sim/srgb.h"

namespace posebench::sim {

bool RgbNoiseOptions::IsValid(std::string* error) const {
  auto fail = [&](const std::string& m) {
    if (error) *error = "rgb noise: " + m;
    return false;
  };
  if (!(exposure_gain > 0.0)) return fail("exposure_gain must be > 0");
  if (!(read_noise_sigma >= 0.0)) return fail("read_noise_sigma must be >= 0");
  if (!(shot_noise_scale >= 0.0)) return fail("shot_noise_scale must be >= 0");
  return true;
}

double RgbNoiseSigma(const RgbNoiseOptions& o, double v) {
  return std::sqrt(o.read_noise_sigma * o.read_noise_sigma + o.shot_noise_scale * v);
}

void ApplyRgbNoise(const RgbNoiseOptions& options, common::Random* rng, cv::Mat* bgr) {
  if (!options.enabled) return;
  assert(bgr && bgr->type() == CV_8UC3);
  assert(rng);
  // 256-entry tables: the exposed value and its noise sigma per input value (a few pow calls
  // per frame, not per pixel).
  std::array<float, 256> mean{}, sigma{};
  for (int i = 0; i < 256; ++i) {
    const double lin = SrgbToLinear(i / 255.0) * options.exposure_gain;
    const double v = 255.0 * LinearToSrgb(std::min(1.0, lin));
    mean[i] = static_cast<float>(v);
    sigma[i] = static_cast<float>(RgbNoiseSigma(options, v));
  }
  const FastNormalTable& normal = FastNormalTable::Get();
  FrameBits bits_source(rng);
  const int n = bgr->cols * bgr->channels();
  auto noisy = [&](std::uint8_t value, std::uint64_t bits) {
    const float x = mean[value] + sigma[value] * normal(static_cast<std::uint32_t>(bits));
    return static_cast<std::uint8_t>(std::clamp(RoundToInt(x), 0, 255));
  };
  for (int y = 0; y < bgr->rows; ++y) {
    std::uint8_t* p = bgr->ptr<std::uint8_t>(y);
    int i = 0;
    // One 64-bit draw feeds five channel values (12 bits each).
    for (; i + 4 < n; i += 5) {
      const std::uint64_t bits = bits_source.Next();
      p[i] = noisy(p[i], bits);
      p[i + 1] = noisy(p[i + 1], bits >> 12);
      p[i + 2] = noisy(p[i + 2], bits >> 24);
      p[i + 3] = noisy(p[i + 3], bits >> 36);
      p[i + 4] = noisy(p[i + 4], bits >> 48);
    }
    for (; i < n; ++i) p[i] = noisy(p[i], bits_source.Next());
  }
}

}  // namespace posebench::sim
