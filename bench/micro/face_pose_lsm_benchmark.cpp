// Paper 002's face pose, one face update on one core (the issue: at least 200 updates/s): the
// pyramid of the face's region, the affine LSM of its patch into the frame, the head's outline
// and the spherical model's yaw, the face-on check, and a re-seed when it comes (what
// face_pose_lsm::FaceTracker::Update does per face, without the skin tracker before it).
// Frames of a 640x480 Kinect at 1.5 m, the person turning the head from 0 to +60 deg in 10 deg
// steps (scenarios/paper002/head_turning_normal.yaml's setting), rendered once per process;
// the skin tracker's faces and foreground for them are computed once, outside the timing. One
// iteration is one update, the frames played forward and back (the head turns on, then back),
// so that every update matches a frame against its neighbour; items/s are updates/s.
#include <benchmark/benchmark.h>

#include <memory>
#include <string>
#include <vector>

#include "algorithms/face_pose_lsm/face_tracker.h"
#include "algorithms/skin_tracker/skin_tracker.h"
#include "sim/world.h"

namespace posebench::bench {
namespace {

constexpr const char* kHeadTurn = R"(
name: head_turn_kinect
fps: 15
frames: 40
seed: 211
people:
  - preset: female_p95
    start: {x_m: 0.0, z_m: 0.0, yaw_deg: 0}
    motion:
      - {clip: stand, duration_s: 0.5}
      - {clip: head_turn, side: left, hold_s: 0.2}
cameras:
  - {name: kinect, model: kinect_v1, position_m: [0.0, 1.5, 1.5], look_at_m: [0.0, 1.45, 0.0], background_frames: 10}
)";

struct Frames {
  std::string error;
  std::vector<sim::WorldFrame> frames;
  std::vector<cv::Mat> foreground;  // the skin tracker's, per frame
  std::vector<std::vector<face_pose_lsm::FaceObservation>> faces;
  common::CameraModel camera;
  Eigen::Isometry3d T_world_camera = Eigen::Isometry3d::Identity();
};

const Frames& Render() {
  static std::unique_ptr<Frames> set = [] {
    auto s = std::make_unique<Frames>();
    sim::Scenario scenario;
    if (!sim::ParseScenario(kHeadTurn, "head_turn_kinect.yaml", &scenario, &s->error)) return s;
    const auto world = sim::World::Create(scenario, sim::WorldOptions{}, &s->error);
    if (!world) return s;
    common::Background background;
    sim::BackgroundOf(world.get(), &background);
    std::vector<cv::Mat> empty;
    for (const common::CameraObservation& f : background.Frames(0)) empty.push_back(f.bgr);
    skin_tracker::SkinTracker skin{skin_tracker::Options{}};
    skin.Reset(empty);
    s->frames.resize(static_cast<std::size_t>(world->NumFrames()));
    common::Observation o;
    for (int i = 0; i < world->NumFrames(); ++i) {
      world->RenderFrame(i, &s->frames[i]);
      sim::ObservationOf(s->frames[i], &o);
      const skin_tracker::SkinFrame& found = skin.Process(o.time_s, o.cameras[0].bgr);
      s->foreground.push_back(skin.foreground().clone());
      auto& faces = s->faces.emplace_back();
      for (const skin_tracker::ClassifiedBlob& b : found.blobs) {
        faces.push_back({b.track_id, b.mean_px, b.shape_cov_px2, b.blob_class == common::BlobClass::kFace});
      }
      s->camera = o.cameras[0].model;
      s->T_world_camera = o.cameras[0].T_world_camera;
    }
    return s;
  }();
  return *set;
}

void BM_FacePoseLsmUpdate(benchmark::State& state) {
  const Frames& set = Render();
  if (!set.error.empty()) {
    state.SkipWithError(set.error.c_str());
    return;
  }
  face_pose_lsm::FaceTracker tracker{face_pose_lsm::Options{}};
  // Forward and back: 0, 1, ..., n - 1, n - 2, ..., 1, 0, 1, ... The clock runs on (times
  // must increase), and the face is in every frame: it goes on.
  const int n = static_cast<int>(set.frames.size());
  std::int64_t step = 0, updates = 0, with_yaw = 0, iterations = 0;
  double time_s = 0.0;
  for (auto _ : state) {
    const int period = 2 * (n - 1);
    const int k = static_cast<int>(step % period);
    const int i = k < n ? k : period - k;
    ++step;
    time_s += 1.0 / 15.0;
    const auto& results = tracker.Update(time_s, set.frames[i].cameras[0].bgr, set.foreground[i], set.camera,
                                         set.T_world_camera, set.faces[i]);
    for (const face_pose_lsm::FaceResult& r : results) {
      ++updates;
      with_yaw += r.has_yaw;
      iterations += r.match.iterations;
    }
    benchmark::DoNotOptimize(results);
  }
  state.SetItemsProcessed(updates);
  state.counters["with_yaw_percent"] = benchmark::Counter(100.0 * static_cast<double>(with_yaw) / std::max<std::int64_t>(updates, 1));
  state.counters["lsm_iterations"] = benchmark::Counter(static_cast<double>(iterations) / std::max<std::int64_t>(updates, 1));
  state.SetLabel("one face, 640x480 Kinect at 1.5 m, one core");
}
BENCHMARK(BM_FacePoseLsmUpdate)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace posebench::bench
