// The runner hands every estimator its sequence's background frames at Reset (FrameSource::
// Background), from a live World and from a sequence folder alike; export writes them.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>

#include "bench/export_command.h"
#include "bench/render_command.h"
#include "bench/runner.h"
#include "sim/scenario/scenario.h"
#include "sim/sequence/sequence_reader.h"
#include "sim/sequence/sequence_writer.h"
#include "sim/world.h"
#include "tests/testing/temp_dir.h"
#include "tests/testing/tiny_scenario.h"

namespace posebench::bench {
namespace {

namespace fs = std::filesystem;

// The tiny scenario with background_frames in its camera's block.
std::string WithBackground(const std::string& name, int n) {
  std::string yaml = testing::TinyScenario(name);
  const std::string end = "look_at_m: [0, 1, 0]}";
  const std::size_t at = yaml.rfind(end);
  EXPECT_NE(at, std::string::npos);
  yaml.replace(at, end.size(), "look_at_m: [0, 1, 0], background_frames: " + std::to_string(n) + "}");
  return yaml;
}

// What a Reset handed over, kept as the Background doc allows (shallow copies).
struct Record {
  int resets = 0;
  common::Background background;
  int frames = 0;
};

class RecordsBackground final : public common::Estimator {
 public:
  explicit RecordsBackground(Record* record) : record_(record) {}
  std::string Name() const override { return "records_background"; }
  common::Inputs Needs() const override { return 0; }
  common::Outputs Gives() const override { return static_cast<common::Outputs>(common::Output::kTorsoYaw); }
  std::vector<std::pair<std::string, std::string>> OptionValues() const override { return {}; }
  void Reset(const common::Background& background) override {
    ++record_->resets;
    record_->background = background;
  }
  common::Estimate Process(const common::Observation&) override {
    ++record_->frames;
    common::Estimate e;
    e.Fail(common::Failure::kNoPersonFound);
    return e;
  }

 private:
  Record* record_;
};

EstimatorInfo RecordsInfo(Record* record) {
  EstimatorInfo info;
  info.name = "records_background";
  info.gives = static_cast<common::Outputs>(common::Output::kTorsoYaw);
  info.create = [record](const OptionSettings&, std::string*) -> std::unique_ptr<common::Estimator> {
    return std::make_unique<RecordsBackground>(record);
  };
  return info;
}

std::unique_ptr<sim::World> MakeWorld(const fs::path& yaml) {
  sim::Scenario scenario;
  std::string error;
  EXPECT_TRUE(sim::LoadScenario(yaml.string(), &scenario, &error)) << error;
  auto world = sim::World::Create(scenario, sim::WorldOptions{}, &error);
  EXPECT_TRUE(world) << error;
  return world;
}

bool SameBytes(const cv::Mat& a, const cv::Mat& b) {
  if (a.size() != b.size() || a.type() != b.type()) return false;
  return a.empty() || cv::norm(a, b, cv::NORM_INF) == 0.0;
}

bool RunWith(FrameSource& source, Record* record, SequenceRunResult* result) {
  RunSequenceOptions options;
  options.reference_every_n_frames = 0;
  const EstimatorInfo info = RecordsInfo(record);
  std::string error;
  const bool ok = RunSequence(source, {EstimatorSpec{&info, {}}}, options, result, &error);
  EXPECT_TRUE(ok) << error;
  return ok;
}

TEST(RunnerBackgroundTest, EveryEstimatorGetsTheBackgroundAtReset) {
  const testing::TempDir dir;
  const fs::path yaml = dir / "tiny.yaml";
  std::ofstream(yaml) << WithBackground("tiny_background", 3);

  // Live.
  Record live;
  SequenceRunResult live_result;
  {
    auto source = MakeWorldSource(MakeWorld(yaml));
    ASSERT_TRUE(RunWith(*source, &live, &live_result));
  }
  EXPECT_EQ(live.resets, 1);
  EXPECT_EQ(live.frames, 3);
  ASSERT_EQ(live.background.cameras.size(), 1u);
  ASSERT_EQ(live.background.Frames(0).size(), 3u);
  common::Background expected;
  auto world = MakeWorld(yaml);
  sim::BackgroundOf(world.get(), &expected);
  for (int k = 0; k < 3; ++k) {
    const common::CameraObservation& got = live.background.cameras[0][k];
    EXPECT_EQ(got.name, "cam");
    EXPECT_TRUE(SameBytes(got.bgr, expected.cameras[0][k].bgr)) << k;
    EXPECT_TRUE(SameBytes(got.depth_m, expected.cameras[0][k].depth_m)) << k;
    EXPECT_FALSE(got.depth_m.empty());
  }

  // From the folder `posebench render` writes: the same images, the same observation hash,
  // which is the manifest's.
  const fs::path seq = dir / "seq";
  sim::SequenceWriterOptions wo;
  wo.movie = false;
  wo.contact_sheet = false;
  ASSERT_EQ(RenderScenarioToSequence("render", yaml.string(), seq.string(), false, sim::WorldOptions{}, wo), 0);
  std::string error;
  auto reader = sim::SequenceReader::Open(seq.string(), &error);
  ASSERT_TRUE(reader) << error;
  const std::string manifest_hash = reader->observation_hash();
  Record read;
  SequenceRunResult read_result;
  {
    auto source = MakeSequenceSource(std::move(reader));
    ASSERT_TRUE(RunWith(*source, &read, &read_result));
  }
  ASSERT_EQ(read.background.Frames(0).size(), 3u);
  for (int k = 0; k < 3; ++k) {
    EXPECT_TRUE(SameBytes(read.background.cameras[0][k].bgr, live.background.cameras[0][k].bgr)) << k;
    EXPECT_TRUE(SameBytes(read.background.cameras[0][k].depth_m, live.background.cameras[0][k].depth_m)) << k;
  }
  EXPECT_EQ(live_result.observation_hash, manifest_hash);
  EXPECT_EQ(read_result.observation_hash, manifest_hash);
}

TEST(RunnerBackgroundTest, WithoutBackgroundFramesResetGetsNoneAndTheHashIsUnchanged) {
  const testing::TempDir dir;
  const fs::path absent = dir / "absent.yaml", zero = dir / "zero.yaml";
  std::ofstream(absent) << testing::TinyScenario("tiny_none");
  std::ofstream(zero) << WithBackground("tiny_none", 0);
  Record a, z;
  SequenceRunResult ra, rz;
  {
    auto source = MakeWorldSource(MakeWorld(absent));
    ASSERT_TRUE(RunWith(*source, &a, &ra));
  }
  {
    auto source = MakeWorldSource(MakeWorld(zero));
    ASSERT_TRUE(RunWith(*source, &z, &rz));
  }
  EXPECT_EQ(a.resets, 1);
  EXPECT_TRUE(a.background.cameras.empty());
  EXPECT_TRUE(z.background.cameras.empty());
  EXPECT_EQ(ra.observation_hash, rz.observation_hash);
  // The hash of the frames alone, as before background frames existed.
  auto world = MakeWorld(absent);
  sim::Sha256 sha;
  sim::WorldFrame frame;
  for (int i = 0; i < world->NumFrames(); ++i) {
    world->RenderFrame(i, &frame);
    sim::HashFrameObservation(frame, &sha);
  }
  EXPECT_EQ(ra.observation_hash, sha.HexDigest());
}

TEST(RunnerBackgroundTest, ExportWritesTheBackgroundFrames) {
  const testing::TempDir dir;
  const fs::path yaml = dir / "tiny.yaml";
  std::ofstream(yaml) << WithBackground("tiny_export_background", 2);
  const fs::path out = dir / "export";
  ASSERT_EQ(RunExport({yaml.string(), out.string(), "--quiet", "--no-movie"}), 0);
  for (const char* f : {"cam/background/color/000000.png", "cam/background/color/000001.png",
                        "cam/background/depth_mm/000001.png", "cam/background/depth_m/000001.f32"}) {
    EXPECT_TRUE(fs::exists(out / f)) << f;
  }
  std::ifstream in(out / "manifest.json");
  const nlohmann::json manifest = nlohmann::json::parse(in);
  EXPECT_EQ(manifest["cameras"][0]["background_frames"], 2);
  EXPECT_EQ(manifest["ground_truth"], false);
  std::string error;
  auto reader = sim::SequenceReader::Open(out.string(), &error);
  ASSERT_TRUE(reader) << error;
  common::Background read;
  ASSERT_TRUE(reader->ReadBackground(&read, &error)) << error;
  common::Background live;
  auto world = MakeWorld(yaml);
  sim::BackgroundOf(world.get(), &live);
  ASSERT_EQ(read.Frames(0).size(), 2u);
  for (int k = 0; k < 2; ++k) {
    EXPECT_TRUE(SameBytes(read.cameras[0][k].bgr, live.cameras[0][k].bgr)) << k;
    EXPECT_TRUE(SameBytes(read.cameras[0][k].depth_m, live.cameras[0][k].depth_m)) << k;
  }
  std::string hash;
  ASSERT_TRUE(reader->ComputeObservationHash(&hash, &error)) << error;
  EXPECT_EQ(hash, manifest["observation_hash_sha256"]);
}

}  // namespace
}  // namespace posebench::bench
