// The simulated world of one scenario: people (avatar + motion), props, room, light, cameras
// and sensors. For a frame it renders every camera and computes the exact ground truth.
//
// Props stand where the scenario puts them, except while a person's lift_bottle clip holds
// one (sim/motion/clips.h): from the clip's grasp to its release the prop moves rigidly with
// the holding hand's wrist frame, T_world_prop(t) = T_world_wrist(t) * T_wrist_prop, the offset
// taken at the grasp (T_wrist_prop = T_world_wrist(t_grasp)^-1 * T_world_prop_rest); the clip's
// pose at the release equals its pose at the grasp, so the prop is back at rest exactly. Each
// lift_bottle is given its bottle in its own placement frame: where the person's previous
// motion part ended (MakeSequence's rule), so the reach goes to where the bottle really is.
// Bottles carry object ids (ObjectTruth::object_id) in the object-id image.
//
// Ownership: a World owns its avatars, motions, prop meshes and the renderer it draws with
// (one GL context). It is not thread-safe; use one World per thread.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include <Eigen/Geometry>
#include <opencv2/core.hpp>

#include "algorithms/common/camera.h"
#include "algorithms/common/observation.h"
#include "sim/ground_truth.h"
#include "sim/render/renderer.h"
#include "sim/scenario/scenario.h"

namespace posebench::sim {

struct WorldOptions {
  RendererOptions renderer;      ///< backend, shadows, clip planes
  int max_frames = 0;            ///< > 0: render at most this many frames of the scenario
  bool IsValid(std::string* error) const;
};

/// One camera's output for a frame: what its sensor gives, and the exact render behind it.
struct CameraFrame {
  std::string name;
  common::CameraModel model;
  Eigen::Isometry3d T_world_camera = Eigen::Isometry3d::Identity();
  double tilt_rad = 0.0;         ///< tilting head's angle at this frame (0 for other rigs)
  RenderedFrame exact;           ///< noise-free colour, depth and labels
  cv::Mat bgr;                   ///< observation: colour with sensor noise (CV_8UC3)
  cv::Mat depth_m;               ///< observation: depth with sensor noise (CV_32F), or empty
  /// observation: what the camera's declared detectors (CameraSpec::detectors) said about this
  /// frame, made by RenderExact from the exact render and the people's motion; each channel
  /// nullopt when the camera has no such detector.
  common::Detections detections;
};

struct WorldFrame {
  int index = 0;
  double time_s = 0.0;
  std::vector<CameraFrame> cameras;   ///< in scenario order
  std::vector<PersonTruth> people;    ///< in scenario order; person_id = index + 1
  /// The scenario's bottles (ObjectTruth), in scenario order; empty when it has none.
  std::vector<ObjectTruth> objects;
};

/// What an estimator may see of a frame: each camera's noisy colour and depth with its
/// calibration, its detectors' output and the timestamp; no exact render, labels or people. The images share the
/// frame's buffers (valid while the frame is); `out` is reused across frames.
void ObservationOf(const WorldFrame& frame, common::Observation* out);

/// How many tracked objects (props of kind bottle) a scenario has: WorldFrame::objects' size.
int NumObjects(const Scenario& scenario);

class World;
/// Every camera's background frames (World::RenderBackground) as an estimator receives them at
/// Reset: out->cameras has one list per camera when any camera asks for background frames, and
/// is empty when none does. Each image owns its buffer (valid as long as out).
void BackgroundOf(World* world, common::Background* out);

class World {
 public:
  ~World();
  /// Builds avatars, motions and props and starts the renderer. Errors name the scenario file,
  /// line and what was wrong (an unknown preset, clip or prop kind, a BVH that does not parse).
  static std::unique_ptr<World> Create(const Scenario& scenario, const WorldOptions& options,
                                       std::string* error);

  const Scenario& scenario() const;
  int NumFrames() const;
  /// The renderer's description (backend, GL vendor, renderer, version): hashes are comparable
  /// only between equal descriptions.
  std::string RendererDescription() const;
  /// Per person, where its motion comes from: the Motion's name (a clip, or "bvh:FILE (scheme
  /// S)" with the joint-naming scheme detected in the file), for the ground truth's record.
  std::vector<std::string> MotionSources() const;
  /// Renders frame `index` (0-based) into out, reusing its buffers: RenderExact, then
  /// ApplySensors.
  void RenderFrame(int index, WorldFrame* out);
  /// Frame `index` without its sensor images: time, truth, camera poses, every camera's exact
  /// images (CameraFrame::exact) and its detectors' output (CameraFrame::detections, from the
  /// exact depth and person ids: sim/sensors/detector_input.h); bgr and depth_m are left as
  /// they were. A frame's detections do not depend on which frames were rendered before.
  void RenderExact(int index, WorldFrame* out);
  /// The sensor images of a frame RenderExact made: bgr and depth_m from the exact images
  /// through each camera's noise model, seeded by (scenario seed, frame->index, camera), so the
  /// result does not depend on which frames came before. Uses only the image noise models,
  /// which RenderExact never touches (the detectors run in RenderExact): one thread may run
  /// this on frame i while another renders frame i + 1 (never two ApplySensors at once).
  void ApplySensors(WorldFrame* frame);

  /// How many empty-scene frames camera `camera` (scenario order) asks for (its
  /// background_frames); 0 for none.
  int NumBackgroundFrames(int camera) const;
  /// Background frame `k` (0 <= k < NumBackgroundFrames(camera)) of camera `camera` into out,
  /// reusing its buffers: the scene without its people and without the props put out after it
  /// (PropSpec::in_empty_scene false; props, room and light as at t = 0, the camera's pose and
  /// tilt at t = 0), exact images in out->exact (person_id all 0) and bgr /
  /// depth_m through the camera's noise models. Frame k's noise stream is the one frame index
  /// -(k + 1) would have: distinct from every sequence frame's and from every other background
  /// frame's, and independent of N and of the order of calls. The exact image is rendered once
  /// per camera and kept. Uses the renderer and the sensor models: not while RenderExact or
  /// ApplySensors runs on another thread.
  void RenderBackground(int camera, int k, CameraFrame* out);

 private:
  struct Impl;
  explicit World(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace posebench::sim
