// Ground truth as JSON (one line per frame in ground_truth.jsonl). Angles in degrees, lengths
// in metres, pixels in OpenCV's convention; floats rounded to 1e-6 so files are stable and small.
// The *FromJson functions are the inverses: a round trip is exact to 1e-6 in the file's units.
// Their errors name the key ("people[0].views.cam.joints_px.l_knee: expected ..."); the caller
// adds the file and line.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "sim/world.h"

namespace posebench::sim {

/// Rounds to 6 decimals (micrometres, micro-degrees): far below any metric's resolution.
double Round6(double v);

nlohmann::json PoseToJson(const common::BodyPose& pose);
nlohmann::json CameraToJson(const common::CameraModel& model);
nlohmann::json TransformToJson(const Eigen::Isometry3d& T);
/// The frame's ground truth: time, cameras' poses, every person with their views, and, only
/// when the scenario has bottles, "objects": per bottle (ObjectTruth) {"object_id", "prop",
/// "kind", "in_empty_scene", "held_by", "T_world_object" (4x4 rows), "views": {CAMERA: {"box":
/// [x, y, width, height] of the visible pixels or null, "visible_pixels"}}}.
nlohmann::json FrameTruthToJson(const WorldFrame& frame);

bool PoseFromJson(const nlohmann::json& value, const std::string& key, common::BodyPose* out,
                  std::string* error);
/// The inverse of CameraToJson (manifest.json's intrinsics).
bool CameraFromJson(const nlohmann::json& value, const std::string& key,
                    common::CameraModel* out, std::string* error);
/// 4 rows of 4 numbers forming a rigid transform (to 1e-4, as rounding to 1e-6 leaves it).
bool TransformFromJson(const nlohmann::json& value, const std::string& key,
                       Eigen::Isometry3d* out, std::string* error);
/// The inverse of FrameTruthToJson. camera_names gives the cameras' order (the file keys them
/// by name): out->cameras is resized to it and each camera's name, T_world_camera and tilt_rad
/// are set (model and images are left as they are); out->index, time_s, people and objects
/// (empty when the line has none) are replaced,
/// reusing out's storage. Joints outside the image (joints_px null) get pixel (0, 0); absent
/// boxes are empty rectangles. Every view named in camera_names must be present.
bool FrameTruthFromJson(const nlohmann::json& line, const std::vector<std::string>& camera_names,
                        WorldFrame* out, std::string* error);

}  // namespace posebench::sim
