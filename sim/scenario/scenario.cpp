#include "sim/scenario/scenario.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <stdexcept>

#include <yaml-cpp/yaml.h>

#include "algorithms/common/nearest_names.h"
#include "algorithms/common/option_fields.h"
#include "algorithms/common/rotation.h"
#include "sim/data_root.h"
#include "sim/motion/bvh_joint_map.h"
#include "sim/scenario/yaml_checked.h"
#include "sim/sequence/staged_folder.h"
#include "sim/text_file.h"

namespace posebench::sim {
namespace {

namespace fs = std::filesystem;

// fs::exists, but a name the system cannot look up (too long, say) is the file's error, not an
// exception that escapes the parser.
bool FileExists(const fs::path& p, const std::string& where) {
  std::error_code ec;
  const bool exists = fs::exists(p, ec);
  if (ec) throw ParseError(where + ": file '" + p.string() + "': " + ec.message());
  return exists;
}

std::string ResolveDataFile(const std::string& name, const std::string& scenario_path,
                            const std::string& where) {
  if (fs::path(name).is_absolute()) {
    if (FileExists(name, where)) return name;
    throw ParseError(where + ": file '" + name + "' does not exist");
  }
  std::string tried;
  for (const auto& dir : DataSearchPath(scenario_path)) {
    const fs::path p = fs::path(dir) / name;
    if (FileExists(p, where)) {
      std::error_code ec;
      const fs::path canonical = fs::weakly_canonical(p, ec);
      return ec ? p.lexically_normal().string() : canonical.string();
    }
    tried += (tried.empty() ? "" : ", ") + dir;
  }
  throw ParseError(where + ": file '" + name + "' not found (searched " + tried + ")");
}

MotionSpec ParseMotion(const YAML::Node& node, const std::string& file, const std::string& ctx,
                       const std::string& scenario_path) {
  CheckedMap m(node, file, ctx);
  MotionSpec s;
  s.line = m.Line();
  const bool has_clip = m.Has("clip");
  const bool has_bvh = m.Has("bvh");
  if (has_clip == has_bvh) {
    throw ParseError(Where(file, node) + ": " + ctx + ": give exactly one of 'clip' or 'bvh'");
  }
  if (has_clip) s.clip = m.String("clip", "");
  if (has_bvh) {
    s.bvh_path = ResolveDataFile(m.String("bvh", ""), scenario_path, Where(file, m.Node("bvh")) +
                                                                         ": " + ctx + ".bvh");
    s.first_frame = m.Integer("first_frame", 0, 0, 10000000);
    s.last_frame = m.Integer("last_frame", -1, -1, 10000000);
    if (s.last_frame >= 0 && s.last_frame < s.first_frame) {
      throw ParseError(m.Error(m.Node("last_frame"), "last_frame",
                               "must be -1 (to the end) or at least first_frame"));
    }
    // joint_map: {l_hip: "Thigh.L", ...}, keyed by the avatar joints a BVH can drive.
    if (YAML::Node jm = m.Node("joint_map")) {
      CheckedMap jmm(jm, file, ctx + ".joint_map");
      for (int j = 0; j < common::kNumJoints; ++j) {
        const auto joint = static_cast<common::Joint>(j);
        if (!IsBvhMappedJoint(joint)) continue;
        const char* key = common::JointName(joint);
        if (jmm.Has(key)) {
          s.bvh_joint_map[key] = jmm.String(key, "");
          if (s.bvh_joint_map[key].empty()) {
            throw ParseError(jmm.Error(jmm.Node(key), key, "expected a BVH joint name"));
          }
        }
      }
      jmm.Finish();
    }
  }
  s.duration_s = m.Number("duration_s", 0.0, 0.0, 3600.0);
  s.speed_mps = m.Number("speed_mps", 0.0, 0.0, 5.0);
  s.angle_deg = m.Number("angle_deg", 0.0, -360.0, 360.0);
  s.hold_s = m.Number("hold_s", 0.0, 0.0, 60.0);
  if (m.Has("side")) s.side = m.Choice("side", "", {"left", "right", "both"});
  // The prop a clip handles (lift_bottle), an index into props; ParseRoot checks it against
  // the props once they are read (they come later in the file).
  if (m.Has("prop")) s.prop = m.Integer("prop", -1, 0, 1000000);
  if (YAML::Node p = m.Node("path_xz_m")) {
    if (!p.IsSequence() || p.size() < 2) {
      throw ParseError(m.Error(p, "path_xz_m", "expected a list of at least two [x, z] points"));
    }
    for (std::size_t i = 0; i < p.size(); ++i) {
      const Eigen::VectorXd v = m.AsVector(p[i], "path_xz_m[" + std::to_string(i) + "]", 2, -50, 50);
      s.path_xz_m.emplace_back(v[0], v[1]);
    }
  }
  m.Finish();
  return s;
}

void ParseBody(CheckedMap& person, PersonSpec* p) {
  YAML::Node b = person.Node("body");
  if (!b) return;
  CheckedMap m(b, person.File(), "people[].body");
  p->body_overridden = true;
  p->body.height_m = m.Number("height_m", p->body.height_m, 0.5, 2.5);
  p->body.global_scale = m.Number("global_scale", p->body.global_scale, 0.5, 1.5);
  p->body.width_factor = m.Number("width_factor", p->body.width_factor, 0.5, 2.0);
  if (YAML::Node seg = m.Node("segments_m")) {
    CheckedMap sm(seg, person.File(), "people[].body.segments_m");
    for (const auto& key : common::SegmentLengths::Keys()) {
      if (sm.Has(key.c_str())) p->body.overrides_m[key] = sm.Number(key.c_str(), 0.0, 0.01, 1.5);
    }
    sm.Finish();
  }
  m.Finish();
}

// An enumeration of `look:` by its names in the file; unset when the key is absent.
template <typename E>
void ParseLookChoice(CheckedMap& m, const char* key, const std::vector<std::pair<std::string, E>>& names,
                     std::optional<E>* out) {
  if (!m.Has(key)) return;
  std::vector<std::string> choices;
  for (const auto& [name, value] : names) choices.push_back(name);
  const std::string typed = m.Choice(key, "", choices);
  for (const auto& [name, value] : names) {
    if (name == typed) *out = value;
  }
}

// look: {skin_rgb: [r, g, b], sleeves: long, ...}: only the keys given are set.
void ParseLook(CheckedMap& person, const std::string& ctx, LookSpec* look) {
  YAML::Node n = person.Node("look");
  if (!n) return;
  CheckedMap m(n, person.File(), ctx + ".look");
  const auto color = [&m](const char* key, std::optional<Eigen::Vector3f>* out) {
    if (m.Has(key)) *out = Eigen::Vector3f(m.Vector(key, Eigen::Vector3d::Zero(), 3, 0, 1).cast<float>());
  };
  using A = AvatarAppearance;
  color("skin_rgb", &look->skin_rgb);
  color("shirt_rgb", &look->shirt_rgb);
  color("shirt_rgb2", &look->shirt_rgb2);
  ParseLookChoice<A::Pattern>(m, "shirt_pattern",
                              {{"plain", A::Pattern::kPlain}, {"stripes", A::Pattern::kStripes},
                               {"checks", A::Pattern::kChecks}, {"noise", A::Pattern::kNoise}},
                              &look->shirt_pattern);
  ParseLookChoice<A::Sleeves>(m, "sleeves", {{"short", A::Sleeves::kShort}, {"long", A::Sleeves::kLong}},
                              &look->sleeves);
  color("trousers_rgb", &look->trousers_rgb);
  color("hair_rgb", &look->hair_rgb);
  ParseLookChoice<A::Hair>(m, "hair",
                           {{"none", A::Hair::kNone}, {"short", A::Hair::kShort}, {"long", A::Hair::kLong}},
                           &look->hair);
  color("shoe_rgb", &look->shoe_rgb);
  m.Finish();
}

std::string JoinNames(const std::vector<std::string>& names) {
  std::string list;
  for (const auto& n : names) list += (list.empty() ? "" : ", ") + n;
  return list;
}

// "unknown WHAT 'typed' (nearest: a, b; expected one of: ...)".
std::string UnknownName(const std::string& what, const std::string& typed,
                        const std::vector<std::string>& valid) {
  const std::string near = JoinNames(common::NearestNames(typed, valid, 3));
  return "unknown " + what + " '" + typed + "' (" + (near.empty() ? "" : "nearest: " + near + "; ") +
         "expected one of: " + JoinNames(valid) + ")";
}

// One detector's options from its mapping's keys other than `name`, set through the Options'
// own field list (common::SetOptionField, as estimator options are), then IsValid.
template <typename Options>
Options ParseDetectorOptions(const YAML::Node& node, const std::string& file, const std::string& ctx) {
  Options options;
  if (!node.IsMap()) return options;
  const std::vector<common::OptionField> fields = options.Fields();
  std::vector<std::string> names;
  for (const common::OptionField& f : fields) names.push_back(f.name);
  for (const auto& kv : node) {
    const std::string key = kv.first.Scalar();
    if (key == "name") continue;
    if (std::find(names.begin(), names.end(), key) == names.end()) {
      throw ParseError(Where(file, kv.first) + ": " + ctx + ": " + UnknownName("option", key, names));
    }
    if (!kv.second.IsScalar()) {
      throw ParseError(Where(file, kv.second) + ": " + ctx + "." + key + ": expected a single value");
    }
    std::string e;
    if (!common::SetOptionField(fields, key, kv.second.Scalar(), &e)) {
      throw ParseError(Where(file, kv.second) + ": " + ctx + "." + e);
    }
  }
  std::string e;
  if (!options.IsValid(&e)) throw ParseError(Where(file, node) + ": " + ctx + ": invalid options: " + e);
  return options;
}

// detectors: [kinect_skeleton, {name: openpose_body25, min_person_size_px: 40}]
DetectorsSpec ParseDetectors(const YAML::Node& list, const std::string& file, const std::string& ctx,
                             const CameraSpec& camera) {
  if (!list.IsSequence()) {
    throw ParseError(Where(file, list) + ": " + ctx + ": expected a list of detectors (" +
                     JoinNames(DetectorNames()) + "), each a name or {name: NAME, option: value}");
  }
  DetectorsSpec d;
  for (std::size_t i = 0; i < list.size(); ++i) {
    const YAML::Node item = list[i];
    const std::string key = ctx + "[" + std::to_string(i) + "]";
    // Not assigned after construction: assigning a YAML::Node overwrites the node it refers to.
    const YAML::Node name_node = item.IsMap() ? item["name"] : item;
    if (!name_node) throw ParseError(Where(file, item) + ": " + key + ": missing key 'name' (the detector)");
    if (!name_node.IsScalar()) {
      throw ParseError(Where(file, item) + ": " + key + ": expected a detector name or {name: NAME, option: value}");
    }
    const std::string name = name_node.Scalar();
    const std::string where = Where(file, name_node) + ": " + key;
    if (name == common::kKinectSkeletonName) {
      if (d.kinect_skeleton) throw ParseError(where + ": " + name + " is listed twice");
      // NiTE tracks people in the depth image.
      if (!camera.sensor.depth) {
        throw ParseError(where + ": kinect_skeleton needs a depth camera (a pinhole camera with sensor.depth: true)");
      }
      d.kinect_skeleton = ParseDetectorOptions<KinectSkeletonOptions>(item, file, key);
    } else if (name == common::kOpenPoseBody25Name) {
      if (d.openpose_body25) throw ParseError(where + ": " + name + " is listed twice");
      d.openpose_body25 = ParseDetectorOptions<OpenPoseBody25Options>(item, file, key);
    } else {
      throw ParseError(where + ": " + UnknownName("detector", name, DetectorNames()));
    }
  }
  return d;
}

CameraSpec ParseCamera(const YAML::Node& node, const std::string& file, const std::string& ctx) {
  CheckedMap m(node, file, ctx);
  CameraSpec c;
  c.line = m.Line();
  c.name = m.String("name", "camera");
  for (char ch : c.name) {
    if (!(std::isalnum(static_cast<unsigned char>(ch)) || ch == '_' || ch == '-')) {
      throw ParseError(m.Error(m.Node("name"), "name", "use letters, digits, '_' and '-' only"));
    }
  }
  const std::string model = m.Choice("model", "kinect_v1", {"kinect_v1", "pinhole", "fisheye"});
  const int width = m.Integer("width_px", model == "kinect_v1" ? 640 : 640, 16, 4096);
  const int height = m.Integer("height_px", 480, 16, 4096);
  if (model == "kinect_v1") {
    common::PinholeCamera k = common::PinholeCamera::KinectV1();
    if (width != 640 || height != 480) k = k.Scaled(width, height);
    c.model = k;
  } else if (model == "pinhole") {
    const double hfov = m.Number("hfov_deg", 60.0, 5.0, 170.0);
    common::PinholeCamera p = common::PinholeCamera::FromFov(width, height, common::DegToRad(hfov));
    if (YAML::Node d = m.Node("distortion")) {
      const Eigen::VectorXd v = m.AsVector(d, "distortion", 5, -2.0, 2.0);
      for (int i = 0; i < 5; ++i) p.distortion[i] = v[i];
    }
    c.model = p;
  } else {
    const double fov = m.Number("fov_deg", 185.0, 30.0, 240.0);
    common::FisheyeCamera f = common::FisheyeCamera::Equidistant(width, height, common::DegToRad(fov));
    if (YAML::Node d = m.Node("distortion")) {
      const Eigen::VectorXd v = m.AsVector(d, "distortion", 4, -1.0, 1.0);
      for (int i = 0; i < 4; ++i) f.distortion[i] = v[i];
    }
    c.model = f;
  }
  const std::string rig = m.Choice("rig", "static", {"static", "robot", "tilting_head"});
  c.rig = rig == "static" ? RigKind::kStatic : rig == "robot" ? RigKind::kRobot : RigKind::kTiltingHead;
  if (c.rig == RigKind::kStatic) {
    c.position_m = m.Vector("position_m", c.position_m, 3, -50, 50);
    c.look_at_m = m.Vector("look_at_m", c.look_at_m, 3, -50, 50);
    if ((c.position_m - c.look_at_m).norm() < 1e-6) {
      throw ParseError(m.Error(node, "look_at_m", "must differ from position_m"));
    }
    const Eigen::Vector3d dir = (c.look_at_m - c.position_m).normalized();
    if (std::abs(dir.y()) > 0.999) {
      throw ParseError(m.Error(node, "look_at_m",
                               "the camera looks straight up or down; its roll is undefined"));
    }
  } else {
    const Eigen::VectorXd xz = m.Vector("robot_xz_m", c.robot_xz_m, 2, -50, 50);
    c.robot_xz_m = xz;
    c.robot_yaw_deg = m.Number("robot_yaw_deg", c.robot_yaw_deg, -360, 360);
    c.height_m = m.Number("height_m", c.height_m, 0.05, 5.0);
    if (c.rig == RigKind::kRobot) {
      c.pitch_deg = m.Number("pitch_deg", 0.0, -89.0, 89.0);
    } else {
      c.axis_to_camera_m = m.Vector("axis_to_camera_m", c.axis_to_camera_m, 3, -1, 1);
      c.tilt_hold_s = m.Number("tilt_hold_s", c.tilt_hold_s, 0.01, 3600);
      if (YAML::Node t = m.Node("tilt_deg")) {
        if (!t.IsSequence() || t.size() == 0) {
          throw ParseError(m.Error(t, "tilt_deg", "expected a list of tilt angles in degrees"));
        }
        c.tilt_deg.clear();
        for (std::size_t i = 0; i < t.size(); ++i) {
          c.tilt_deg.push_back(m.AsNumber(t[i], "tilt_deg[" + std::to_string(i) + "]", -89, 89));
        }
      }
    }
  }
  // Fish-eye cameras give colour only: asking one for depth is an error, not a silent no.
  const bool fisheye = std::holds_alternative<common::FisheyeCamera>(c.model);
  if (fisheye) c.sensor.depth = false;
  if (YAML::Node s = m.Node("sensor")) {
    CheckedMap sm(s, file, ctx + ".sensor");
    c.sensor.depth = sm.Bool("depth", c.sensor.depth);
    if (fisheye && c.sensor.depth) {
      throw ParseError(sm.Error(sm.Node("depth"), "depth",
                                "a fish-eye camera gives colour only (expected false or absent)"));
    }
    c.sensor.depth_noise = sm.Bool("depth_noise", c.sensor.depth_noise);
    c.sensor.rgb_noise = sm.Bool("rgb_noise", c.sensor.rgb_noise);
    c.sensor.exposure_gain = sm.Number("exposure_gain", c.sensor.exposure_gain, 0.05, 20.0);
    sm.Finish();
  }
  // Without depth there is no depth noise (the manifest records both).
  if (!c.sensor.depth) c.sensor.depth_noise = false;
  // Empty-scene frames before the sequence (paper 004's background image, paper 002's model).
  c.background_frames = m.Integer("background_frames", 0, 0, kMaxBackgroundFrames);
  if (YAML::Node d = m.Node("detectors")) c.detectors = ParseDetectors(d, file, ctx + ".detectors", c);
  m.Finish();
  return c;
}

// Which clips take `prop:` and what it may name: lift_bottle needs one, of a bottle; no other
// clip takes one. Checked once props are read (people come first in a file).
void CheckPropsHandled(const Scenario& s, const std::string& path) {
  for (std::size_t i = 0; i < s.people.size(); ++i) {
    for (std::size_t k = 0; k < s.people[i].motion.size(); ++k) {
      const MotionSpec& m = s.people[i].motion[k];
      const std::string where = path + ":" + std::to_string(m.line) + ": people[" + std::to_string(i) +
                                "].motion[" + std::to_string(k) + "]";
      const bool takes_prop = m.clip == "lift_bottle";
      if (!takes_prop && m.prop >= 0) {
        throw ParseError(where + ".prop: only clip lift_bottle takes a prop" +
                         (m.clip.empty() ? std::string(" (this is a BVH motion)") : " (this is '" + m.clip + "')"));
      }
      if (!takes_prop) continue;
      if (m.prop < 0) {
        throw ParseError(where + ": clip lift_bottle needs 'prop: N', the index of the bottle in props (0-based)");
      }
      if (m.prop >= static_cast<int>(s.props.size())) {
        throw ParseError(where + ".prop: " + std::to_string(m.prop) + " is not an index of props (the scenario has " +
                         std::to_string(s.props.size()) + " prop" + (s.props.size() == 1 ? "" : "s") +
                         (s.props.empty() ? ")" : ", 0 to " + std::to_string(s.props.size() - 1) + ")"));
      }
      const PropSpec& prop = s.props[static_cast<std::size_t>(m.prop)];
      if (prop.kind != "bottle") {
        throw ParseError(where + ".prop: props[" + std::to_string(m.prop) + "] is a '" + prop.kind +
                         "'; lift_bottle lifts a bottle");
      }
    }
  }
}

void ParseRoot(const YAML::Node& root, const std::string& path, Scenario* s) {
  CheckedMap m(root, path, "scenario");
  s->source_path = path;
  s->name = m.String("name", fs::path(path).stem().string());
  // It names the scenario's sequence and results folders.
  if (const std::string why = PathComponentError(s->name); !why.empty()) {
    throw ParseError((m.Has("name") ? m.Error(m.Node("name"), "name", why)
                                    : path + ": the file name gives the scenario's name, which " + why +
                                          "; add name: with letters, digits, '_', '-' and '.'"));
  }
  s->description = m.String("description", "");
  s->fps = m.Number("fps", s->fps, 1.0, 240.0);
  s->frames = m.Integer("frames", s->frames, 1, 100000);
  s->seed = static_cast<std::uint64_t>(m.Integer("seed", 1, 0, 2147483647));

  if (YAML::Node r = m.Node("room")) {
    CheckedMap rm(r, path, "room");
    s->room.floor = rm.Bool("floor", s->room.floor);
    s->room.walls = rm.Bool("walls", s->room.walls);
    s->room.ceiling = rm.Bool("ceiling", s->room.ceiling);
    s->room.clutter = rm.Bool("clutter", s->room.clutter);
    s->room.size_m = rm.Vector("size_m", s->room.size_m, 3, 1.0, 50.0);
    rm.Finish();
  }
  if (YAML::Node l = m.Node("light")) {
    CheckedMap lm(l, path, "light");
    s->light.ambient_rgb = lm.Vector("ambient_rgb", s->light.ambient_rgb, 3, 0.0, 4.0);
    s->light.directional_rgb = lm.Vector("directional_rgb", s->light.directional_rgb, 3, 0.0, 4.0);
    s->light.direction_to_light = lm.Vector("direction_to_light", s->light.direction_to_light, 3, -1e3, 1e3);
    if (s->light.direction_to_light.norm() < 1e-9) {
      throw ParseError(lm.Error(l, "direction_to_light", "must not be zero"));
    }
    s->light.shadows = lm.Bool("shadows", s->light.shadows);
    if (YAML::Node ch = lm.Node("changes")) {
      if (!ch.IsSequence()) throw ParseError(lm.Error(ch, "changes", "expected a list"));
      for (std::size_t i = 0; i < ch.size(); ++i) {
        CheckedMap cm(ch[i], path, "light.changes[" + std::to_string(i) + "]");
        LightChange c;
        c.time_s = cm.Number("time_s", 0.0, 0.0, 1e6);
        c.ramp_s = cm.Number("ramp_s", 0.0, 0.0, 1e6);
        c.ambient_scale = cm.Number("ambient_scale", 1.0, 0.0, 10.0);
        c.directional_scale = cm.Number("directional_scale", 1.0, 0.0, 10.0);
        cm.Finish();
        s->light.changes.push_back(c);
      }
    }
    lm.Finish();
  }
  if (YAML::Node ps = m.Node("people")) {
    if (!ps.IsSequence()) throw ParseError(m.Error(ps, "people", "expected a list of people"));
    if (ps.size() > 8) throw ParseError(m.Error(ps, "people", "at most 8 people"));
    for (std::size_t i = 0; i < ps.size(); ++i) {
      const std::string ctx = "people[" + std::to_string(i) + "]";
      CheckedMap pm(ps[i], path, ctx);
      PersonSpec p;
      p.line = pm.Line();
      p.preset = pm.String("preset", "default");
      ParseBody(pm, &p);
      // Checked before the mesh file is looked up: the conflict is the error either way.
      if (pm.Has("look") && pm.Has("mesh_file")) {
        throw ParseError(pm.Error(pm.Node("look"), "look",
                                  "a person with mesh_file has the mesh's own look; give look: only "
                                  "for a preset's generated body"));
      }
      ParseLook(pm, ctx, &p.look);
      if (pm.Has("mesh_file")) {
        p.mesh_file = ResolveDataFile(pm.String("mesh_file", ""), path,
                                      Where(path, pm.Node("mesh_file")) + ": " + ctx + ".mesh_file");
      }
      if (YAML::Node st = pm.Node("start")) {
        CheckedMap sm(st, path, ctx + ".start");
        p.start_x_m = sm.Number("x_m", 0.0, -50, 50);
        p.start_z_m = sm.Number("z_m", 0.0, -50, 50);
        p.start_yaw_deg = sm.Number("yaw_deg", 0.0, -360, 360);
        sm.Finish();
      }
      if (YAML::Node mo = pm.Node("motion")) {
        if (!mo.IsSequence()) throw ParseError(pm.Error(mo, "motion", "expected a list of clips"));
        for (std::size_t k = 0; k < mo.size(); ++k) {
          p.motion.push_back(ParseMotion(mo[k], path, ctx + ".motion[" + std::to_string(k) + "]", path));
        }
      }
      pm.Finish();
      s->people.push_back(std::move(p));
    }
  }
  if (YAML::Node pr = m.Node("props")) {
    if (!pr.IsSequence()) throw ParseError(m.Error(pr, "props", "expected a list of props"));
    for (std::size_t i = 0; i < pr.size(); ++i) {
      const std::string ctx = "props[" + std::to_string(i) + "]";
      CheckedMap pm(pr[i], path, ctx);
      PropSpec p;
      p.line = pm.Line();
      if (!pm.Has("kind")) throw ParseError(Where(path, pr[i]) + ": " + ctx + ": missing key 'kind'");
      p.kind = pm.String("kind", "");
      p.position_m = pm.Vector("position_m", p.position_m, 3, -50, 50);
      p.yaw_deg = pm.Number("yaw_deg", 0.0, -360, 360);
      if (pm.Has("color_rgb")) p.color_rgb = pm.Vector("color_rgb", Eigen::Vector3d::Zero(), 3, 0, 1);
      p.in_empty_scene = pm.Bool("in_empty_scene", true);
      if (YAML::Node params = pm.Node("params")) {
        if (!params.IsMap()) throw ParseError(pm.Error(params, "params", "expected a mapping"));
        for (const auto& kv : params) {
          p.params[kv.first.Scalar()] =
              pm.AsNumber(kv.second, "params." + kv.first.Scalar(), -1e6, 1e6);
        }
      }
      if (YAML::Node dk = pm.Node("door_deg")) {
        // Either one angle or a list of [time_s, angle_deg] keys.
        if (dk.IsScalar()) {
          p.door_keys_deg.emplace_back(0.0, pm.AsNumber(dk, "door_deg", -180, 180));
        } else if (dk.IsSequence()) {
          for (std::size_t k = 0; k < dk.size(); ++k) {
            const Eigen::VectorXd v = pm.AsVector(dk[k], "door_deg[" + std::to_string(k) + "]", 2, -1e6, 1e6);
            if (v[1] < -180 || v[1] > 180) {
              throw ParseError(pm.Error(dk[k], "door_deg", "angles must be in [-180, 180]"));
            }
            if (!p.door_keys_deg.empty() && v[0] < p.door_keys_deg.back().first) {
              throw ParseError(pm.Error(dk[k], "door_deg", "key times must increase"));
            }
            p.door_keys_deg.emplace_back(v[0], v[1]);
          }
        } else {
          throw ParseError(pm.Error(dk, "door_deg", "expected an angle or a list of [time_s, angle_deg]"));
        }
      }
      pm.Finish();
      s->props.push_back(std::move(p));
    }
  }
  if (YAML::Node cs = m.Node("cameras")) {
    if (!cs.IsSequence() || cs.size() == 0) {
      throw ParseError(m.Error(cs, "cameras", "expected a non-empty list of cameras"));
    }
    std::set<std::string> names;
    for (std::size_t i = 0; i < cs.size(); ++i) {
      CameraSpec c = ParseCamera(cs[i], path, "cameras[" + std::to_string(i) + "]");
      if (!names.insert(c.name).second) {
        throw ParseError(Where(path, cs[i]) + ": cameras[" + std::to_string(i) + "]: name '" +
                         c.name + "' is used twice");
      }
      s->cameras.push_back(std::move(c));
    }
  } else {
    s->cameras.push_back(CameraSpec{});
  }
  CheckPropsHandled(*s, path);
  m.Finish();
}

}  // namespace

bool LookSpec::Any() const {
  return skin_rgb || shirt_rgb || shirt_rgb2 || shirt_pattern || sleeves || trousers_rgb || hair_rgb ||
         hair || shoe_rgb;
}

bool LookSpec::IsValid(std::string* why) const {
  const std::pair<const char*, const std::optional<Eigen::Vector3f>*> colors[] = {
      {"skin_rgb", &skin_rgb}, {"shirt_rgb", &shirt_rgb}, {"shirt_rgb2", &shirt_rgb2},
      {"trousers_rgb", &trousers_rgb}, {"hair_rgb", &hair_rgb}, {"shoe_rgb", &shoe_rgb}};
  for (const auto& [key, c] : colors) {
    if (!*c) continue;
    const Eigen::Array3f a = (*c)->array();
    // Negated so that NaN fails too.
    if (!((a >= 0.0f).all() && (a <= 1.0f).all())) {
      *why = std::string(key) + ": expected sRGB components in [0, 1]";
      return false;
    }
  }
  return true;
}

void LookSpec::ApplyTo(AvatarAppearance* look) const {
  if (skin_rgb) look->skin_rgb = *skin_rgb;
  if (shirt_rgb) look->shirt_rgb = *shirt_rgb;
  if (shirt_rgb2) look->shirt_rgb2 = *shirt_rgb2;
  if (shirt_pattern) look->shirt_pattern = *shirt_pattern;
  if (sleeves) look->sleeves = *sleeves;
  if (trousers_rgb) look->trousers_rgb = *trousers_rgb;
  if (hair_rgb) look->hair_rgb = *hair_rgb;
  if (hair) look->hair = *hair;
  if (shoe_rgb) look->shoe_rgb = *shoe_rgb;
}

std::vector<std::string> DetectorNames() {
  return {common::kKinectSkeletonName, common::kOpenPoseBody25Name};
}

std::vector<std::string> DetectorsSpec::Names() const {
  std::vector<std::string> names;
  if (kinect_skeleton) names.push_back(common::kKinectSkeletonName);
  if (openpose_body25) names.push_back(common::kOpenPoseBody25Name);
  return names;
}

std::vector<std::string> DataSearchPath(const std::string& scenario_path) {
  std::vector<std::string> dirs;
  const fs::path own = fs::path(scenario_path).parent_path();
  dirs.push_back(own.empty() ? "." : own.string());
  std::string error;  // no data folder: only the scenario's own folder is searched
  const std::string root = DataRoot(&error);
  if (!root.empty()) {
    dirs.push_back((fs::path(root) / "assets" / "mocap").string());
    dirs.push_back((fs::path(root) / "assets").string());
  }
  return dirs;
}

bool ParseScenario(const std::string& text, const std::string& path, Scenario* out,
                   std::string* error) {
  try {
    const YAML::Node root = LoadYamlDocument(text, path);
    if (!root.IsMap()) {
      *error = path + ": expected a YAML mapping at the top level (a scenario)";
      return false;
    }
    if (root["suite"]) {
      *error = path + ": this is a suite file (it has 'suite:'), not a scenario";
      return false;
    }
    Scenario s;
    ParseRoot(root, path, &s);
    *out = std::move(s);
    return true;
  } catch (const YAML::Exception& e) {
    *error = path + ":" + std::to_string(e.mark.line + 1) + ": YAML syntax error: " + e.msg;
  } catch (const ParseError& e) {
    *error = e.what();
  }
  return false;
}

bool LoadScenario(const std::string& path, Scenario* out, std::string* error) {
  std::string text;
  if (!ReadTextFile(path, &text, error)) return false;
  return ParseScenario(text, path, out, error);
}

bool IsSuiteFile(const std::string& path) {
  try {
    const YAML::Node root = LoadYamlFile(path);
    return root.IsMap() && root["suite"];
  } catch (const YAML::Exception&) {
    return false;
  } catch (const ParseError&) {
    return false;  // a scenario's loader reports it
  }
}

bool LoadSuite(const std::string& path, Suite* out, std::string* error) {
  std::string text;
  if (!ReadTextFile(path, &text, error)) return false;
  try {
    const YAML::Node root = LoadYamlDocument(text, path);
    CheckedMap m(root, path, "suite");
    Suite s;
    s.source_path = path;
    s.name = m.String("suite", fs::path(path).stem().string());
    if (const std::string why = PathComponentError(s.name); !why.empty()) {
      throw ParseError(m.Error(m.Node("suite"), "suite", why));
    }
    m.String("description", "");
    // The harness's keys (bench/suite_config.h reads and checks them).
    for (const char* key : {"estimators", "options", "check"}) m.Node(key);
    YAML::Node list = m.Node("scenarios");
    if (!list || !list.IsSequence() || list.size() == 0) {
      throw ParseError(Where(path, root) + ": suite: expected 'scenarios:' with a list of files");
    }
    for (std::size_t i = 0; i < list.size(); ++i) {
      if (!list[i].IsScalar()) {
        throw ParseError(Where(path, list[i]) + ": suite.scenarios[" + std::to_string(i) +
                         "]: expected a file name");
      }
      const fs::path p = fs::path(path).parent_path() / list[i].Scalar();
      if (!FileExists(p, Where(path, list[i]) + ": suite.scenarios[" + std::to_string(i) + "]")) {
        throw ParseError(Where(path, list[i]) + ": suite.scenarios[" + std::to_string(i) +
                         "]: file '" + p.string() + "' does not exist");
      }
      s.scenario_paths.push_back(p.lexically_normal().string());
    }
    m.Finish();
    *out = std::move(s);
    return true;
  } catch (const YAML::Exception& e) {
    *error = path + ":" + std::to_string(e.mark.line + 1) + ": YAML syntax error: " + e.msg;
  } catch (const ParseError& e) {
    *error = e.what();
  }
  return false;
}

}  // namespace posebench::sim
