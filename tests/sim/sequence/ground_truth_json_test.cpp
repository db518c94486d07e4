// The objects of the ground-truth JSON (sim/sequence/ground_truth_json.h): written only for a
// sequence with bottles, read back exactly, bad values named by key; and through a written
// sequence folder (object_id images, the truth lines) back to the live frames.
#include "sim/sequence/ground_truth_json.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <functional>
#include <string>

#include "sim/scenario/scenario.h"
#include "sim/sequence/sequence_reader.h"
#include "sim/sequence/sequence_writer.h"

namespace posebench::sim {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

WorldFrame FrameWithObjects() {
  WorldFrame f;
  f.index = 7;
  f.time_s = 0.7;
  f.cameras.resize(2);
  f.cameras[0].name = "cam";
  f.cameras[1].name = "side";
  ObjectTruth o;
  o.object_id = 2;
  o.prop_index = 5;
  o.in_empty_scene = false;
  o.held_by = 1;
  o.T_world_object.linear() = Eigen::AngleAxisd(0.3, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  o.T_world_object.translation() = Eigen::Vector3d(0.1, 1.2, -0.4);
  o.views.resize(2);
  o.views[0].box = cv::Rect(10, 20, 5, 30);
  o.views[0].visible_pixels = 120;
  f.objects.push_back(o);
  return f;
}

TEST(GroundTruthJsonTest, ObjectsRoundTrip) {
  const WorldFrame f = FrameWithObjects();
  const json line = FrameTruthToJson(f);
  ASSERT_TRUE(line.contains("objects"));
  EXPECT_EQ(line["objects"][0]["views"]["side"]["box"], nullptr);
  WorldFrame back;
  std::string error;
  ASSERT_TRUE(FrameTruthFromJson(json::parse(line.dump()), {"cam", "side"}, &back, &error)) << error;
  ASSERT_EQ(back.objects.size(), 1u);
  const ObjectTruth& o = back.objects[0];
  EXPECT_EQ(o.object_id, 2);
  EXPECT_EQ(o.prop_index, 5);
  EXPECT_EQ(o.kind, "bottle");
  EXPECT_FALSE(o.in_empty_scene);
  EXPECT_EQ(o.held_by, 1);
  EXPECT_TRUE(o.T_world_object.matrix().isApprox(f.objects[0].T_world_object.matrix(), 1e-5));
  ASSERT_EQ(o.views.size(), 2u);
  EXPECT_EQ(o.views[0].box, cv::Rect(10, 20, 5, 30));
  EXPECT_EQ(o.views[0].visible_pixels, 120);
  EXPECT_TRUE(o.views[1].box.empty());
  EXPECT_EQ(o.views[1].visible_pixels, 0);
  // A frame without objects writes no key, and reading it clears them.
  WorldFrame none = f;
  none.objects.clear();
  const json plain = FrameTruthToJson(none);
  EXPECT_FALSE(plain.contains("objects"));
  ASSERT_TRUE(FrameTruthFromJson(plain, {"cam", "side"}, &back, &error)) << error;
  EXPECT_TRUE(back.objects.empty());
}

TEST(GroundTruthJsonTest, BadObjectsAreNamedByKey) {
  const json good = FrameTruthToJson(FrameWithObjects());
  struct Case {
    const char* what;
    std::function<void(json*)> spoil;
    const char* message;
  };
  const Case cases[] = {
      {"not an array", [](json* j) { (*j)["objects"] = 3; }, "objects: expected an array"},
      {"id out of range", [](json* j) { (*j)["objects"][0]["object_id"] = 0; }, "objects[0].object_id: expected an object id from 1 to 255"},
      {"missing key", [](json* j) { (*j)["objects"][0].erase("held_by"); }, "objects[0].held_by"},
      {"unknown key", [](json* j) { (*j)["objects"][0]["colour"] = 1; }, "colour"},
      {"pixels without a box", [](json* j) { (*j)["objects"][0]["views"]["side"]["visible_pixels"] = 4; },
       "objects[0].views.side: expected a box exactly when visible_pixels > 0"},
      {"negative pixels", [](json* j) { (*j)["objects"][0]["views"]["cam"]["visible_pixels"] = -1; },
       "objects[0].views.cam.visible_pixels"},
      {"a camera missing", [](json* j) { (*j)["objects"][0]["views"].erase("side"); }, "objects[0].views.side: missing"},
      {"an unknown camera", [](json* j) { (*j)["objects"][0]["views"]["top"] = (*j)["objects"][0]["views"]["cam"]; },
       "objects[0].views.top: not a camera of the sequence"},
      {"an id twice", [](json* j) { (*j)["objects"].push_back((*j)["objects"][0]); }, "objects[1].object_id"},
      {"not rigid", [](json* j) { (*j)["objects"][0]["T_world_object"][0][0] = 2.0; }, "objects[0].T_world_object"},
  };
  for (const Case& c : cases) {
    json line = good;
    c.spoil(&line);
    WorldFrame out;
    std::string error;
    EXPECT_FALSE(FrameTruthFromJson(line, {"cam", "side"}, &out, &error)) << c.what;
    EXPECT_NE(error.find(c.message), std::string::npos) << c.what << ": " << error;
  }
}

TEST(GroundTruthJsonTest, ASequenceWithBottlesReadsBackItsObjectsAndObjectIds) {
  const std::string yaml = R"(
name: objects_sequence
fps: 10
frames: 3
seed: 2
light: {shadows: false}
people:
  - preset: default
props:
  - {kind: bottle, position_m: [0.3, 0.9, 0.6], in_empty_scene: false}
cameras:
  - name: cam
    model: pinhole
    width_px: 160
    height_px: 120
    hfov_deg: 70
    position_m: [0.0, 1.3, 2.6]
    look_at_m: [0.0, 1.0, 0.0]
)";
  Scenario scenario;
  std::string error;
  ASSERT_TRUE(ParseScenario(yaml, "objects_sequence.yaml", &scenario, &error)) << error;
  auto world = World::Create(scenario, WorldOptions{}, &error);
  ASSERT_TRUE(world) << error;
  const fs::path dir = fs::path(testing::TempDir()) / "objects_sequence";
  fs::remove_all(dir);
  SequenceWriterOptions options;
  options.movie = false;
  options.contact_sheet = false;
  options.overwrite = true;
  auto writer = SequenceWriter::Open(dir.string(), scenario, options, &error);
  ASSERT_TRUE(writer) << error;
  std::vector<WorldFrame> live(3);
  for (int i = 0; i < 3; ++i) {
    world->RenderFrame(i, &live[static_cast<std::size_t>(i)]);
    live[static_cast<std::size_t>(i)].cameras[0].exact.object_id = live[static_cast<std::size_t>(i)].cameras[0].exact.object_id.clone();
    ASSERT_TRUE(writer->Write(live[static_cast<std::size_t>(i)], &error)) << error;
  }
  ASSERT_TRUE(writer->Finish(&error)) << error;
  EXPECT_TRUE(fs::is_directory(dir / "cam" / "object_id"));
  auto reader = SequenceReader::Open(dir.string(), &error);
  ASSERT_TRUE(reader) << error;
  for (int i = 0; i < 3; ++i) {
    WorldFrame back;
    ASSERT_TRUE(reader->Read(i, &back, &error)) << error;
    const WorldFrame& f = live[static_cast<std::size_t>(i)];
    ASSERT_EQ(back.objects.size(), 1u);
    EXPECT_EQ(back.objects[0].object_id, 1);
    EXPECT_FALSE(back.objects[0].in_empty_scene);
    EXPECT_EQ(back.objects[0].views[0].box, f.objects[0].views[0].box);
    EXPECT_EQ(back.objects[0].views[0].visible_pixels, f.objects[0].views[0].visible_pixels);
    EXPECT_GT(back.objects[0].views[0].visible_pixels, 0);
    EXPECT_EQ(cv::norm(back.cameras[0].exact.object_id, f.cameras[0].exact.object_id, cv::NORM_INF), 0.0);
  }
  fs::remove_all(dir);
}

}  // namespace
}  // namespace posebench::sim
