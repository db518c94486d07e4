// Structured-light (Kinect v1) depth noise on a rendered z-depth image.
//
// Input and output: CV_32FC1 z-depth in metres along the camera's optical axis (not ray length),
// 0 = no measurement, in the depth camera's frame (OpenCV: x right, y down, z forward). The
// depth camera is the IR camera; its projector sits baseline_m away along the camera's x axis.
//
// The model, per pixel, in this order:
//  1. axial noise in z: sigma_z(z) = 0.0012 + 0.0019 (z - 0.4)^2 m (Nguyen, Izadi, Lovell 2012,
//     "Modeling Kinect sensor noise for improved 3D reconstruction and tracking", eq. for
//     10-60 degrees incidence), Gaussian;
//  2. quantisation in disparity space: d = f b / z is rounded to multiples of
//     disparity_step_px (the Kinect reports 1/8-pixel disparities), z = f b / d, so that the
//     depth steps grow as z^2 / (f b) * step, as a real Kinect's do;
//  3. range gating: measured depths outside [min_range_m, max_range_m] become 0;
//  4. edge dropout, decided on the noise-free input (it is a geometric effect, and deciding it
//     on noisy depth would turn quantisation steps into false edges):
//       - the projector's shadow: a surface the projector cannot see gets no pattern. Along an
//         image row (an epipolar line) a pixel is in shadow when a nearer pixel on the
//         projector's side has the same or a smaller projector coordinate u - f b / z. With the
//         projector on the camera's +x side (projector_on_positive_x), the shadow falls on the
//         far surface just left (-x) of a near object's left edge, its width the disparity
//         difference f b (1/z_near - 1/z_far) pixels (about 7 px for 2 m against 3 m);
//       - a band of edge_dropout_width_px pixels on both sides of every depth discontinuity
//         (horizontal and vertical neighbours differing by more than
//         max(edge_jump_m, edge_jump_relative * nearer z)), where the pattern is too broken to
//         match;
//  5. lateral noise: each output pixel takes the depth of the (noisy) pixel at a random offset
//     (dx, dy), each rounded from N(0, sigma_L), sigma_L = 0.8 + 0.035 theta / (pi/2 - theta)
//     pixels (Nguyen 2012), theta the angle between the surface normal (from the noise-free
//     depth, one per 2x2 block) and the viewing ray, capped at lateral_max_angle_rad.
//     Sampling a neighbour (not blending) jitters edges by sigma_L without inventing depths
//     between surfaces.
//
// The focal length f is the camera's fx_px; normals use the ideal pinhole (distortion only
// changes theta, negligibly). All randomness comes from the caller's common::Random stream (64
// bits per frame seed a SplitMix64 sequence, see FrameBits; normal draws use a tabulated
// inverse CDF, see FastNormalTable), in a fixed pixel order, so the same stream state and input
// give byte-identical output.
#pragma once

#include <string>

#include <opencv2/core.hpp>

#include "algorithms/common/camera.h"
#include "algorithms/common/random.h"

namespace posebench::sim {

struct DepthNoiseOptions {
  bool enabled = true;                  ///< false: ApplyDepthNoise leaves the image untouched
  double baseline_m = 0.075;            ///< projector to IR camera distance (Kinect v1: 7.5 cm)
  bool quantisation = true;             ///< round disparity to disparity_step_px
  double disparity_step_px = 1.0 / 8.0; ///< disparity resolution, pixels
  double min_range_m = 0.5;             ///< measured depths below this become 0
  double max_range_m = 4.5;             ///< measured depths above this become 0
  bool axial_noise = true;              ///< Gaussian z noise, sigma_z(z) as in the header comment
  double axial_noise_scale = 1.0;       ///< multiplies sigma_z (a noisier or better unit)
  bool lateral_noise = true;            ///< random sub-pixel shift of the sample position
  double lateral_max_angle_rad = 1.3962634015954636;  ///< 80 deg: where Nguyen's fit ends
  bool edge_dropout = true;             ///< projector shadow and discontinuity band
  bool projector_shadow = true;         ///< the shadow part of the edge dropout
  bool projector_on_positive_x = true;  ///< projector on the IR camera's +x side
  double edge_jump_m = 0.05;            ///< discontinuity: neighbour depths differ by more than
  double edge_jump_relative = 0.03;     ///<   max(edge_jump_m, edge_jump_relative * nearer z)
  int edge_dropout_width_px = 1;        ///< band dropped on each side of a discontinuity; 0 = none

  bool IsValid(std::string* error) const;
};

struct DepthNoiseSummary {
  int dropped_range = 0;  ///< pixels with a measurement that range gating removed
  int dropped_edges = 0;  ///< pixels with a measurement that edge dropout removed
};

/// The model's predictions, for tests and documentation.
/// Axial standard deviation at depth z (metres), before quantisation.
double KinectAxialSigmaM(double z_m);
/// The depth step (metres) that one disparity step makes at depth z: z^2 / (f b) * step.
double DisparityStepDepthM(const DepthNoiseOptions& options, double fx_px, double z_m);
/// Total predicted standard deviation of the measured depth at z for a fronto-parallel surface:
/// sqrt(sigma_axial^2 + step_z^2 / 12) (quantisation as uniform rounding error, valid while
/// sigma_axial is at least about half a step, true from 0.5 to 4.5 m with the defaults).
double PredictedDepthSigmaM(const DepthNoiseOptions& options, double fx_px, double z_m);
/// Lateral sigma in pixels at incidence angle theta (radians), capped as in the options.
double KinectLateralSigmaPx(const DepthNoiseOptions& options, double theta_rad);

/// The model with its scratch buffers: after the first frame of a given size it allocates
/// nothing.
class DepthNoiseModel {
 public:
  explicit DepthNoiseModel(const DepthNoiseOptions& options = {});
  const DepthNoiseOptions& options() const { return options_; }

  /// Applies the noise in place. depth_m must be CV_32FC1 of the camera's size (asserted).
  DepthNoiseSummary Apply(const common::PinholeCamera& camera, common::Random* rng,
                          cv::Mat* depth_m);

 private:
  void ComputeEdgeMask(const common::PinholeCamera& camera, const cv::Mat& depth);
  void ComputeLateralSigma(const cv::Mat& depth);

  DepthNoiseOptions options_;
  cv::Mat mask_;    ///< CV_8U: 1 where edge dropout removes the pixel
  cv::Mat noisy_;   ///< CV_32F: after steps 1-4, before the lateral shift
  cv::Mat sigma_;   ///< CV_32F: lateral sigma (pixels) of each pixel
  cv::Mat shift_;   ///< CV_32S: lateral offset dy * cols + dx of each pixel's sample
  cv::Mat column_x_, row_y_;  ///< CV_32F: (u - cx) / fx per column, (v - cy) / fy per row
  static constexpr int kLateralLutSize = 1024;
  float lateral_lut_[kLateralLutSize + 1] = {};  ///< sigma_L by cos^2(theta), equal steps
};

/// One-shot convenience (allocates its scratch each call).
DepthNoiseSummary ApplyDepthNoise(const DepthNoiseOptions& options,
                                  const common::PinholeCamera& camera, common::Random* rng,
                                  cv::Mat* depth_m);

}  // namespace posebench::sim
