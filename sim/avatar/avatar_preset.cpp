#include "sim/avatar/avatar_preset.h"

namespace posebench::sim {
namespace {

using Pattern = AvatarAppearance::Pattern;
using Sleeves = AvatarAppearance::Sleeves;
using Hair = AvatarAppearance::Hair;

// Skin tones, roughly Fitzpatrick I..VI as seen in sRGB photographs under daylight.
const Eigen::Vector3f kSkinI(0.96f, 0.84f, 0.76f);
const Eigen::Vector3f kSkinII(0.91f, 0.74f, 0.62f);
const Eigen::Vector3f kSkinIII(0.80f, 0.62f, 0.48f);
const Eigen::Vector3f kSkinIV(0.66f, 0.48f, 0.34f);
const Eigen::Vector3f kSkinV(0.49f, 0.33f, 0.23f);
const Eigen::Vector3f kSkinVI(0.33f, 0.22f, 0.16f);

AvatarPreset Make(const char* name, double height_m, double width_factor, AvatarShape shape,
                  AvatarAppearance look) {
  AvatarPreset p;
  p.name = name;
  p.body.height_m = height_m;
  p.body.width_factor = width_factor;
  p.shape = shape;
  p.look = look;
  return p;
}

AvatarAppearance Look(Eigen::Vector3f skin, Eigen::Vector3f shirt, Eigen::Vector3f shirt2,
                      Pattern pattern, Sleeves sleeves, Eigen::Vector3f trousers,
                      Eigen::Vector3f hair_rgb, Hair hair, Eigen::Vector3f shoes) {
  AvatarAppearance a;
  a.skin_rgb = skin;
  a.shirt_rgb = shirt;
  a.shirt_rgb2 = shirt2;
  a.shirt_pattern = pattern;
  a.sleeves = sleeves;
  a.trousers_rgb = trousers;
  a.hair_rgb = hair_rgb;
  a.hair = hair;
  a.shoe_rgb = shoes;
  return a;
}

std::vector<AvatarPreset> MakePresets() {
  using V = Eigen::Vector3f;
  const AvatarShape male{1.0, 1.0, 1.0};
  const AvatarShape female{0.93, 0.86, 1.06};
  std::vector<AvatarPreset> p;
  // Stature percentiles of adult populations (ANSUR II-like): the 5th percentile woman, the
  // median woman and man, the 95th percentile man; s follows build, not height.
  p.push_back(Make("male_p50", 1.75, 1.0, male,
                   Look(kSkinII, V(0.15f, 0.25f, 0.55f), V(0.92f, 0.92f, 0.90f), Pattern::kStripes,
                        Sleeves::kShort, V(0.20f, 0.27f, 0.45f), V(0.20f, 0.13f, 0.08f),
                        Hair::kShort, V(0.12f, 0.12f, 0.12f))));
  p.push_back(Make("female_p05", 1.52, 0.9, female,
                   Look(kSkinI, V(0.75f, 0.12f, 0.15f), V(0.95f, 0.93f, 0.88f), Pattern::kChecks,
                        Sleeves::kLong, V(0.10f, 0.10f, 0.12f), V(0.78f, 0.63f, 0.38f),
                        Hair::kLong, V(0.85f, 0.85f, 0.83f))));
  p.push_back(Make("female_p50", 1.62, 0.95, female,
                   Look(kSkinVI, V(0.95f, 0.75f, 0.20f), V(0.75f, 0.35f, 0.10f), Pattern::kNoise,
                        Sleeves::kShort, V(0.60f, 0.55f, 0.40f), V(0.06f, 0.05f, 0.05f),
                        Hair::kLong, V(0.35f, 0.20f, 0.10f))));
  p.push_back(Make("male_p95", 1.90, 1.15, male,
                   Look(kSkinV, V(0.20f, 0.50f, 0.30f), V(0.10f, 0.25f, 0.15f), Pattern::kPlain,
                        Sleeves::kLong, V(0.45f, 0.45f, 0.48f), V(0.08f, 0.06f, 0.05f),
                        Hair::kNone, V(0.08f, 0.08f, 0.08f))));
  p.push_back(Make("male_p05", 1.63, 0.95, male,
                   Look(kSkinIV, V(0.10f, 0.10f, 0.10f), V(0.90f, 0.90f, 0.90f), Pattern::kChecks,
                        Sleeves::kShort, V(0.12f, 0.15f, 0.30f), V(0.05f, 0.04f, 0.04f),
                        Hair::kShort, V(0.55f, 0.35f, 0.20f))));
  p.push_back(Make("female_p95", 1.75, 1.1, female,
                   Look(kSkinIII, V(0.45f, 0.20f, 0.55f), V(0.85f, 0.75f, 0.90f), Pattern::kStripes,
                        Sleeves::kLong, V(0.30f, 0.22f, 0.15f), V(0.45f, 0.20f, 0.08f),
                        Hair::kShort, V(0.15f, 0.15f, 0.18f))));
  return p;
}

}  // namespace

const std::vector<AvatarPreset>& AvatarPresets() {
  static const std::vector<AvatarPreset> presets = MakePresets();
  return presets;
}

const AvatarPreset* FindAvatarPreset(std::string_view name) {
  if (name == "default") name = "male_p50";
  for (const auto& p : AvatarPresets()) {
    if (p.name == name) return &p;
  }
  return nullptr;
}

std::string AvatarPresetNames() {
  std::string s = "default";
  for (const auto& p : AvatarPresets()) s += ", " + p.name;
  return s;
}

}  // namespace posebench::sim
