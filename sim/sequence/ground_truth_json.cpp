#include "sim/sequence/ground_truth_json.h"

#include <cmath>

#include "algorithms/common/rotation.h"
#include "sim/sequence/json_fields.h"

namespace posebench::sim {

using nlohmann::json;

double Round6(double v) {
  const double r = std::round(v * 1e6) / 1e6;
  return r == 0.0 ? 0.0 : r;  // no "-0"
}

namespace {

json Vec(const Eigen::Vector3d& v) { return json::array({Round6(v.x()), Round6(v.y()), Round6(v.z())}); }
json Vec(const Eigen::Vector2d& v) { return json::array({Round6(v.x()), Round6(v.y())}); }
json Deg(double rad) { return Round6(common::RadToDeg(rad)); }
json Box(const cv::Rect& r) {
  if (r.area() <= 0) return nullptr;
  return json::array({r.x, r.y, r.width, r.height});
}

}  // namespace

nlohmann::json PoseToJson(const common::BodyPose& pose) {
  json dof = json::object();
  for (int i = 0; i < common::kNumDof; ++i) {
    dof[common::GetDofInfo(static_cast<common::Dof>(i)).name] = Deg(pose.dof_rad[i]);
  }
  const Eigen::Quaterniond q = pose.root_rotation.normalized();
  return json{{"root_position_m", Vec(pose.root_position_m)},
              {"root_rotation_wxyz", json::array({Round6(q.w()), Round6(q.x()), Round6(q.y()), Round6(q.z())})},
              {"dof_deg", dof}};
}

nlohmann::json TransformToJson(const Eigen::Isometry3d& T) {
  json rows = json::array();
  for (int r = 0; r < 4; ++r) {
    json row = json::array();
    for (int c = 0; c < 4; ++c) row.push_back(Round6(T.matrix()(r, c)));
    rows.push_back(row);
  }
  return rows;
}

nlohmann::json CameraToJson(const common::CameraModel& model) {
  if (const auto* p = std::get_if<common::PinholeCamera>(&model)) {
    return json{{"model", "pinhole"},
                {"width_px", p->width_px},
                {"height_px", p->height_px},
                {"fx_px", p->fx_px},
                {"fy_px", p->fy_px},
                {"cx_px", p->cx_px},
                {"cy_px", p->cy_px},
                {"distortion_k1k2p1p2k3", p->distortion}};
  }
  const auto& f = std::get<common::FisheyeCamera>(model);
  return json{{"model", "fisheye_kannala_brandt"},
              {"width_px", f.width_px},
              {"height_px", f.height_px},
              {"fx_px", f.fx_px},
              {"fy_px", f.fy_px},
              {"cx_px", f.cx_px},
              {"cy_px", f.cy_px},
              {"distortion_k1k2k3k4", f.distortion},
              {"max_theta_deg", Round6(common::RadToDeg(f.max_theta_rad))}};
}

nlohmann::json FrameTruthToJson(const WorldFrame& frame) {
  json cams = json::object();
  for (const CameraFrame& c : frame.cameras) {
    cams[c.name] = json{{"T_world_camera", TransformToJson(c.T_world_camera)},
                        {"tilt_deg", Deg(c.tilt_rad)}};
  }
  json people = json::array();
  for (const PersonTruth& p : frame.people) {
    json joints = json::object();
    for (int j = 0; j < common::kNumJoints; ++j) {
      joints[common::JointName(static_cast<common::Joint>(j))] = Vec(p.joints_world_m[j]);
    }
    json sites = json::object();
    for (int e = 0; e < common::kNumEndSites; ++e) {
      sites[common::EndSiteName(static_cast<common::EndSite>(e))] = Vec(p.end_sites_world_m[e]);
    }
    json views = json::object();
    for (std::size_t ci = 0; ci < p.views.size() && ci < frame.cameras.size(); ++ci) {
      const PersonView& v = p.views[ci];
      json px = json::object(), cam_m = json::object(), in_view = json::object(),
           visible = json::object();
      for (int j = 0; j < common::kNumJoints; ++j) {
        const char* name = common::JointName(static_cast<common::Joint>(j));
        cam_m[name] = Vec(v.joints_camera_m[j]);
        px[name] = v.in_view[j] ? Vec(v.joints_px[j]) : json(nullptr);
        in_view[name] = v.in_view[j];
        visible[name] = v.visible[j];
      }
      views[frame.cameras[ci].name] = json{{"joints_camera_m", cam_m},
                                          {"joints_px", px},
                                          {"in_view", in_view},
                                          {"visible", visible},
                                          {"torso_yaw_deg", Deg(v.torso_yaw_rad)},
                                          {"head_yaw_deg", Deg(v.head_yaw_rad)},
                                          {"face_box", Box(v.face_box)},
                                          {"left_hand_box", Box(v.left_hand_box)},
                                          {"right_hand_box", Box(v.right_hand_box)},
                                          {"mask_pixels", v.mask_pixels}};
    }
    people.push_back(json{{"person_id", p.person_id},
                          {"posture", PostureName(p.posture)},
                          {"floor_xz_m", Vec(p.floor_xz_m)},
                          {"torso_yaw_world_deg", Deg(p.torso_yaw_world_rad)},
                          {"head_yaw_world_deg", Deg(p.head_yaw_world_rad)},
                          {"pose", PoseToJson(p.pose)},
                          {"joints_world_m", joints},
                          {"end_sites_world_m", sites},
                          {"views", views}});
  }
  json out{{"frame", frame.index}, {"time_s", Round6(frame.time_s)}, {"cameras", cams}, {"people", people}};
  // Only a scenario with bottles has objects: every other sequence's lines are as before.
  if (!frame.objects.empty()) {
    json objects = json::array();
    for (const ObjectTruth& o : frame.objects) {
      json views = json::object();
      for (std::size_t ci = 0; ci < o.views.size() && ci < frame.cameras.size(); ++ci) {
        views[frame.cameras[ci].name] =
            json{{"box", Box(o.views[ci].box)}, {"visible_pixels", o.views[ci].visible_pixels}};
      }
      objects.push_back(json{{"object_id", o.object_id},
                             {"prop", o.prop_index},
                             {"kind", o.kind},
                             {"in_empty_scene", o.in_empty_scene},
                             {"held_by", o.held_by},
                             {"T_world_object", TransformToJson(o.T_world_object)},
                             {"views", views}});
    }
    out["objects"] = std::move(objects);
  }
  return out;
}

// ---- Reading back -----------------------------------------------------------------------

namespace {

bool DegFromJson(const json& value, const std::string& key, double* rad, std::string* error) {
  double deg = 0.0;
  if (!JsonNumber(value, key, &deg, error)) return false;
  *rad = common::DegToRad(deg);
  return true;
}

bool BoxFromJson(const json& value, const std::string& key, cv::Rect* out, std::string* error) {
  if (value.is_null()) {
    *out = cv::Rect();
    return true;
  }
  int v[4];
  const bool ok = value.is_array() && value.size() == 4 && JsonInt(value[0], key, &v[0], error) &&
                  JsonInt(value[1], key, &v[1], error) && JsonInt(value[2], key, &v[2], error) &&
                  JsonInt(value[3], key, &v[3], error);
  if (!ok) return JsonFail(key, "null or [x, y, width, height] in whole pixels", value, error);
  *out = cv::Rect(v[0], v[1], v[2], v[3]);
  return true;
}

/// An object with exactly the n names name_of(0..n-1); read(value, key, i) reads each.
template <typename NameOf, typename Read>
bool NamedObject(const json& value, const std::string& key, int n, NameOf name_of, Read read,
                 std::string* error) {
  if (!JsonIsObject(value, key, error)) return false;
  for (int i = 0; i < n; ++i) {
    const char* name = name_of(i);
    const auto it = value.find(name);
    if (it == value.end()) {
      *error = JsonKey(key, name) + ": missing";
      return false;
    }
    if (!read(*it, JsonKey(key, name), i)) return false;
  }
  if (value.size() != static_cast<std::size_t>(n)) {
    for (const auto& item : value.items()) {
      bool known = false;
      for (int i = 0; i < n && !known; ++i) known = item.key() == name_of(i);
      if (!known) {
        *error = JsonKey(key, item.key()) + ": unknown name";
        return false;
      }
    }
  }
  return true;
}

const char* JointNameOf(int j) { return common::JointName(static_cast<common::Joint>(j)); }
const char* EndSiteNameOf(int e) { return common::EndSiteName(static_cast<common::EndSite>(e)); }
const char* DofNameOf(int d) { return common::GetDofInfo(static_cast<common::Dof>(d)).name; }

bool ViewFromJson(const json& value, const std::string& key, PersonView* v, std::string* error) {
  if (!JsonCheckObject(
          value, key,
          {"joints_camera_m", "joints_px", "in_view", "visible", "torso_yaw_deg", "head_yaw_deg",
           "face_box", "left_hand_box", "right_hand_box", "mask_pixels"},
          {"joints_camera_m", "joints_px", "in_view", "visible", "torso_yaw_deg", "head_yaw_deg",
           "face_box", "left_hand_box", "right_hand_box", "mask_pixels"},
          error)) {
    return false;
  }
  const int n = common::kNumJoints;
  return NamedObject(
             value["joints_camera_m"], JsonKey(key, "joints_camera_m"), n, JointNameOf,
             [&](const json& j, const std::string& k, int i) {
               return JsonVector<3>(j, k, &v->joints_camera_m[i], error);
             },
             error) &&
         NamedObject(
             value["in_view"], JsonKey(key, "in_view"), n, JointNameOf,
             [&](const json& j, const std::string& k, int i) {
               return JsonBool(j, k, &v->in_view[i], error);
             },
             error) &&
         NamedObject(
             value["visible"], JsonKey(key, "visible"), n, JointNameOf,
             [&](const json& j, const std::string& k, int i) {
               return JsonBool(j, k, &v->visible[i], error);
             },
             error) &&
         NamedObject(
             value["joints_px"], JsonKey(key, "joints_px"), n, JointNameOf,
             [&](const json& j, const std::string& k, int i) {
               // null where the joint is outside the image (in_view false).
               if (j.is_null() && !v->in_view[i]) {
                 v->joints_px[i].setZero();
                 return true;
               }
               if (j.is_null()) return JsonFail(k, "[x, y] (the joint is in view)", j, error);
               return JsonVector<2>(j, k, &v->joints_px[i], error);
             },
             error) &&
         DegFromJson(value["torso_yaw_deg"], JsonKey(key, "torso_yaw_deg"), &v->torso_yaw_rad,
                     error) &&
         DegFromJson(value["head_yaw_deg"], JsonKey(key, "head_yaw_deg"), &v->head_yaw_rad,
                     error) &&
         BoxFromJson(value["face_box"], JsonKey(key, "face_box"), &v->face_box, error) &&
         BoxFromJson(value["left_hand_box"], JsonKey(key, "left_hand_box"), &v->left_hand_box,
                     error) &&
         BoxFromJson(value["right_hand_box"], JsonKey(key, "right_hand_box"), &v->right_hand_box,
                     error) &&
         JsonInt(value["mask_pixels"], JsonKey(key, "mask_pixels"), &v->mask_pixels, error);
}

// A views object names only the sequence's cameras (each of which the caller has read).
bool OnlyCameraKeys(const json& views, const std::string& views_key, const std::vector<std::string>& camera_names,
                    std::string* error) {
  if (views.size() == camera_names.size()) return true;
  for (const auto& item : views.items()) {
    bool known = false;
    for (const std::string& name : camera_names) known = known || item.key() == name;
    if (!known) {
      *error = JsonKey(views_key, item.key()) + ": not a camera of the sequence";
      return false;
    }
  }
  return true;
}

bool PersonFromJson(const json& value, const std::string& key,
                    const std::vector<std::string>& camera_names, PersonTruth* p,
                    std::string* error) {
  if (!JsonCheckObject(
          value, key,
          {"person_id", "posture", "floor_xz_m", "torso_yaw_world_deg", "head_yaw_world_deg",
           "pose", "joints_world_m", "end_sites_world_m", "views"},
          {"person_id", "posture", "floor_xz_m", "torso_yaw_world_deg", "head_yaw_world_deg",
           "pose", "joints_world_m", "end_sites_world_m", "views"},
          error)) {
    return false;
  }
  std::string posture;
  if (!JsonInt(value["person_id"], JsonKey(key, "person_id"), &p->person_id, error) ||
      !JsonString(value["posture"], JsonKey(key, "posture"), &posture, error)) {
    return false;
  }
  const auto parsed = common::PostureFromName(posture);
  if (!parsed)
    return JsonFail(JsonKey(key, "posture"), "standing, sitting or lying", value["posture"], error);
  p->posture = *parsed;
  if (!JsonVector<2>(value["floor_xz_m"], JsonKey(key, "floor_xz_m"), &p->floor_xz_m, error) ||
      !DegFromJson(value["torso_yaw_world_deg"], JsonKey(key, "torso_yaw_world_deg"),
                   &p->torso_yaw_world_rad, error) ||
      !DegFromJson(value["head_yaw_world_deg"], JsonKey(key, "head_yaw_world_deg"),
                   &p->head_yaw_world_rad, error) ||
      !PoseFromJson(value["pose"], JsonKey(key, "pose"), &p->pose, error) ||
      !NamedObject(
          value["joints_world_m"], JsonKey(key, "joints_world_m"), common::kNumJoints, JointNameOf,
          [&](const json& j, const std::string& k, int i) {
            return JsonVector<3>(j, k, &p->joints_world_m[i], error);
          },
          error) ||
      !NamedObject(
          value["end_sites_world_m"], JsonKey(key, "end_sites_world_m"), common::kNumEndSites,
          EndSiteNameOf,
          [&](const json& j, const std::string& k, int i) {
            return JsonVector<3>(j, k, &p->end_sites_world_m[i], error);
          },
          error)) {
    return false;
  }
  const json& views = value["views"];
  const std::string views_key = JsonKey(key, "views");
  if (!JsonIsObject(views, views_key, error)) return false;
  p->views.resize(camera_names.size());
  for (std::size_t ci = 0; ci < camera_names.size(); ++ci) {
    const json* view = JsonMember(views, views_key, camera_names[ci].c_str(),
                                  "the person's view from that camera", error);
    if (!view || !ViewFromJson(*view, JsonKey(views_key, camera_names[ci]), &p->views[ci], error))
      return false;
  }
  return OnlyCameraKeys(views, views_key, camera_names, error);
}

bool ObjectFromJson(const json& value, const std::string& key, const std::vector<std::string>& camera_names,
                    ObjectTruth* o, std::string* error) {
  const std::initializer_list<const char*> keys = {"object_id", "prop", "kind", "in_empty_scene",
                                                   "held_by", "T_world_object", "views"};
  if (!JsonCheckObject(value, key, keys, keys, error) ||
      !JsonInt(value["object_id"], JsonKey(key, "object_id"), &o->object_id, error) ||
      !JsonInt(value["prop"], JsonKey(key, "prop"), &o->prop_index, error) ||
      !JsonString(value["kind"], JsonKey(key, "kind"), &o->kind, error) ||
      !JsonBool(value["in_empty_scene"], JsonKey(key, "in_empty_scene"), &o->in_empty_scene, error) ||
      !JsonInt(value["held_by"], JsonKey(key, "held_by"), &o->held_by, error) ||
      !TransformFromJson(value["T_world_object"], JsonKey(key, "T_world_object"), &o->T_world_object, error)) {
    return false;
  }
  if (o->object_id < 1 || o->object_id > 255) {
    return JsonFail(JsonKey(key, "object_id"), "an object id from 1 to 255", value["object_id"], error);
  }
  if (o->prop_index < 0) return JsonFail(JsonKey(key, "prop"), "a prop index >= 0", value["prop"], error);
  if (o->held_by < 0) return JsonFail(JsonKey(key, "held_by"), "a person id, or 0 for none", value["held_by"], error);
  const json& views = value["views"];
  const std::string views_key = JsonKey(key, "views");
  if (!JsonIsObject(views, views_key, error)) return false;
  o->views.resize(camera_names.size());
  for (std::size_t ci = 0; ci < camera_names.size(); ++ci) {
    const json* view = JsonMember(views, views_key, camera_names[ci].c_str(), "the object's view from that camera", error);
    const std::string view_key = JsonKey(views_key, camera_names[ci]);
    if (!view || !JsonCheckObject(*view, view_key, {"box", "visible_pixels"}, {"box", "visible_pixels"}, error) ||
        !BoxFromJson((*view)["box"], JsonKey(view_key, "box"), &o->views[ci].box, error) ||
        !JsonInt((*view)["visible_pixels"], JsonKey(view_key, "visible_pixels"), &o->views[ci].visible_pixels, error)) {
      return false;
    }
    if (o->views[ci].visible_pixels < 0) {
      return JsonFail(JsonKey(view_key, "visible_pixels"), "a pixel count >= 0", (*view)["visible_pixels"], error);
    }
    if ((o->views[ci].visible_pixels > 0) != (o->views[ci].box.area() > 0)) {
      return JsonFail(view_key, "a box exactly when visible_pixels > 0", *view, error);
    }
  }
  return OnlyCameraKeys(views, views_key, camera_names, error);
}

}  // namespace

bool PoseFromJson(const json& value, const std::string& key, common::BodyPose* out,
                  std::string* error) {
  if (!JsonCheckObject(value, key, {"root_position_m", "root_rotation_wxyz", "dof_deg"},
                       {"root_position_m", "root_rotation_wxyz", "dof_deg"}, error)) {
    return false;
  }
  double q[4];
  if (!JsonVector<3>(value["root_position_m"], JsonKey(key, "root_position_m"),
                     &out->root_position_m, error) ||
      !JsonNumbers(value["root_rotation_wxyz"], JsonKey(key, "root_rotation_wxyz"), 4, q, error)) {
    return false;
  }
  const double norm = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
  if (std::abs(norm - 1.0) > 1e-4) {
    return JsonFail(JsonKey(key, "root_rotation_wxyz"), "a unit quaternion (w, x, y, z)",
                    value["root_rotation_wxyz"], error);
  }
  // Kept as written (not renormalised), so that a round trip is exact to the file's 1e-6.
  out->root_rotation = Eigen::Quaterniond(q[0], q[1], q[2], q[3]);
  return NamedObject(
      value["dof_deg"], JsonKey(key, "dof_deg"), common::kNumDof, DofNameOf,
      [&](const json& j, const std::string& k, int i) {
        return DegFromJson(j, k, &out->dof_rad[i], error);
      },
      error);
}

bool CameraFromJson(const json& value, const std::string& key, common::CameraModel* out,
                    std::string* error) {
  if (!JsonIsObject(value, key, error)) return false;
  const json* model =
      JsonMember(value, key, "model", "\"pinhole\" or \"fisheye_kannala_brandt\"", error);
  if (!model) return false;
  const bool pinhole = *model == "pinhole";
  if (!pinhole && *model != "fisheye_kannala_brandt") {
    return JsonFail(JsonKey(key, "model"), "\"pinhole\" or \"fisheye_kannala_brandt\"", *model,
                    error);
  }
  const char* distortion = pinhole ? "distortion_k1k2p1p2k3" : "distortion_k1k2k3k4";
  if (pinhole) {
    if (!JsonCheckObject(
            value, key,
            {"model", "width_px", "height_px", "fx_px", "fy_px", "cx_px", "cy_px", distortion},
            {"model", "width_px", "height_px", "fx_px", "fy_px", "cx_px", "cy_px", distortion},
            error)) {
      return false;
    }
  } else if (!JsonCheckObject(value, key,
                              {"model", "width_px", "height_px", "fx_px", "fy_px", "cx_px", "cy_px",
                               distortion, "max_theta_deg"},
                              {"model", "width_px", "height_px", "fx_px", "fy_px", "cx_px", "cy_px",
                               distortion, "max_theta_deg"},
                              error)) {
    return false;
  }
  auto read_common = [&](auto* c) {
    return JsonInt(value["width_px"], JsonKey(key, "width_px"), &c->width_px, error) &&
           JsonInt(value["height_px"], JsonKey(key, "height_px"), &c->height_px, error) &&
           JsonNumber(value["fx_px"], JsonKey(key, "fx_px"), &c->fx_px, error) &&
           JsonNumber(value["fy_px"], JsonKey(key, "fy_px"), &c->fy_px, error) &&
           JsonNumber(value["cx_px"], JsonKey(key, "cx_px"), &c->cx_px, error) &&
           JsonNumber(value["cy_px"], JsonKey(key, "cy_px"), &c->cy_px, error) &&
           JsonNumbers(value[distortion], JsonKey(key, distortion),
                       static_cast<int>(c->distortion.size()), c->distortion.data(), error);
  };
  std::string invalid;
  if (pinhole) {
    common::PinholeCamera c;
    if (!read_common(&c)) return false;
    if (!c.IsValid(&invalid))
      return JsonFail(key, "a valid pinhole camera (" + invalid + ")", value, error);
    *out = c;
  } else {
    common::FisheyeCamera c;
    if (!read_common(&c) || !DegFromJson(value["max_theta_deg"], JsonKey(key, "max_theta_deg"),
                                         &c.max_theta_rad, error)) {
      return false;
    }
    if (!c.IsValid(&invalid))
      return JsonFail(key, "a valid fish-eye camera (" + invalid + ")", value, error);
    *out = c;
  }
  return true;
}

bool TransformFromJson(const json& value, const std::string& key, Eigen::Isometry3d* out,
                       std::string* error) {
  const char* expected = "4 rows of 4 numbers (a rigid transform)";
  if (!value.is_array() || value.size() != 4) return JsonFail(key, expected, value, error);
  Eigen::Matrix4d m;
  for (int r = 0; r < 4; ++r) {
    double row[4];
    if (!JsonNumbers(value[r], JsonIndexKey(key, r), 4, row, error)) return false;
    for (int c = 0; c < 4; ++c) m(r, c) = row[c];
  }
  const Eigen::Matrix3d R = m.topLeftCorner<3, 3>();
  const bool rigid =
      (R.transpose() * R - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() < 1e-4 &&
      R.determinant() > 0 &&
      (m.row(3) - Eigen::RowVector4d(0, 0, 0, 1)).cwiseAbs().maxCoeff() < 1e-9;
  if (!rigid) return JsonFail(key, expected, value, error);
  // Kept as written (not re-orthonormalised), so that a round trip is exact to 1e-6.
  out->matrix() = m;
  return true;
}

bool FrameTruthFromJson(const json& line, const std::vector<std::string>& camera_names,
                        WorldFrame* out, std::string* error) {
  if (!JsonCheckObject(line, "", {"frame", "time_s", "cameras", "people", "objects"},
                       {"frame", "time_s", "cameras", "people"}, error) ||
      !JsonInt(line["frame"], "frame", &out->index, error) ||
      !JsonNumber(line["time_s"], "time_s", &out->time_s, error)) {
    return false;
  }
  const json& cams = line["cameras"];
  if (!JsonIsObject(cams, "cameras", error)) return false;
  out->cameras.resize(camera_names.size());
  for (std::size_t ci = 0; ci < camera_names.size(); ++ci) {
    const std::string key = JsonKey("cameras", camera_names[ci]);
    const json* cam =
        JsonMember(cams, "cameras", camera_names[ci].c_str(), "the camera's pose", error);
    if (!cam || !JsonCheckObject(*cam, key, {"T_world_camera", "tilt_deg"},
                                 {"T_world_camera", "tilt_deg"}, error)) {
      return false;
    }
    CameraFrame& c = out->cameras[ci];
    c.name = camera_names[ci];
    if (!TransformFromJson((*cam)["T_world_camera"], JsonKey(key, "T_world_camera"),
                           &c.T_world_camera, error) ||
        !DegFromJson((*cam)["tilt_deg"], JsonKey(key, "tilt_deg"), &c.tilt_rad, error)) {
      return false;
    }
  }
  if (cams.size() != camera_names.size()) {
    return JsonFail("cameras",
                    "exactly the sequence's " + std::to_string(camera_names.size()) + " camera(s)",
                    cams, error);
  }
  const json& people = line["people"];
  if (!people.is_array()) return JsonFail("people", "an array", people, error);
  out->people.resize(people.size());
  for (std::size_t i = 0; i < people.size(); ++i) {
    if (!PersonFromJson(people[i], JsonIndexKey("people", i), camera_names, &out->people[i], error))
      return false;
  }
  // Absent for a sequence without bottles (and in files from before objects existed).
  out->objects.clear();
  if (line.contains("objects")) {
    const json& objects = line["objects"];
    if (!objects.is_array()) return JsonFail("objects", "an array", objects, error);
    out->objects.resize(objects.size());
    for (std::size_t i = 0; i < objects.size(); ++i) {
      if (!ObjectFromJson(objects[i], JsonIndexKey("objects", i), camera_names, &out->objects[i], error))
        return false;
      for (std::size_t k = 0; k < i; ++k) {
        if (out->objects[k].object_id == out->objects[i].object_id) {
          return JsonFail(JsonKey(JsonIndexKey("objects", i), "object_id"), "an id no other object of the frame has",
                          objects[i]["object_id"], error);
        }
      }
    }
  }
  return true;
}

}  // namespace posebench::sim
