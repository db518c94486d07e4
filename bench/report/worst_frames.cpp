#include "bench/report/worst_frames.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <opencv2/imgproc.hpp>

#include "algorithms/common/rotation.h"
#include "sim/sequence/sequence_writer.h"

namespace posebench::bench::report {

using nlohmann::json;

namespace {

const cv::Scalar kTruthBgr(40, 200, 40);
const cv::Scalar kEstimateBgr(40, 40, 230);

std::optional<double> Number(const json& record, const char* key) {
  const auto it = record.find(key);
  if (it == record.end() || !it->is_number()) return std::nullopt;
  return it->get<double>();
}

std::optional<Eigen::Vector2d> Xz(const json& record, const char* key) {
  const auto it = record.find(key);
  if (it == record.end() || !it->is_array() || it->size() != 2 || !(*it)[0].is_number() || !(*it)[1].is_number()) {
    return std::nullopt;
  }
  return Eigen::Vector2d((*it)[0].get<double>(), (*it)[1].get<double>());
}

// A floor point (y = 0) in thumbnail pixels; nullopt when the camera cannot image it.
std::optional<cv::Point> FloorPixel(const sim::CameraFrame& camera, const Eigen::Vector2d& xz, double scale) {
  const Eigen::Vector3d p_camera = camera.T_world_camera.inverse() * Eigen::Vector3d(xz.x(), 0.0, xz.y());
  const auto px = common::Project(camera.model, p_camera);
  if (!px) return std::nullopt;
  return cv::Point(static_cast<int>(std::lround(px->x() * scale)), static_cast<int>(std::lround(px->y() * scale)));
}

// A yaw about +Y is a heading on the floor: 0 = +Z, growing towards +X (sim/ground_truth.h).
void DrawYawArrow(const sim::CameraFrame& camera, const Eigen::Vector2d& origin_xz, double yaw_world_rad,
                  double length_m, double scale, const cv::Scalar& color, cv::Mat* image) {
  const Eigen::Vector2d tip = origin_xz + length_m * Eigen::Vector2d(std::sin(yaw_world_rad), std::cos(yaw_world_rad));
  const auto a = FloorPixel(camera, origin_xz, scale);
  const auto b = FloorPixel(camera, tip, scale);
  if (!a || !b) return;
  cv::arrowedLine(*image, *a, *b, color, 2, cv::LINE_AA, 0, 0.25);
}

void DrawDot(const sim::CameraFrame& camera, const Eigen::Vector2d& xz, double scale, const cv::Scalar& color,
             cv::Mat* image) {
  const auto p = FloorPixel(camera, xz, scale);
  if (!p) return;
  cv::circle(*image, *p, 5, cv::Scalar(255, 255, 255), cv::FILLED, cv::LINE_AA);
  cv::circle(*image, *p, 4, color, cv::FILLED, cv::LINE_AA);
}

}  // namespace

const std::vector<FrameError>& FrameErrors() {
  static const std::vector<FrameError> errors = {
      {"joints", "joints_mean_error_m", "mean joint error", "m"},
      {"joint_angles", "joint_angles_mean_error_deg", "mean joint-angle error", "deg"},
      {"torso_yaw", "torso_yaw_error_deg", "torso yaw error", "deg"},
      {"floor_position", "floor_error_m", "floor position error", "m"},
      {"head_yaw", "head_yaw_error_deg", "head yaw error", "deg"},
  };
  return errors;
}

std::optional<FrameError> MainFrameError(const json& frames, const std::string& paper) {
  auto any_frame_has = [&frames](const std::string& key) {
    if (!frames.is_array()) return false;
    for (const json& f : frames) {
      if (f.is_object() && Number(f, key.c_str())) return true;
    }
    return false;
  };
  static const std::vector<std::pair<std::string, std::string>> paper_output = {
      {"000", "torso_yaw"}, {"001", "joints"}, {"002", "head_yaw"}, {"003", "floor_position"}, {"004", "joint_angles"}};
  for (const auto& [id, output] : paper_output) {
    if (id != paper) continue;
    for (const FrameError& e : FrameErrors()) {
      if (e.output == output && any_frame_has(e.key)) return e;
    }
  }
  for (const FrameError& e : FrameErrors()) {
    if (any_frame_has(e.key)) return e;
  }
  return std::nullopt;
}

std::vector<WorstFrame> PickWorstFrames(const json& frames, const FrameError& error, int n) {
  std::vector<WorstFrame> candidates;
  if (!frames.is_array()) return candidates;
  for (const json& f : frames) {
    if (!f.is_object()) continue;
    const auto e = Number(f, error.key.c_str());
    const auto index = Number(f, "frame");
    if (!e || !index || !std::isfinite(*e)) continue;
    candidates.push_back({static_cast<int>(*index), *e, &f});
  }
  std::stable_sort(candidates.begin(), candidates.end(), [](const WorstFrame& a, const WorstFrame& b) {
    if (a.error != b.error) return a.error > b.error;
    return a.frame < b.frame;
  });
  if (static_cast<int>(candidates.size()) > n) candidates.resize(static_cast<std::size_t>(std::max(n, 0)));
  return candidates;
}

bool OverlayOptions::IsValid(std::string* error) const {
  if (width_px < 32 || width_px > 4096) {
    *error = "thumbnail width_px: expected a value in [32, 4096]";
    return false;
  }
  if (!(arrow_length_m > 0.0 && arrow_length_m <= 5.0)) {
    *error = "arrow_length_m: expected a value in (0, 5]";
    return false;
  }
  return true;
}

cv::Mat DrawWorstFrame(const sim::WorldFrame& frame, const json& record, const OverlayOptions& options,
                       std::string* mismatch) {
  mismatch->clear();
  const int camera_index = static_cast<int>(Number(record, "camera").value_or(0));
  if (frame.cameras.empty()) return cv::Mat();
  const std::size_t c =
      static_cast<std::size_t>(std::clamp(camera_index, 0, static_cast<int>(frame.cameras.size()) - 1));
  const sim::CameraFrame& camera = frame.cameras[c];
  const double scale = static_cast<double>(options.width_px) / camera.bgr.cols;
  const int height_px = std::max(1, static_cast<int>(std::lround(camera.bgr.rows * scale)));
  cv::Mat image;
  cv::resize(camera.bgr, image, cv::Size(options.width_px, height_px), 0, 0, cv::INTER_AREA);

  if (!frame.people.empty() && c < frame.people.front().views.size()) {
    const sim::PersonTruth& person = frame.people.front();
    const sim::PersonView& view = person.views[c];
    sim::DrawSkeleton(view, scale, &image);

    // Relative yaws (results) become world headings through the truth: the relative yaw is the
    // world yaw minus the bearing of the camera, the same for estimate and truth.
    const double truth_relative_rad = view.torso_yaw_rad;
    const auto record_truth_deg = Number(record, "torso_yaw_truth_deg");
    const auto record_floor_truth = Xz(record, "floor_xz_truth_m");
    if (record_truth_deg && std::abs(common::RadToDeg(common::WrapAngle(common::DegToRad(*record_truth_deg) - truth_relative_rad))) > 0.01) {
      char buf[160];
      std::snprintf(buf, sizeof buf, "re-rendered torso yaw truth %.2f deg, the run's %.2f deg",
                    common::RadToDeg(truth_relative_rad), *record_truth_deg);
      *mismatch = buf;
    }
    if (record_floor_truth && (*record_floor_truth - person.floor_xz_m).norm() > 1e-3) {
      char buf[160];
      std::snprintf(buf, sizeof buf, "re-rendered floor position truth (%.3f, %.3f) m, the run's (%.3f, %.3f) m",
                    person.floor_xz_m.x(), person.floor_xz_m.y(), record_floor_truth->x(), record_floor_truth->y());
      *mismatch += (mismatch->empty() ? "" : "; ") + std::string(buf);
    }

    const Eigen::Vector2d truth_xz = person.floor_xz_m;
    DrawDot(camera, truth_xz, scale, kTruthBgr, &image);
    const bool has_torso = record_truth_deg.has_value();
    if (has_torso) {
      DrawYawArrow(camera, truth_xz, person.torso_yaw_world_rad, options.arrow_length_m, scale, kTruthBgr, &image);
    }
    const auto estimate_xz = Xz(record, "floor_xz_m");
    if (estimate_xz) DrawDot(camera, *estimate_xz, scale, kEstimateBgr, &image);
    if (const auto estimate_deg = Number(record, "torso_yaw_deg")) {
      const double estimate_world_rad =
          person.torso_yaw_world_rad + common::WrapAngle(common::DegToRad(*estimate_deg) - truth_relative_rad);
      DrawYawArrow(camera, estimate_xz.value_or(truth_xz), estimate_world_rad, options.arrow_length_m, scale,
                   kEstimateBgr, &image);
    }
  }

  const std::string label = "frame " + std::to_string(frame.index);
  const cv::Point at(4, 14);
  cv::putText(image, label, at, cv::FONT_HERSHEY_SIMPLEX, 0.45, cv::Scalar(0, 0, 0), 3, cv::LINE_AA);
  cv::putText(image, label, at, cv::FONT_HERSHEY_SIMPLEX, 0.45, cv::Scalar(255, 255, 255), 1, cv::LINE_AA);
  return image;
}

}  // namespace posebench::bench::report
