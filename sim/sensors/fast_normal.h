// A tabulated standard normal for per-pixel sensor noise.
//
// common::Random::Normal (Marsaglia polar) costs a log, a sqrt and a rejection loop per pair,
// about 20 ns: several milliseconds for the 300k to 900k draws a 640x480 frame needs. This
// table maps 12 random bits to one of 4096 equiprobable normal quantiles (the inverse CDF at
// the cell centres, by Acklam's rational approximation), rescaled so that the table's variance
// is exactly 1. The tails are cut at +-3.7 sigma, which is irrelevant for sensor noise, and the
// values are fixed arithmetic, so draws are as deterministic as the bits fed in.
#pragma once

#include <array>
#include <cstdint>

#include "algorithms/common/random.h"

namespace posebench::sim {

class FastNormalTable {
 public:
  static constexpr int kBits = 12;
  static constexpr int kSize = 1 << kBits;

  /// The process-wide table (built once, read-only afterwards).
  static const FastNormalTable& Get();

  /// A standard normal from the low kBits of bits.
  float operator()(std::uint32_t bits) const { return table_[bits & (kSize - 1)]; }

 private:
  FastNormalTable();
  std::array<float, kSize> table_{};
};

/// Bulk random bits for one frame: 64 bits per step from SplitMix64 (common/random.h), seeded
/// with 64 bits drawn from the caller's stream. SplitMix64's state update is a single add, so
/// consecutive draws pipeline, unlike PCG32's serial multiply; one frame's 300k to 1M draws
/// cost a fraction of a millisecond. Deterministic: the same stream state gives the same bits.
class FrameBits {
 public:
  explicit FrameBits(common::Random* rng)
      : state_((static_cast<std::uint64_t>(rng->NextU32()) << 32) | rng->NextU32()) {}
  std::uint64_t Next() { return common::SplitMix64(&state_); }

 private:
  std::uint64_t state_;
};

/// floor(x + 0.5) for x > -1024 without a libm call (x86-64's baseline has no SSE4.1 round).
inline int RoundToInt(float x) { return static_cast<int>(x + 1024.5f) - 1024; }

}  // namespace posebench::sim
