// Every registered estimator's per-frame cost, with no benchmark code of its own: one case per
// estimator (BM_Estimator/NAME), Process on a fixed set of rendered frames, rendered once per
// process outside the timing loop. The first set is ten frames of the real avatar waving in the
// furnished room, seen by a 640x480 Kinect with sensor noise and both simulated detectors
// (NiTE registering at once), after ten frames of the empty room (every Reset gets them); an estimator that needs what it
// lacks (a fish-eye, several views) gets the same frames with a 185-degree fish-eye added. One
// iteration is one frame, cycling through the set (a new pass is a new sequence: Reset); items/s
// are frames/s on one core. The label names the set and how many of its frames had an estimate.
#include <benchmark/benchmark.h>

#include <memory>
#include <string>
#include <vector>

#include "bench/registry.h"
#include "sim/world.h"

namespace posebench::bench {
namespace {

constexpr const char* kRoom = R"(
fps: 15
frames: 40
seed: 1
people:
  - preset: default
    start: {x_m: 0.2, z_m: 0.0, yaw_deg: 30}
    motion: [{clip: wave, duration_s: 3}]
props:
  - {kind: chair, position_m: [1.0, 0, -0.5]}
  - {kind: table, position_m: [-1.3, 0, -0.8], yaw_deg: 15}
cameras:
  - {name: kinect, model: kinect_v1, position_m: [0, 1.1, 2.8], look_at_m: [0, 1, 0], background_frames: 10,
     detectors: [{name: kinect_skeleton, acquisition_s: 0.1, registration_success_probability: 1,
                  unregistrable_probability: 0}, openpose_body25]}
)";
constexpr const char* kFisheye = R"(
  - {name: fisheye, model: fisheye, width_px: 640, height_px: 480, fov_deg: 185,
     position_m: [0.5, 1.2, 2.6], look_at_m: [0, 1, 0]}
)";
constexpr int kFramesPerSet = 10;
constexpr int kFrameStep = 4;  // frames 0, 4, ..., 36: the arm up, waving and down again

struct FrameSet {
  std::string name, error;
  std::vector<sim::WorldFrame> frames;           // own the images
  std::vector<common::Observation> observations;  // refer into frames
  common::Background background;                 // the empty room (paper 002 learns from it)
};

std::unique_ptr<FrameSet> Render(const std::string& name, const std::string& yaml) {
  auto set = std::make_unique<FrameSet>();
  set->name = name;
  sim::Scenario scenario;
  if (!sim::ParseScenario("name: " + name + yaml, name + ".yaml", &scenario, &set->error)) return set;
  const auto world = sim::World::Create(scenario, sim::WorldOptions{}, &set->error);
  if (!world) return set;
  sim::BackgroundOf(world.get(), &set->background);
  set->frames.resize(kFramesPerSet);
  set->observations.resize(kFramesPerSet);
  for (int i = 0; i < kFramesPerSet; ++i) {
    world->RenderFrame(i * kFrameStep, &set->frames[i]);
    sim::ObservationOf(set->frames[i], &set->observations[i]);
    set->observations[i].frame_index = i;
  }
  return set;
}

// The sets, in order of preference, each rendered on first use.
const FrameSet& Set(int index) {
  static std::unique_ptr<FrameSet> sets[2];
  if (!sets[index]) {
    sets[index] = index == 0 ? Render("kinect640x480", kRoom)
                             : Render("kinect640x480_fisheye640x480", std::string(kRoom) + kFisheye);
  }
  return *sets[index];
}

void RunEstimator(benchmark::State& state, const std::string& name) {
  const EstimatorInfo* info = FindEstimator(name);
  std::string error;
  std::unique_ptr<common::Estimator> estimator = info ? info->create({}, &error) : nullptr;
  if (!estimator) {
    state.SkipWithError((name + ": " + (info ? error : "not registered")).c_str());
    return;
  }
  const FrameSet* set = nullptr;
  std::string missing;
  for (int i = 0; i < 2 && !set; ++i) {
    const FrameSet& candidate = Set(i);
    if (!candidate.error.empty()) {
      state.SkipWithError(candidate.error.c_str());
      return;
    }
    missing = common::MissingInputs(info->needs, candidate.observations.front(), &candidate.background);
    if (missing.empty()) set = &candidate;
  }
  if (!set) {
    state.SkipWithError((name + " " + missing + ": no benchmark frame set has it").c_str());
    return;
  }
  // A first pass allocates the buffers; an estimator that finds nothing would be timed on its
  // failure path, which is not what it costs.
  estimator->Reset(set->background);
  int valid = 0;
  for (const common::Observation& o : set->observations) valid += estimator->Process(o).valid;
  if (valid == 0) {
    state.SkipWithError((name + " gave no estimate on any frame of " + set->name).c_str());
    return;
  }
  std::size_t i = 0;
  for (auto _ : state) {
    if (i == set->observations.size()) {
      estimator->Reset(set->background);
      i = 0;
    }
    common::Estimate estimate = estimator->Process(set->observations[i++]);
    benchmark::DoNotOptimize(estimate);
  }
  state.SetItemsProcessed(state.iterations());
  state.SetLabel(set->name + ", " + std::to_string(valid) + "/" + std::to_string(set->observations.size()) +
                 " frames with an estimate");
}

[[maybe_unused]] const bool kRegistered = [] {
  for (const EstimatorInfo& e : Estimators()) {
    benchmark::RegisterBenchmark(("BM_Estimator/" + e.name).c_str(),
                                 [name = e.name](benchmark::State& state) { RunEstimator(state, name); })
        ->Unit(benchmark::kMillisecond)
        ->MinTime(1.0);
  }
  return true;
}();

}  // namespace
}  // namespace posebench::bench
