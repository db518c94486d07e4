// Body posture, as ground truth labels it and estimators report it (paper 003 tells standing
// from lying; sitting is posebench's addition). One definition shared by sim, estimators and
// metrics; the value indexes confusion matrices.
#pragma once

#include <cstdint>
#include <optional>
#include <string_view>

namespace posebench::common {

enum class Posture : std::uint8_t { kStanding, kSitting, kLying };
inline constexpr int kNumPostures = 3;

constexpr const char* PostureName(Posture posture) {
  switch (posture) {
    case Posture::kStanding: return "standing";
    case Posture::kSitting: return "sitting";
    case Posture::kLying: return "lying";
  }
  return "unknown";
}

constexpr std::optional<Posture> PostureFromName(std::string_view name) {
  for (Posture p : {Posture::kStanding, Posture::kSitting, Posture::kLying}) {
    if (name == PostureName(p)) return p;
  }
  return std::nullopt;
}

}  // namespace posebench::common
