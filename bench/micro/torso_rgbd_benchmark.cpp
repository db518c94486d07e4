// Paper 000's speed figures: torso_rgbd (its skin tracker included) on one core, 640x480 RGB-D
// from a Kinect v1, with one and with two users in the office (the paper: "approximately 25
// frames per second for a single user and 18 frames per second for two users" on a 3.5 GHz i7;
// the issue: at least 50 and 36). Frames rendered once per process: the users at 2.3 m raising
// hands and turning their torsos, 30 frames/s, after 30 frames of the empty office. One
// iteration is one frame; items/s are frames/s; users_per_frame counts the users estimated.
#include <benchmark/benchmark.h>

#include <memory>
#include <string>
#include <vector>

#include "algorithms/torso_rgbd/torso_rgbd.h"
#include "sim/world.h"

namespace posebench::bench {
namespace {

constexpr const char* kOffice = R"(
fps: 30
frames: 120
seed: 11
room: {floor: true, walls: true, clutter: true}
props:
  - {kind: table, position_m: [1.6, 0, -0.9], yaw_deg: 15}
  - {kind: chair, position_m: [-1.5, 0, -0.6], yaw_deg: 40}
cameras:
  - {name: kinect, model: kinect_v1, position_m: [0.0, 1.2, 2.3], look_at_m: [0.0, 1.0, 0.0], background_frames: 30}
people:
  - {preset: male_p50, start: {x_m: -0.45, z_m: 0.0, yaw_deg: 10}, motion: [{clip: raise_hand, side: right}, {clip: turn_torso, angle_deg: 40}]}
)";
constexpr const char* kSecondUser = R"(
  - {preset: female_p50, start: {x_m: 0.5, z_m: 0.1, yaw_deg: -15}, motion: [{clip: turn_torso, angle_deg: 40}, {clip: wave, side: left}]}
)";
constexpr int kFrames = 60;
constexpr int kFrameStep = 2;

struct Frames {
  std::string error;
  std::vector<sim::WorldFrame> frames;
  std::vector<common::Observation> observations;  // refer into frames
  std::vector<cv::Mat> empty;
};

const Frames& Render(int users) {
  static std::unique_ptr<Frames> sets[2];
  std::unique_ptr<Frames>& s = sets[users - 1];
  if (s) return *s;
  s = std::make_unique<Frames>();
  sim::Scenario scenario;
  const std::string yaml = std::string("name: office_") + std::to_string(users) + "_users" + kOffice + (users == 2 ? kSecondUser : "");
  if (!sim::ParseScenario(yaml, "office.yaml", &scenario, &s->error)) return *s;
  const auto world = sim::World::Create(scenario, sim::WorldOptions{}, &s->error);
  if (!world) return *s;
  common::Background background;
  sim::BackgroundOf(world.get(), &background);
  for (const common::CameraObservation& f : background.Frames(0)) s->empty.push_back(f.bgr.clone());
  s->frames.resize(kFrames);
  s->observations.resize(kFrames);
  for (int i = 0; i < kFrames; ++i) {
    world->RenderFrame(i * kFrameStep, &s->frames[i]);
    sim::ObservationOf(s->frames[i], &s->observations[i]);
  }
  return *s;
}

void BM_TorsoRgbd(benchmark::State& state) {
  const int users = static_cast<int>(state.range(0));
  const Frames& set = Render(users);
  if (!set.error.empty()) {
    state.SkipWithError(set.error.c_str());
    return;
  }
  torso_rgbd::TorsoTracker tracker{torso_rgbd::Options{}};
  tracker.Reset(set.empty);
  std::size_t i = 0, estimated = 0;
  for (auto _ : state) {
    if (i == set.observations.size()) {
      tracker.Reset(set.empty);
      i = 0;
    }
    const common::CameraObservation& c = set.observations[i].cameras[0];
    const std::vector<torso_rgbd::UserResult>& out = tracker.Process(
        set.observations[i].time_s, c.bgr, c.depth_m, std::get<common::PinholeCamera>(c.model), c.T_world_camera);
    for (const torso_rgbd::UserResult& u : out) estimated += u.ok ? 1 : 0;
    ++i;
    benchmark::DoNotOptimize(out);
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["users_per_frame"] =
      benchmark::Counter(static_cast<double>(estimated) / static_cast<double>(state.iterations()));
  state.SetLabel(std::to_string(users) + (users == 1 ? " user" : " users") + ", 640x480 RGB-D, skin tracker included, one core");
}
BENCHMARK(BM_TorsoRgbd)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->MinTime(2.0);

}  // namespace
}  // namespace posebench::bench
