// Paper 002's Bayesian skin-colour model (section II-A and II-D, after Argyros and Lourakis,
// ECCV 2004): the probability that a foreground pixel of colour c shows skin,
//   P(s | c) = P(c | s) P(s) / P(c),
// from a prior trained offline and from evidence gathered at run time from blobs classified as
// faces, mixed as eq. 3: P(s | c) = gamma P_train(s | c) + (1 - gamma) P_h(s | c).
//
// The colour c is the pixel's sRGB chromaticity (r, g) = (R, G) / (R + G + B), quantised to
// kChromaBins x kChromaBins cells, and its brightness (R + G + B) in kBrightnessBins levels.
// Chromaticity barely changes when the light's intensity does (a power law keeps ratios),
// which is what the paper's "gradual variations of illumination" need; the coarse brightness
// tells pale skin from a grey or white shirt of the same hue, which chromaticity alone cannot.
// Pixels darker than a floor (R + G + B below min_sum) have no usable chromaticity and are
// never skin.
//
// The prior P_train(s | c) is a committed table (skin_prior_table.inc) made by
// `posebench_skin_prior` (bench/tools/skin_prior.cpp) from rendered skin of every skin tone
// under varied light; nothing here reads ground truth.
#pragma once

#include <algorithm>
#include <array>
#include <cstdint>
#include <string>

#include <opencv2/core.hpp>

#include "algorithms/common/option_fields.h"

namespace posebench::skin_tracker {

/// Chromaticity cells per axis (r and g each in [0, 1)) and brightness levels.
inline constexpr int kChromaBins = 64;
inline constexpr int kBrightnessBins = 8;
inline constexpr int kNumColourBins = kBrightnessBins * kChromaBins * kChromaBins;

/// The cell of an sRGB colour (8-bit), or -1 when it is too dark to have a chromaticity
/// (R + G + B < min_sum): (brightness * kChromaBins + r cell) * kChromaBins + g cell.
inline int ColourBin(int b, int g, int r, int min_sum) {
  const int sum = r + g + b;
  if (sum < min_sum || sum == 0) return -1;
  // r / sum in [0, 1]; 1 maps into the last cell.
  const int rb = std::min(kChromaBins - 1, (r * kChromaBins) / sum);
  const int gb = std::min(kChromaBins - 1, (g * kChromaBins) / sum);
  const int yb = std::min(kBrightnessBins - 1, (sum * kBrightnessBins) / 766);
  return (yb * kChromaBins + rb) * kChromaBins + gb;
}

/// A histogram over colour cells (counts, or probabilities).
using ColourTable = std::array<float, kNumColourBins>;

/// The committed offline prior P_train(s | c) (skin_prior_table.inc).
const ColourTable& TrainedSkinPrior();
/// The brightness floor the prior was trained with (R + G + B, 8-bit sRGB).
int TrainedMinSum();

struct SkinColourOptions {
  /// Eq. 3's gamma: the weight of the offline prior against the online evidence. The paper's
  /// 0.5 ("gave good results in a series of experiments involving gradual variations of
  /// illumination").
  double gamma = 0.5;
  /// Per frame, how much of the online histograms is kept (exponential forgetting): 0.95 at
  /// 15 fps forgets half in about 0.9 s, so the evidence is "recent" (section II-D).
  double online_decay = 0.95;
  /// Online foreground pixels a colour cell needs before P_h(s | c) is trusted there; below
  /// it the cell keeps the prior alone (effectively gamma = 1).
  double min_online_count = 20.0;
  bool IsValid(std::string* error) const;
  std::vector<common::OptionField> Fields();
};

/// The skin model of one camera: offline prior plus online adaptation. Not thread-safe.
class SkinColourModel {
 public:
  explicit SkinColourModel(const SkinColourOptions& options = {},
                           const ColourTable& prior = TrainedSkinPrior());

  /// Forgets the online evidence.
  void Reset();
  /// Adds one frame's evidence: the colour cells of a sample of foreground pixels and of those
  /// of them that belong to blobs classified as faces with high confidence (the tracker
  /// samples around its confident faces). Call once per
  /// frame, after classification; it first forgets (online_decay) and then recomputes the mixed
  /// table.
  void Update(const ColourTable& foreground_counts, const ColourTable& face_counts);
  /// The mixed P(s | c) of eq. 3 (the prior alone until there is online evidence).
  const ColourTable& Probability() const { return mixed_; }
  float Probability(int bin) const { return bin < 0 ? 0.0f : mixed_[static_cast<std::size_t>(bin)]; }
  /// Whether any online evidence is in use.
  bool Adapted() const { return adapted_; }

 private:
  SkinColourOptions options_;
  ColourTable prior_;
  ColourTable online_foreground_{};  ///< decayed counts of foreground colours (P_h(c))
  ColourTable online_skin_{};        ///< decayed counts of face colours (P_h(c | s) P_h(s))
  ColourTable mixed_{};
  bool adapted_ = false;
};

}  // namespace posebench::skin_tracker
