#include "sim/sequence/sequence_writer.h"

#include "sim/sequence/staged_folder.h"

#include <unistd.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <algorithm>
#include <filesystem>
#include <variant>
#include <fstream>

#include <opencv2/imgproc.hpp>

#include "algorithms/common/rotation.h"
#include "sim/sequence/detections_json.h"
#include "sim/sequence/ground_truth_json.h"
#include "sim/sequence/png_writer.h"

namespace posebench::sim {
namespace {

namespace fs = std::filesystem;

std::string FrameName(int index, const char* ext) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%06d.%s", index, ext);
  return buf;
}

void HashMat(const cv::Mat& m, Sha256* sha) {
  if (m.empty()) return;
  if (m.isContinuous()) {
    sha->Update(m.data, m.total() * m.elemSize());
  } else {
    for (int r = 0; r < m.rows; ++r) sha->Update(m.ptr(r), m.cols * m.elemSize());
  }
}

bool WriteRaw(const fs::path& path, const cv::Mat& m, std::string* error) {
  std::ofstream out(path, std::ios::binary);
  for (int r = 0; r < m.rows && out; ++r) {
    out.write(reinterpret_cast<const char*>(m.ptr(r)), static_cast<std::streamsize>(m.cols * m.elemSize()));
  }
  if (!out) {
    *error = path.string() + ": write failed";
    return false;
  }
  return true;
}

bool WritePng(const fs::path& path, const cv::Mat& m, int compression, std::string* error) {
  PngWriteOptions options;
  options.compression_level = compression;
  return WritePngFile(path.string(), m, options, error);
}

bool WriteCalibration(const fs::path& path, const CameraFrame& c, std::string* error) {
  cv::FileStorage fsw(path.string(), cv::FileStorage::WRITE);
  if (!fsw.isOpened()) {
    *error = path.string() + ": cannot write";
    return false;
  }
  fsw << "image_width" << common::Width(c.model);
  fsw << "image_height" << common::Height(c.model);
  if (const auto* p = std::get_if<common::PinholeCamera>(&c.model)) {
    fsw << "camera_model" << "pinhole";
    const Eigen::Matrix3d K = p->K();
    cv::Mat k(3, 3, CV_64F);
    for (int r = 0; r < 3; ++r)
      for (int col = 0; col < 3; ++col) k.at<double>(r, col) = K(r, col);
    fsw << "camera_matrix" << k;
    fsw << "distortion_coefficients" << cv::Mat(1, 5, CV_64F, const_cast<double*>(p->distortion.data())).clone();
  } else {
    const auto& f = std::get<common::FisheyeCamera>(c.model);
    fsw << "camera_model" << "fisheye_kannala_brandt";
    cv::Mat k = (cv::Mat_<double>(3, 3) << f.fx_px, 0, f.cx_px, 0, f.fy_px, f.cy_px, 0, 0, 1);
    fsw << "camera_matrix" << k;
    fsw << "distortion_coefficients" << cv::Mat(1, 4, CV_64F, const_cast<double*>(f.distortion.data())).clone();
    fsw << "max_theta_rad" << f.max_theta_rad;
  }
  cv::Mat T(4, 4, CV_64F);
  for (int r = 0; r < 4; ++r)
    for (int col = 0; col < 4; ++col) T.at<double>(r, col) = c.T_world_camera.matrix()(r, col);
  fsw << "T_world_camera_first_frame" << T;
  fsw << "depth_png_unit" << "millimetre";
  return true;
}

}  // namespace

void HashCameraObservation(const cv::Mat& bgr, const cv::Mat& depth_m, Sha256* sha) {
  HashMat(bgr, sha);
  HashMat(depth_m, sha);
}

namespace {

void HashU64(std::uint64_t v, Sha256* sha) {
  unsigned char bytes[8];
  for (int i = 0; i < 8; ++i) bytes[i] = static_cast<unsigned char>(v >> (8 * i));  // little-endian
  sha->Update(bytes, sizeof(bytes));
}

void HashDouble(double v, Sha256* sha) { HashU64(std::bit_cast<std::uint64_t>(v), sha); }

// One frame's cameras (CameraFrame or CameraObservation: both have bgr, depth_m, detections):
// every camera's images, then every camera's detections.
template <typename Cameras>
void HashCameras(const Cameras& cameras, Sha256* sha) {
  for (const auto& c : cameras) HashCameraObservation(c.bgr, c.depth_m, sha);
  for (const auto& c : cameras) HashDetections(c.detections, sha);
}

}  // namespace

void HashDetections(const common::Detections& detections, Sha256* sha) {
  if (detections.kinect_skeleton) {
    sha->Update(common::kKinectSkeletonName);
    HashU64(detections.kinect_skeleton->size(), sha);
    for (const common::SkeletonDetection& u : *detections.kinect_skeleton) {
      HashU64(static_cast<std::uint64_t>(static_cast<std::int64_t>(u.user_id)), sha);
      for (int j = 0; j < common::kNumNiteJoints; ++j) {
        for (int a = 0; a < 3; ++a) HashDouble(u.joints_camera_m[j][a], sha);
        HashDouble(u.confidence[j], sha);
      }
    }
  }
  if (detections.openpose_body25) {
    sha->Update(common::kOpenPoseBody25Name);
    HashU64(detections.openpose_body25->size(), sha);
    for (const common::KeypointDetection& p : *detections.openpose_body25) {
      for (int k = 0; k < common::kNumBody25; ++k) {
        HashDouble(p.keypoints_px[k].x(), sha);
        HashDouble(p.keypoints_px[k].y(), sha);
        HashDouble(p.confidence[k], sha);
      }
    }
  }
}

void HashFrameObservation(const WorldFrame& frame, Sha256* sha) { HashCameras(frame.cameras, sha); }

void HashFrameObservation(const common::Observation& observation, Sha256* sha) {
  HashCameras(observation.cameras, sha);
}

void HashBackground(const common::Background& background, Sha256* sha) {
  for (const auto& frames : background.cameras) {
    for (const common::CameraObservation& c : frames) HashCameraObservation(c.bgr, c.depth_m, sha);
  }
}

std::string CameraPosesLine(const WorldFrame& frame) {
  // Full precision, unlike the ground truth's 1e-6: an estimator reading the sequence back must
  // see bit for bit the extrinsics and timestamps it would see live. nlohmann writes the
  // shortest text that reads back to the same double, the same on every machine.
  nlohmann::ordered_json cams = nlohmann::ordered_json::array();
  for (const CameraFrame& c : frame.cameras) {
    nlohmann::ordered_json rows = nlohmann::ordered_json::array();
    for (int r = 0; r < 4; ++r) {
      nlohmann::ordered_json row = nlohmann::ordered_json::array();
      for (int col = 0; col < 4; ++col) row.push_back(c.T_world_camera.matrix()(r, col) + 0.0);  // no "-0"
      rows.push_back(row);
    }
    nlohmann::ordered_json cam;
    cam["name"] = c.name;
    cam["T_world_camera"] = rows;
    cam["tilt_deg"] = common::RadToDeg(c.tilt_rad) + 0.0;  // estimators see T_world_camera only
    cams.push_back(cam);
  }
  // Keys in the documented order (frame first), which an ordinary json object would sort.
  nlohmann::ordered_json line;
  line["frame"] = frame.index;
  line["time_s"] = frame.time_s;
  line["cameras"] = cams;
  return line.dump();
}

bool SequenceWriterOptions::IsValid(std::string* error) const {
  if (movie_size.width < 16 || movie_size.height < 16) {
    *error = "movie_size must be at least 16x16";
    return false;
  }
  if (contact_sheet_frames < 1 || contact_sheet_frames > 100) {
    *error = "contact_sheet_frames must be in [1, 100]";
    return false;
  }
  if (png_compression < 0 || png_compression > 9) {
    *error = "png_compression must be in [0, 9]";
    return false;
  }
  return true;
}

SequenceWriter::~SequenceWriter() {
  // Close the files before folder_ (destroyed after this body) removes an unfinished folder.
  movie_.release();
  gt_.reset();
  cameras_.reset();
  kinect_.clear();
}

std::uint64_t EstimatedSequenceBytes(const Scenario& scenario, const SequenceWriterOptions& options) {
  // Bytes per pixel as written, from sequences of the shipped scenarios: noisy colour PNGs
  // keep about 70 % of their raw size, depth PNGs about half, label PNGs a tenth; .f32 is raw.
  double per_frame = 0.0;
  for (const auto& c : scenario.cameras) {
    const double pixels = std::visit([](const auto& m) { return static_cast<double>(m.width_px) * m.height_px; }, c.model);
    per_frame += pixels * 3 * 0.7;
    if (c.sensor.depth) per_frame += pixels * (2 * 0.5 + 4) + (options.ground_truth ? pixels * 4 : 0.0);
    if (options.ground_truth) per_frame += pixels * 2 * 0.1;
  }
  double background = 0.0;  // colour and depth, no truth
  for (const auto& c : scenario.cameras) {
    const double pixels = std::visit([](const auto& m) { return static_cast<double>(m.width_px) * m.height_px; }, c.model);
    background += c.background_frames * (pixels * 3 * 0.7 + (c.sensor.depth ? pixels * (2 * 0.5 + 4) : 0.0));
  }
  for (const auto& c : scenario.cameras) per_frame += 4096.0 * c.detectors.Names().size();  // a few people
  if (options.movie) per_frame += options.movie_size.area() * 3 * 0.1;  // MJPEG
  return static_cast<std::uint64_t>(per_frame * std::max(scenario.frames, 0) + background) + (1u << 20);
}

std::unique_ptr<SequenceWriter> SequenceWriter::Open(const std::string& dir,
                                                     const Scenario& scenario,
                                                     const SequenceWriterOptions& options,
                                                     std::string* error) {
  if (!options.IsValid(error)) return nullptr;
  std::unique_ptr<SequenceWriter> w(new SequenceWriter());
  w->folder_ = StagedFolder::Open(dir, options.overwrite, error, options.inputs);
  if (!w->folder_) return nullptr;
  {
    std::error_code space_ec;
    const fs::space_info space = fs::space(w->folder_->staging_path(), space_ec);
    const std::uint64_t needed = EstimatedSequenceBytes(scenario, options);
    if (!space_ec && space.available < needed) {
      char text[256];
      std::snprintf(text, sizeof(text), "%s: the sequence needs about %.1f MB (%d frames) and the disk has %.1f MB free; "
                    "free space, pick another --out or render fewer --frames", dir.c_str(), needed / 1e6,
                    scenario.frames, space.available / 1e6);
      *error = text;
      return nullptr;
    }
  }
  w->tmp_dir_ = w->folder_->staging_path();
  w->scenario_ = scenario;
  w->options_ = options;
  w->background_frames_.assign(scenario.cameras.size(), 0);
  std::error_code ec;
  for (const auto& c : scenario.cameras) {
    for (const char* sub : {"color", "depth_mm", "depth_m", "truth_depth_m", "part_id", "person_id"}) {
      const bool truth = std::string(sub) == "truth_depth_m" || std::string(sub) == "part_id" ||
                         std::string(sub) == "person_id";
      const bool depth = std::string(sub).rfind("depth", 0) == 0 || std::string(sub) == "truth_depth_m";
      if (truth && !options.ground_truth) continue;
      if (depth && !c.sensor.depth) continue;
      fs::create_directories(fs::path(w->tmp_dir_) / c.name / sub, ec);
    }
    if (options.ground_truth && NumObjects(scenario) > 0) fs::create_directories(fs::path(w->tmp_dir_) / c.name / "object_id", ec);
    if (c.detectors.openpose_body25) fs::create_directories(fs::path(w->tmp_dir_) / c.name / OpenPoseFolderName(), ec);
    w->kinect_paths_.push_back((fs::path(w->tmp_dir_) / c.name / KinectSkeletonFileName()).string());
    w->kinect_.push_back(c.detectors.kinect_skeleton
                             ? std::make_unique<std::ofstream>(w->kinect_paths_.back(), std::ios::binary)
                             : nullptr);
  }
  w->cameras_path_ = (fs::path(w->tmp_dir_) / "cameras.jsonl").string();
  w->cameras_ = std::make_unique<std::ofstream>(w->cameras_path_, std::ios::binary);
  if (options.ground_truth) {
    w->gt_path_ = (fs::path(w->tmp_dir_) / "ground_truth.jsonl").string();
    w->gt_ = std::make_unique<std::ofstream>(w->gt_path_, std::ios::binary);
  }
  if (options.contact_sheet) {
    const int n = std::min(options.contact_sheet_frames, scenario.frames);
    for (int i = 0; i < n; ++i) {
      w->thumbnail_frames_.push_back(n == 1 ? 0 : static_cast<int>(std::lround(
                                                      static_cast<double>(i) * (scenario.frames - 1) / (n - 1))));
    }
  }
  return w;
}

void DrawSkeleton(const PersonView& view, double scale, cv::Mat* image) {
  auto pt = [&](int j) {
    return cv::Point(static_cast<int>(std::lround(view.joints_px[j].x() * scale)),
                     static_cast<int>(std::lround(view.joints_px[j].y() * scale)));
  };
  for (int j = 0; j < common::kNumJoints; ++j) {
    const auto parent = common::Parent(static_cast<common::Joint>(j));
    if (!parent) continue;
    const int p = common::Index(*parent);
    if (!view.in_view[j] || !view.in_view[p]) continue;
    cv::line(*image, pt(p), pt(j), cv::Scalar(40, 220, 40), 1, cv::LINE_AA);
  }
  for (int j = 0; j < common::kNumJoints; ++j) {
    if (!view.in_view[j]) continue;
    // Green: visible; red: in view but occluded.
    const cv::Scalar color = view.visible[j] ? cv::Scalar(60, 255, 60) : cv::Scalar(60, 60, 255);
    cv::circle(*image, pt(j), 2, color, cv::FILLED, cv::LINE_AA);
  }
}

bool SequenceWriter::WriteBackground(const common::Background& background, std::string* error) {
  if (background_written_ || frames_written_ > 0) {
    *error = "SequenceWriter: the background frames go once, before the first frame";
    return false;
  }
  const std::size_t num_cameras = scenario_.cameras.size();
  if (!background.cameras.empty() && background.cameras.size() != num_cameras) {
    *error = "SequenceWriter: background frames for " + std::to_string(background.cameras.size()) +
             " camera(s); the scenario has " + std::to_string(num_cameras);
    return false;
  }
  // Everything checked before anything is written or hashed.
  for (std::size_t ci = 0; ci < num_cameras; ++ci) {
    const CameraSpec& spec = scenario_.cameras[ci];
    const std::vector<common::CameraObservation>& frames = background.Frames(ci);
    const std::string which = "SequenceWriter: camera '" + spec.name + "': ";
    if (static_cast<int>(frames.size()) != spec.background_frames) {
      *error = which + std::to_string(frames.size()) + " background frame(s); the scenario asks for " +
               std::to_string(spec.background_frames);
      return false;
    }
    const cv::Size size(common::Width(spec.model), common::Height(spec.model));
    for (const common::CameraObservation& o : frames) {
      if (o.bgr.type() != CV_8UC3 || o.bgr.size() != size || o.depth_m.empty() == spec.sensor.depth ||
          (!o.depth_m.empty() && (o.depth_m.type() != CV_32F || o.depth_m.size() != size))) {
        *error = which + "a background frame is not the camera's colour" +
                 std::string(spec.sensor.depth ? " and depth" : "") + " image size";
        return false;
      }
    }
  }
  background_written_ = true;
  const fs::path root(tmp_dir_);
  for (std::size_t ci = 0; ci < num_cameras; ++ci) {
    const std::vector<common::CameraObservation>& frames = background.Frames(ci);
    if (frames.empty()) continue;
    const fs::path dir = root / scenario_.cameras[ci].name / "background";
    std::error_code ec;
    for (const char* sub : {"color", "depth_mm", "depth_m"}) {
      if (std::string(sub) != "color" && frames.front().depth_m.empty()) continue;
      fs::create_directories(dir / sub, ec);
      if (ec) {
        *error = (dir / sub).string() + ": cannot create: " + ec.message();
        return false;
      }
    }
    for (std::size_t k = 0; k < frames.size(); ++k) {
      const common::CameraObservation& o = frames[k];
      const int index = static_cast<int>(k);
      HashCameraObservation(o.bgr, o.depth_m, &observation_sha_);
      HashCameraObservation(o.bgr, o.depth_m, &sha_);
      if (!WritePng(dir / "color" / FrameName(index, "png"), o.bgr, options_.png_compression, error)) return false;
      if (!o.depth_m.empty()) {
        cv::Mat mm;
        o.depth_m.convertTo(mm, CV_16U, 1000.0);  // saturates beyond 65.535 m
        if (!WritePng(dir / "depth_mm" / FrameName(index, "png"), mm, options_.png_compression, error)) return false;
        if (!WriteRaw(dir / "depth_m" / FrameName(index, "f32"), o.depth_m, error)) return false;
      }
    }
    background_frames_[ci] = static_cast<int>(frames.size());
  }
  return true;
}

bool SequenceWriter::Write(const WorldFrame& frame, std::string* error) {
  const fs::path root(tmp_dir_);
  if (frame.cameras.size() != scenario_.cameras.size()) {
    *error = "SequenceWriter: frame " + std::to_string(frame.index) + " has " + std::to_string(frame.cameras.size()) +
             " camera(s); the scenario has " + std::to_string(scenario_.cameras.size());
    return false;
  }
  for (const CameraFrame& c : frame.cameras) {
    const fs::path cam = root / c.name;
    // The sequence hash of an export is its observation hash: colour then depth, per camera.
    HashCameraObservation(c.bgr, c.depth_m, &observation_sha_);
    HashMat(c.bgr, &sha_);
    if (!WritePng(cam / "color" / FrameName(frame.index, "png"), c.bgr, options_.png_compression, error)) return false;
    if (!c.depth_m.empty()) {
      HashMat(c.depth_m, &sha_);
      cv::Mat mm;
      c.depth_m.convertTo(mm, CV_16U, 1000.0);  // saturates beyond 65.535 m
      if (!WritePng(cam / "depth_mm" / FrameName(frame.index, "png"), mm, options_.png_compression, error)) return false;
      if (!WriteRaw(cam / "depth_m" / FrameName(frame.index, "f32"), c.depth_m, error)) return false;
    }
    if (options_.ground_truth) {
      if (!c.depth_m.empty()) {
        HashMat(c.exact.depth_m, &sha_);
        if (!WriteRaw(cam / "truth_depth_m" / FrameName(frame.index, "f32"), c.exact.depth_m, error)) return false;
      }
      HashMat(c.exact.part_id, &sha_);
      HashMat(c.exact.person_id, &sha_);
      if (!WritePng(cam / "part_id" / FrameName(frame.index, "png"), c.exact.part_id, options_.png_compression, error)) return false;
      if (!WritePng(cam / "person_id" / FrameName(frame.index, "png"), c.exact.person_id, options_.png_compression, error)) return false;
      // Only a scenario with bottles has object ids: every other sequence hashes as before.
      if (NumObjects(scenario_) > 0) {
        HashMat(c.exact.object_id, &sha_);
        if (!WritePng(cam / "object_id" / FrameName(frame.index, "png"), c.exact.object_id, options_.png_compression, error)) return false;
      }
    }
    if (frames_written_ == 0 && !WriteCalibration(cam / "calibration.yaml", c, error)) return false;
  }
  // The detectors, after every camera's images in both hashes (HashFrameObservation).
  for (std::size_t ci = 0; ci < frame.cameras.size(); ++ci) {
    const CameraFrame& c = frame.cameras[ci];
    const DetectorsSpec& declared = scenario_.cameras[ci].detectors;
    if (declared.kinect_skeleton.has_value() != c.detections.kinect_skeleton.has_value() ||
        declared.openpose_body25.has_value() != c.detections.openpose_body25.has_value()) {
      *error = "SequenceWriter: camera '" + c.name + "': frame " + std::to_string(frame.index) +
               " has other detector channels than the scenario declares";
      return false;
    }
    HashDetections(c.detections, &observation_sha_);
    HashDetections(c.detections, &sha_);
    if (c.detections.kinect_skeleton) {
      *kinect_[ci] << KinectSkeletonLine(frame.index, *c.detections.kinect_skeleton) << "\n";
      if (!*kinect_[ci]) {
        *error = kinect_paths_[ci] + ": write failed";
        return false;
      }
    }
    if (c.detections.openpose_body25) {
      const fs::path path = root / c.name / OpenPoseFolderName() / OpenPoseFileName(frame.index);
      std::ofstream out(path, std::ios::binary);
      out << OpenPoseKeypointsText(*c.detections.openpose_body25) << "\n";
      if (!out) {
        *error = path.string() + ": write failed";
        return false;
      }
    }
  }
  *cameras_ << CameraPosesLine(frame) << "\n";
  if (!*cameras_) {
    *error = cameras_path_ + ": write failed";
    return false;
  }
  if (options_.ground_truth) {
    const std::string line = FrameTruthToJson(frame).dump() + "\n";
    sha_.Update(line);
    *gt_ << line;
    if (!*gt_) {
      *error = gt_path_ + ": write failed";
      return false;
    }
  }
  if (!frame.cameras.empty() && (options_.movie || options_.contact_sheet)) {
    const CameraFrame& c = frame.cameras.front();
    cv::Mat small;
    cv::resize(c.bgr, small, options_.movie_size, 0, 0, cv::INTER_AREA);
    if (options_.ground_truth) {
      const double scale = static_cast<double>(options_.movie_size.width) / c.bgr.cols;
      for (const PersonTruth& p : frame.people) {
        if (!p.views.empty()) DrawSkeleton(p.views.front(), scale, &small);
      }
    }
    if (options_.movie) {
      if (!movie_.isOpened()) {
        const std::string path = (root / "movie.avi").string();
        movie_.open(path, cv::CAP_OPENCV_MJPEG, cv::VideoWriter::fourcc('M', 'J', 'P', 'G'),
                    scenario_.fps, options_.movie_size, true);
        if (!movie_.isOpened()) {
          *error = path + ": cannot open the MJPEG movie writer";
          return false;
        }
      }
      movie_.write(small);
    }
    for (int f : thumbnail_frames_) {
      if (f == frame.index) {
        cv::Mat thumb = small.clone();
        cv::putText(thumb, std::to_string(frame.index), {4, 14}, cv::FONT_HERSHEY_SIMPLEX, 0.45,
                    cv::Scalar(255, 255, 255), 1, cv::LINE_AA);
        thumbnails_.push_back(thumb);
        break;
      }
    }
  }
  ++frames_written_;
  return true;
}

bool SequenceWriter::Finish(std::string* error) {
  movie_.release();
  // Closing flushes: a full disk shows here, not at the last Write.
  const auto close = [error](std::unique_ptr<std::ofstream>* stream, const std::string& path) {
    if (!*stream) return true;
    (*stream)->close();
    const bool ok = !(*stream)->fail();
    stream->reset();
    if (!ok) *error = path + ": write failed";
    return ok;
  };
  if (!close(&gt_, gt_path_) || !close(&cameras_, cameras_path_)) return false;
  for (std::size_t ci = 0; ci < kinect_.size(); ++ci) {
    if (!close(&kinect_[ci], kinect_paths_[ci])) return false;
  }
  hash_ = sha_.HexDigest();
  observation_hash_ = observation_sha_.HexDigest();
  const fs::path root(tmp_dir_);
  if (!thumbnails_.empty()) {
    const int cols = std::min<int>(4, static_cast<int>(thumbnails_.size()));
    const int rows = (static_cast<int>(thumbnails_.size()) + cols - 1) / cols;
    const cv::Size t = thumbnails_.front().size();
    cv::Mat sheet(rows * t.height, cols * t.width, CV_8UC3, cv::Scalar(32, 32, 32));
    for (std::size_t i = 0; i < thumbnails_.size(); ++i) {
      const int r = static_cast<int>(i) / cols, c = static_cast<int>(i) % cols;
      thumbnails_[i].copyTo(sheet(cv::Rect(c * t.width, r * t.height, t.width, t.height)));
    }
    if (!WritePng(root / "contact_sheet.png", sheet, 3, error)) return false;
  }
  nlohmann::json cams = nlohmann::json::array();
  for (std::size_t ci = 0; ci < scenario_.cameras.size(); ++ci) {
    const CameraSpec& c = scenario_.cameras[ci];
    cams.push_back(nlohmann::json{{"name", c.name},
                                  {"intrinsics", CameraToJson(c.model)},
                                  {"depth", c.sensor.depth},
                                  {"depth_noise", c.sensor.depth_noise},
                                  {"rgb_noise", c.sensor.rgb_noise},
                                  {"background_frames", background_frames_[ci]},
                                  {"detectors", c.detectors.Names()}});
  }
  nlohmann::json manifest = {
      {"schema", "posebench.sequence/1"},
      {"producer", options_.producer},
      {"scenario", scenario_.name},
      {"scenario_file", scenario_.source_path},
      {"description", scenario_.description},
      {"frames", frames_written_},
      {"fps", scenario_.fps},
      {"seed", scenario_.seed},
      {"cameras", cams},
      {"ground_truth", options_.ground_truth},
      {"depth_png_unit", "millimetre"},
      {"depth_raw", "float32 little-endian metres, row-major, z along the optical axis, 0 = none"},
      {"renderer", options_.renderer_description},
      {"sequence_hash_sha256", hash_},
      {"observation_hash_sha256", observation_hash_},
  };
  // How many people there are is the truth a detector is scored on: not in an export.
  if (options_.ground_truth) {
    manifest["people"] = scenario_.people.size();
    manifest["motion_sources"] = options_.motion_sources;
  }
  {
    std::ofstream out(root / "manifest.json", std::ios::binary);
    out << manifest.dump(2) << "\n";
    if (!out) {
      *error = (root / "manifest.json").string() + ": write failed";
      return false;
    }
  }
  if (!folder_->Commit(error)) return false;
  finished_ = true;
  return true;
}

}  // namespace posebench::sim
