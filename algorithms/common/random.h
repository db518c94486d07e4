// Portable, seeded random streams (DESIGN.md, Determinism): PCG32 (O'Neill's pcg32, XSH-RR)
// seeded through SplitMix64, and the few distributions posebench needs, written here because
// standard-library distributions differ between library versions.
//
// A scenario has one seed; each consumer takes a named stream (Stream(seed, "depth_noise")), so
// adding a new consumer never changes the numbers an existing one draws.
#pragma once

#include <cmath>
#include <cstdint>
#include <string_view>

namespace posebench::common {

/// SplitMix64 step: a good 64-bit mixer for seeding.
constexpr std::uint64_t SplitMix64(std::uint64_t* state) {
  std::uint64_t z = (*state += 0x9e3779b97f4a7c15ULL);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

/// FNV-1a over a name, to derive a stream id.
constexpr std::uint64_t HashName(std::string_view name) {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (char c : name) {
    h ^= static_cast<unsigned char>(c);
    h *= 0x100000001b3ULL;
  }
  return h;
}

class Random {
 public:
  explicit Random(std::uint64_t seed, std::uint64_t stream = 0) { Seed(seed, stream); }
  /// The stream called name of a scenario seed.
  static Random Stream(std::uint64_t seed, std::string_view name) {
    return Random(seed, HashName(name));
  }

  void Seed(std::uint64_t seed, std::uint64_t stream) {
    std::uint64_t s = seed ^ (stream * 0xd1342543de82ef95ULL);
    inc_ = (SplitMix64(&s) << 1u) | 1u;
    state_ = 0;
    NextU32();
    state_ += SplitMix64(&s);
    NextU32();
    has_spare_ = false;
  }

  std::uint32_t NextU32() {
    const std::uint64_t old = state_;
    state_ = old * 6364136223846793005ULL + inc_;
    const auto xorshifted = static_cast<std::uint32_t>(((old >> 18u) ^ old) >> 27u);
    const auto rot = static_cast<std::uint32_t>(old >> 59u);
    return (xorshifted >> rot) | (xorshifted << ((~rot + 1u) & 31u));
  }

  /// Uniform in [0, 1) with 53 random bits.
  double Uniform() {
    const std::uint64_t hi = NextU32() >> 5;  // 27 bits
    const std::uint64_t lo = NextU32() >> 6;  // 26 bits
    return static_cast<double>((hi << 26) | lo) * (1.0 / 9007199254740992.0);
  }
  double Uniform(double lo, double hi) { return lo + (hi - lo) * Uniform(); }
  /// Uniform integer in [0, n), n > 0, without modulo bias (Lemire).
  std::uint32_t UniformInt(std::uint32_t n) {
    std::uint64_t m = static_cast<std::uint64_t>(NextU32()) * n;
    auto l = static_cast<std::uint32_t>(m);
    if (l < n) {
      const std::uint32_t t = (~n + 1u) % n;
      while (l < t) {
        m = static_cast<std::uint64_t>(NextU32()) * n;
        l = static_cast<std::uint32_t>(m);
      }
    }
    return static_cast<std::uint32_t>(m >> 32);
  }
  /// Standard normal by the Marsaglia polar method.
  double Normal() {
    if (has_spare_) {
      has_spare_ = false;
      return spare_;
    }
    double u, v, s;
    do {
      u = 2.0 * Uniform() - 1.0;
      v = 2.0 * Uniform() - 1.0;
      s = u * u + v * v;
    } while (s >= 1.0 || s == 0.0);
    const double f = std::sqrt(-2.0 * std::log(s) / s);
    spare_ = v * f;
    has_spare_ = true;
    return u * f;
  }
  double Normal(double mean, double sigma) { return mean + sigma * Normal(); }

 private:
  std::uint64_t state_ = 0;
  std::uint64_t inc_ = 1;
  double spare_ = 0.0;
  bool has_spare_ = false;
};

}  // namespace posebench::common
