// The detector channels end to end: a scenario's `detectors:` reach the kinect_skeleton
// estimator through the harness (live and read back from a sequence folder), posebench export
// writes them, and a detector's files put into a rendered folder reach it through posebench run.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

#include "bench/export_command.h"
#include "bench/registry.h"
#include "bench/render_command.h"
#include "bench/run_command.h"
#include "bench/runner.h"
#include "sim/scenario/scenario.h"
#include "sim/sequence/detections_json.h"
#include "sim/sequence/sequence_reader.h"
#include "tests/testing/temp_dir.h"
#include "tests/testing/tiny_scenario.h"

namespace posebench::bench {
namespace {

namespace fs = std::filesystem;

// The tiny scenario (a person 3 m in front of a depth camera), 6 frames long, with a Kinect
// skeleton that registers at once and OpenPose.
std::string Scene(bool detectors) {
  std::string yaml = testing::TinyScenario("detectors_run");
  const auto replace = [&yaml](const std::string& from, const std::string& to) {
    const std::size_t at = yaml.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    if (at != std::string::npos) yaml.replace(at, from.size(), to);
  };
  replace("frames: 3", "frames: 6");
  if (detectors) {
    replace("look_at_m: [0, 1, 0]}",
            "look_at_m: [0, 1, 0],\n     detectors: [{name: kinect_skeleton, acquisition_s: 0,\n"
            "       registration_success_probability: 1, unregistrable_probability: 0}, openpose_body25]}");
  }
  return yaml;
}

fs::path WriteScenario(const fs::path& dir, bool detectors) {
  const fs::path p = dir / (detectors ? "with.yaml" : "without.yaml");
  std::ofstream(p) << Scene(detectors);
  return p;
}

SequenceRunResult RunKinect(FrameSource& source) {
  EstimatorSpec spec;
  spec.info = FindEstimator("kinect_skeleton");
  EXPECT_TRUE(spec.info);
  RunSequenceOptions options;
  options.reference_every_n_frames = 0;
  SequenceRunResult result;
  std::string error;
  EXPECT_TRUE(RunSequence(source, {spec}, options, &result, &error)) << error;
  return result;
}

std::unique_ptr<FrameSource> Live(const fs::path& yaml) {
  sim::Scenario s;
  std::string error;
  EXPECT_TRUE(sim::LoadScenario(yaml.string(), &s, &error)) << error;
  auto world = sim::World::Create(s, sim::WorldOptions{}, &error);
  EXPECT_TRUE(world) << error;
  return MakeWorldSource(std::move(world));
}

TEST(DetectorsRunTest, KinectSkeletonEstimatorGivesPeopleLiveAndReadBack) {
  const testing::TempDir dir;
  const fs::path yaml = WriteScenario(dir, true);
  auto live_source = Live(yaml);
  const SequenceRunResult live = RunKinect(*live_source);
  ASSERT_EQ(live.estimators.size(), 1u);
  ASSERT_FALSE(live.estimators[0].skipped) << live.estimators[0].skip_reason;
  const nlohmann::json counts = live.estimators[0].scorer->CountsJson();
  EXPECT_EQ(counts["frames"], 6);
  EXPECT_EQ(counts["people_present"], 6);
  // NiTE's one-frame lag: the first frame has no skeleton yet... or has one; most frames match.
  EXPECT_GE(counts["people_matched"].get<int>(), 5) << counts.dump();

  // The same through a rendered sequence folder: same hash, same figures.
  const fs::path seq = dir / "seq";
  sim::SequenceWriterOptions wo;
  wo.movie = false;
  wo.contact_sheet = false;
  ASSERT_EQ(RenderScenarioToSequence("render", yaml.string(), seq.string(), false, sim::WorldOptions{}, wo), 0);
  std::string error;
  auto reader = sim::SequenceReader::Open(seq.string(), &error);
  ASSERT_TRUE(reader) << error;
  EXPECT_EQ(reader->observation_hash(), live.observation_hash);
  auto read_source = MakeSequenceSource(std::move(reader));
  const SequenceRunResult read = RunKinect(*read_source);
  EXPECT_EQ(read.observation_hash, live.observation_hash);
  ASSERT_EQ(read.estimators.size(), 1u);
  EXPECT_EQ(read.estimators[0].scorer->CountsJson(), counts);
  EXPECT_EQ(ResultsJson("s", read, read.estimators[0])["summary"], ResultsJson("s", live, live.estimators[0])["summary"]);
  // The results name the help the estimator had: the detector, its error model and options
  // live; the folder it was read from otherwise.
  const nlohmann::json live_sources = ResultsJson("s", live, live.estimators[0])["sources"];
  ASSERT_EQ(live_sources.size(), 1u);
  EXPECT_EQ(live_sources[0]["detector"], "kinect_skeleton");
  EXPECT_NE(live_sources[0]["model"].get<std::string>().find("sim/sensors/kinect_skeleton.h"), std::string::npos);
  EXPECT_TRUE(live_sources[0]["options"].contains("acquisition_s"));
  const nlohmann::json read_sources = ResultsJson("s", read, read.estimators[0])["sources"];
  ASSERT_EQ(read_sources.size(), 1u);
  EXPECT_NE(read_sources[0]["model"].get<std::string>().find("kinect_skeleton.jsonl"), std::string::npos);

  // Without the detector the estimator is skipped: it has nothing to read.
  auto plain = Live(WriteScenario(dir, false));
  const SequenceRunResult skipped = RunKinect(*plain);
  EXPECT_TRUE(skipped.estimators[0].skipped);
}

TEST(DetectorsRunTest, ExportWritesTheDetectors) {
  const testing::TempDir dir;
  const fs::path yaml = WriteScenario(dir, true);
  const fs::path out = dir / "export";
  ASSERT_EQ(RunExport({yaml.string(), out.string(), "--quiet", "--no-movie"}), 0);
  EXPECT_TRUE(fs::exists(out / "cam" / "kinect_skeleton.jsonl"));
  for (int i = 0; i < 6; ++i) EXPECT_TRUE(fs::exists(out / "cam" / "openpose_body25" / sim::OpenPoseFileName(i))) << i;
  EXPECT_FALSE(fs::exists(out / "ground_truth.jsonl"));
  std::ifstream in(out / "manifest.json");
  const nlohmann::json manifest = nlohmann::json::parse(in);
  EXPECT_EQ(manifest["cameras"][0]["detectors"], nlohmann::json::array({"kinect_skeleton", "openpose_body25"}));
  std::string error;
  auto reader = sim::SequenceReader::Open(out.string(), &error);
  ASSERT_TRUE(reader) << error;
  std::string hash;
  ASSERT_TRUE(reader->ComputeObservationHash(&hash, &error)) << error;
  EXPECT_EQ(hash, manifest["observation_hash_sha256"]);
}

TEST(DetectorsRunTest, ADetectorsFilesPutIntoARenderedFolderReachTheEstimator) {
  // bench/PROTOCOL.md: render without detectors, put a detector's output in (here the
  // simulated one from another render stands in for a real NiTE recording), posebench run.
  const testing::TempDir dir;
  const fs::path with = dir / "with", without = dir / "without";
  sim::SequenceWriterOptions wo;
  wo.movie = false;
  wo.contact_sheet = false;
  ASSERT_EQ(RenderScenarioToSequence("render", WriteScenario(dir, true).string(), with.string(), false,
                                     sim::WorldOptions{}, wo),
            0);
  ASSERT_EQ(RenderScenarioToSequence("render", WriteScenario(dir, false).string(), without.string(), false,
                                     sim::WorldOptions{}, wo),
            0);
  fs::copy_file(with / "cam" / "kinect_skeleton.jsonl", without / "cam" / "kinect_skeleton.jsonl");
  const fs::path run = dir / "run";
  ASSERT_EQ(RunRun({without.string(), "--out", run.string(), "--quiet", "--estimators", "kinect_skeleton"}), 0);
  std::ifstream in(run / "results" / "detectors_run" / "kinect_skeleton.json");
  ASSERT_TRUE(in) << "no results for kinect_skeleton";
  const nlohmann::json results = nlohmann::json::parse(in);
  EXPECT_GE(results["summary"]["counts"]["people_matched"].get<int>(), 5) << results["summary"].dump();
}

}  // namespace
}  // namespace posebench::bench
