// Ground truth as JSON (one line per frame in ground_truth.jsonl). Angles in degrees, lengths
// in metres, pixels in OpenCV's convention; floats rounded to 1e-6 so files are stable and small.
#pragma once

#include <nlohmann/json.hpp>

#include "sim/world.h"

namespace posebench::sim {

/// Rounds to 6 decimals (micrometres, micro-degrees): far below any metric's resolution.
double Round6(double v);

nlohmann::json PoseToJson(const common::BodyPose& pose);
nlohmann::json CameraToJson(const common::CameraModel& model);
nlohmann::json TransformToJson(const Eigen::Isometry3d& T);
/// The frame's ground truth: time, cameras' poses, and every person with their views.
nlohmann::json FrameTruthToJson(const WorldFrame& frame);

}  // namespace posebench::sim
