// sRGB transfer functions (IEC 61966-2-1), the one definition used by mesh I/O and the renderer.
// Values are in [0, 1]; inputs outside are not clamped.
#pragma once

#include <cmath>
#include <cstdint>

namespace posebench::sim {

/// sRGB-encoded value -> linear light.
inline float SrgbToLinear(float c) {
  return c <= 0.04045f ? c / 12.92f : std::pow((c + 0.055f) / 1.055f, 2.4f);
}

/// Linear light -> sRGB-encoded value.
inline float LinearToSrgb(float l) {
  return l <= 0.0031308f ? 12.92f * l : 1.055f * std::pow(l, 1.0f / 2.4f) - 0.055f;
}

/// Linear light -> the nearest 8-bit sRGB code (clamped to 0..255).
inline std::uint8_t LinearToSrgbCode(float l) {
  const float c = LinearToSrgb(std::fmin(std::fmax(l, 0.0f), 1.0f));
  return static_cast<std::uint8_t>(std::lround(255.0f * c));
}

}  // namespace posebench::sim
