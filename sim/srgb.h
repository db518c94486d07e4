// sRGB transfer functions (IEC 61966-2-1), the one definition used by mesh I/O, the renderer and
// the RGB sensor model. Values are in [0, 1]; inputs outside are not clamped.
#pragma once

#include <cmath>
#include <cstdint>

namespace posebench::sim {

/// sRGB-encoded value -> linear light (float or double).
template <typename T>
T SrgbToLinear(T c) {
  return c <= T(0.04045) ? c / T(12.92) : std::pow((c + T(0.055)) / T(1.055), T(2.4));
}

/// Linear light -> sRGB-encoded value (float or double).
template <typename T>
T LinearToSrgb(T l) {
  return l <= T(0.0031308) ? T(12.92) * l : T(1.055) * std::pow(l, T(1) / T(2.4)) - T(0.055);
}

/// Linear light -> the nearest 8-bit sRGB code (clamped to 0..255).
inline std::uint8_t LinearToSrgbCode(float l) {
  const float c = LinearToSrgb(std::fmin(std::fmax(l, 0.0f), 1.0f));
  return static_cast<std::uint8_t>(std::lround(255.0f * c));
}

}  // namespace posebench::sim
