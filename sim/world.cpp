#include "sim/world.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstdio>
#include <optional>

#include "algorithms/common/random.h"
#include "algorithms/common/rotation.h"
#include "sim/avatar/avatar.h"
#include "sim/avatar/avatar_io.h"
#include "sim/avatar/avatar_preset.h"
#include "sim/motion/bvh.h"
#include "sim/motion/clips.h"
#include "sim/motion/motion.h"
#include "sim/scenario/rig.h"
#include "sim/scene/props.h"
#include "sim/sensors/depth_noise.h"
#include "sim/sensors/detector_input.h"
#include "sim/sensors/kinect_skeleton.h"
#include "sim/sensors/openpose_body25.h"
#include "sim/sensors/rgb_noise.h"
#include "sim/skinning.h"

namespace posebench::sim {

bool WorldOptions::IsValid(std::string* error) const {
  if (max_frames < 0) {
    *error = "max_frames must be >= 0";
    return false;
  }
  return renderer.IsValid(error);
}

struct World::Impl {
  Scenario scenario;
  WorldOptions options;
  std::unique_ptr<Renderer> renderer;

  struct Person {
    Avatar avatar;
    std::unique_ptr<Motion> motion;
    FloorPlacement placement;
    MeshId mesh = -1;
    MeshId shadow_mesh = -1;  // Avatar::shadow_mesh when it has one
    SkinningMatrices skinning;
  };
  std::vector<Person> people;

  struct Prop {
    MeshId mesh = -1;
    Eigen::Isometry3f T_world_prop = Eigen::Isometry3f::Identity();  ///< at rest
    int spec = -1;  ///< index in scenario.props; -1 for the room
    Eigen::Isometry3f T_prop_part = Eigen::Isometry3f::Identity();  ///< where a held prop's part sits
    bool in_empty_scene = true;
    std::uint8_t object_id = 0;
    // Articulated props: the door moves about a hinge.
    bool is_door = false;
    ArticulatedProp hinge;  // geometry of the hinge (meshes left empty)
    std::vector<std::pair<double, double>> door_keys_deg;
    bool casts_shadow = true;
  };
  std::vector<Prop> props;

  /// A hand holding a scenario prop (a lift_bottle clip), person-motion time.
  struct Hold {
    int person = 0;  ///< index into people
    bool left = false;
    double grasp_s = 0.0, release_s = 0.0;
    Eigen::Isometry3d T_wrist_prop = Eigen::Isometry3d::Identity();  ///< taken at the grasp
    std::string where;  ///< the motion part, for messages
  };
  /// Per scenario prop: its rest pose, who holds it when, and its pose in the current frame.
  struct PropState {
    Eigen::Isometry3d T_world_rest = Eigen::Isometry3d::Identity();
    std::vector<Hold> holds;  ///< sorted by grasp, never overlapping
    Eigen::Isometry3d T_world_now = Eigen::Isometry3d::Identity();
    int held_by = 0;  ///< person_id, 0 = at rest
    int object_id = 0;  ///< > 0 for a bottle
  };
  std::vector<PropState> prop_states;
  /// Sets every prop's pose for a frame at time t from the people's skeletons then (states).
  void PoseProps(double t, const std::vector<common::SkeletonState>& states);

  struct Camera {
    DepthNoiseModel depth_noise;
    RgbNoiseOptions rgb_noise;
    std::uint64_t depth_stream = 0;
    std::uint64_t rgb_stream = 0;
    // The declared detectors (CameraSpec::detectors). RenderExact alone runs them: ApplySensors
    // may run on another thread at the same time, and the Kinect model memoises.
    std::optional<KinectSkeletonModel> kinect_skeleton;
    std::optional<OpenPoseBody25Model> openpose_body25;
    DetectorFrame detector_frame;  ///< reused every frame (its clutter is set once)
  };
  std::vector<Camera> cameras;
  /// The scenario's props as person detectors may mistake them (OpenPose's false people): the
  /// world AABB of each prop's static parts (a cupboard's door, which moves, is left out; the
  /// room is not a prop).
  std::vector<ClutterBox> clutter;

  /// The people as camera `camera`'s detectors see them at any frame: motion, placement and
  /// forward kinematics at the frame's time, in the camera frame of the camera's pose at that
  /// frame (CameraPoseAt). Renders nothing.
  class CameraBodies final : public BodyHistory {
   public:
    CameraBodies(const Impl& world, std::size_t camera) : world_(world), camera_(camera) {}
    int NumPeople() const override { return static_cast<int>(world_.people.size()); }
    BodySample Sample(int person_index, int frame) const override {
      const Person& p = world_.people[static_cast<std::size_t>(person_index)];
      const double t = world_.scenario.TimeS(frame);
      const common::BodyPose pose = ApplyPlacement(p.placement, p.motion->Sample(t));
      return MakeBodySample(common::ForwardKinematics(p.avatar.skeleton, pose),
                            CameraPoseAt(world_.scenario.cameras[camera_], t));
    }

   private:
    const Impl& world_;
    std::size_t camera_;
  };
  /// Camera ci's detectors on the exact render of frame `index` (cf->exact), into
  /// cf->detections.
  void Detect(std::size_t ci, int index, CameraFrame* cf);
  std::vector<DrawItem> items;  // reused every frame
  std::vector<common::SkeletonState> states;
  /// Per camera, the exact render of the empty scene (RenderBackground), made on first use.
  std::vector<std::optional<RenderedFrame>> background_exact;

  std::string Where(int line) const {
    return scenario.source_path + (line > 0 ? ":" + std::to_string(line) : "");
  }
  /// What a scenario may not do at any frame (see the definition).
  bool CheckGeometry(std::string* error) const;
  /// Appends the props (room included) as they stand at time t (held ones as PoseProps left
  /// them) to items; for the empty scene (background) every prop at rest and those not in it
  /// (PropSpec::in_empty_scene false) left out.
  void AddProps(double t, bool background = false);
  /// The scene's light at time t, its shadow map centred on people_center (world, metres).
  Lighting LightAt(double t, const Eigen::Vector3f& people_center) const;
  /// Camera ci's noise on the exact images of cf, seeded by frame_seed: bgr and depth_m.
  void ApplyCameraSensors(std::size_t ci, std::uint64_t frame_seed, CameraFrame* cf);
};

namespace {

Eigen::Isometry3f FloorTransform(const Eigen::Vector3d& position, double yaw_deg) {
  Eigen::Isometry3f T = Eigen::Isometry3f::Identity();
  T.linear() = Eigen::AngleAxisf(static_cast<float>(common::DegToRad(yaw_deg)), Eigen::Vector3f::UnitY())
                   .toRotationMatrix();
  T.translation() = position.cast<float>();
  return T;
}

// The scenario seed mixed with the frame index: every frame's sensor noise is its own stream.
std::uint64_t FrameSeed(std::uint64_t scenario_seed, int frame) {
  return scenario_seed ^ (0x9e3779b97f4a7c15ULL * static_cast<std::uint64_t>(frame + 1));
}

double DoorAngleDeg(const std::vector<std::pair<double, double>>& keys, double t) {
  if (keys.empty()) return 0.0;
  if (t <= keys.front().first) return keys.front().second;
  for (std::size_t i = 1; i < keys.size(); ++i) {
    if (t <= keys[i].first) {
      const double span = keys[i].first - keys[i - 1].first;
      const double w = span > 0 ? (t - keys[i - 1].first) / span : 1.0;
      return keys[i - 1].second + w * (keys[i].second - keys[i - 1].second);
    }
  }
  return keys.back().second;
}

Eigen::Isometry3d FloorTransformD(const Eigen::Vector3d& position, double yaw_deg) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Eigen::AngleAxisd(common::DegToRad(yaw_deg), Eigen::Vector3d::UnitY()).toRotationMatrix();
  T.translation() = position;
  return T;
}

double PropParam(const PropSpec& p, const char* key, double fallback) {
  const auto it = p.params.find(key);
  return it == p.params.end() ? fallback : it->second;
}

// A hand's hold of a prop as a person's motion says it (person-motion time); the offset is
// taken once the person's motion exists.
struct HoldSpec {
  int prop = 0;
  bool left = false;
  double grasp_s = 0.0, release_s = 0.0;
  std::string where;
};

std::unique_ptr<Motion> MakePersonMotion(const PersonSpec& spec, const Avatar& avatar,
                                         std::uint64_t seed, int person_index,
                                         const std::vector<PropSpec>& props,
                                         const FloorPlacement& start, const std::string& file,
                                         std::vector<HoldSpec>* holds, std::string* error) {
  std::vector<std::unique_ptr<Motion>> parts;
  // Where each part plays (MakeSequence's rule) and when it starts, so that a clip that
  // handles a prop gets it in its own frame and its grasp in the person's motion time.
  FloorPlacement part_placement;
  double part_start_s = 0.0;
  std::vector<MotionSpec> motion = spec.motion;
  if (motion.empty()) {
    MotionSpec stand;
    stand.clip = "stand";
    stand.line = spec.line;
    motion.push_back(stand);
  }
  for (std::size_t i = 0; i < motion.size(); ++i) {
    const MotionSpec& m = motion[i];
    const std::string where = file + ":" + std::to_string(m.line) + ": people[" +
                              std::to_string(person_index) + "].motion[" + std::to_string(i) + "]: ";
    std::string e;
    std::unique_ptr<Motion> part;
    if (!m.bvh_path.empty()) {
      BvhSkeleton bvh;
      if (!ParseBvh(m.bvh_path, &bvh, &e)) {
        *error = where + e;
        return nullptr;
      }
      BvhOptions o;
      o.first_frame = m.first_frame;
      o.last_frame = m.last_frame;
      o.joint_map = m.bvh_joint_map;
      part = MakeBvhMotion(bvh, o, avatar.lengths, &e);
    } else {
      ClipParams p;
      p.name = m.clip;
      p.duration_s = m.duration_s;
      if (m.speed_mps > 0) p.speed_mps = m.speed_mps;
      p.angle_deg = m.angle_deg;
      p.path_xz_m = m.path_xz_m;
      p.side = m.side;
      if (m.hold_s > 0) p.hold_s = m.hold_s;
      p.seed = common::HashName("motion") ^ (seed + 0x9e37u * static_cast<std::uint64_t>(person_index + 1));
      // lift_bottle starts at its frame's origin facing +Z (clips.h): that frame is where the
      // previous part ended, so the bottle is put into it from the world.
      const FloorPlacement clip_frame =
          parts.empty() ? FloorPlacement{}
                        : PlacementOf(ApplyPlacement(part_placement, parts.back()->Sample(parts.back()->DurationS())));
      const FloorPlacement world_frame = Compose(start, clip_frame);
      const PropSpec* prop = m.prop >= 0 ? &props.at(static_cast<std::size_t>(m.prop)) : nullptr;
      if (prop) {
        const Eigen::Isometry3d T_world_clip = FloorTransformD(Eigen::Vector3d(world_frame.x_m, 0.0, world_frame.z_m),
                                                               common::RadToDeg(world_frame.yaw_rad));
        ClipProp cp;
        cp.position_m = T_world_clip.inverse() * prop->position_m;
        cp.height_m = PropParam(*prop, "height_m", BottleOptions{}.height_m);
        cp.radius_m = PropParam(*prop, "radius_m", BottleOptions{}.radius_m);
        p.prop = cp;
      }
      ClipGrasp grasp;
      part = MakeClip(p, avatar.lengths, &e, &grasp);
      if (!part && prop) {
        char text[192];
        std::snprintf(text, sizeof(text), " (props[%d] stands at (%.2f, %.2f, %.2f) m; the clip starts with the person at (%.2f, %.2f) m)",
                      m.prop, prop->position_m.x(), prop->position_m.y(), prop->position_m.z(), world_frame.x_m,
                      world_frame.z_m);
        e += text;
      }
      if (part && grasp.holds) {
        // The clip must start at its frame's origin, or it reached for the wrong place.
        [[maybe_unused]] const FloorPlacement own =
            parts.empty() ? FloorPlacement{} : NextPartPlacement(part_placement, *parts.back(), *part);
        assert(std::abs(own.x_m - clip_frame.x_m) < 1e-9 && std::abs(own.z_m - clip_frame.z_m) < 1e-9 &&
               std::abs(common::WrapAngle(own.yaw_rad - clip_frame.yaw_rad)) < 1e-9);
        holds->push_back({m.prop, grasp.left, part_start_s + grasp.grasp_s, part_start_s + grasp.release_s,
                          file + ":" + std::to_string(m.line) + ": people[" + std::to_string(person_index) +
                              "].motion[" + std::to_string(i) + "]"});
      }
    }
    if (!part) {
      *error = where + e;
      return nullptr;
    }
    if (!parts.empty()) part_placement = NextPartPlacement(part_placement, *parts.back(), *part);
    part_start_s += part->DurationS();
    parts.push_back(std::move(part));
  }
  if (parts.size() == 1) return std::move(parts.front());
  return MakeSequence(std::move(parts));
}

// Distance from point p to the segment a-b.
double DistanceToSegment(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  const Eigen::Vector3d ab = b - a;
  const double len2 = ab.squaredNorm();
  const double u = len2 > 0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (a + u * ab - p).norm();
}

std::string AtTime(double t, int frame) {
  char text[64];
  std::snprintf(text, sizeof(text), "at t = %.2f s (frame %d)", t, frame);
  return text;
}

// What a scenario may not do at any frame: put NaN into the truth (a BVH with inf values), a
// person's joint through a wall or out of the room, a camera outside the room or inside a
// person (its image would be the inside of a mesh). Checked on the skeleton alone, before
// anything is rendered.
}  // namespace

bool World::Impl::CheckGeometry(std::string* error) const {
  const World::Impl& w = *this;
  const Scenario& s = w.scenario;
  const RoomSpec& room = s.room;
  const double half_x = 0.5 * room.size_m.x(), half_z = 0.5 * room.size_m.z();
  // Joints are centres: a hand may touch the wall, its centre stays this far inside.
  constexpr double kJointWallMarginM = 0.02;
  // Closer than this to a bone, a camera's centre is inside the body (limbs are 4-8 cm thick).
  constexpr double kCameraBodyClearanceM = 0.06;
  auto outside = [&](const Eigen::Vector3d& p, double margin) {
    return std::abs(p.x()) > half_x - margin || std::abs(p.z()) > half_z - margin ||
           (room.ceiling && p.y() > room.size_m.y() - margin);
  };
  std::vector<common::SkeletonState> states(w.people.size());
  for (int f = 0; f < s.frames; ++f) {
    const double t = s.TimeS(f);
    for (std::size_t i = 0; i < w.people.size(); ++i) {
      const World::Impl::Person& person = w.people[i];
      const common::BodyPose pose = ApplyPlacement(person.placement, person.motion->Sample(t));
      states[i] = common::ForwardKinematics(person.avatar.skeleton, pose);
      const PersonSpec& spec = s.people[i];
      for (int j = 0; j < common::kNumJoints; ++j) {
        const auto joint = static_cast<common::Joint>(j);
        const Eigen::Vector3d p = states[i].Position(joint);
        const std::string who = w.Where(spec.line) + ": people[" + std::to_string(i) + "]: " + AtTime(t, f) + " ";
        if (!p.allFinite()) {
          *error = who + "the motion puts " + common::JointName(joint) +
                   " at a position that is not a number (NaN or inf in the motion data?)";
          return false;
        }
        if (room.walls && outside(p, kJointWallMarginM)) {
          char text[192];
          std::snprintf(text, sizeof(text), "%s is at (%.2f, %.2f, %.2f) m, in or beyond a wall of the %.1f x %.1f m room "
                        "(walls at x = +-%.2f, z = +-%.2f m); move the person or the path, or enlarge room.size_m",
                        common::JointName(joint), p.x(), p.y(), p.z(), room.size_m.x(), room.size_m.z(), half_x, half_z);
          *error = who + text;
          return false;
        }
      }
    }
    for (const CameraSpec& c : s.cameras) {
      const Eigen::Vector3d centre = CameraPoseAt(c, t).translation();
      const std::string where = w.Where(c.line) + ": camera '" + c.name + "': " + AtTime(t, f) + " ";
      if (room.walls && outside(centre, 0.0)) {
        char text[128];
        std::snprintf(text, sizeof(text), "its centre (%.2f, %.2f, %.2f) m is outside the room", centre.x(), centre.y(),
                      centre.z());
        *error = where + text;
        return false;
      }
      for (std::size_t i = 0; i < w.people.size(); ++i) {
        for (int j = 1; j < common::kNumJoints; ++j) {
          const auto joint = static_cast<common::Joint>(j);
          const auto parent = common::Parent(joint);
          if (!parent) continue;
          if (DistanceToSegment(centre, states[i].Position(*parent), states[i].Position(joint)) < kCameraBodyClearanceM) {
            *error = where + "it is inside people[" + std::to_string(i) + "] (at the bone to " +
                     common::JointName(joint) + "); move the camera or the person";
            return false;
          }
        }
      }
    }
  }
  return true;
}

void World::Impl::PoseProps(double t, const std::vector<common::SkeletonState>& states) {
  for (PropState& prop : prop_states) {
    prop.T_world_now = prop.T_world_rest;
    prop.held_by = 0;
    for (const Hold& h : prop.holds) {
      // At the grasp and the release the hand's pose puts the prop at rest either way.
      if (!(t > h.grasp_s && t < h.release_s)) continue;
      const common::Joint wrist = h.left ? common::Joint::kLWrist : common::Joint::kRWrist;
      prop.T_world_now = states[static_cast<std::size_t>(h.person)].T_world_joint[common::Index(wrist)] * h.T_wrist_prop;
      prop.held_by = h.person + 1;
    }
  }
}

void World::Impl::AddProps(double t, bool background) {
  for (const Prop& p : props) {
    if (background && !p.in_empty_scene) continue;
    DrawItem item;
    item.mesh = p.mesh;
    item.T_world_mesh = p.T_world_prop;
    item.object_id = p.object_id;
    if (!background && p.spec >= 0 && prop_states[static_cast<std::size_t>(p.spec)].held_by > 0) {
      item.T_world_mesh = prop_states[static_cast<std::size_t>(p.spec)].T_world_now.cast<float>() * p.T_prop_part;
    }
    if (p.is_door) {
      const float a = static_cast<float>(common::DegToRad(DoorAngleDeg(p.door_keys_deg, t)));
      item.T_world_mesh = p.T_world_prop * p.hinge.T_body_door(a);
    }
    item.casts_shadow = p.casts_shadow;
    items.push_back(item);
  }
}

Lighting World::Impl::LightAt(double t, const Eigen::Vector3f& people_center) const {
  const Scenario& s = scenario;
  // Light, with scripted changes: each change ramps linearly to its scales.
  double ambient_scale = 1.0, directional_scale = 1.0;
  for (const LightChange& c : s.light.changes) {
    if (t < c.time_s) continue;
    const double u = c.ramp_s > 0 ? std::min(1.0, (t - c.time_s) / c.ramp_s) : 1.0;
    ambient_scale += u * (c.ambient_scale - ambient_scale);
    directional_scale += u * (c.directional_scale - directional_scale);
  }
  Lighting light;
  light.ambient_rgb = (s.light.ambient_rgb * ambient_scale).cast<float>();
  light.directional_rgb = (s.light.directional_rgb * directional_scale).cast<float>();
  light.direction_to_light_world = s.light.direction_to_light.normalized().cast<float>();
  light.shadow_center_world = Eigen::Vector3f(people_center.x(), 0.8f, people_center.z());
  light.shadow_radius_m = 3.0f;
  return light;
}

void World::Impl::ApplyCameraSensors(std::size_t ci, std::uint64_t frame_seed, CameraFrame* cf) {
  const CameraSpec& spec = scenario.cameras[ci];
  Camera& sensor = cameras[ci];
  cf->exact.bgr.copyTo(cf->bgr);
  common::Random rgb_rng(frame_seed, sensor.rgb_stream);
  ApplyRgbNoise(sensor.rgb_noise, &rgb_rng, &cf->bgr);
  if (spec.sensor.depth && std::holds_alternative<common::PinholeCamera>(spec.model)) {
    cf->exact.depth_m.copyTo(cf->depth_m);
    common::Random depth_rng(frame_seed, sensor.depth_stream);
    sensor.depth_noise.Apply(std::get<common::PinholeCamera>(spec.model), &depth_rng, &cf->depth_m);
  } else {
    cf->depth_m.release();
  }
}

void World::Impl::Detect(std::size_t ci, int index, CameraFrame* cf) {
  Camera& sensor = cameras[ci];
  if (!sensor.kinect_skeleton && !sensor.openpose_body25) {
    cf->detections = common::Detections{};
    return;
  }
  const CameraBodies bodies(*this, ci);
  DetectorFrame& f = sensor.detector_frame;
  f.frame_index = index;
  f.fps = scenario.fps;
  f.seed = scenario.seed;
  f.camera_index = static_cast<int>(ci);
  f.model = cf->model;
  f.T_world_camera = cf->T_world_camera;
  f.depth_m = cf->exact.depth_m;      // shared headers: the detectors only read them
  f.person_id = cf->exact.person_id;
  f.bodies = &bodies;
  if (sensor.kinect_skeleton) {
    cf->detections.kinect_skeleton = sensor.kinect_skeleton->Detect(f);
  } else {
    cf->detections.kinect_skeleton.reset();
  }
  if (sensor.openpose_body25) {
    cf->detections.openpose_body25 = sensor.openpose_body25->Detect(f);
  } else {
    cf->detections.openpose_body25.reset();
  }
  f.bodies = nullptr;
  f.depth_m.release();
  f.person_id.release();
}

World::World(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
World::~World() = default;

std::unique_ptr<World> World::Create(const Scenario& scenario, const WorldOptions& options,
                                     std::string* error) {
  if (!options.IsValid(error)) return nullptr;
  auto impl = std::make_unique<Impl>();
  impl->scenario = scenario;
  impl->options = options;
  for (const CameraSpec& c : scenario.cameras) {
    std::string e;
    if (!common::IsValid(c.model, &e)) {
      *error = impl->Where(c.line) + ": camera '" + c.name + "': " + e;
      return nullptr;
    }
    // The scenario parser checks them too; a Scenario built in code may not have been parsed.
    if ((c.detectors.kinect_skeleton && !c.detectors.kinect_skeleton->IsValid(&e)) ||
        (c.detectors.openpose_body25 && !c.detectors.openpose_body25->IsValid(&e))) {
      *error = impl->Where(c.line) + ": camera '" + c.name + "': detectors: invalid options: " + e;
      return nullptr;
    }
  }
  RendererOptions ro = options.renderer;
  ro.shadows = ro.shadows && scenario.light.shadows;
  impl->renderer = Renderer::Create(ro, error);
  if (!impl->renderer) return nullptr;
  Renderer& r = *impl->renderer;

  std::vector<std::pair<int, HoldSpec>> all_holds;  // (person index, hold), people in order
  for (std::size_t i = 0; i < scenario.people.size(); ++i) {
    const PersonSpec& spec = scenario.people[i];
    const AvatarPreset* preset = FindAvatarPreset(spec.preset);
    if (!preset) {
      *error = impl->Where(spec.line) + ": people[" + std::to_string(i) + "].preset: unknown preset '" +
               spec.preset + "' (expected one of: " + AvatarPresetNames() + ")";
      return nullptr;
    }
    AvatarPreset chosen = *preset;
    if (spec.body_overridden) chosen.body = spec.body;
    std::string e;
    if (!chosen.body.IsValid(&e)) {
      *error = impl->Where(spec.line) + ": people[" + std::to_string(i) + "].body: " + e;
      return nullptr;
    }
    // The parser checks these too; a Scenario built in code may not have been parsed.
    if (spec.look.Any() && !spec.mesh_file.empty()) {
      *error = impl->Where(spec.line) + ": people[" + std::to_string(i) +
               "].look: a person with mesh_file has the mesh's own look";
      return nullptr;
    }
    if (!spec.look.IsValid(&e)) {
      *error = impl->Where(spec.line) + ": people[" + std::to_string(i) + "].look." + e;
      return nullptr;
    }
    spec.look.ApplyTo(&chosen.look);
    Impl::Person person;
    if (spec.mesh_file.empty()) {
      AvatarBuildSummary summary;
      if (!BuildAvatar(chosen, AvatarMeshOptions{}, &person.avatar, &summary, &e)) {
        *error = impl->Where(spec.line) + ": people[" + std::to_string(i) + "]: avatar: " + e;
        return nullptr;
      }
    } else {
      // posebench's own glTF keeps part ids and body parameters; any other rig goes through assimp.
      std::string gltf_error;
      if (!LoadAvatarGltf(spec.mesh_file, &person.avatar, &gltf_error) &&
          !LoadRiggedMeshAssimp(spec.mesh_file, chosen.body, &person.avatar, &e)) {
        *error = impl->Where(spec.line) + ": people[" + std::to_string(i) + "].mesh_file: " + e;
        return nullptr;
      }
    }
    person.placement.x_m = spec.start_x_m;
    person.placement.z_m = spec.start_z_m;
    person.placement.yaw_rad = common::DegToRad(spec.start_yaw_deg);
    std::vector<HoldSpec> holds;
    person.motion = MakePersonMotion(spec, person.avatar, scenario.seed, static_cast<int>(i), scenario.props,
                                     person.placement, scenario.source_path, &holds, error);
    if (!person.motion) return nullptr;
    for (const HoldSpec& h : holds) all_holds.push_back({static_cast<int>(i), h});
    person.mesh = r.Upload(person.avatar.mesh);
    if (!person.avatar.shadow_mesh.positions.empty()) {
      person.shadow_mesh = r.Upload(person.avatar.shadow_mesh);
    }
    impl->people.push_back(std::move(person));
  }

  // Room: floor, walls and clutter are rigid meshes like any prop.
  auto add_rigid = [&](const Mesh& mesh, const Eigen::Isometry3f& T) {
    Impl::Prop p;
    p.mesh = r.Upload(mesh);
    p.T_world_prop = T;
    impl->props.push_back(std::move(p));
  };
  const RoomSpec& room = scenario.room;
  if (room.floor) {
    FloorOptions fo;
    fo.size_x_m = room.size_m.x();
    fo.size_z_m = room.size_m.z();
    fo.seed = scenario.seed;
    add_rigid(MakeFloor(fo), Eigen::Isometry3f::Identity());
  }
  if (room.walls) {
    WallsOptions wo;
    wo.size_x_m = room.size_m.x();
    wo.size_z_m = room.size_m.z();
    wo.height_m = room.size_m.y();
    wo.ceiling = room.ceiling;
    add_rigid(MakeWalls(wo), Eigen::Isometry3f::Identity());
  }
  if (room.clutter) {
    // Dress the back wall (-Z), which a camera in front of the person sees behind them.
    BackgroundClutterOptions co;
    co.width_m = std::min(4.0, room.size_m.x() - 0.5);
    co.height_m = std::min(2.5, room.size_m.y() - 0.1);
    co.seed = scenario.seed;
    Eigen::Isometry3f T = Eigen::Isometry3f::Identity();
    T.translation() = Eigen::Vector3f(0.0f, 0.0f, static_cast<float>(-0.5 * room.size_m.z() + 0.005));
    add_rigid(MakeBackgroundClutter(co), T);
  }
  // Bottles are the tracked objects: ids 1, 2, ... in scenario order (ObjectTruth).
  impl->prop_states.resize(scenario.props.size());
  int num_objects = 0;
  for (std::size_t i = 0; i < scenario.props.size(); ++i) {
    const PropSpec& spec = scenario.props[i];
    Impl::PropState& state = impl->prop_states[i];
    state.T_world_rest = FloorTransformD(spec.position_m, spec.yaw_deg);
    state.T_world_now = state.T_world_rest;
    if (spec.kind == "bottle") {
      if (num_objects == 255) {
        *error = impl->Where(spec.line) + ": props[" + std::to_string(i) +
                 "]: more than 255 bottles (the object-id image is 8-bit)";
        return nullptr;
      }
      state.object_id = ++num_objects;
    }
  }
  for (std::size_t i = 0; i < scenario.props.size(); ++i) {
    const PropSpec& spec = scenario.props[i];
    PropMeshes meshes;
    std::string e;
    if (!MakeProp(spec.kind, spec.params, spec.color_rgb, &meshes, &e)) {
      *error = impl->Where(spec.line) + ": props[" + std::to_string(i) + "]: " + e;
      return nullptr;
    }
    const Eigen::Isometry3f T_world_prop = FloorTransform(spec.position_m, spec.yaw_deg);
    ClutterBox box;
    box.prop_index = static_cast<int>(i);
    bool any_vertex = false;
    for (std::size_t k = 0; k < meshes.parts.size(); ++k) {
      if (meshes.door_part && static_cast<int>(k) == *meshes.door_part) continue;  // it moves
      const Eigen::Isometry3f T = T_world_prop * meshes.parts[k].T_prop_part;
      for (const Eigen::Vector3f& v : meshes.parts[k].mesh.positions) {
        const Eigen::Vector3d p = (T * v).cast<double>();
        box.min_world_m = any_vertex ? box.min_world_m.cwiseMin(p) : p;
        box.max_world_m = any_vertex ? box.max_world_m.cwiseMax(p) : p;
        any_vertex = true;
      }
    }
    if (any_vertex) impl->clutter.push_back(box);
    for (std::size_t k = 0; k < meshes.parts.size(); ++k) {
      Impl::Prop p;
      p.mesh = r.Upload(meshes.parts[k].mesh);
      p.T_world_prop = T_world_prop * meshes.parts[k].T_prop_part;
      p.spec = static_cast<int>(i);
      p.T_prop_part = meshes.parts[k].T_prop_part;
      p.in_empty_scene = spec.in_empty_scene;
      p.object_id = static_cast<std::uint8_t>(impl->prop_states[i].object_id);
      if (meshes.door_part && static_cast<int>(k) == *meshes.door_part) {
        p.T_world_prop = T_world_prop;
        p.is_door = true;
        p.hinge = meshes.hinge;
        p.hinge.body = Mesh{};
        p.hinge.door = Mesh{};
        p.door_keys_deg = spec.door_keys_deg;
      }
      impl->props.push_back(std::move(p));
    }
  }

  // The holds: each offset from the holding wrist at the grasp; one hand at a time per prop.
  for (const auto& [person_index, h] : all_holds) {
    const Impl::Person& person = impl->people[static_cast<std::size_t>(person_index)];
    const common::BodyPose pose = ApplyPlacement(person.placement, person.motion->Sample(h.grasp_s));
    const common::SkeletonState state = common::ForwardKinematics(person.avatar.skeleton, pose);
    const common::Joint wrist = h.left ? common::Joint::kLWrist : common::Joint::kRWrist;
    Impl::PropState& prop = impl->prop_states[static_cast<std::size_t>(h.prop)];
    Impl::Hold hold;
    hold.person = person_index;
    hold.left = h.left;
    hold.grasp_s = h.grasp_s;
    hold.release_s = h.release_s;
    hold.T_wrist_prop = state.T_world_joint[common::Index(wrist)].inverse() * prop.T_world_rest;
    hold.where = h.where;
    prop.holds.push_back(std::move(hold));
  }
  for (std::size_t i = 0; i < impl->prop_states.size(); ++i) {
    std::vector<Impl::Hold>& holds = impl->prop_states[i].holds;
    std::stable_sort(holds.begin(), holds.end(),
                     [](const Impl::Hold& a, const Impl::Hold& b) { return a.grasp_s < b.grasp_s; });
    for (std::size_t k = 1; k < holds.size(); ++k) {
      if (holds[k].grasp_s < holds[k - 1].release_s) {
        char text[160];
        std::snprintf(text, sizeof(text), ".prop: props[%zu] is still held by %s's hand from %.2f s to %.2f s, "
                      "and this clip grabs it at %.2f s; one hand at a time", i, holds[k - 1].left ? "the left" : "the right",
                      holds[k - 1].grasp_s, holds[k - 1].release_s, holds[k].grasp_s);
        *error = holds[k].where + text + " (the other: " + holds[k - 1].where + ")";
        return nullptr;
      }
    }
  }

  if (!impl->CheckGeometry(error)) return nullptr;
  for (const CameraSpec& c : scenario.cameras) {
    DepthNoiseOptions dn;
    dn.enabled = c.sensor.depth_noise;
    RgbNoiseOptions rn;
    rn.enabled = c.sensor.rgb_noise;
    rn.exposure_gain = c.sensor.exposure_gain;
    // One stream per camera and purpose, re-seeded per frame: frame i's noise does not depend
    // on which frames were rendered before it.
    Impl::Camera cam{DepthNoiseModel(dn), rn, common::HashName("depth_noise/" + c.name),
                     common::HashName("rgb_noise/" + c.name), std::nullopt, std::nullopt, DetectorFrame{}};
    // Create checked the options above (IsValid); the models assert it.
    if (c.detectors.kinect_skeleton) cam.kinect_skeleton.emplace(*c.detectors.kinect_skeleton);
    if (c.detectors.openpose_body25) cam.openpose_body25.emplace(*c.detectors.openpose_body25);
    cam.detector_frame.clutter = impl->clutter;
    impl->cameras.push_back(std::move(cam));
  }
  return std::unique_ptr<World>(new World(std::move(impl)));
}

const Scenario& World::scenario() const { return impl_->scenario; }

int World::NumFrames() const {
  const int n = impl_->scenario.frames;
  return impl_->options.max_frames > 0 ? std::min(n, impl_->options.max_frames) : n;
}

std::string World::RendererDescription() const { return impl_->renderer->Description(); }

std::vector<std::string> World::MotionSources() const {
  std::vector<std::string> sources;
  for (const Impl::Person& p : impl_->people) sources.push_back(p.motion->Name());
  return sources;
}

void World::RenderFrame(int index, WorldFrame* out) {
  RenderExact(index, out);
  ApplySensors(out);
}

void World::RenderExact(int index, WorldFrame* out) {
  Impl& w = *impl_;
  const Scenario& s = w.scenario;
  const double t = s.TimeS(index);
  out->index = index;
  out->time_s = t;
  out->people.resize(w.people.size());
  out->cameras.resize(s.cameras.size());

  std::vector<common::SkeletonState>& states = w.states;
  states.resize(w.people.size());
  Eigen::Vector3f people_center = Eigen::Vector3f::Zero();
  for (std::size_t i = 0; i < w.people.size(); ++i) {
    Impl::Person& p = w.people[i];
    const common::BodyPose pose = ApplyPlacement(p.placement, p.motion->Sample(t));
    states[i] = common::ForwardKinematics(p.avatar.skeleton, pose);
    p.skinning = ComputeSkinningMatrices(p.avatar.skeleton, p.avatar.rest_root_height_m, states[i]);
    // Keep the views' storage: steady-state frames allocate nothing.
    std::vector<PersonView> views = std::move(out->people[i].views);
    out->people[i] = MakePersonTruth(static_cast<int>(i) + 1, pose, states[i], p.avatar.rest_root_height_m);
    out->people[i].views = std::move(views);
    people_center += states[i].Position(common::Joint::kHumanoidRoot).cast<float>();
  }
  if (!w.people.empty()) people_center /= static_cast<float>(w.people.size());

  w.items.clear();
  // People first: they are usually nearest the camera, so the room behind them fails the
  // depth test early instead of being shaded and overwritten.
  for (std::size_t i = 0; i < w.people.size(); ++i) {
    DrawItem item;
    item.mesh = w.people[i].mesh;
    item.shadow_mesh = w.people[i].shadow_mesh;
    item.skinning = &w.people[i].skinning;
    item.person_id = static_cast<std::uint8_t>(i + 1);
    w.items.push_back(item);
  }

  w.PoseProps(t, states);
  w.AddProps(t);
  const Lighting light = w.LightAt(t, people_center);

  for (std::size_t ci = 0; ci < s.cameras.size(); ++ci) {
    const CameraSpec& spec = s.cameras[ci];
    CameraFrame& cf = out->cameras[ci];
    cf.name = spec.name;
    cf.model = spec.model;
    cf.T_world_camera = CameraPoseAt(spec, t);
    cf.tilt_rad = TiltAt(spec, t);
    w.renderer->Render(w.items, light, spec.model, cf.T_world_camera, &cf.exact);
    w.Detect(ci, index, &cf);
  }
  for (std::size_t i = 0; i < w.people.size(); ++i) {
    PersonTruth& truth = out->people[i];
    truth.views.resize(s.cameras.size());
    for (std::size_t ci = 0; ci < s.cameras.size(); ++ci) {
      const CameraFrame& cf = out->cameras[ci];
      truth.views[ci] = MakePersonView(truth, states[i], cf.model, cf.T_world_camera, cf.exact.depth_m,
                                       cf.exact.part_id, cf.exact.person_id);
    }
  }
  std::size_t num_objects = 0;
  for (const Impl::PropState& prop : w.prop_states) num_objects += prop.object_id > 0;
  out->objects.resize(num_objects);
  std::size_t k = 0;
  for (std::size_t i = 0; i < w.prop_states.size(); ++i) {
    const Impl::PropState& prop = w.prop_states[i];
    if (prop.object_id == 0) continue;
    ObjectTruth& o = out->objects[k++];
    o.object_id = prop.object_id;
    o.prop_index = static_cast<int>(i);
    o.kind = s.props[i].kind;
    o.in_empty_scene = s.props[i].in_empty_scene;
    o.T_world_object = prop.T_world_now;
    o.held_by = prop.held_by;
    o.views.resize(s.cameras.size());
  }
  for (std::size_t ci = 0; ci < s.cameras.size() && num_objects > 0; ++ci) {
    MakeObjectViews(out->cameras[ci].exact.object_id, static_cast<int>(ci), &out->objects);
  }
}

void World::ApplySensors(WorldFrame* frame) {
  Impl& w = *impl_;
  const Scenario& s = w.scenario;
  assert(frame->cameras.size() == s.cameras.size());
  const std::uint64_t frame_seed = FrameSeed(s.seed, frame->index);
  for (std::size_t ci = 0; ci < s.cameras.size(); ++ci) {
    w.ApplyCameraSensors(ci, frame_seed, &frame->cameras[ci]);
  }
}

int World::NumBackgroundFrames(int camera) const {
  const auto& cameras = impl_->scenario.cameras;
  if (camera < 0 || camera >= static_cast<int>(cameras.size())) return 0;
  return cameras[static_cast<std::size_t>(camera)].background_frames;
}

void World::RenderBackground(int camera, int k, CameraFrame* out) {
  Impl& w = *impl_;
  const Scenario& s = w.scenario;
  assert(camera >= 0 && camera < static_cast<int>(s.cameras.size()));
  assert(k >= 0 && k < NumBackgroundFrames(camera));
  const auto ci = static_cast<std::size_t>(camera);
  const CameraSpec& spec = s.cameras[ci];
  constexpr double t = 0.0;
  out->name = spec.name;
  out->model = spec.model;
  out->T_world_camera = CameraPoseAt(spec, t);
  out->tilt_rad = TiltAt(spec, t);
  w.background_exact.resize(s.cameras.size());
  std::optional<RenderedFrame>& exact = w.background_exact[ci];
  if (!exact) {
    // The shadow map is centred where frame 0 centres it, so that the props' shadows fall on
    // the same texels as in the sequence's frames (the people's own shadows are absent).
    Eigen::Vector3f people_center = Eigen::Vector3f::Zero();
    for (const Impl::Person& p : w.people) {
      const common::BodyPose pose = ApplyPlacement(p.placement, p.motion->Sample(t));
      people_center += common::ForwardKinematics(p.avatar.skeleton, pose)
                           .Position(common::Joint::kHumanoidRoot)
                           .cast<float>();
    }
    if (!w.people.empty()) people_center /= static_cast<float>(w.people.size());
    w.items.clear();
    w.AddProps(t, /*background=*/true);
    exact.emplace();
    w.renderer->Render(w.items, w.LightAt(t, people_center), spec.model, out->T_world_camera, &*exact);
  }
  exact->bgr.copyTo(out->exact.bgr);
  exact->depth_m.copyTo(out->exact.depth_m);
  exact->part_id.copyTo(out->exact.part_id);
  exact->person_id.copyTo(out->exact.person_id);
  exact->object_id.copyTo(out->exact.object_id);
  // Frame index -(k + 1): FrameSeed multiplies the golden-ratio constant (odd, so a bijection
  // modulo 2^64) by -k here and by f + 1 >= 1 for frame f, so no background frame shares a
  // sequence frame's stream.
  w.ApplyCameraSensors(ci, FrameSeed(s.seed, -(k + 1)), out);
}

int NumObjects(const Scenario& scenario) {
  int n = 0;
  for (const PropSpec& p : scenario.props) n += p.kind == "bottle";
  return n;
}

void BackgroundOf(World* world, common::Background* out) {
  out->cameras.clear();
  const int num_cameras = static_cast<int>(world->scenario().cameras.size());
  bool any = false;
  for (int ci = 0; ci < num_cameras; ++ci) any = any || world->NumBackgroundFrames(ci) > 0;
  if (!any) return;
  out->cameras.resize(static_cast<std::size_t>(num_cameras));
  CameraFrame frame;
  for (int ci = 0; ci < num_cameras; ++ci) {
    std::vector<common::CameraObservation>& list = out->cameras[static_cast<std::size_t>(ci)];
    for (int k = 0; k < world->NumBackgroundFrames(ci); ++k) {
      world->RenderBackground(ci, k, &frame);
      common::CameraObservation o;
      o.name = frame.name;
      o.model = frame.model;
      o.T_world_camera = frame.T_world_camera;
      o.bgr = frame.bgr.clone();
      if (!frame.depth_m.empty()) o.depth_m = frame.depth_m.clone();
      list.push_back(std::move(o));
    }
  }
}

void ObservationOf(const WorldFrame& frame, common::Observation* out) {
  out->frame_index = frame.index;
  out->time_s = frame.time_s;
  out->cameras.resize(frame.cameras.size());
  for (std::size_t i = 0; i < frame.cameras.size(); ++i) {
    const CameraFrame& c = frame.cameras[i];
    common::CameraObservation& o = out->cameras[i];
    o.name = c.name;
    o.model = c.model;
    o.T_world_camera = c.T_world_camera;
    o.bgr = c.bgr;
    o.depth_m = c.depth_m;
    o.detections = c.detections;
  }
}

}  // namespace posebench::sim
