#include "sim/sequence/ground_truth_json.h"

#include <cmath>

#include "algorithms/common/rotation.h"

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
  return json{{"frame", frame.index},
              {"time_s", Round6(frame.time_s)},
              {"cameras", cams},
              {"people", people}};
}

}  // namespace posebench::sim
