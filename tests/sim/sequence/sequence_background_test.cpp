// Background frames in sequence folders: SequenceWriter::WriteBackground and
// SequenceReader::ReadBackground, their files, manifest counts and hashes.
#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

#include "sim/sequence/sequence_reader.h"
#include "sim/sequence/sequence_writer.h"
#include "sim/sequence/sha256.h"
#include "sim/world.h"
#include "tests/testing/temp_dir.h"
#include "tests/testing/write_sequence.h"

namespace posebench::sim {
namespace {

namespace fs = std::filesystem;

// A depth camera on a tilting head (its pose moves after frame 0) and a colour-only fish-eye.
std::string Scene(const std::string& cam_extra, const std::string& fish_extra) {
  return R"(
name: background_seq
fps: 10
frames: 3
seed: 9
room: {floor: true, walls: false, clutter: false}
people:
  - preset: default
    motion: [{clip: wave, side: right, duration_s: 2}]
props:
  - {kind: chair, position_m: [0.6, 0, -0.5]}
cameras:
  - name: cam
    model: pinhole
    width_px: 160
    height_px: 120
    hfov_deg: 60
    rig: tilting_head
    robot_xz_m: [0.0, 2.8]
    robot_yaw_deg: 180
    height_m: 1.2
    tilt_deg: [0, 20]
    tilt_hold_s: 0.08
)" + cam_extra + R"(
  - name: fish
    model: fisheye
    width_px: 128
    height_px: 96
    fov_deg: 185
    position_m: [0.5, 1.3, 2.5]
    look_at_m: [0.0, 1.0, 0.0]
)" + fish_extra;
}
const std::string kWithBackground = Scene("    background_frames: 2\n", "    background_frames: 1\n");

bool SameBytes(const cv::Mat& a, const cv::Mat& b) {
  if (a.empty() || b.empty()) return a.empty() && b.empty();
  if (a.size() != b.size() || a.type() != b.type()) return false;
  for (int r = 0; r < a.rows; ++r) {
    if (std::memcmp(a.ptr(r), b.ptr(r), a.cols * a.elemSize()) != 0) return false;
  }
  return true;
}

using testing::WrittenSequence;

/// Renders yaml into dir; write_background = false leaves WriteBackground uncalled.
WrittenSequence RenderAndWrite(const std::string& yaml, const fs::path& dir, bool ground_truth,
                               bool write_background = true) {
  return testing::WriteSequence(yaml, "background_seq.yaml", dir, {ground_truth, write_background});
}

nlohmann::json Manifest(const fs::path& dir) {
  std::ifstream in(dir / "manifest.json");
  return nlohmann::json::parse(in);
}

TEST(SequenceBackgroundTest, WritesAndReadsBackTheSameImages) {
  const testing::TempDir root;
  const WrittenSequence w = RenderAndWrite(kWithBackground, root / "seq", true);
  const fs::path seq = root / "seq";
  for (const char* f : {"cam/background/color/000000.png", "cam/background/color/000001.png",
                        "cam/background/depth_m/000001.f32", "cam/background/depth_mm/000001.png",
                        "fish/background/color/000000.png"}) {
    EXPECT_TRUE(fs::exists(seq / f)) << f;
  }
  EXPECT_FALSE(fs::exists(seq / "cam/background/color/000002.png"));
  EXPECT_FALSE(fs::exists(seq / "fish/background/depth_m"));  // colour only
  EXPECT_FALSE(fs::exists(seq / "cam/background/person_id"));  // no one to label
  const nlohmann::json manifest = Manifest(seq);
  EXPECT_EQ(manifest["cameras"][0]["background_frames"], 2);
  EXPECT_EQ(manifest["cameras"][1]["background_frames"], 1);

  std::string error;
  auto reader = SequenceReader::Open(seq.string(), &error);
  ASSERT_TRUE(reader) << error;
  EXPECT_EQ(reader->cameras()[0].background_frames, 2);
  EXPECT_EQ(reader->cameras()[1].background_frames, 1);
  common::Background read;
  ASSERT_TRUE(reader->ReadBackground(&read, &error)) << error;
  ASSERT_EQ(read.cameras.size(), 2u);
  WorldFrame frame0;
  ASSERT_TRUE(reader->Read(0, &frame0, &error)) << error;
  for (std::size_t ci = 0; ci < 2; ++ci) {
    ASSERT_EQ(read.cameras[ci].size(), w.background.cameras[ci].size()) << ci;
    for (std::size_t k = 0; k < read.cameras[ci].size(); ++k) {
      const common::CameraObservation& a = w.background.cameras[ci][k];
      const common::CameraObservation& b = read.cameras[ci][k];
      EXPECT_EQ(a.name, b.name);
      EXPECT_TRUE(SameBytes(a.bgr, b.bgr)) << ci << " " << k;
      EXPECT_TRUE(SameBytes(a.depth_m, b.depth_m)) << ci << " " << k;
      EXPECT_TRUE(a.T_world_camera.matrix() == b.T_world_camera.matrix()) << ci << " " << k;
      EXPECT_TRUE(b.T_world_camera.matrix() == frame0.cameras[ci].T_world_camera.matrix());
    }
  }
  EXPECT_FALSE(read.cameras[0][0].depth_m.empty());
  EXPECT_TRUE(read.cameras[1][0].depth_m.empty());
}

TEST(SequenceBackgroundTest, HashesCoverTheBackgroundAndAreUnchangedWithout) {
  const testing::TempDir root;
  const WrittenSequence with = RenderAndWrite(kWithBackground, root / "with", true);
  const WrittenSequence without = RenderAndWrite(Scene("", ""), root / "without", true);
  const WrittenSequence zero = RenderAndWrite(Scene("    background_frames: 0\n", ""), root / "zero", true);
  const WrittenSequence uncalled = RenderAndWrite(Scene("", ""), root / "uncalled", true, false);
  // Without background frames the hashes are what they were before they existed.
  EXPECT_EQ(zero.sequence_hash, without.sequence_hash);
  EXPECT_EQ(uncalled.sequence_hash, without.sequence_hash);
  EXPECT_EQ(zero.observation_hash, without.observation_hash);
  EXPECT_TRUE(without.background.cameras.empty());
  // With them, both hashes move, and the observation hash is the live one, background first.
  EXPECT_NE(with.sequence_hash, without.sequence_hash);
  EXPECT_NE(with.observation_hash, without.observation_hash);
  EXPECT_EQ(with.observation_hash, with.live_observation_hash);
  std::string error, read_hash;
  auto reader = SequenceReader::Open((root / "with").string(), &error);
  ASSERT_TRUE(reader) << error;
  ASSERT_TRUE(reader->ComputeObservationHash(&read_hash, &error)) << error;
  EXPECT_EQ(read_hash, with.observation_hash);
  // An export: observations only, its sequence hash its observation hash.
  const WrittenSequence exported = RenderAndWrite(kWithBackground, root / "export", false);
  EXPECT_EQ(exported.sequence_hash, exported.observation_hash);
  EXPECT_EQ(exported.observation_hash, with.observation_hash);
  EXPECT_TRUE(fs::exists(root / "export/cam/background/depth_m/000001.f32"));
}

TEST(SequenceBackgroundTest, AMissingOrBrokenBackgroundFileFailsAtOpen) {
  const testing::TempDir root;
  RenderAndWrite(kWithBackground, root / "seq", false);
  const auto open_error = [](const fs::path& dir) {
    std::string error;
    EXPECT_EQ(SequenceReader::Open(dir.string(), &error), nullptr);
    return error;
  };
  const auto copy = [&](const std::string& name) {
    fs::copy(root / "seq", root / name, fs::copy_options::recursive);
    return root / name;
  };
  {
    const fs::path d = copy("missing");
    fs::remove(d / "fish/background/color/000000.png");
    const std::string e = open_error(d);
    EXPECT_NE(e.find("fish/background/color/000000.png: missing"), std::string::npos) << e;
  }
  {
    const fs::path d = copy("short");
    fs::resize_file(d / "cam/background/depth_m/000001.f32", 100);
    const std::string e = open_error(d);
    EXPECT_NE(e.find("cam/background/depth_m/000001.f32: expected 76800 bytes"), std::string::npos) << e;
  }
  for (const char* bad : {"-1", "601", "\"two\""}) {
    const fs::path d = copy(std::string("count") + (bad[0] == '"' ? "s" : bad));
    nlohmann::json manifest = Manifest(d);
    manifest["cameras"][0]["background_frames"] = nlohmann::json::parse(bad);
    std::ofstream(d / "manifest.json", std::ios::trunc) << manifest.dump(2);
    const std::string e = open_error(d);
    EXPECT_NE(e.find("manifest.json: cameras[0].background_frames"), std::string::npos) << bad << ": " << e;
  }
  {
    // A manifest that says more frames than the folder holds names the first one missing.
    const fs::path d = copy("more");
    nlohmann::json manifest = Manifest(d);
    manifest["cameras"][0]["background_frames"] = 3;
    std::ofstream(d / "manifest.json", std::ios::trunc) << manifest.dump(2);
    const std::string e = open_error(d);
    EXPECT_NE(e.find("cam/background/color/000002.png: missing"), std::string::npos) << e;
  }
  {
    // Sequences written before background frames existed have no count: none.
    const fs::path d = copy("old");
    fs::remove_all(d / "cam/background");
    fs::remove_all(d / "fish/background");
    nlohmann::json manifest = Manifest(d);
    for (auto& c : manifest["cameras"]) c.erase("background_frames");
    std::ofstream(d / "manifest.json", std::ios::trunc) << manifest.dump(2);
    std::string error;
    auto reader = SequenceReader::Open(d.string(), &error);
    ASSERT_TRUE(reader) << error;
    common::Background background;
    ASSERT_TRUE(reader->ReadBackground(&background, &error)) << error;
    EXPECT_TRUE(background.cameras.empty());
  }
}

TEST(SequenceBackgroundTest, TheWriterRefusesABackgroundThatDoesNotFit) {
  const testing::TempDir root;
  Scenario scenario;
  std::string error;
  ASSERT_TRUE(ParseScenario(kWithBackground, "background_seq.yaml", &scenario, &error)) << error;
  auto world = World::Create(scenario, WorldOptions{}, &error);
  ASSERT_TRUE(world) << error;
  common::Background background;
  BackgroundOf(world.get(), &background);
  SequenceWriterOptions options;
  options.movie = false;
  options.contact_sheet = false;
  {
    auto writer = SequenceWriter::Open((root / "a").string(), scenario, options, &error);
    ASSERT_TRUE(writer) << error;
    common::Background short_one = background;
    short_one.cameras[0].pop_back();
    EXPECT_FALSE(writer->WriteBackground(short_one, &error));
    EXPECT_NE(error.find("camera 'cam': 1 background frame(s); the scenario asks for 2"), std::string::npos)
        << error;
    common::Background no_depth = background;
    no_depth.cameras[0][1].depth_m.release();
    EXPECT_FALSE(writer->WriteBackground(no_depth, &error));
    EXPECT_NE(error.find("camera 'cam'"), std::string::npos) << error;
    ASSERT_TRUE(writer->WriteBackground(background, &error)) << error;
    EXPECT_FALSE(writer->WriteBackground(background, &error));
    EXPECT_NE(error.find("once, before the first frame"), std::string::npos) << error;
  }
  {
    auto writer = SequenceWriter::Open((root / "b").string(), scenario, options, &error);
    ASSERT_TRUE(writer) << error;
    WorldFrame frame;
    world->RenderFrame(0, &frame);
    ASSERT_TRUE(writer->Write(frame, &error)) << error;
    EXPECT_FALSE(writer->WriteBackground(background, &error));
    EXPECT_NE(error.find("before the first frame"), std::string::npos) << error;
  }
  // Neither writer finished: no folder is left.
  EXPECT_FALSE(fs::exists(root / "a"));
  EXPECT_FALSE(fs::exists(root / "b"));
}

}  // namespace
}  // namespace posebench::sim
