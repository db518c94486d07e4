// The files of a sequence folder that hold a camera's person detectors (common::Detections),
// in the formats bench/PROTOCOL.md documents, so that a real detector's output can stand in for
// the simulated one:
//
//   <camera>/kinect_skeleton.jsonl   one line per frame, in order:
//     {"frame":0,"users":[{"user_id":1,"joints_camera_m":{"head":[x,y,z],...},
//      "confidence":{"head":1.0,...}}]}
//     the 15 NiTE joints by common::NiteJointName, OpenCV camera frame (x right, y down,
//     z forward), metres; NiTE's confidences (0, 0.5, 1; any value in [0, 1] is read).
//   <camera>/openpose_body25/<12-digit frame>_keypoints.json   one file per frame, OpenPose's
//     own --write_json format: {"version":1.3,"people":[{"person_id":[-1],
//     "pose_keypoints_2d":[x0,y0,c0,...,x24,y24,c24],"face_keypoints_2d":[],...}]}, pixels of
//     the camera's image (OpenCV convention), BODY_25 order.
//
// Numbers are written at full precision (nlohmann's shortest text that reads back to the same
// double), so that a folder read back gives the live values bit for bit. Readers set *error to
// "KEY: what was expected" (sim/sequence/json_fields.h); the caller names the file and line.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "algorithms/common/detections.h"

namespace posebench::sim {

/// The file name of a camera's kinect_skeleton channel ("kinect_skeleton.jsonl") and the
/// folder of its openpose_body25 channel ("openpose_body25").
std::string KinectSkeletonFileName();
std::string OpenPoseFolderName();

/// One line of kinect_skeleton.jsonl (without the newline).
std::string KinectSkeletonLine(int frame, const std::vector<common::SkeletonDetection>& users);
/// Parses one line's JSON: its frame and users. Unknown keys are errors; every joint is required.
bool KinectSkeletonFromJson(const nlohmann::json& line, int* frame,
                            std::vector<common::SkeletonDetection>* users, std::string* error);

/// "000000000042_keypoints.json": the name the writer gives frame 42.
std::string OpenPoseFileName(int frame);
/// The frame number of an OpenPose output file: the digits just before "_keypoints.json"
/// ("clip_000000000042_keypoints.json" from --video, "000042_keypoints.json" from --image_dir
/// on a sequence's color/ folder); nullopt for any other name.
std::optional<long long> OpenPoseFrameNumber(const std::string& file_name);
/// The whole text of one frame's file (OpenPose's keys, in OpenPose's order).
std::string OpenPoseKeypointsText(const std::vector<common::KeypointDetection>& people);
/// Parses one frame's file: "people", each with "pose_keypoints_2d" of 75 numbers. OpenPose's
/// other keys ("version", "person_id", face, hands, 3-D, "part_candidates") are ignored.
bool OpenPoseFromJson(const nlohmann::json& file, std::vector<common::KeypointDetection>* people,
                      std::string* error);

}  // namespace posebench::sim
