#include "algorithms/skin_tracker/background_model.h"

#include <algorithm>
#include <cmath>

namespace posebench::skin_tracker {
namespace {

// The gain is the median brightness ratio over every kGainStride-th pixel of every
// kGainStride-th row: about 4800 samples of a 640 x 480 image.
constexpr int kGainStride = 8;
// Model pixels darker than this (sum of the three channels) say nothing about the gain.
constexpr float kGainMinSum = 45.0f;

}  // namespace

bool BackgroundModelOptions::IsValid(std::string* error) const {
  auto fail = [&](const char* what) {
    if (error) *error = what;
    return false;
  };
  if (!(learning_rate >= 0.0 && learning_rate <= 1.0)) return fail("learning_rate must be in [0, 1]");
  if (!(threshold_sigma > 0.0)) return fail("threshold_sigma must be > 0");
  if (!(min_sigma > 0.0)) return fail("min_sigma must be > 0");
  if (!(shadow_min_ratio > 0.0 && shadow_min_ratio <= shadow_max_ratio && shadow_max_ratio <= 1.0)) {
    return fail("need 0 < shadow_min_ratio <= shadow_max_ratio <= 1");
  }
  if (!(shadow_chroma_tolerance >= 0.0)) return fail("shadow_chroma_tolerance must be >= 0");
  return true;
}

BackgroundModel::BackgroundModel(const BackgroundModelOptions& options) : options_(options) {}

void BackgroundModel::Reset() {
  mean_.release();
  inv_var_.release();
  gain_ = 1.0;
}

void BackgroundModel::Learn(const std::vector<cv::Mat>& empty_frames) {
  Reset();
  if (empty_frames.empty()) return;
  const cv::Size size = empty_frames.front().size();
  cv::Mat sum = cv::Mat::zeros(size, CV_64FC3), sum_sq = cv::Mat::zeros(size, CV_64FC3);
  for (const cv::Mat& f : empty_frames) {
    CV_Assert(f.type() == CV_8UC3 && f.size() == size);
    cv::Mat f64;
    f.convertTo(f64, CV_64FC3);
    sum += f64;
    sum_sq += f64.mul(f64);
  }
  const double n = static_cast<double>(empty_frames.size());
  cv::Mat mean64 = sum / n;
  cv::Mat var3 = sum_sq / n - mean64.mul(mean64);
  mean64.convertTo(mean_, CV_32FC3);
  inv_var_.create(size, CV_32F);
  const double min_var = options_.min_sigma * options_.min_sigma;
  for (int y = 0; y < size.height; ++y) {
    const auto* v = var3.ptr<cv::Vec3d>(y);
    auto* iv = inv_var_.ptr<float>(y);
    for (int x = 0; x < size.width; ++x) {
      const double var = (v[x][0] + v[x][1] + v[x][2]) / 3.0;
      iv[x] = static_cast<float>(1.0 / std::max(var, min_var));
    }
  }
}

double BackgroundModel::EstimateGain(const cv::Mat& bgr) const {
  std::vector<float> ratios;
  ratios.reserve(static_cast<std::size_t>((bgr.rows / kGainStride + 1) * (bgr.cols / kGainStride + 1)));
  for (int y = kGainStride / 2; y < bgr.rows; y += kGainStride) {
    const auto* in = bgr.ptr<cv::Vec3b>(y);
    const auto* m = mean_.ptr<cv::Vec3f>(y);
    for (int x = kGainStride / 2; x < bgr.cols; x += kGainStride) {
      const float model = m[x][0] + m[x][1] + m[x][2];
      if (model < kGainMinSum) continue;
      ratios.push_back(static_cast<float>(in[x][0] + in[x][1] + in[x][2]) / model);
    }
  }
  if (ratios.empty()) return 1.0;
  auto mid = ratios.begin() + static_cast<std::ptrdiff_t>(ratios.size() / 2);
  std::nth_element(ratios.begin(), mid, ratios.end());
  return std::clamp(static_cast<double>(*mid), 0.2, 5.0);
}

void BackgroundModel::Apply(const cv::Mat& bgr, cv::Mat* foreground) {
  CV_Assert(bgr.type() == CV_8UC3);
  foreground->create(bgr.size(), CV_8U);
  if (mean_.empty() || mean_.size() != bgr.size()) {
    // No empty-scene frames: this frame is the background.
    Learn({bgr});
    foreground->setTo(0);
    return;
  }
  gain_ = options_.compensate_gain ? EstimateGain(bgr) : 1.0;
  const auto gain = static_cast<float>(gain_);
  const auto threshold_sq = static_cast<float>(options_.threshold_sigma * options_.threshold_sigma);
  const auto rate = static_cast<float>(options_.learning_rate);
  const auto shadow_lo = static_cast<float>(options_.shadow_min_ratio);
  const auto shadow_hi = static_cast<float>(options_.shadow_max_ratio);
  const auto chroma_tol = static_cast<float>(options_.shadow_chroma_tolerance);
  const auto min_inv_var = static_cast<float>(1.0 / (255.0 * 255.0));
  const auto max_inv_var = static_cast<float>(1.0 / (options_.min_sigma * options_.min_sigma));
  for (int y = 0; y < bgr.rows; ++y) {
    const auto* in = bgr.ptr<cv::Vec3b>(y);
    auto* m = mean_.ptr<cv::Vec3f>(y);
    auto* iv = inv_var_.ptr<float>(y);
    auto* out = foreground->ptr<std::uint8_t>(y);
    for (int x = 0; x < bgr.cols; ++x) {
      const float i0 = in[x][0], i1 = in[x][1], i2 = in[x][2];
      const float m0 = gain * m[x][0], m1 = gain * m[x][1], m2 = gain * m[x][2];
      const float d0 = i0 - m0, d1 = i1 - m1, d2 = i2 - m2;
      const float dist_sq = (d0 * d0 + d1 * d1 + d2 * d2) * iv[x];
      bool is_foreground = dist_sq > threshold_sq;
      if (is_foreground) {
        // A shadow: the model's colour, darker by a bounded ratio.
        const float mm = m0 * m0 + m1 * m1 + m2 * m2;
        const float ratio = mm > 0.0f ? (i0 * m0 + i1 * m1 + i2 * m2) / mm : 0.0f;
        if (ratio >= shadow_lo && ratio < shadow_hi) {
          const float si = i0 + i1 + i2, sm = m0 + m1 + m2;
          if (si > 0.0f && sm > 0.0f) {
            const float c0 = i0 / si - m0 / sm, c1 = i1 / si - m1 / sm, c2 = i2 / si - m2 / sm;
            if (std::max({std::abs(c0), std::abs(c1), std::abs(c2)}) <= chroma_tol) is_foreground = false;
          }
        }
        out[x] = is_foreground ? 255 : 0;
        continue;  // foreground and shadows do not teach the background
      }
      out[x] = 0;
      // Towards the frame's own value, so that a lasting change of light ends with gain 1.
      m[x][0] += rate * (i0 - m[x][0]);
      m[x][1] += rate * (i1 - m[x][1]);
      m[x][2] += rate * (i2 - m[x][2]);
      const float var = 1.0f / iv[x];
      const float new_var = var + rate * ((d0 * d0 + d1 * d1 + d2 * d2) / 3.0f - var);
      iv[x] = std::clamp(1.0f / std::max(new_var, 1e-6f), min_inv_var, max_inv_var);
    }
  }
}

}  // namespace posebench::skin_tracker

namespace posebench::skin_tracker {

std::vector<common::OptionField> BackgroundModelOptions::Fields() {
  return {
      {"learning_rate", "per frame", "how far the model moves towards a background pixel", &learning_rate},
      {"threshold_sigma", "sigma", "foreground beyond this many standard deviations", &threshold_sigma},
      {"min_sigma", "8-bit levels", "standard deviation floor of the model", &min_sigma},
      {"compensate_gain", "", "scale the model by the frame's global brightness ratio", &compensate_gain},
      {"shadow_min_ratio", "fraction", "darkest shadow, relative to the model", &shadow_min_ratio},
      {"shadow_max_ratio", "fraction", "lightest shadow, relative to the model", &shadow_max_ratio},
      {"shadow_chroma_tolerance", "chromaticity", "largest chromaticity change of a shadow", &shadow_chroma_tolerance},
  };
}

}  // namespace posebench::skin_tracker
