// Detector channels in sequence folders: SequenceWriter writes <camera>/kinect_skeleton.jsonl
// and <camera>/openpose_body25/*_keypoints.json, SequenceReader reads them back bit for bit,
// accepts a real OpenPose output folder and checks the files up front.
#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "sim/sequence/detections_json.h"
#include "sim/sequence/sequence_reader.h"
#include "sim/sequence/sequence_writer.h"
#include "sim/sequence/sha256.h"
#include "sim/world.h"
#include "tests/testing/temp_dir.h"
#include "tests/testing/write_sequence.h"

namespace posebench::sim {
namespace {

namespace fs = std::filesystem;

constexpr const char* kScene = R"(
name: detectors_seq
fps: 10
frames: 3
seed: 8
room: {floor: true, walls: false, clutter: false}
people:
  - preset: default
    motion: [{clip: wave, side: left, duration_s: 2}]
cameras:
  - name: cam
    model: pinhole
    width_px: 160
    height_px: 120
    hfov_deg: 60
    position_m: [0, 1.2, 3]
    look_at_m: [0, 1, 0]
    detectors:
      - {name: kinect_skeleton, acquisition_s: 0, registration_success_probability: 1, unregistrable_probability: 0}
      - openpose_body25
  - {name: side, model: pinhole, width_px: 160, height_px: 120, hfov_deg: 60,
     position_m: [1.0, 1.2, 3], look_at_m: [0, 1, 0]}
)";

std::string DetectionsHash(const common::Detections& d) {
  Sha256 sha;
  HashDetections(d, &sha);
  return sha.HexDigest();
}

std::string ReadAll(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

void WriteAll(const fs::path& p, const std::string& text) { std::ofstream(p, std::ios::binary) << text; }

testing::WrittenSequence RenderAndWrite(const fs::path& dir, bool ground_truth) {
  testing::WrittenSequence live = testing::WriteSequence(kScene, "detectors_seq.yaml", dir, {ground_truth, true});
  EXPECT_EQ(live.observation_hash, live.live_observation_hash);
  return live;
}

std::string OpenError(const fs::path& dir) {
  std::string error;
  EXPECT_FALSE(SequenceReader::Open(dir.string(), &error)) << dir;
  return error;
}

TEST(SequenceDetectorsTest, WrittenAndReadBackBitForBit) {
  const testing::TempDir tmp;
  const fs::path dir = tmp / "seq";
  const testing::WrittenSequence live = RenderAndWrite(dir, /*ground_truth=*/true);
  ASSERT_EQ(live.frames.size(), 3u);
  ASSERT_TRUE(live.frames[0].cameras[0].detections.kinect_skeleton);
  ASSERT_FALSE(live.frames[0].cameras[0].detections.kinect_skeleton->empty());

  EXPECT_TRUE(fs::exists(dir / "cam" / "kinect_skeleton.jsonl"));
  for (int i = 0; i < 3; ++i) EXPECT_TRUE(fs::exists(dir / "cam" / "openpose_body25" / OpenPoseFileName(i))) << i;
  EXPECT_EQ(OpenPoseFileName(2), "000000000002_keypoints.json");
  EXPECT_FALSE(fs::exists(dir / "side" / "kinect_skeleton.jsonl"));
  EXPECT_FALSE(fs::exists(dir / "side" / "openpose_body25"));

  // The manifest lists each camera's detectors; OpenPose's own format on disk.
  const nlohmann::json manifest = nlohmann::json::parse(ReadAll(dir / "manifest.json"));
  EXPECT_EQ(manifest["cameras"][0]["detectors"], nlohmann::json::array({"kinect_skeleton", "openpose_body25"}));
  EXPECT_EQ(manifest["cameras"][1]["detectors"], nlohmann::json::array());
  const nlohmann::json op = nlohmann::json::parse(ReadAll(dir / "cam" / "openpose_body25" / OpenPoseFileName(0)));
  EXPECT_EQ(op["version"], 1.3);
  ASSERT_GE(op["people"].size(), 1u);
  EXPECT_EQ(op["people"][0]["person_id"], nlohmann::json::array({-1}));
  EXPECT_EQ(op["people"][0]["pose_keypoints_2d"].size(), 75u);
  for (const char* k : {"face_keypoints_2d", "hand_left_keypoints_2d", "hand_right_keypoints_2d", "pose_keypoints_3d",
                        "face_keypoints_3d", "hand_left_keypoints_3d", "hand_right_keypoints_3d"}) {
    EXPECT_EQ(op["people"][0][k], nlohmann::json::array()) << k;
  }
  const nlohmann::json line = nlohmann::json::parse(ReadAll(dir / "cam" / "kinect_skeleton.jsonl").substr(0, ReadAll(dir / "cam" / "kinect_skeleton.jsonl").find('\n')));
  EXPECT_EQ(line["frame"], 0);
  EXPECT_EQ(line["users"][0]["joints_camera_m"]["left_shoulder"].size(), 3u);

  std::string error;
  auto reader = SequenceReader::Open(dir.string(), &error);
  ASSERT_TRUE(reader) << error;
  EXPECT_EQ(reader->cameras()[0].detectors, (std::vector<std::string>{"kinect_skeleton", "openpose_body25"}));
  EXPECT_TRUE(reader->cameras()[1].detectors.empty());
  WorldFrame f;
  for (int i = 0; i < 3; ++i) {
    ASSERT_TRUE(reader->Read(i, &f, &error)) << error;
    for (std::size_t c = 0; c < 2; ++c) {
      const common::Detections& a = live.frames[i].cameras[c].detections;
      const common::Detections& b = f.cameras[c].detections;
      EXPECT_EQ(a.kinect_skeleton.has_value(), b.kinect_skeleton.has_value());
      EXPECT_EQ(a.openpose_body25.has_value(), b.openpose_body25.has_value());
      // The hash's bytes are the doubles themselves: equal hashes, equal bits.
      EXPECT_EQ(DetectionsHash(a), DetectionsHash(b)) << "frame " << i << " camera " << c;
    }
  }
  std::string hash;
  ASSERT_TRUE(reader->ComputeObservationHash(&hash, &error)) << error;
  EXPECT_EQ(hash, live.observation_hash);
  EXPECT_EQ(reader->observation_hash(), live.observation_hash);
}

TEST(SequenceDetectorsTest, AnExportHasThemAndItsSequenceHashIsItsObservationHash) {
  const testing::TempDir tmp;
  const fs::path dir = tmp / "export";
  const testing::WrittenSequence live = RenderAndWrite(dir, /*ground_truth=*/false);
  const nlohmann::json manifest = nlohmann::json::parse(ReadAll(dir / "manifest.json"));
  EXPECT_EQ(manifest["sequence_hash_sha256"], live.observation_hash);
  EXPECT_EQ(manifest["observation_hash_sha256"], live.observation_hash);
  EXPECT_TRUE(fs::exists(dir / "cam" / "kinect_skeleton.jsonl"));
  EXPECT_TRUE(fs::exists(dir / "cam" / "openpose_body25" / OpenPoseFileName(2)));
}

TEST(SequenceDetectorsTest, ARealOpenPoseFolderIsReadAsItIs) {
  const testing::TempDir tmp;
  const fs::path dir = tmp / "seq";
  RenderAndWrite(dir, /*ground_truth=*/true);
  // OpenPose run on a video writes <video>_<12 digits>_keypoints.json, with its own spacing
  // and keys; here into the camera that had no detector (the manifest does not list it).
  const fs::path op = dir / "side" / "openpose_body25";
  fs::create_directories(op);
  std::string pose = "[";
  for (int k = 0; k < 25; ++k) pose += std::string(k ? "," : "") + std::to_string(10 + k) + ".5," + std::to_string(20 + k) + ",0.75";
  pose += "]";
  for (int i = 0; i < 3; ++i) {
    char name[64];
    std::snprintf(name, sizeof(name), "movie_%012d_keypoints.json", i);
    const std::string people =
        i == 1 ? "" : "{\"person_id\":[-1],\"pose_keypoints_2d\":" + pose + ",\"face_keypoints_2d\":[],"
                      "\"hand_left_keypoints_2d\":[],\"hand_right_keypoints_2d\":[],\"pose_keypoints_3d\":[],"
                      "\"face_keypoints_3d\":[],\"hand_left_keypoints_3d\":[],\"hand_right_keypoints_3d\":[]}";
    WriteAll(op / name, "{\n    \"version\":1.3,\n    \"people\":[" + people + "],\n    \"part_candidates\":[]\n}\n");
  }
  WriteAll(op / "notes.txt", "not a keypoints file: ignored");
  std::string error;
  auto reader = SequenceReader::Open(dir.string(), &error);
  ASSERT_TRUE(reader) << error;
  EXPECT_EQ(reader->cameras()[1].detectors, (std::vector<std::string>{"openpose_body25"}));
  WorldFrame f;
  ASSERT_TRUE(reader->Read(2, &f, &error)) << error;
  ASSERT_TRUE(f.cameras[1].detections.openpose_body25);
  ASSERT_EQ(f.cameras[1].detections.openpose_body25->size(), 1u);
  const common::KeypointDetection& p = f.cameras[1].detections.openpose_body25->front();
  EXPECT_EQ(p.keypoints_px[3], Eigen::Vector2d(13.5, 23.0));
  EXPECT_EQ(p.confidence[24], 0.75);
  EXPECT_FALSE(f.cameras[1].detections.kinect_skeleton);
  ASSERT_TRUE(reader->Read(1, &f, &error)) << error;
  EXPECT_TRUE(f.cameras[1].detections.openpose_body25->empty());

  // OpenPose on the color/ folder (--image_dir) names the files after the images.
  EXPECT_EQ(OpenPoseFrameNumber("000042_keypoints.json"), 42);
  EXPECT_EQ(OpenPoseFrameNumber("cam_000000000007_keypoints.json"), 7);
  EXPECT_FALSE(OpenPoseFrameNumber("keypoints.json"));
  EXPECT_FALSE(OpenPoseFrameNumber("abc_keypoints.json"));
  EXPECT_FALSE(OpenPoseFrameNumber("000001_keypoints.json.bak"));
}

TEST(SequenceDetectorsTest, BadDetectorFilesFailAtOpenNamingTheFile) {
  const testing::TempDir tmp;
  const fs::path dir = tmp / "seq";
  RenderAndWrite(dir, /*ground_truth=*/true);
  const fs::path kinect = dir / "cam" / "kinect_skeleton.jsonl";
  const fs::path op = dir / "cam" / "openpose_body25";
  const std::string kinect_text = ReadAll(kinect);

  // Truncated: a line short, and cut in the middle of a line.
  WriteAll(kinect, kinect_text.substr(0, kinect_text.rfind('\n', kinect_text.size() - 2) + 1));
  std::string e = OpenError(dir);
  EXPECT_NE(e.find(kinect.string() + ": 2 line(s), but manifest.json says 3 frame(s)"), std::string::npos) << e;
  WriteAll(kinect, kinect_text.substr(0, kinect_text.size() / 2));
  e = OpenError(dir);
  EXPECT_NE(e.find(kinect.string() + ":"), std::string::npos) << e;
  EXPECT_NE(e.find("not valid JSON"), std::string::npos) << e;
  // A joint missing, and a confidence out of range.
  nlohmann::json first = nlohmann::json::parse(kinect_text.substr(0, kinect_text.find('\n')));
  first["users"][0]["joints_camera_m"].erase("neck");
  WriteAll(kinect, first.dump() + kinect_text.substr(kinect_text.find('\n')));
  e = OpenError(dir);
  EXPECT_NE(e.find(kinect.string() + ":1: users[0].joints_camera_m.neck: missing"), std::string::npos) << e;
  // Listed in the manifest but gone.
  fs::remove(kinect);
  e = OpenError(dir);
  EXPECT_NE(e.find(kinect.string() + ": missing (manifest.json lists kinect_skeleton for camera \"cam\")"),
            std::string::npos)
      << e;
  WriteAll(kinect, kinect_text);

  // OpenPose: a file missing, one of another model, bad JSON.
  const std::string keypoints = ReadAll(op / OpenPoseFileName(1));
  fs::remove(op / OpenPoseFileName(1));
  e = OpenError(dir);
  EXPECT_NE(e.find(op.string() + ": 2 *_keypoints.json file(s), but manifest.json says 3 frame(s)"), std::string::npos)
      << e;
  WriteAll(op / OpenPoseFileName(1), R"({"version":1.3,"people":[{"pose_keypoints_2d":[1,2,0.5]}]})");
  e = OpenError(dir);
  EXPECT_NE(e.find((op / OpenPoseFileName(1)).string() + ": people[0].pose_keypoints_2d: expected 75 numbers"),
            std::string::npos)
      << e;
  WriteAll(op / OpenPoseFileName(1), "{\"people\":[");
  e = OpenError(dir);
  EXPECT_NE(e.find((op / OpenPoseFileName(1)).string() + ": not valid JSON"), std::string::npos) << e;
  // A gap in the numbering.
  WriteAll(op / OpenPoseFileName(1), keypoints);
  fs::rename(op / OpenPoseFileName(2), op / OpenPoseFileName(5));
  e = OpenError(dir);
  EXPECT_NE(e.find("expected consecutive frame numbers"), std::string::npos) << e;
  fs::rename(op / OpenPoseFileName(5), op / OpenPoseFileName(2));
  std::string error;
  EXPECT_TRUE(SequenceReader::Open(dir.string(), &error)) << error;
}

}  // namespace
}  // namespace posebench::sim
