// What an avatar looks like (skin, clothing, hair) and a small set of named bodies that span an
// adult population, so that a scenario can say "female_p05" instead of listing dimensions.
//
// Colours are sRGB in [0, 1]. The skin tones are picked along the Fitzpatrick I..VI range so that
// skin detectors and appearance-based trackers are exercised on more than one tone.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

#include "algorithms/common/anthropometry.h"

namespace posebench::sim {

struct AvatarAppearance {
  enum class Pattern { kPlain, kStripes, kChecks, kNoise };
  enum class Sleeves { kShort, kLong };
  enum class Hair { kNone, kShort, kLong };

  Eigen::Vector3f skin_rgb{0.87f, 0.69f, 0.56f};  ///< face, neck, hands, bare forearms
  Eigen::Vector3f shirt_rgb{0.15f, 0.25f, 0.55f};
  Eigen::Vector3f shirt_rgb2{0.92f, 0.92f, 0.90f};  ///< second colour of the pattern
  /// Texture on the shirt: multi-view matchers (paper 003, NCC on patches) need contrast there.
  Pattern shirt_pattern = Pattern::kStripes;
  /// Short sleeves end half-way down the upper arm and leave the forearms bare.
  Sleeves sleeves = Sleeves::kShort;
  Eigen::Vector3f trousers_rgb{0.20f, 0.27f, 0.45f};
  Eigen::Vector3f hair_rgb{0.20f, 0.13f, 0.08f};
  Hair hair = Hair::kShort;
  Eigen::Vector3f shoe_rgb{0.12f, 0.12f, 0.12f};
};

/// Proportions of the trunk's flesh relative to the Drillis-Contini figure (1 = the table's
/// average adult). They change the silhouette only; the skeleton comes from body alone.
struct AvatarShape {
  double chest = 1.0;  ///< chest half-width and depth
  double waist = 1.0;  ///< waist half-width and depth
  double hips = 1.0;   ///< hip half-width and buttock depth
};

struct AvatarPreset {
  std::string name;
  common::Anthropometry body;
  AvatarShape shape;
  AvatarAppearance look;
};

/// The built-in presets, in a fixed order. "male_p50" is the default body (1.75 m, s = 1).
const std::vector<AvatarPreset>& AvatarPresets();
/// A preset by name; "default" is an alias of "male_p50". nullptr when there is none.
const AvatarPreset* FindAvatarPreset(std::string_view name);
/// The names FindAvatarPreset accepts, comma-separated, for error messages.
std::string AvatarPresetNames();

}  // namespace posebench::sim
