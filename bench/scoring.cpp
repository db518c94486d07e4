#include "bench/scoring.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstdio>
#include <limits>
#include <utility>

#include "algorithms/common/rotation.h"
#include "bench/metrics/floor_posture.h"
#include "bench/metrics/head_pose.h"
#include "bench/metrics/joints.h"
#include "bench/metrics/orientation.h"
#include "sim/sequence/ground_truth_json.h"

namespace posebench::bench {

using common::Output;
using nlohmann::json;

bool ScoringOptions::IsValid(std::string* error) const {
  if (!(head_success_threshold_deg > 0.0 && head_success_threshold_deg <= 180.0)) {
    *error = "head_success_threshold_deg: expected a value in (0, 180]";
    return false;
  }
  if (!(joint_threshold_m > 0.0)) {
    *error = "joint_threshold_m: expected a value > 0";
    return false;
  }
  if (!(floor_gate_m > 0.0)) {
    *error = "floor_gate_m: expected a value > 0";
    return false;
  }
  if (!(image_gate_fraction > 0.0)) {
    *error = "image_gate_fraction: expected a value > 0";
    return false;
  }
  if (!(fps > 0.0)) {
    *error = "fps: expected a value > 0";
    return false;
  }
  if (min_object_pixels < 1) {
    *error = "min_object_pixels: expected a value >= 1";
    return false;
  }
  return true;
}

std::string HeadYawBinFigure(double lower_deg, double upper_deg) {
  char name[64];
  std::snprintf(name, sizeof name, "head_yaw.success_%03d_%03d_percent", static_cast<int>(std::lround(lower_deg)),
                static_cast<int>(std::lround(upper_deg)));
  return name;
}

SequenceScorer::SequenceScorer(common::Outputs outputs, const ScoringOptions& options)
    : outputs_(outputs), options_(options) {}

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Where an estimated person stands on the floor, if the estimate says so through an output it
// declares (an undeclared field is not the method's answer).
std::optional<Eigen::Vector2d> FloorXz(const common::PersonEstimate& e, common::Outputs outputs) {
  if (e.floor_position_world_m && common::Has(outputs, Output::kFloorPosition)) {
    return Eigen::Vector2d(e.floor_position_world_m->x(), e.floor_position_world_m->z());
  }
  if (e.joints_world_m && common::Has(outputs, Output::kJoints)) {
    const Eigen::Vector3d& root = (*e.joints_world_m)[common::Index(common::Joint::kHumanoidRoot)];
    if (root.allFinite()) return Eigen::Vector2d(root.x(), root.z());
  }
  return std::nullopt;
}

// A person's height in an image: the vertical extent of their joints in view, at least 20
// pixels (a person barely in view still gets a usable gate).
double ImageHeightPx(const sim::PersonView& v) {
  double top = kInf, bottom = -kInf;
  for (int k = 0; k < common::kNumJoints; ++k) {
    if (!v.in_view[k]) continue;
    top = std::min(top, v.joints_px[k].y());
    bottom = std::max(bottom, v.joints_px[k].y());
  }
  return std::max(20.0, bottom - top);
}

bool HasPosition(const common::PersonEstimate& e, common::Outputs outputs) {
  return FloorXz(e, outputs) || e.head_px || (e.joints_px && common::Has(outputs, Output::kImageJoints));
}

}  // namespace

double SequenceScorer::MatchDistance(const common::PersonEstimate& e, const sim::PersonTruth& p,
                                     int people_present, bool has_position) const {
  if (const std::optional<Eigen::Vector2d> xz = FloorXz(e, outputs_)) return (*xz - p.floor_xz_m).norm() / options_.floor_gate_m;
  if (e.head_px) {
    const sim::PersonView& v = p.views[static_cast<std::size_t>(e.camera_index)];
    const int head = common::Index(common::Joint::kSkullbase);
    if (!v.in_view[head]) return kInf;
    return (*e.head_px - v.joints_px[head]).norm() / (options_.image_gate_fraction * ImageHeightPx(v));
  }
  if (e.joints_px && common::Has(outputs_, Output::kImageJoints)) {
    // A person whose head the detector missed (hidden behind someone): the median distance
    // of the joints it gives to the true ones in view.
    const sim::PersonView& v = p.views[static_cast<std::size_t>(e.camera_index)];
    std::vector<double> distances;
    for (int k = 0; k < common::kNumJoints; ++k) {
      const Eigen::Vector2d& q = (*e.joints_px)[k];
      if (v.in_view[k] && q.allFinite()) distances.push_back((q - v.joints_px[k]).norm());
    }
    if (distances.empty()) return kInf;
    return metrics::Summarize(distances).median / (options_.image_gate_fraction * ImageHeightPx(v));
  }
  // No position: only the one person there can be it.
  return !has_position && people_present == 1 ? 1.0 : kInf;
}

bool SequenceScorer::Add(int frame_index, const std::optional<common::Estimate>& estimate,
                         const std::vector<sim::PersonTruth>& people, int num_cameras, std::string* error) {
  static const std::vector<sim::ObjectTruth> kNoObjects;
  return Add(frame_index, estimate, people, kNoObjects, num_cameras, error);
}

bool SequenceScorer::Add(int frame_index, const std::optional<common::Estimate>& estimate,
                         const std::vector<sim::PersonTruth>& people, const std::vector<sim::ObjectTruth>& objects,
                         int num_cameras, std::string* error) {
  const bool valid = estimate && estimate->valid;
  if (valid) {
    auto bad_camera = [&](int index, const std::string& what) {
      *error = "frame " + std::to_string(frame_index) + ": " + what + " names camera " + std::to_string(index) +
               ", but the sequence has " + std::to_string(num_cameras) + " camera" + (num_cameras == 1 ? "" : "s") +
               " (indices 0 to " + std::to_string(num_cameras - 1) + ")";
      return false;
    };
    for (std::size_t k = 0; k < estimate->people.size(); ++k) {
      const common::PersonEstimate& e = estimate->people[k];
      if (e.camera_index < 0 || e.camera_index >= num_cameras) {
        return bad_camera(e.camera_index, estimate->people.size() == 1
                                              ? std::string("the estimate")
                                              : "person " + std::to_string(k) + " (track " + std::to_string(e.track_id) + ")");
      }
    }
    for (const common::TrackedBlob& b : estimate->blobs) {
      if (b.camera_index < 0 || b.camera_index >= num_cameras) {
        return bad_camera(b.camera_index, "blob track " + std::to_string(b.track_id));
      }
    }
    for (const common::TrackFailure& t : estimate->track_failures) {
      if (t.camera_index < 0 || t.camera_index >= num_cameras) {
        return bad_camera(t.camera_index, "failed track " + std::to_string(t.track_id));
      }
    }
  }
  Frame f;
  f.index = frame_index;
  f.valid = valid;
  if (!valid) {
    // The text is built for failed frames only; a frame that succeeds costs no string.
    f.failure = estimate ? estimate->failure : common::Failure::kNoEstimate;
    f.reason = estimate ? common::FailureText(*estimate) : common::FailureName(f.failure);
  }
  if (estimate) f.track_failures = estimate->track_failures;
  f.people.resize(people.size());
  metrics::PeopleFrame match;
  std::vector<int> present_index;  // into people, per row of the matching
  for (std::size_t i = 0; i < people.size(); ++i) {
    const sim::PersonTruth& p = people[i];
    assert(static_cast<int>(p.views.size()) == num_cameras);
    Unit& u = f.people[i];
    u.person_id = p.person_id;
    if (common::Has(outputs_, Output::kJoints)) u.joints = std::make_unique<Unit::Joints>();
    if (common::Has(outputs_, Output::kJointAngles)) u.dof = std::make_unique<Unit::JointAngles>();
    // Present, and each joint visible, where any camera the estimator was given sees it.
    for (const sim::PersonView& v : p.views) {
      u.present = u.present || v.mask_pixels > 0;
      if (!u.joints) continue;
      for (int k = 0; k < common::kNumJoints; ++k) u.joints->visible[k] = u.joints->visible[k] || v.visible[k];
    }
    u.floor_truth_m = Eigen::Vector3d(p.floor_xz_m.x(), 0.0, p.floor_xz_m.y());
    u.posture_truth = p.posture;
    if (u.joints) u.joints->truth_m = p.joints_world_m;
    if (u.dof) {
      for (int d = 0; d < common::kNumArticulatedDof; ++d) u.dof->truth_rad[d] = p.pose.dof_rad[d];
    }
    if (u.present) {
      match.truth_ids.push_back(p.person_id);
      present_index.push_back(static_cast<int>(i));
    }
  }
  f.people_present = static_cast<int>(present_index.size());

  // Match the estimated people to the present ones.
  static const std::vector<common::PersonEstimate> kNobody;
  const std::vector<common::PersonEstimate>& estimated = valid ? estimate->people : kNobody;
  for (const common::PersonEstimate& e : estimated) match.track_ids.push_back(e.track_id);
  match.distance.resize(static_cast<Eigen::Index>(present_index.size()), static_cast<Eigen::Index>(estimated.size()));
  for (std::size_t j = 0; j < estimated.size(); ++j) {
    const bool has_position = HasPosition(estimated[j], outputs_);
    for (std::size_t r = 0; r < present_index.size(); ++r) {
      match.distance(static_cast<Eigen::Index>(r), static_cast<Eigen::Index>(j)) =
          MatchDistance(estimated[j], people[static_cast<std::size_t>(present_index[r])], f.people_present, has_position);
    }
  }
  const metrics::PeopleFrameResult matched = tracking_.Add(match);
  f.false_positives = matched.false_positives;
  f.identity_switches = matched.identity_switches;
  std::vector<int> estimate_of_person(people.size(), -1);
  for (std::size_t r = 0; r < present_index.size(); ++r) {
    estimate_of_person[static_cast<std::size_t>(present_index[r])] = matched.estimate_of_truth[r];
  }

  for (std::size_t i = 0; i < people.size(); ++i) {
    Unit& u = f.people[i];
    const int j = estimate_of_person[i];
    const common::PersonEstimate* e = j >= 0 ? &estimated[static_cast<std::size_t>(j)] : nullptr;
    u.matched = e != nullptr;
    u.camera = e ? e->camera_index : 0;
    const sim::PersonView& v = people[i].views[static_cast<std::size_t>(u.camera)];
    u.torso_truth_rad = v.torso_yaw_rad;
    u.head_truth_rad = v.head_yaw_rad;
    if (!e) continue;
    u.track_id = e->track_id;
    if (common::Has(outputs_, Output::kTorsoYaw)) u.torso_yaw_rad = e->torso_yaw_rad;
    if (common::Has(outputs_, Output::kHeadYaw)) u.head_yaw_rad = e->head_yaw_rad;
    if (common::Has(outputs_, Output::kFloorPosition)) u.floor_m = e->floor_position_world_m;
    if (common::Has(outputs_, Output::kPosture)) u.posture = e->posture;
    if (u.joints) u.joints->estimate_m = e->joints_world_m;
    if (u.dof) u.dof->estimate_rad = e->dof_rad;
    if (common::Has(outputs_, Output::kImageJoints)) {
      u.image_joints = std::make_unique<Unit::ImageJoints>();
      u.image_joints->estimate_px = e->joints_px;
      u.image_joints->truth_px = v.joints_px;
      u.image_joints->visible = v.visible;
      u.image_joints->height_px = ImageHeightPx(v);
    }
  }

  if (common::Has(outputs_, Output::kBlobs)) {
    // Every camera's blobs: the estimate's camera index does not choose which truth counts.
    for (const sim::PersonTruth& p : people) {
      for (int camera = 0; camera < static_cast<int>(p.views.size()); ++camera) {
        const sim::PersonView& v = p.views[static_cast<std::size_t>(camera)];
        const std::pair<common::BlobClass, const cv::Rect*> boxes[] = {
            {common::BlobClass::kFace, &v.face_box},
            {common::BlobClass::kLeftHand, &v.left_hand_box},
            {common::BlobClass::kRightHand, &v.right_hand_box}};
        for (const auto& [blob_class, box] : boxes) {
          if (box->empty()) continue;
          metrics::TrueBlob t;
          t.id = (camera * 256 + p.person_id) * common::kNumBlobClasses + static_cast<int>(blob_class);
          t.blob_class = blob_class;
          t.box_min_px = Eigen::Vector2d(box->x, box->y);
          t.box_max_px = Eigen::Vector2d(box->x + box->width, box->y + box->height);
          t.camera = camera;
          f.blobs_truth.push_back(t);
        }
      }
    }
    if (valid) {
      f.blobs.emplace();
      for (const common::TrackedBlob& b : estimate->blobs) {
        if (common::IsSkinBlobClass(b.blob_class)) f.blobs->push_back({b.track_id, b.blob_class, b.centre_px, b.camera_index});
      }
    }
    f.blobs_matched = static_cast<int>(
        blob_matcher_.Next(f.blobs_truth, f.blobs ? *f.blobs : std::vector<metrics::EstimatedBlob>{}).size());

    // Objects put out after the empty scene, in every camera where enough of them shows.
    bool any_scored = false;
    for (const sim::ObjectTruth& o : objects) {
      if (o.in_empty_scene) continue;
      any_scored = true;
      assert(static_cast<int>(o.views.size()) == num_cameras);
      for (int camera = 0; camera < static_cast<int>(o.views.size()); ++camera) {
        const sim::ObjectView& v = o.views[static_cast<std::size_t>(camera)];
        if (v.visible_pixels < options_.min_object_pixels || v.box.empty()) continue;
        metrics::TrueBlob t;
        t.id = camera * 256 + o.object_id;
        t.blob_class = common::BlobClass::kObject;
        t.box_min_px = Eigen::Vector2d(v.box.x, v.box.y);
        t.box_max_px = Eigen::Vector2d(v.box.x + v.box.width, v.box.y + v.box.height);
        t.camera = camera;
        t.object_id = o.object_id;
        f.objects_truth.push_back(t);
      }
    }
    scores_objects_ = scores_objects_ || any_scored;
    if (any_scored) {
      if (valid) {
        f.objects.emplace();
        for (const common::TrackedBlob& b : estimate->blobs) {
          if (b.blob_class == common::BlobClass::kObject) f.objects->push_back({b.track_id, b.blob_class, b.centre_px, b.camera_index});
        }
      }
      f.objects_matched = static_cast<int>(
          object_matcher_.Next(f.objects_truth, f.objects ? *f.objects : std::vector<metrics::EstimatedBlob>{}).size());
    }
  }
  frames_.push_back(std::move(f));
  return true;
}

namespace {

// A failure's key in the summary's counts: its kind (its detail differs from frame to frame),
// marked when nobody was in view.
std::string FailureKey(common::Failure failure, int people_present) {
  const std::string name = common::FailureName(failure);
  return people_present > 0 ? name : name + " (person not in view)";
}

}  // namespace

std::map<std::string, int> SequenceScorer::Failures() const {
  std::map<std::string, int> out;
  for (const Frame& f : frames_) {
    if (!f.valid) ++out[FailureKey(f.failure, f.people_present)];
  }
  return out;
}

std::map<std::string, int> SequenceScorer::TrackFailures() const {
  std::map<std::string, int> out;
  for (const Frame& f : frames_) {
    for (const common::TrackFailure& t : f.track_failures) ++out[FailureKey(t.failure, f.people_present)];
  }
  return out;
}

nlohmann::json SequenceScorer::CountsJson() const {
  int present = 0, valid = 0, valid_present = 0, people_present = 0, people_matched = 0, false_detections = 0;
  for (const Frame& f : frames_) {
    present += f.people_present > 0;
    valid += f.valid;
    valid_present += f.valid && f.people_present > 0;
    people_present += f.people_present;
    for (const Unit& u : f.people) people_matched += u.matched;
    false_detections += f.false_positives;
  }
  return json{{"frames", frames()},
              {"frames_person_present", present},
              {"frames_valid", valid},
              {"frames_valid_person_present", valid_present},
              {"people_present", people_present},
              {"people_matched", people_matched},
              {"false_detections", false_detections}};
}

namespace {

void AddAngle(const std::string& prefix, const metrics::AngleErrorSummary& s,
              std::vector<Figure>* out) {
  out->push_back({prefix + ".mean_error_deg", s.mean_error_deg, "deg", true});
  out->push_back({prefix + ".std_error_deg", s.std_error_deg, "deg", true});
  out->push_back({prefix + ".median_error_deg", s.median_error_deg, "deg", true});
  out->push_back({prefix + ".max_error_deg", s.max_error_deg, "deg", true});
}

}  // namespace

std::vector<Figure> SequenceScorer::Summary() const {
  std::vector<Figure> out;
  // Every present person of every frame is scored; estimated people matched to nobody are
  // false detections.
  std::vector<bool> detected, present;
  std::vector<const Unit*> scored, upright;
  int false_detections = 0;
  for (const Frame& f : frames_) {
    false_detections += f.false_positives;
    for (const Unit& u : f.people) {
      if (!u.present) continue;
      detected.push_back(u.matched);
      present.push_back(true);
      scored.push_back(&u);
      // A lying body's forward direction points at the ceiling: its yaw is not defined.
      if (u.posture_truth != common::Posture::kLying) upright.push_back(&u);
    }
  }
  const metrics::DetectionSummary dp = metrics::DetectionPercentage(detected, present);
  out.push_back({"detection.dp_percent", dp.dp_percent, "%", false});
  out.push_back({"detection.false_detections", static_cast<double>(false_detections), "people", true});
  const metrics::PeopleTrackingCounts& tracking = tracking_.Total();
  out.push_back({"tracking.mota_percent", tracking.MotaPercent(), "%", false});
  out.push_back({"tracking.idf1_percent", tracking_.Idf1Percent(), "%", false});
  out.push_back({"tracking.identity_switches", static_cast<double>(tracking.identity_switches), "switches", true});
  for (const auto& [in_view, counts] : tracking_.ByPeopleInView()) {
    if (in_view == 0) continue;  // MOTA is over true people
    out.push_back({"tracking.mota_" + std::to_string(in_view) + (in_view == 1 ? "_person" : "_people") + "_percent",
                   counts.MotaPercent(), "%", false});
  }

  if (common::Has(outputs_, Output::kTorsoYaw)) {
    std::vector<std::optional<double>> e;
    std::vector<double> t;
    for (const Unit* f : upright) {
      e.push_back(f->torso_yaw_rad);
      t.push_back(f->torso_truth_rad);
    }
    const auto s = metrics::OrientationError(e, t);
    out.push_back({"torso_yaw.dp_percent", metrics::Percent(s.frames_used, s.frames_total), "%", false});
    AddAngle("torso_yaw", s, &out);
  }
  if (common::Has(outputs_, Output::kHeadYaw)) {
    std::vector<std::optional<double>> e;
    std::vector<double> t;
    for (const Unit* f : upright) {
      e.push_back(f->head_yaw_rad);
      t.push_back(f->head_truth_rad);
    }
    const auto s = metrics::HeadPoseSuccess(e, t, common::DegToRad(options_.head_success_threshold_deg),
                                            metrics::UniformBinEdgesDeg(0, 180, 10));
    out.push_back({"head_yaw.dp_percent", metrics::Percent(s.error.frames_used, s.error.frames_total), "%", false});
    out.push_back({"head_yaw.success_percent", s.success_rate_percent, "%", false});
    AddAngle("head_yaw", s.error, &out);
    // Paper 002's success per angle: one figure per 10 deg bin of |true yaw|,
    // head_yaw.success_LLL_UUU_percent (NaN for a bin no frame fell in).
    for (const metrics::HeadPoseBin& b : s.bins) {
      out.push_back({HeadYawBinFigure(b.lower_deg, b.upper_deg), b.success_rate_percent, "%", false});
    }
  }
  if (common::Has(outputs_, Output::kJoints)) {
    std::vector<std::optional<metrics::JointPositions>> e;
    std::vector<metrics::JointPositions> t;
    std::vector<std::vector<bool>> valid;
    for (const Unit* f : scored) {
      const Unit::Joints& j = *f->joints;
      if (j.estimate_m) {
        e.emplace_back(metrics::JointPositions(j.estimate_m->begin(), j.estimate_m->end()));
      } else {
        e.emplace_back(std::nullopt);
      }
      t.emplace_back(j.truth_m.begin(), j.truth_m.end());
      valid.emplace_back(j.visible.begin(), j.visible.end());
    }
    const auto s = metrics::JointErrors(e, t, valid, options_.joint_threshold_m);
    out.push_back({"joints.ade_m", s.ade_m, "m", true});
    out.push_back({"joints.map", s.map, "fraction", false});
    out.push_back({"joints.median_error_m", s.median_m, "m", true});
    for (int j = 0; j < common::kNumJoints && j < static_cast<int>(s.per_joint_ade_m.size()); ++j) {
      out.push_back({std::string("joints.") + common::JointName(static_cast<common::Joint>(j)) + ".ade_m",
                     s.per_joint_ade_m[static_cast<std::size_t>(j)], "m", true});
    }
  }
  if (common::Has(outputs_, Output::kJointAngles)) {
    std::vector<std::optional<metrics::ArticulatedAngles>> e;
    std::vector<metrics::ArticulatedAngles> t;
    for (const Unit* f : scored) {
      e.push_back(f->dof->estimate_rad);
      t.push_back(f->dof->truth_rad);
    }
    const auto s = metrics::DofErrors(e, t);
    out.push_back({"joint_angles.mean_error_deg", s.average_mean_error_deg, "deg", true});
    out.push_back({"joint_angles.std_error_deg", s.average_std_error_deg, "deg", true});
    for (int d = 0; d < common::kNumArticulatedDof; ++d) {
      out.push_back({std::string("joint_angles.") + common::GetDofInfo(static_cast<common::Dof>(d)).name + ".mean_error_deg",
                     s.per_dof[static_cast<std::size_t>(d)].mean_error_deg, "deg", true});
    }
  }
  if (common::Has(outputs_, Output::kImageJoints)) {
    // Over the matched people's joints that the estimate gives and the camera sees.
    std::vector<double> errors_px;
    int correct = 0;
    for (const Unit* f : scored) {
      if (!f->image_joints || !f->image_joints->estimate_px) continue;
      const Unit::ImageJoints& j = *f->image_joints;
      for (int k = 0; k < common::kNumJoints; ++k) {
        const Eigen::Vector2d& p = (*j.estimate_px)[k];
        if (!j.visible[k] || !p.allFinite()) continue;
        const double error = (p - j.truth_px[k]).norm();
        errors_px.push_back(error);
        correct += error <= options_.image_pck_fraction * j.height_px;
      }
    }
    const metrics::ErrorStats stats = metrics::Summarize(errors_px);
    out.push_back({"image_joints.pck_percent", metrics::Percent(correct, stats.count), "%", false});
    out.push_back({"image_joints.mean_error_px", stats.mean, "px", true});
    out.push_back({"image_joints.median_error_px", stats.median, "px", true});
  }
  if (common::Has(outputs_, Output::kFloorPosition)) {
    std::vector<std::optional<Eigen::Vector3d>> e;
    std::vector<Eigen::Vector3d> t;
    for (const Unit* f : scored) {
      e.push_back(f->floor_m);
      t.push_back(f->floor_truth_m);
    }
    const auto s = metrics::FloorPositionError(e, t);
    out.push_back({"floor_position.mean_error_m", s.mean_error_m, "m", true});
    out.push_back({"floor_position.std_error_m", s.std_error_m, "m", true});
    out.push_back({"floor_position.median_error_m", s.median_error_m, "m", true});
    out.push_back({"floor_position.max_error_m", s.max_error_m, "m", true});
  }
  if (common::Has(outputs_, Output::kPosture)) {
    std::vector<std::optional<common::Posture>> e;
    std::vector<common::Posture> t;
    for (const Unit* f : scored) {
      e.push_back(f->posture);
      t.push_back(f->posture_truth);
    }
    const auto s = metrics::PostureAccuracy(e, t);
    out.push_back({"posture.accuracy_percent", s.accuracy_percent, "%", false});
  }
  if (common::Has(outputs_, Output::kBlobs)) {
    // Over all frames, not only the scored person's: every person's blobs are truth.
    std::vector<std::optional<std::vector<metrics::EstimatedBlob>>> e;
    std::vector<std::vector<metrics::TrueBlob>> t;
    for (const Frame& f : frames_) {
      e.push_back(f.blobs);
      t.push_back(f.blobs_truth);
    }
    const auto s = metrics::BlobTracking(e, t);
    out.push_back({"blobs.detection_rate_percent", s.detection_rate_percent, "%", false});
    out.push_back({"blobs.precision_percent", s.precision_percent, "%", false});
    out.push_back({"blobs.classification_accuracy_percent", s.classification_accuracy_percent, "%", false});
    out.push_back({"blobs.identity_switches", static_cast<double>(s.identity_switches), "switches", true});
    // Per class: the face figure is the rate "for faces where a face is visible".
    for (int c = 0; c < common::kNumBlobClasses; ++c) {
      out.push_back({std::string("blobs.") + common::BlobClassName(static_cast<common::BlobClass>(c)) +
                         "_detection_rate_percent",
                     s.detection_rate_per_class_percent[static_cast<std::size_t>(c)], "%", false});
    }
    // Person-minutes: each frame counts, for every person with a true blob in it, one frame
    // period.
    double person_frames = 0.0;
    for (const Frame& f : frames_) {
      std::vector<int> people;
      for (const metrics::TrueBlob& b : f.blobs_truth) people.push_back(b.id / common::kNumBlobClasses);
      std::sort(people.begin(), people.end());
      person_frames += static_cast<double>(std::unique(people.begin(), people.end()) - people.begin());
    }
    const double person_minutes = person_frames / options_.fps / 60.0;
    out.push_back({"blobs.identity_switches_per_person_minute",
                   person_minutes > 0.0 ? s.identity_switches / person_minutes : metrics::kNaN, "switches/min", true});
  }
  if (common::Has(outputs_, Output::kBlobs) && scores_objects_) {
    std::vector<std::optional<std::vector<metrics::EstimatedBlob>>> e;
    std::vector<std::vector<metrics::TrueBlob>> t;
    for (const Frame& f : frames_) {
      e.push_back(f.objects);
      t.push_back(f.objects_truth);
    }
    const auto s = metrics::ObjectTracking(e, t);
    out.push_back({"objects.detection_rate_percent", s.detection_rate_percent, "%", false});
    out.push_back({"objects.worst_detection_rate_percent", s.worst_detection_rate_percent, "%", false});
    out.push_back({"objects.precision_percent", s.precision_percent, "%", false});
    out.push_back({"objects.identity_switches", static_cast<double>(s.identity_switches), "switches", true});
  }
  return out;
}

namespace {

json Num(double v) { return std::isfinite(v) ? json(sim::Round6(v)) : json(nullptr); }
json Deg(double rad) { return Num(common::RadToDeg(rad)); }

}  // namespace

nlohmann::json SequenceScorer::FramesJson() const {
  json frames = json::array();
  for (int i = 0; i < this->frames(); ++i) frames.push_back(FrameJson(i));
  return frames;
}

nlohmann::json SequenceScorer::PersonJson(const Unit& u) const {
  json j{{"present", u.present}, {"camera", u.camera}};
  if (u.matched && u.track_id != 0) j["track_id"] = u.track_id;
  if (common::Has(outputs_, Output::kTorsoYaw)) {
    j["torso_yaw_truth_deg"] = Deg(u.torso_truth_rad);
    if (u.torso_yaw_rad) {
      j["torso_yaw_deg"] = Deg(*u.torso_yaw_rad);
      j["torso_yaw_error_deg"] = Deg(metrics::AngleErrorRad(*u.torso_yaw_rad, u.torso_truth_rad));
    }
  }
  if (common::Has(outputs_, Output::kHeadYaw)) {
    j["head_yaw_truth_deg"] = Deg(u.head_truth_rad);
    if (u.head_yaw_rad) {
      j["head_yaw_deg"] = Deg(*u.head_yaw_rad);
      j["head_yaw_error_deg"] = Deg(metrics::AngleErrorRad(*u.head_yaw_rad, u.head_truth_rad));
    }
  }
  if (common::Has(outputs_, Output::kFloorPosition)) {
    j["floor_xz_truth_m"] = json::array({Num(u.floor_truth_m.x()), Num(u.floor_truth_m.z())});
    if (u.floor_m) {
      j["floor_xz_m"] = json::array({Num(u.floor_m->x()), Num(u.floor_m->z())});
      const Eigen::Vector2d d(u.floor_m->x() - u.floor_truth_m.x(), u.floor_m->z() - u.floor_truth_m.z());
      j["floor_error_m"] = Num(d.norm());
    }
  }
  if (common::Has(outputs_, Output::kPosture)) {
    j["posture_truth"] = common::PostureName(u.posture_truth);
    if (u.posture) j["posture"] = common::PostureName(*u.posture);
  }
  if (u.joints && u.joints->estimate_m) {
    const Unit::Joints& jt = *u.joints;
    double sum = 0;
    int n = 0;
    for (int k = 0; k < common::kNumJoints; ++k) {
      if (!jt.visible[k] || !(*jt.estimate_m)[k].allFinite()) continue;
      sum += ((*jt.estimate_m)[k] - jt.truth_m[k]).norm();
      ++n;
    }
    j["joints_mean_error_m"] = n > 0 ? Num(sum / n) : json(nullptr);
  }
  if (u.image_joints && u.image_joints->estimate_px) {
    const Unit::ImageJoints& jt = *u.image_joints;
    double sum = 0;
    int n = 0;
    for (int k = 0; k < common::kNumJoints; ++k) {
      if (!jt.visible[k] || !(*jt.estimate_px)[k].allFinite()) continue;
      sum += ((*jt.estimate_px)[k] - jt.truth_px[k]).norm();
      ++n;
    }
    j["image_joints_mean_error_px"] = n > 0 ? Num(sum / n) : json(nullptr);
  }
  if (u.dof && u.dof->estimate_rad) {
    double sum = 0;
    for (int d = 0; d < common::kNumArticulatedDof; ++d) {
      sum += metrics::AngleErrorRad((*u.dof->estimate_rad)[d], u.dof->truth_rad[d]);
    }
    j["joint_angles_mean_error_deg"] = Deg(sum / common::kNumArticulatedDof);
  }
  return j;
}

nlohmann::json SequenceScorer::FrameJson(int index) const {
  const Frame& f = frames_.at(static_cast<std::size_t>(index));
  // The first person's fields at the top level, where single-person results have them.
  json j{{"frame", f.index}};
  json first = f.people.empty() ? json{{"present", false}, {"camera", 0}} : PersonJson(f.people.front());
  j["present"] = first["present"];
  j["valid"] = f.valid;
  for (const auto& [key, value] : first.items()) {
    if (key != "present") j[key] = value;
  }
  if (!f.valid) j["reason"] = f.reason;
  if (!f.track_failures.empty()) {
    json tracks = json::array();
    for (const common::TrackFailure& t : f.track_failures) {
      tracks.push_back({{"track_id", t.track_id}, {"camera", t.camera_index}, {"reason", common::FailureText(t.failure, t.detail)}});
    }
    j["track_failures"] = std::move(tracks);
  }
  if (f.people.size() > 1) {
    json others = json::array();
    for (std::size_t i = 1; i < f.people.size(); ++i) {
      json o{{"person_id", f.people[i].person_id}};
      const json person = PersonJson(f.people[i]);  // items() must not outlive what it iterates
      for (const auto& [key, value] : person.items()) o[key] = value;
      others.push_back(std::move(o));
    }
    j["people"] = std::move(others);
  }
  if (f.false_positives > 0) j["false_positives"] = f.false_positives;
  if (f.identity_switches > 0) j["identity_switches"] = f.identity_switches;
  if (common::Has(outputs_, Output::kBlobs)) {
    j["blobs_true"] = f.blobs_truth.size();
    if (f.blobs) j["blobs_matched"] = f.blobs_matched;
    if (scores_objects_) {
      j["objects_true"] = f.objects_truth.size();
      if (f.objects) j["objects_matched"] = f.objects_matched;
    }
  }
  return j;
}

nlohmann::json FiguresToJson(const std::vector<Figure>& figures) {
  json out = json::object();
  for (const Figure& f : figures) {
    out[f.name] = json{{"value", Num(f.value)}, {"unit", f.unit}, {"better", f.lower_is_better ? "lower" : "higher"}};
  }
  return out;
}

}  // namespace posebench::bench
