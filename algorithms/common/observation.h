// What a sensor gives for one frame: images, calibration and a timestamp. This is everything
// an estimator may see; ground truth never appears here.
//
// Ownership: the images are cv::Mat headers that may share the producer's buffers. They are
// valid only during the Estimator::Process call that receives them; an estimator that keeps an
// image across frames must clone it.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Geometry>
#include <opencv2/core.hpp>

#include "algorithms/common/camera.h"
#include "algorithms/common/detections.h"

namespace posebench::common {

/// One camera's frame.
struct CameraObservation {
  std::string name;
  CameraModel model;  ///< intrinsics (pinhole with OpenCV K + distortion, or fish-eye)
  /// Extrinsics, camera (OpenCV: x right, y down, z forward) to world (+Y up, floor Y = 0), as a
  /// robot knows it from calibration and its own joint encoders (a tilting head's current angle
  /// included). Metres.
  Eigen::Isometry3d T_world_camera = Eigen::Isometry3d::Identity();
  cv::Mat bgr;      ///< CV_8UC3 colour, or empty when the camera gives none
  cv::Mat depth_m;  ///< CV_32F z-depth in metres, 0 = no measurement; empty without depth
  /// What the camera's declared person detectors (scenario `detectors:`) said about this frame;
  /// each channel is nullopt when the camera has no such detector.
  Detections detections;

  bool HasDepth() const { return !depth_m.empty(); }
  bool IsFisheye() const { return std::holds_alternative<FisheyeCamera>(model); }
};

/// The scene without its people, before the sequence starts (a camera's `background_frames: N`
/// in its scenario): what paper 004 subtracts and paper 002 learns its background from. Same
/// sensor, same noise model, same calibration as the sequence's first frame.
///
/// Ownership: unlike Observation's, these images stay valid for the whole sequence (until the
/// next Reset): an estimator may keep the Mats (shallow copies) without cloning.
struct Background {
  /// Per camera, in the sequence's camera order: its empty-scene frames, oldest first; an
  /// empty list for a camera that asks for none. Empty altogether when no camera asks.
  std::vector<std::vector<CameraObservation>> cameras;

  /// The frames of camera `index`, or none.
  const std::vector<CameraObservation>& Frames(std::size_t index) const {
    static const std::vector<CameraObservation> kNone;
    return index < cameras.size() ? cameras[index] : kNone;
  }
};

struct Observation {
  int frame_index = 0;  ///< 0-based position in the sequence
  double time_s = 0.0;  ///< timestamp of the frame, seconds from the start of the sequence
  std::vector<CameraObservation> cameras;  ///< in the sequence's camera order
};

}  // namespace posebench::common
