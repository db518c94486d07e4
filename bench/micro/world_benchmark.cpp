// Whole-frame cost as a user pays it: one person (the real avatar) in the furnished room with
// shadows and textures on, colour + depth + labels read back, sensor noise and ground truth.
// Items/s are frames/s on one core; run two processes (taskset -c 0 / -c 1) for both cores.
#include <benchmark/benchmark.h>

#include "sim/world.h"

namespace posebench::sim {
namespace {

std::string ScenarioText(const char* camera) {
  return std::string(R"(
name: bench
fps: 30
frames: 100000
seed: 1
people:
  - preset: default
    motion: [{clip: wave, duration_s: 4}]
props:
  - {kind: chair, position_m: [1.0, 0, -0.5]}
cameras:
)") + camera;
}

void RunWorld(benchmark::State& state, const std::string& yaml) {
  Scenario s;
  std::string error;
  if (!ParseScenario(yaml, "bench.yaml", &s, &error)) {
    state.SkipWithError(error.c_str());
    return;
  }
  auto world = World::Create(s, WorldOptions{}, &error);
  if (!world) {
    state.SkipWithError(error.c_str());
    return;
  }
  WorldFrame frame;
  int i = 0;
  world->RenderFrame(i++, &frame);  // first frame allocates
  for (auto _ : state) {
    world->RenderFrame(i++ % 120, &frame);
    benchmark::DoNotOptimize(frame.cameras.front().bgr.data);
  }
  state.SetItemsProcessed(state.iterations());
}

void BM_WorldFrame_Kinect640x480(benchmark::State& state) {
  RunWorld(state, ScenarioText("  - {name: k, model: kinect_v1, position_m: [0, 1.2, 2.5], look_at_m: [0, 1, 0]}\n"));
}
void BM_WorldFrame_Pinhole320x240(benchmark::State& state) {
  RunWorld(state, ScenarioText("  - {name: p, model: pinhole, width_px: 320, height_px: 240, hfov_deg: 57, "
                               "position_m: [0, 1.2, 2.5], look_at_m: [0, 1, 0]}\n"));
}
void BM_WorldFrame_Fisheye640x480(benchmark::State& state) {
  RunWorld(state, ScenarioText("  - {name: f, model: fisheye, fov_deg: 185, rig: robot, robot_xz_m: [0, 2.5], "
                               "height_m: 1.3}\n"));
}

BENCHMARK(BM_WorldFrame_Pinhole320x240)->Unit(benchmark::kMillisecond)->MinTime(2.0);
BENCHMARK(BM_WorldFrame_Kinect640x480)->Unit(benchmark::kMillisecond)->MinTime(2.0);
BENCHMARK(BM_WorldFrame_Fisheye640x480)->Unit(benchmark::kMillisecond)->MinTime(2.0);

}  // namespace
}  // namespace posebench::sim
