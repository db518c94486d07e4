// Foreground from a per-pixel background model (the "standard segmentation technique" paper
// 002 and paper 000 start from): a running Gaussian per pixel (Wren et al., Pfinder, 1997)
// learnt on the camera's empty-scene frames and kept up to date on the pixels it calls
// background, with two additions a robot's room needs:
//   - global gain compensation: each frame's brightness relative to the model (the median
//     ratio over a pixel grid) scales the model before the test, so a light switched or dimmed
//     (paper 002's illumination changes) does not turn the whole image into foreground while
//     the model catches up;
//   - shadow suppression: a pixel darker than the model by a ratio in [shadow_min_ratio, 1)
//     with the model's chromaticity is a shadow (as in OpenCV's MOG2, Prati et al. 2003), not
//     foreground; a person's shadow on a wooden bar would otherwise look like skin.
// Images are CV_8UC3 BGR; the mask is CV_8U, 255 = foreground.
#pragma once

#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "algorithms/common/option_fields.h"

namespace posebench::skin_tracker {

struct BackgroundModelOptions {
  /// Per frame, how far the model moves towards a background pixel's value (0.01 at 15 fps:
  /// a time constant of about 7 s, slow enough that a person who stands still stays foreground
  /// for the length of an order at the bar).
  double learning_rate = 0.01;
  /// A pixel is foreground when its squared distance to the (gain-scaled) mean, in units of
  /// its standard deviation summed over the three channels, exceeds threshold_sigma^2.
  double threshold_sigma = 4.0;
  /// Standard deviation floor, 8-bit levels: sensor noise the empty frames may under-sample.
  double min_sigma = 5.0;
  /// Scale the model by the frame's global brightness ratio (see the file comment).
  bool compensate_gain = true;
  /// Shadows: darker than the model by at least this ratio (and at most shadow_max_ratio) and
  /// within shadow_chroma_tolerance of its chromaticity.
  double shadow_min_ratio = 0.45;
  double shadow_max_ratio = 0.95;
  double shadow_chroma_tolerance = 0.03;
  bool IsValid(std::string* error) const;
  std::vector<common::OptionField> Fields();
};

/// Not thread-safe. One per camera.
class BackgroundModel {
 public:
  explicit BackgroundModel(const BackgroundModelOptions& options = {});

  /// Learns mean and variance from empty-scene frames (all the same size, CV_8UC3); with no
  /// frames the first Apply's image becomes the model (everything in it is background).
  void Learn(const std::vector<cv::Mat>& empty_frames);
  /// Forgets the model.
  void Reset();
  bool Learnt() const { return !mean_.empty(); }

  /// The foreground mask of `bgr` (CV_8UC3 of the learnt size; a new size restarts the model
  /// from this image) into `foreground` (CV_8U, reused), then updates the model on the pixels
  /// found background.
  void Apply(const cv::Mat& bgr, cv::Mat* foreground);
  /// The brightness ratio of the last Apply's frame to the model (1 without compensation).
  double LastGain() const { return gain_; }

 private:
  double EstimateGain(const cv::Mat& bgr) const;

  BackgroundModelOptions options_;
  cv::Mat mean_;      ///< CV_32FC3
  cv::Mat inv_var_;   ///< CV_32F: 1 / sigma^2, sigma averaged over the channels
  double gain_ = 1.0;
};

}  // namespace posebench::skin_tracker
