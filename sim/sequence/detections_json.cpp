#include "sim/sequence/detections_json.h"

#include <cctype>
#include <cstdio>
#include <utility>

#include "sim/sequence/json_fields.h"

namespace posebench::sim {

using nlohmann::json;
using nlohmann::ordered_json;

namespace {

constexpr const char* kKeypointsSuffix = "_keypoints.json";

bool Confidence(const json& value, const std::string& key, double* out, std::string* error) {
  if (!JsonNumber(value, key, out, error)) return false;
  if (*out < 0.0 || *out > 1.0) return JsonFail(key, "a confidence in [0, 1]", value, error);
  return true;
}

bool IsNiteJointName(const std::string& name) {
  for (int j = 0; j < common::kNumNiteJoints; ++j) {
    if (name == common::NiteJointName(static_cast<common::NiteJoint>(j))) return true;
  }
  return false;
}

}  // namespace

std::string KinectSkeletonFileName() { return std::string(common::kKinectSkeletonName) + ".jsonl"; }
std::string OpenPoseFolderName() { return common::kOpenPoseBody25Name; }

std::string KinectSkeletonLine(int frame, const std::vector<common::SkeletonDetection>& users) {
  ordered_json list = ordered_json::array();
  for (const common::SkeletonDetection& u : users) {
    ordered_json joints = ordered_json::object(), confidence = ordered_json::object();
    for (int j = 0; j < common::kNumNiteJoints; ++j) {
      const char* name = common::NiteJointName(static_cast<common::NiteJoint>(j));
      const Eigen::Vector3d& p = u.joints_camera_m[j];
      joints[name] = ordered_json::array({p.x(), p.y(), p.z()});
      confidence[name] = u.confidence[j];
    }
    ordered_json user;
    user["user_id"] = u.user_id;
    user["joints_camera_m"] = std::move(joints);
    user["confidence"] = std::move(confidence);
    list.push_back(std::move(user));
  }
  ordered_json line;
  line["frame"] = frame;
  line["users"] = std::move(list);
  return line.dump();
}

bool KinectSkeletonFromJson(const json& line, int* frame, std::vector<common::SkeletonDetection>* users,
                            std::string* error) {
  if (!JsonCheckObject(line, "", {"frame", "users"}, {"frame", "users"}, error) ||
      !JsonInt(line["frame"], "frame", frame, error)) {
    return false;
  }
  const json& list = line["users"];
  if (!list.is_array()) return JsonFail("users", "an array of users", list, error);
  users->clear();
  for (std::size_t i = 0; i < list.size(); ++i) {
    const std::string key = JsonIndexKey("users", i);
    common::SkeletonDetection u;
    if (!JsonCheckObject(list[i], key, {"user_id", "joints_camera_m", "confidence"},
                         {"user_id", "joints_camera_m", "confidence"}, error) ||
        !JsonInt(list[i]["user_id"], JsonKey(key, "user_id"), &u.user_id, error)) {
      return false;
    }
    const json& joints = list[i]["joints_camera_m"];
    const json& confidence = list[i]["confidence"];
    const std::string jkey = JsonKey(key, "joints_camera_m"), ckey = JsonKey(key, "confidence");
    if (!JsonIsObject(joints, jkey, error) || !JsonIsObject(confidence, ckey, error)) return false;
    for (const auto& [object, okey] : {std::pair{&joints, jkey}, std::pair{&confidence, ckey}}) {
      for (const auto& item : object->items()) {
        if (!IsNiteJointName(item.key())) {
          *error = JsonKey(okey, item.key()) +
                   ": unknown joint (expected NiTE's 15: head, neck, torso, left_shoulder, ... right_foot)";
          return false;
        }
      }
    }
    for (int j = 0; j < common::kNumNiteJoints; ++j) {
      const char* name = common::NiteJointName(static_cast<common::NiteJoint>(j));
      const json* p = JsonMember(joints, jkey, name, "[x, y, z] in metres (all 15 NiTE joints are required)", error);
      const json* c = p ? JsonMember(confidence, ckey, name, "a confidence in [0, 1]", error) : nullptr;
      if (!c || !JsonVector<3>(*p, JsonKey(jkey, name), &u.joints_camera_m[j], error) ||
          !Confidence(*c, JsonKey(ckey, name), &u.confidence[j], error)) {
        return false;
      }
    }
    users->push_back(u);
  }
  return true;
}

std::string OpenPoseFileName(int frame) {
  char buf[48];
  std::snprintf(buf, sizeof(buf), "%012d%s", frame, kKeypointsSuffix);
  return buf;
}

std::optional<long long> OpenPoseFrameNumber(const std::string& file_name) {
  const std::string suffix = kKeypointsSuffix;
  if (file_name.size() <= suffix.size() ||
      file_name.compare(file_name.size() - suffix.size(), suffix.size(), suffix) != 0) {
    return std::nullopt;
  }
  const std::size_t end = file_name.size() - suffix.size();
  std::size_t begin = end;
  while (begin > 0 && std::isdigit(static_cast<unsigned char>(file_name[begin - 1]))) --begin;
  // At most 18 digits: the number fits a long long.
  if (begin == end || end - begin > 18) return std::nullopt;
  return std::stoll(file_name.substr(begin, end - begin));
}

std::string OpenPoseKeypointsText(const std::vector<common::KeypointDetection>& people) {
  ordered_json list = ordered_json::array();
  for (const common::KeypointDetection& p : people) {
    ordered_json pose = ordered_json::array();
    for (int k = 0; k < common::kNumBody25; ++k) {
      pose.push_back(p.keypoints_px[k].x());
      pose.push_back(p.keypoints_px[k].y());
      pose.push_back(p.confidence[k]);
    }
    ordered_json person;
    person["person_id"] = ordered_json::array({-1});
    person["pose_keypoints_2d"] = std::move(pose);
    for (const char* empty : {"face_keypoints_2d", "hand_left_keypoints_2d", "hand_right_keypoints_2d",
                              "pose_keypoints_3d", "face_keypoints_3d", "hand_left_keypoints_3d",
                              "hand_right_keypoints_3d"}) {
      person[empty] = ordered_json::array();
    }
    list.push_back(std::move(person));
  }
  ordered_json file;
  file["version"] = 1.3;
  file["people"] = std::move(list);
  return file.dump();
}

bool OpenPoseFromJson(const json& file, std::vector<common::KeypointDetection>* people, std::string* error) {
  if (!JsonIsObject(file, "", error)) return false;
  const json* list = JsonMember(file, "", "people", "an array of people (OpenPose's --write_json format)", error);
  if (!list) return false;
  if (!list->is_array()) return JsonFail("people", "an array of people", *list, error);
  people->clear();
  for (std::size_t i = 0; i < list->size(); ++i) {
    const std::string key = JsonIndexKey("people", i);
    if (!JsonIsObject((*list)[i], key, error)) return false;
    const json* pose = JsonMember((*list)[i], key, "pose_keypoints_2d",
                                  "75 numbers (BODY_25: x, y, confidence per keypoint)", error);
    if (!pose) return false;
    const std::string pkey = JsonKey(key, "pose_keypoints_2d");
    double v[3 * common::kNumBody25];
    if (!JsonNumbers(*pose, pkey, 3 * common::kNumBody25, v, error)) {
      // The commonest mistake: another OpenPose model (COCO: 18 keypoints, MPI: 15).
      if (pose->is_array()) {
        *error = pkey + ": expected 75 numbers (BODY_25: x, y, confidence for each of 25 keypoints; run OpenPose "
                        "with --model_pose BODY_25), got " + std::to_string(pose->size()) + " value(s)";
      }
      return false;
    }
    common::KeypointDetection d;
    for (int k = 0; k < common::kNumBody25; ++k) {
      d.keypoints_px[k] = Eigen::Vector2d(v[3 * k], v[3 * k + 1]);
      if (!Confidence((*pose)[3 * k + 2], pkey + "[" + std::to_string(3 * k + 2) + "]", &d.confidence[k], error)) {
        return false;
      }
    }
    people->push_back(d);
  }
  return true;
}

}  // namespace posebench::sim
