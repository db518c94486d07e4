// libFuzzer target: the detector files of a sequence folder (sim/sequence/detections_json.h),
// which a user may replace with a real detector's output. The input is one file's text: read
// as a kinect_skeleton.jsonl line and as an OpenPose keypoints file, the way the sequence
// reader reads them (sim::ParseJsonText first); what reads back is written again and must read
// back the same (the writer's full-precision numbers). Its first line is also tried as an
// OpenPose file name.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "fuzz/fuzz_util.h"
#include "sim/json_text.h"
#include "sim/sequence/detections_json.h"

namespace {

using posebench::common::KeypointDetection;
using posebench::common::SkeletonDetection;

bool SameUsers(const std::vector<SkeletonDetection>& a, const std::vector<SkeletonDetection>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (a[i].user_id != b[i].user_id || a[i].confidence != b[i].confidence) return false;
    for (int j = 0; j < posebench::common::kNumNiteJoints; ++j) {
      if (a[i].joints_camera_m[j] != b[i].joints_camera_m[j]) return false;
    }
  }
  return true;
}

bool SamePeople(const std::vector<KeypointDetection>& a, const std::vector<KeypointDetection>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (a[i].confidence != b[i].confidence) return false;
    for (int k = 0; k < posebench::common::kNumBody25; ++k) {
      if (a[i].keypoints_px[k] != b[i].keypoints_px[k]) return false;
    }
  }
  return true;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(posebench::fuzz::AsText(data, size));
  (void)posebench::sim::OpenPoseFrameNumber(text.substr(0, text.find('\n')));
  nlohmann::json j;
  std::string error;
  if (!posebench::sim::ParseJsonText(text, &j, &error)) return 0;
  int frame = 0;
  std::vector<SkeletonDetection> users;
  if (posebench::sim::KinectSkeletonFromJson(j, &frame, &users, &error)) {
    nlohmann::json again;
    std::vector<SkeletonDetection> users_again;
    int frame_again = 0;
    if (!posebench::sim::ParseJsonText(posebench::sim::KinectSkeletonLine(frame, users), &again, &error) ||
        !posebench::sim::KinectSkeletonFromJson(again, &frame_again, &users_again, &error) || frame_again != frame ||
        !SameUsers(users, users_again)) {
      std::abort();  // what the writer wrote does not read back as what was read
    }
  }
  std::vector<KeypointDetection> people;
  if (posebench::sim::OpenPoseFromJson(j, &people, &error)) {
    nlohmann::json again;
    std::vector<KeypointDetection> people_again;
    if (!posebench::sim::ParseJsonText(posebench::sim::OpenPoseKeypointsText(people), &again, &error) ||
        !posebench::sim::OpenPoseFromJson(again, &people_again, &error) || !SamePeople(people, people_again)) {
      std::abort();
    }
  }
  return 0;
}
