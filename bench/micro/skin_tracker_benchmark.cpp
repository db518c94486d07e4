// Paper 002's speed figures: the skin tracker on one core with four people at the bar, 640x480
// (the paper: "exceeding 20 frames per second" for its whole system; the issue: at least 60
// for the tracker), and what its object colour classes add. Frames of scenarios/ci_bartender.yaml's
// setting rendered once per process: four customers at a 1.05 m bar before a Kinect v1,
// raising hands and touching faces, with the four bottles of scenarios/paper002/bartender_2.yaml
// put out after the 30 empty-bar frames. One iteration is one frame; items/s are frames/s.
#include <benchmark/benchmark.h>

#include <memory>
#include <string>
#include <vector>

#include "algorithms/skin_tracker/colour_classes.h"
#include "algorithms/skin_tracker/skin_tracker.h"
#include "sim/world.h"

namespace posebench::bench {
namespace {

constexpr const char* kBar = R"(
name: four_at_the_bar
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
  - {kind: bottle, position_m: [-0.38, 1.05, 1.5], params: {height_m: 0.30}, color_rgb: [0.10, 0.50, 0.20], in_empty_scene: false}
  - {kind: bottle, position_m: [0.02, 1.05, 1.5], params: {height_m: 0.25}, color_rgb: [0.45, 0.25, 0.08], in_empty_scene: false}
  - {kind: bottle, position_m: [0.38, 1.05, 1.5], params: {height_m: 0.32}, color_rgb: [0.15, 0.30, 0.75], in_empty_scene: false}
  - {kind: bottle, position_m: [0.5, 1.05, 1.55], params: {height_m: 0.28, label: 0}, color_rgb: [0.70, 0.10, 0.12], in_empty_scene: false}
cameras:
  - {name: kinect, model: kinect_v1, position_m: [0.0, 1.5, 2.5], look_at_m: [0.0, 1.45, 0.5], background_frames: 30}
)";
constexpr int kFrames = 60;
constexpr int kFrameStep = 2;

struct Frames {
  std::string error;
  std::vector<sim::WorldFrame> frames;
  std::vector<cv::Mat> empty;
};

const Frames& Render() {
  static std::unique_ptr<Frames> set = [] {
    auto s = std::make_unique<Frames>();
    sim::Scenario scenario;
    if (!sim::ParseScenario(kBar, "four_at_the_bar.yaml", &scenario, &s->error)) return s;
    const auto world = sim::World::Create(scenario, sim::WorldOptions{}, &s->error);
    if (!world) return s;
    common::Background background;
    sim::BackgroundOf(world.get(), &background);
    for (const common::CameraObservation& f : background.Frames(0)) s->empty.push_back(f.bgr.clone());
    s->frames.resize(kFrames);
    for (int i = 0; i < kFrames; ++i) world->RenderFrame(i * kFrameStep, &s->frames[i]);
    return s;
  }();
  return *set;
}

// Arg 1: with the bar's object colour classes (the default); 0: skin only, for the ratio.
void BM_SkinTrackerFourPeople(benchmark::State& state) {
  const Frames& set = Render();
  if (!set.error.empty()) {
    state.SkipWithError(set.error.c_str());
    return;
  }
  skin_tracker::Options options;
  options.track_objects = state.range(0) != 0;
  skin_tracker::SkinTracker tracker{options};
  tracker.Reset(set.empty);
  std::size_t i = 0, blobs = 0;
  for (auto _ : state) {
    if (i == set.frames.size()) {
      tracker.Reset(set.empty);
      i = 0;
    }
    const sim::WorldFrame& f = set.frames[i];
    const skin_tracker::SkinFrame& out = tracker.Process(f.time_s, f.cameras[0].bgr);
    blobs += out.blobs.size();
    ++i;
    benchmark::DoNotOptimize(out);
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["blobs_per_frame"] = benchmark::Counter(static_cast<double>(blobs) / static_cast<double>(state.iterations()));
  state.SetLabel(options.track_objects ? "4 people, 640x480, objects tracked, one core"
                                       : "4 people, 640x480, skin only, one core");
}
BENCHMARK(BM_SkinTrackerFourPeople)->Arg(1)->Arg(0)->Unit(benchmark::kMillisecond);

// ColourClassModel::ClassPosteriors alone, on the same frames with the skin tracker's own
// foreground mask and skin probability of each (the tracker run once per frame before timing,
// so the foreground fraction is the tracker's real one).
void BM_ColourClassPosteriors(benchmark::State& state) {
  struct Inputs {
    std::vector<cv::Mat> foreground, skin;
    double foreground_fraction = 0.0;
  };
  const Frames& set = Render();
  if (!set.error.empty()) {
    state.SkipWithError(set.error.c_str());
    return;
  }
  static const Inputs inputs = [&set] {
    Inputs in;
    skin_tracker::SkinTracker tracker{skin_tracker::Options{}};
    tracker.Reset(set.empty);
    for (const sim::WorldFrame& f : set.frames) {
      tracker.Process(f.time_s, f.cameras[0].bgr);
      in.foreground.push_back(tracker.foreground().clone());
      in.skin.push_back(tracker.skin_probability().clone());
      in.foreground_fraction += static_cast<double>(cv::countNonZero(in.foreground.back())) /
                                static_cast<double>(in.foreground.back().total()) / static_cast<double>(set.frames.size());
    }
    return in;
  }();
  const skin_tracker::ColourClassModel model;
  skin_tracker::ClassPosteriorImages out;
  std::size_t i = 0;
  double object_px = 0.0;
  for (auto _ : state) {
    model.ClassPosteriors(set.frames[i].cameras[0].bgr, inputs.foreground[i], &out, inputs.skin[i]);
    for (int n : out.pixels) object_px += n;
    benchmark::DoNotOptimize(out.labels.data);
    i = (i + 1) % set.frames.size();
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["foreground_fraction"] = benchmark::Counter(inputs.foreground_fraction);
  state.counters["object_px_per_frame"] = benchmark::Counter(object_px / static_cast<double>(state.iterations()));
  state.SetLabel("4 people, 4 bottles, 640x480, with skin, one core");
}
BENCHMARK(BM_ColourClassPosteriors)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace posebench::bench
