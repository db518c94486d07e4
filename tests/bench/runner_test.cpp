#include "bench/runner.h"

#include <gtest/gtest.h>

#include <memory>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

namespace posebench::bench {
namespace {

// Frames without a renderer: one 8 x 6 depth camera, one person in its view.
class FakeSource final : public FrameSource {
 public:
  const std::string& ScenarioName() const override { return name_; }
  std::string ScenarioFile() const override { return "fake.yaml"; }
  int NumFrames() const override { return 3; }
  double Fps() const override { return 10.0; }
  std::string Origin() const override { return "fake"; }
  std::string RendererDescription() const override { return "none"; }
  bool Read(int index, sim::WorldFrame* frame, std::string*) override {
    frame->index = index;
    frame->time_s = index / 10.0;
    frame->cameras.resize(1);
    sim::CameraFrame& c = frame->cameras[0];
    c.name = "cam";
    c.model = common::PinholeCamera::KinectV1();
    c.bgr = cv::Mat(6, 8, CV_8UC3, cv::Scalar::all(index));
    c.depth_m = cv::Mat(6, 8, CV_32F, cv::Scalar(2.0));
    sim::PersonTruth p;
    p.person_id = 1;
    p.joints_world_m.fill(Eigen::Vector3d::Zero());
    p.end_sites_world_m.fill(Eigen::Vector3d::Zero());
    sim::PersonView v;
    v.joints_camera_m.fill(Eigen::Vector3d::Zero());
    v.joints_px.fill(Eigen::Vector2d::Zero());
    v.mask_pixels = 20;
    p.views = {v};
    frame->people = {p};
    return true;
  }

 private:
  std::string name_ = "fake";
};

// Says the torso faces camera `camera` head-on, in every frame.
class NamesCamera final : public common::Estimator {
 public:
  explicit NamesCamera(int camera) : camera_(camera) {}
  std::string Name() const override { return "names_camera"; }
  common::Inputs Needs() const override { return 0; }
  common::Outputs Gives() const override { return static_cast<common::Outputs>(common::Output::kTorsoYaw); }
  std::vector<std::pair<std::string, std::string>> OptionValues() const override { return {}; }
  void Reset(const common::Background&) override {}
  common::Estimate Process(const common::Observation&) override {
    common::Estimate e;
    e.valid = true;
    e.AddPerson(camera_).torso_yaw_rad = 0.0;
    return e;
  }

 private:
  int camera_;
};

EstimatorInfo NamesCameraInfo(int camera) {
  EstimatorInfo info;
  info.name = "names_camera";
  info.gives = static_cast<common::Outputs>(common::Output::kTorsoYaw);
  info.create = [camera](const OptionSettings&, std::string*) -> std::unique_ptr<common::Estimator> {
    return std::make_unique<NamesCamera>(camera);
  };
  return info;
}

// An estimate that names a camera the sequence lacks is the estimator's bug: the run fails
// with a message, rather than scoring the frame as one without the person.
TEST(RunnerTest, AnEstimateNamingACameraTheSequenceLacksFailsTheRun) {
  RunSequenceOptions options;
  options.reference_every_n_frames = 0;
  const EstimatorInfo bad = NamesCameraInfo(1);
  FakeSource source;
  SequenceRunResult result;
  std::string error;
  EXPECT_FALSE(RunSequence(source, {EstimatorSpec{&bad, {}}}, options, &result, &error));
  EXPECT_NE(error.find("names_camera on fake"), std::string::npos) << error;
  EXPECT_NE(error.find("frame 0"), std::string::npos) << error;
  EXPECT_NE(error.find("names camera 1, but the sequence has 1 camera"), std::string::npos) << error;

  const EstimatorInfo good = NamesCameraInfo(0);
  FakeSource again;
  ASSERT_TRUE(RunSequence(again, {EstimatorSpec{&good, {}}}, options, &result, &error)) << error;
  ASSERT_EQ(result.estimators.size(), 1u);
  EXPECT_EQ(result.estimators[0].scorer->frames(), 3);
  EXPECT_EQ(result.estimators[0].scorer->CountsJson()["frames_valid_person_present"], 3);
}

}  // namespace
}  // namespace posebench::bench
