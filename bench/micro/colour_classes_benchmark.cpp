// Paper 002's object colour classes (section II-B, algorithms/skin_tracker/colour_classes.h):
// ColourClassModel::ClassPosteriors on 640x480 Kinect frames of four customers at a bar with
// the four bottles of scenarios/paper002/bartender_2.yaml, with the skin tracker's own
// foreground mask and skin probability of each frame (SkinTracker run once per frame before
// timing), so the foreground fraction is the tracker's real one. One iteration is one frame,
// one core; items/s are frames/s. The whole skin tracker must stay above 60 frames/s
// (BM_SkinTrackerFourPeople); this is what the object classes add.
#include <benchmark/benchmark.h>

#include <memory>
#include <string>
#include <vector>

#include "algorithms/skin_tracker/colour_classes.h"
#include "algorithms/skin_tracker/skin_tracker.h"
#include "sim/world.h"

namespace posebench::bench {
namespace {

constexpr const char* kBarWithBottles = R"(
name: four_at_the_bar_with_bottles
fps: 15
frames: 120
seed: 7
people:
  - {preset: male_p50, start: {x_m: -0.75, z_m: 0.6, yaw_deg: 10}, motion: [{clip: raise_hand, side: right}, {clip: hand_to_face}]}
  - {preset: female_p50, start: {x_m: -0.25, z_m: 0.4, yaw_deg: 0}, motion: [{clip: wave, side: left}, {clip: stand, duration_s: 2}]}
  - {preset: male_p05, start: {x_m: 0.25, z_m: 0.7, yaw_deg: -5}, motion: [{clip: hand_to_face, side: left}, {clip: point_sideways}]}
  - {preset: female_p05, start: {x_m: 0.75, z_m: 0.5, yaw_deg: -15}, motion: [{clip: stand, duration_s: 2}, {clip: raise_hand}]}
props:
  - {kind: table, position_m: [0, 0, 1.6], params: {height_m: 1.05, size_x_m: 3.0, size_z_m: 0.5}}
  - {kind: bottle, position_m: [-0.38, 1.05, 1.5], params: {height_m: 0.30}, color_rgb: [0.10, 0.50, 0.20]}
  - {kind: bottle, position_m: [0.02, 1.05, 1.5], params: {height_m: 0.25}, color_rgb: [0.45, 0.25, 0.08]}
  - {kind: bottle, position_m: [0.38, 1.05, 1.5], params: {height_m: 0.32}, color_rgb: [0.15, 0.30, 0.75]}
  - {kind: bottle, position_m: [0.5, 1.05, 1.55], params: {height_m: 0.28, label: 0}, color_rgb: [0.70, 0.10, 0.12]}
cameras:
  - {name: kinect, model: kinect_v1, position_m: [0.0, 1.5, 2.5], look_at_m: [0.0, 1.45, 0.5], background_frames: 30}
)";
constexpr int kFrames = 30;
constexpr int kFrameStep = 4;

struct Frame {
  cv::Mat bgr, foreground, skin;
};
struct Frames {
  std::string error;
  std::vector<Frame> frames;
  double foreground_fraction = 0.0;
};

const Frames& Render() {
  static std::unique_ptr<Frames> set = [] {
    auto s = std::make_unique<Frames>();
    sim::Scenario scenario;
    if (!sim::ParseScenario(kBarWithBottles, "four_at_the_bar_with_bottles.yaml", &scenario, &s->error)) return s;
    const auto world = sim::World::Create(scenario, sim::WorldOptions{}, &s->error);
    if (!world) return s;
    common::Background background;
    sim::BackgroundOf(world.get(), &background);
    std::vector<cv::Mat> empty;
    for (const common::CameraObservation& f : background.Frames(0)) empty.push_back(f.bgr.clone());
    skin_tracker::SkinTracker tracker{skin_tracker::Options{}};
    tracker.Reset(empty);
    sim::WorldFrame wf;
    double fg = 0.0;
    for (int i = 0; i < kFrames; ++i) {
      world->RenderFrame(i * kFrameStep, &wf);
      const cv::Mat& bgr = wf.cameras[0].bgr;
      tracker.Process(wf.time_s, bgr);
      s->frames.push_back({bgr.clone(), tracker.foreground().clone(), tracker.skin_probability().clone()});
      fg += static_cast<double>(cv::countNonZero(tracker.foreground())) / static_cast<double>(bgr.total());
    }
    s->foreground_fraction = fg / kFrames;
    return s;
  }();
  return *set;
}

void BM_ColourClassPosteriors(benchmark::State& state) {
  const Frames& set = Render();
  if (!set.error.empty()) {
    state.SkipWithError(set.error.c_str());
    return;
  }
  const skin_tracker::ColourClassModel model;
  skin_tracker::ClassPosteriorImages out;
  std::size_t i = 0;
  double object_px = 0.0;
  for (auto _ : state) {
    const Frame& f = set.frames[i];
    model.ClassPosteriors(f.bgr, f.foreground, &out, f.skin);
    for (int n : out.pixels) object_px += n;
    benchmark::DoNotOptimize(out.labels.data);
    i = (i + 1) % set.frames.size();
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["foreground_fraction"] = benchmark::Counter(set.foreground_fraction);
  state.counters["object_px_per_frame"] = benchmark::Counter(object_px / static_cast<double>(state.iterations()));
  state.SetLabel("4 people, 4 bottles, 640x480, with skin, one core");
}
BENCHMARK(BM_ColourClassPosteriors)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace posebench::bench
