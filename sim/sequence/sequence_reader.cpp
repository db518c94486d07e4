#include "sim/sequence/sequence_reader.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <opencv2/core/persistence.hpp>
#include <opencv2/imgcodecs.hpp>
#include <sstream>
#include <tuple>

#include "algorithms/common/rotation.h"
#include "sim/sequence/detections_json.h"
#include "sim/sequence/ground_truth_json.h"
#include "sim/sequence/json_fields.h"
#include "sim/sequence/sequence_writer.h"
#include "sim/sequence/png_reader.h"
#include "sim/sequence/sha256.h"
#include "sim/sequence/staged_folder.h"
#include "sim/json_text.h"
#include "sim/text_file.h"

namespace posebench::sim {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

constexpr const char* kSequenceSchema = "posebench.sequence/1";

std::string FrameFile(int index, const char* ext) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%06d.%s", index, ext);
  return buf;
}

std::string AtLine(const std::string& path, int line) {
  return path + ":" + std::to_string(line) + ": ";
}

bool ParseLine(const std::string& text, json* out, std::string* error) {
  return ParseJsonText(text, out, error, /*one_line=*/true);
}

bool SameNumber(double a, double b, double tolerance) {
  return std::abs(a - b) <= tolerance * std::max(1.0, std::abs(a));
}

/// Two models agree (the calibration file against the manifest's copy of the intrinsics).
bool SameModel(const common::CameraModel& a, const common::CameraModel& b) {
  if (a.index() != b.index()) return false;
  const auto same = [](const auto& x, const auto& y) {
    bool ok = x.width_px == y.width_px && x.height_px == y.height_px &&
              SameNumber(x.fx_px, y.fx_px, 1e-9) && SameNumber(x.fy_px, y.fy_px, 1e-9) &&
              SameNumber(x.cx_px, y.cx_px, 1e-9) && SameNumber(x.cy_px, y.cy_px, 1e-9);
    for (std::size_t i = 0; i < x.distortion.size(); ++i)
      ok = ok && SameNumber(x.distortion[i], y.distortion[i], 1e-9);
    return ok;
  };
  if (const auto* p = std::get_if<common::PinholeCamera>(&a))
    return same(*p, std::get<common::PinholeCamera>(b));
  const auto& f = std::get<common::FisheyeCamera>(a);
  const auto& g = std::get<common::FisheyeCamera>(b);
  // The manifest rounds max_theta to 1e-6 degrees.
  return same(f, g) && std::abs(f.max_theta_rad - g.max_theta_rad) < 1e-7;
}

bool ReadMatrix(const cv::FileStorage& storage, const std::string& path, const char* key, int rows,
                int cols, cv::Mat* out, std::string* error) {
  const cv::FileNode node = storage[key];
  cv::Mat m;
  if (!node.empty() && node.isMap()) node >> m;
  if (m.rows != rows || m.cols != cols || m.channels() != 1) {
    *error = path + ": " + key + ": expected a " + std::to_string(rows) + "x" +
             std::to_string(cols) + " opencv-matrix";
    return false;
  }
  m.convertTo(*out, CV_64F);
  return true;
}

/// <camera>/calibration.yaml as SequenceWriter writes it (OpenCV FileStorage).
bool ReadCalibration(const std::string& path, common::CameraModel* out, std::string* error) {
  try {
    cv::FileStorage storage(path, cv::FileStorage::READ | cv::FileStorage::FORMAT_YAML);
    if (!storage.isOpened()) {
      *error = path + ": cannot open";
      return false;
    }
    const cv::FileNode width = storage["image_width"], height = storage["image_height"],
                       model = storage["camera_model"];
    if (!width.isInt() || !height.isInt()) {
      *error = path + ": image_width, image_height: expected integers (pixels)";
      return false;
    }
    const std::string kind = model.isString() ? static_cast<std::string>(model) : std::string();
    if (kind != "pinhole" && kind != "fisheye_kannala_brandt") {
      *error = path + ": camera_model: expected pinhole or fisheye_kannala_brandt";
      return false;
    }
    cv::Mat K, d;
    const bool pinhole = kind == "pinhole";
    if (!ReadMatrix(storage, path, "camera_matrix", 3, 3, &K, error) ||
        !ReadMatrix(storage, path, "distortion_coefficients", 1, pinhole ? 5 : 4, &d, error)) {
      return false;
    }
    std::string invalid;
    auto fill = [&](auto* c) {
      c->width_px = static_cast<int>(width);
      c->height_px = static_cast<int>(height);
      c->fx_px = K.at<double>(0, 0);
      c->fy_px = K.at<double>(1, 1);
      c->cx_px = K.at<double>(0, 2);
      c->cy_px = K.at<double>(1, 2);
      for (std::size_t i = 0; i < c->distortion.size(); ++i)
        c->distortion[i] = d.at<double>(0, static_cast<int>(i));
    };
    if (pinhole) {
      common::PinholeCamera c;
      fill(&c);
      if (!c.IsValid(&invalid)) {
        *error = path + ": not a valid pinhole calibration: " + invalid;
        return false;
      }
      *out = c;
    } else {
      common::FisheyeCamera c;
      fill(&c);
      const cv::FileNode theta = storage["max_theta_rad"];
      if (!theta.isReal() && !theta.isInt()) {
        *error = path + ": max_theta_rad: expected a number (half the field of view, radians)";
        return false;
      }
      c.max_theta_rad = static_cast<double>(theta);
      if (!c.IsValid(&invalid)) {
        *error = path + ": not a valid fish-eye calibration: " + invalid;
        return false;
      }
      *out = c;
    }
    return true;
  } catch (const cv::Exception& e) {
    *error = path + ": not an OpenCV FileStorage YAML file: " + e.err;
    return false;
  }
}

bool ReadRawF32(const std::string& path, const cv::Size& size, cv::Mat* out, std::string* error) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    *error = path + ": cannot open";
    return false;
  }
  out->create(size, CV_32F);
  const std::streamsize bytes = static_cast<std::streamsize>(out->total() * out->elemSize());
  in.read(reinterpret_cast<char*>(out->data), bytes);
  if (in.gcount() != bytes || in.peek() != std::ifstream::traits_type::eof()) {
    *error = path + ": expected " + std::to_string(bytes) + " bytes (" +
             std::to_string(size.width) + "x" + std::to_string(size.height) + " float32)";
    return false;
  }
  if constexpr (std::endian::native == std::endian::big) {
    // The files are little-endian on every machine.
    for (std::size_t i = 0; i < out->total(); ++i) {
      auto* b = out->data + 4 * i;
      std::swap(b[0], b[3]);
      std::swap(b[1], b[2]);
    }
  }
  return true;
}

bool CheckFile(const std::string& path, std::uintmax_t expected_size, std::string* error) {
  std::error_code ec;
  const std::uintmax_t size = fs::file_size(path, ec);
  if (ec) {
    *error = path + ": missing";
    return false;
  }
  if (expected_size > 0 && size != expected_size) {
    *error = path + ": expected " + std::to_string(expected_size) + " bytes, found " +
             std::to_string(size);
    return false;
  }
  return true;
}

/// <camera>/kinect_skeleton.jsonl: one line per frame, in order, `frames` lines.
bool ReadKinectSkeletonFile(const std::string& path, int frames, std::vector<common::Detections>* out,
                            std::string* error) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    *error = path + ": cannot open";
    return false;
  }
  std::string text, message;
  int line = 0;
  std::vector<common::SkeletonDetection> users;
  while (std::getline(in, text)) {
    ++line;
    json j;
    int frame = -1;
    if (!ParseLine(text, &j, &message) || !KinectSkeletonFromJson(j, &frame, &users, &message)) {
      *error = AtLine(path, line) + message;
      return false;
    }
    if (frame != line - 1) {
      *error = AtLine(path, line) + "frame: expected " + std::to_string(line - 1) +
               " (one line per frame, in order), got " + std::to_string(frame);
      return false;
    }
    if (line <= frames) (*out)[static_cast<std::size_t>(line - 1)].kinect_skeleton = users;
  }
  if (line != frames) {
    *error = path + ": " + std::to_string(line) + " line(s), but manifest.json says " + std::to_string(frames) +
             " frame(s)";
    return false;
  }
  return true;
}

/// <camera>/openpose_body25/: every *_keypoints.json, ordered by the frame number in its name
/// (consecutive, one file per frame), each in OpenPose's --write_json format.
bool ReadOpenPoseFolder(const std::string& folder, int frames, std::vector<common::Detections>* out,
                        std::string* error) {
  std::vector<std::pair<long long, std::string>> files;
  std::error_code ec;
  for (fs::directory_iterator it(folder, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (const auto number = OpenPoseFrameNumber(name); number && it->is_regular_file(ec)) {
      files.emplace_back(*number, it->path().string());
    }
  }
  if (ec) {
    *error = folder + ": cannot list: " + ec.message();
    return false;
  }
  std::sort(files.begin(), files.end());
  if (static_cast<int>(files.size()) != frames) {
    *error = folder + ": " + std::to_string(files.size()) + " *_keypoints.json file(s), but manifest.json says " +
             std::to_string(frames) + " frame(s) (one file per frame)";
    return false;
  }
  std::string text, message;
  std::vector<common::KeypointDetection> people;
  for (std::size_t i = 0; i < files.size(); ++i) {
    const auto& [number, path] = files[i];
    if (i > 0 && number != files[i - 1].first + 1) {
      *error = path + ": frame number " + std::to_string(number) + " after " + std::to_string(files[i - 1].first) +
               " (" + files[i - 1].second + "): expected consecutive frame numbers, one file per frame";
      return false;
    }
    json j;
    if (!ReadTextFile(path, &text, error)) return false;
    if (!ParseJsonText(text, &j, &message) || !OpenPoseFromJson(j, &people, &message)) {
      *error = path + ": " + message;
      return false;
    }
    (*out)[i].openpose_body25 = people;
  }
  return true;
}

bool ValidFolderName(const std::string& name) {
  return !name.empty() && name != "." && name != ".." && name.find('/') == std::string::npos &&
         name.find('\\') == std::string::npos;
}

}  // namespace

SequenceReader::~SequenceReader() = default;

std::vector<std::string> SequenceReader::CameraNames() const {
  std::vector<std::string> names;
  for (const SequenceCamera& c : cameras_) names.push_back(c.name);
  return names;
}

std::string SequenceReader::FramePath(const std::string& camera, const char* kind,
                                      int index) const {
  const bool png = std::string(kind) == "color" || std::string(kind) == "part_id" ||
                   std::string(kind) == "person_id" || std::string(kind) == "object_id";
  return (fs::path(dir_) / camera / kind / FrameFile(index, png ? "png" : "f32")).string();
}

std::string SequenceReader::BackgroundPath(const std::string& camera, const char* kind,
                                           int k) const {
  const bool png = std::string(kind) == "color";
  return (fs::path(dir_) / camera / "background" / kind / FrameFile(k, png ? "png" : "f32")).string();
}

std::unique_ptr<SequenceReader> SequenceReader::Open(const std::string& dir, std::string* error) {
  std::error_code ec;
  if (!fs::exists(dir, ec)) {
    *error = dir + ": no such folder";
    return nullptr;
  }
  if (!fs::is_directory(dir, ec)) {
    *error = dir + ": not a folder (a sequence is a folder written by posebench render or export)";
    return nullptr;
  }
  std::unique_ptr<SequenceReader> r(new SequenceReader());
  r->dir_ = dir;
  const std::string manifest_path = (fs::path(dir) / "manifest.json").string();
  if (!fs::exists(manifest_path, ec)) {
    *error = dir + ": not a posebench sequence (no manifest.json)";
    return nullptr;
  }

  // manifest.json: pretty-printed, so errors name the key rather than the line.
  json manifest;
  {
    std::string text;
    if (!ReadTextFile(manifest_path, &text, error)) return nullptr;
    if (!ParseJsonText(text, &manifest, error)) {
      error->insert(0, manifest_path + ": ");
      return nullptr;
    }
  }
  const auto fail = [&](const std::string& path, const std::string& message) {
    *error = path + ": " + message;
    return nullptr;
  };
  std::string message;
  if (!JsonIsObject(manifest, "", &message)) return fail(manifest_path, message);
  for (const char* key : {"schema", "scenario", "frames", "fps", "cameras", "ground_truth",
                          "renderer", "sequence_hash_sha256"}) {
    if (!manifest.contains(key)) return fail(manifest_path, std::string(key) + ": missing");
  }
  std::string schema;
  if (!JsonString(manifest["schema"], "schema", &schema, &message))
    return fail(manifest_path, message);
  if (schema != kSequenceSchema) {
    return fail(manifest_path, "schema: expected \"" + std::string(kSequenceSchema) + "\", got \"" +
                                   schema + "\"");
  }
  int frames = 0;
  if (!JsonString(manifest["scenario"], "scenario", &r->scenario_name_, &message) ||
      !JsonInt(manifest["frames"], "frames", &frames, &message) ||
      !JsonNumber(manifest["fps"], "fps", &r->fps_, &message) ||
      !JsonBool(manifest["ground_truth"], "ground_truth", &r->has_ground_truth_, &message) ||
      !JsonString(manifest["renderer"], "renderer", &r->renderer_description_, &message) ||
      !JsonString(manifest["sequence_hash_sha256"], "sequence_hash_sha256", &r->sequence_hash_,
                  &message)) {
    return fail(manifest_path, message);
  }
  // The scenario's name becomes a results folder's name.
  if (const std::string why = PathComponentError(r->scenario_name_); !why.empty()) {
    return fail(manifest_path, "scenario: " + why);
  }
  if (frames < 0)
    return fail(manifest_path, "frames: expected a count >= 0, got " + std::to_string(frames));
  if (r->fps_ <= 0) return fail(manifest_path, "fps: expected a positive rate");
  if (manifest.contains("observation_hash_sha256") &&
      !JsonString(manifest["observation_hash_sha256"], "observation_hash_sha256",
                  &r->observation_hash_, &message)) {
    return fail(manifest_path, message);
  }
  const json& cams = manifest["cameras"];
  if (!cams.is_array() || cams.empty()) {
    JsonFail("cameras", "a non-empty array", cams, &message);
    return fail(manifest_path, message);
  }
  for (std::size_t ci = 0; ci < cams.size(); ++ci) {
    const std::string key = JsonIndexKey("cameras", ci);
    SequenceCamera c;
    common::CameraModel manifest_model;
    if (!JsonIsObject(cams[ci], key, &message)) return fail(manifest_path, message);
    const json* name = JsonMember(cams[ci], key, "name", "the camera's name", &message);
    const json* intrinsics =
        name ? JsonMember(cams[ci], key, "intrinsics", "an object", &message) : nullptr;
    const json* depth =
        intrinsics ? JsonMember(cams[ci], key, "depth", "true or false", &message) : nullptr;
    if (!depth || !JsonString(*name, JsonKey(key, "name"), &c.name, &message) ||
        !CameraFromJson(*intrinsics, JsonKey(key, "intrinsics"), &manifest_model, &message) ||
        !JsonBool(*depth, JsonKey(key, "depth"), &c.depth, &message)) {
      return fail(manifest_path, message);
    }
    if (!ValidFolderName(c.name))
      return fail(manifest_path,
                  JsonKey(key, "name") + ": expected a folder name, got \"" + c.name + "\"");
    for (const SequenceCamera& other : r->cameras_) {
      if (other.name == c.name)
        return fail(manifest_path, JsonKey(key, "name") + ": \"" + c.name + "\" appears twice");
    }
    const std::string calibration = (fs::path(dir) / c.name / "calibration.yaml").string();
    if (!fs::exists(calibration, ec))
      return fail(calibration, "missing (every camera of a sequence has one)");
    if (!ReadCalibration(calibration, &c.model, error)) return nullptr;
    if (!SameModel(c.model, manifest_model)) {
      return fail(calibration,
                  "disagrees with the intrinsics of camera \"" + c.name + "\" in manifest.json");
    }
    if (cams[ci].contains("background_frames")) {
      const std::string bkey = JsonKey(key, "background_frames");
      if (!JsonInt(cams[ci]["background_frames"], bkey, &c.background_frames, &message))
        return fail(manifest_path, message);
      if (c.background_frames < 0 || c.background_frames > kMaxBackgroundFrames) {
        return fail(manifest_path, bkey + ": expected a count in [0, " +
                                       std::to_string(kMaxBackgroundFrames) + "], got " +
                                       std::to_string(c.background_frames));
      }
    }
    if (cams[ci].contains("detectors")) {
      const std::string dkey = JsonKey(key, "detectors");
      const json& list = cams[ci]["detectors"];
      if (!list.is_array()) {
        JsonFail(dkey, "an array of detector names", list, &message);
        return fail(manifest_path, message);
      }
      const std::vector<std::string> known = DetectorNames();
      for (std::size_t k = 0; k < list.size(); ++k) {
        std::string name;
        if (!JsonString(list[k], JsonIndexKey(dkey, k), &name, &message)) return fail(manifest_path, message);
        if (std::find(known.begin(), known.end(), name) == known.end()) {
          std::string valid;
          for (const auto& n : known) valid += (valid.empty() ? "" : ", ") + n;
          return fail(manifest_path, JsonIndexKey(dkey, k) + ": unknown detector \"" + name +
                                         "\" (expected one of: " + valid + ")");
        }
        if (std::find(c.detectors.begin(), c.detectors.end(), name) != c.detectors.end()) {
          return fail(manifest_path, JsonIndexKey(dkey, k) + ": \"" + name + "\" appears twice");
        }
        c.detectors.push_back(name);
      }
    }
    r->cameras_.push_back(std::move(c));
  }
  const std::vector<std::string> names = r->CameraNames();

  // cameras.jsonl: one line per frame, each camera's pose in manifest order.
  const std::string poses_path = (fs::path(dir) / "cameras.jsonl").string();
  {
    std::ifstream in(poses_path, std::ios::binary);
    if (!in) return fail(poses_path, "missing (every sequence has the cameras' poses per frame)");
    std::string text;
    int line = 0;
    while (std::getline(in, text)) {
      ++line;
      const std::string at = AtLine(poses_path, line);
      json j;
      if (!ParseLine(text, &j, &message) ||
          !JsonCheckObject(j, "", {"frame", "time_s", "cameras"}, {"frame", "time_s", "cameras"},
                           &message)) {
        *error = at + message;
        return nullptr;
      }
      FramePoses poses;
      int frame = -1;
      if (!JsonInt(j["frame"], "frame", &frame, &message) ||
          !JsonNumber(j["time_s"], "time_s", &poses.time_s, &message)) {
        *error = at + message;
        return nullptr;
      }
      if (frame != line - 1) {
        *error = at + "frame: expected " + std::to_string(line - 1) +
                 " (one line per frame, in order), got " + std::to_string(frame);
        return nullptr;
      }
      const json& jc = j["cameras"];
      if (!jc.is_array() || jc.size() != names.size()) {
        JsonFail("cameras",
                 "an array of the sequence's " + std::to_string(names.size()) + " camera(s)", jc,
                 &message);
        *error = at + message;
        return nullptr;
      }
      for (std::size_t ci = 0; ci < names.size(); ++ci) {
        const std::string key = JsonIndexKey("cameras", ci);
        std::string name;
        Eigen::Isometry3d T;
        double tilt_deg = 0.0;
        if (!JsonCheckObject(jc[ci], key, {"name", "T_world_camera", "tilt_deg"},
                             {"name", "T_world_camera", "tilt_deg"}, &message) ||
            !JsonString(jc[ci]["name"], JsonKey(key, "name"), &name, &message) ||
            !TransformFromJson(jc[ci]["T_world_camera"], JsonKey(key, "T_world_camera"), &T,
                               &message) ||
            !JsonNumber(jc[ci]["tilt_deg"], JsonKey(key, "tilt_deg"), &tilt_deg, &message)) {
          *error = at + message;
          return nullptr;
        }
        if (name != names[ci]) {
          *error = at + JsonKey(key, "name") + ": expected \"" + names[ci] +
                   "\" (manifest.json's camera order), got \"" + name + "\"";
          return nullptr;
        }
        poses.T_world_camera.push_back(T);
        poses.tilt_rad.push_back(common::DegToRad(tilt_deg));
      }
      r->frames_.push_back(std::move(poses));
    }
    if (static_cast<int>(r->frames_.size()) != frames) {
      return fail(poses_path, std::to_string(r->frames_.size()) +
                                  " line(s), but manifest.json says " + std::to_string(frames) +
                                  " frame(s)");
    }
  }

  // The detector channels: those the manifest lists must be there; files of a channel it does
  // not list are read too (a real detector's output put into the folder).
  r->detections_.assign(r->cameras_.size(), std::vector<common::Detections>(static_cast<std::size_t>(frames)));
  for (std::size_t ci = 0; ci < r->cameras_.size(); ++ci) {
    SequenceCamera& c = r->cameras_[ci];
    const auto listed = [&](const char* name) {
      return std::find(c.detectors.begin(), c.detectors.end(), name) != c.detectors.end();
    };
    const std::string kinect = (fs::path(dir) / c.name / KinectSkeletonFileName()).string();
    const std::string openpose = (fs::path(dir) / c.name / OpenPoseFolderName()).string();
    const bool has_kinect = fs::exists(kinect, ec), has_openpose = fs::is_directory(openpose, ec);
    for (const auto& [name, path, present] : {std::tuple{common::kKinectSkeletonName, kinect, has_kinect},
                                              std::tuple{common::kOpenPoseBody25Name, openpose, has_openpose}}) {
      if (listed(name) && !present) {
        return fail(path, std::string("missing (manifest.json lists ") + name + " for camera \"" + c.name + "\")");
      }
    }
    if (has_kinect && !ReadKinectSkeletonFile(kinect, frames, &r->detections_[ci], error)) return nullptr;
    if (has_openpose && !ReadOpenPoseFolder(openpose, frames, &r->detections_[ci], error)) return nullptr;
    // In the fixed order of DetectorNames, whatever order the manifest used.
    c.detectors.clear();
    if (has_kinect) c.detectors.push_back(common::kKinectSkeletonName);
    if (has_openpose) c.detectors.push_back(common::kOpenPoseBody25Name);
  }

  // ground_truth.jsonl: present exactly when the manifest says so. Every line is parsed now,
  // and its offset kept so that Read parses only its own line.
  r->gt_path_ = (fs::path(dir) / "ground_truth.jsonl").string();
  const bool gt_exists = fs::exists(r->gt_path_, ec);
  if (gt_exists != r->has_ground_truth_) {
    return fail(r->gt_path_, r->has_ground_truth_
                                 ? "missing (manifest.json says ground_truth: true)"
                                 : "present, but manifest.json says ground_truth: false");
  }
  if (r->has_ground_truth_) {
    r->gt_.open(r->gt_path_, std::ios::binary);
    if (!r->gt_) return fail(r->gt_path_, "cannot open");
    WorldFrame scratch;
    std::string text;
    int line = 0;
    for (std::streamoff offset = r->gt_.tellg(); std::getline(r->gt_, text);
         offset = r->gt_.tellg()) {
      ++line;
      const std::string at = AtLine(r->gt_path_, line);
      json j;
      if (!ParseLine(text, &j, &message) || !FrameTruthFromJson(j, names, &scratch, &message)) {
        *error = at + message;
        return nullptr;
      }
      if (scratch.index != line - 1) {
        *error = at + "frame: expected " + std::to_string(line - 1) +
                 " (one line per frame, in order), got " + std::to_string(scratch.index);
        return nullptr;
      }
      if (line <= frames && std::abs(scratch.time_s - r->frames_[line - 1].time_s) > 1e-6) {
        *error = at + "time_s: disagrees with cameras.jsonl";
        return nullptr;
      }
      r->gt_line_offsets_.push_back(offset);
    }
    if (static_cast<int>(r->gt_line_offsets_.size()) != frames) {
      return fail(r->gt_path_, std::to_string(r->gt_line_offsets_.size()) +
                                   " line(s), but manifest.json says " + std::to_string(frames) +
                                   " frame(s)");
    }
    r->gt_.clear();  // getline stopped at the end
  }

  // Every frame's files, so that a truncated copy fails now rather than in the middle of a run:
  // the background frames first, then the sequence's.
  for (const SequenceCamera& c : r->cameras_) {
    const std::uintmax_t depth_bytes =
        4u * static_cast<std::uintmax_t>(common::Width(c.model)) * common::Height(c.model);
    for (int k = 0; k < c.background_frames; ++k) {
      if (!CheckFile(r->BackgroundPath(c.name, "color", k), 0, error)) return nullptr;
      if (c.depth && !CheckFile(r->BackgroundPath(c.name, "depth_m", k), depth_bytes, error))
        return nullptr;
    }
  }
  // Object ids exist for a sequence with bottles (SequenceWriter), in every camera or none.
  if (r->has_ground_truth_ && !r->cameras_.empty()) {
    std::error_code ec;
    r->has_object_ids_ = fs::is_directory(fs::path(r->dir_) / r->cameras_.front().name / "object_id", ec);
  }
  for (int i = 0; i < frames; ++i) {
    for (const SequenceCamera& c : r->cameras_) {
      const std::uintmax_t depth_bytes =
          4u * static_cast<std::uintmax_t>(common::Width(c.model)) * common::Height(c.model);
      if (!CheckFile(r->FramePath(c.name, "color", i), 0, error)) return nullptr;
      if (c.depth && !CheckFile(r->FramePath(c.name, "depth_m", i), depth_bytes, error))
        return nullptr;
      if (!r->has_ground_truth_) continue;
      if (c.depth && !CheckFile(r->FramePath(c.name, "truth_depth_m", i), depth_bytes, error))
        return nullptr;
      if (!CheckFile(r->FramePath(c.name, "part_id", i), 0, error) ||
          !CheckFile(r->FramePath(c.name, "person_id", i), 0, error) ||
          (r->has_object_ids_ && !CheckFile(r->FramePath(c.name, "object_id", i), 0, error))) {
        return nullptr;
      }
    }
  }
  return r;
}

bool SequenceReader::ReadPng(const std::string& path, int type, const cv::Size& size, cv::Mat* out,
                             std::string* error) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    *error = path + ": cannot open";
    return false;
  }
  in.seekg(0, std::ios::end);
  file_buffer_.resize(static_cast<std::size_t>(in.tellg()));
  in.seekg(0);
  in.read(reinterpret_cast<char*>(file_buffer_.data()),
          static_cast<std::streamsize>(file_buffer_.size()));
  if (!in) {
    *error = path + ": read failed";
    return false;
  }
  // *out's storage is reused when size and type match (steady state).
  std::string why;
  if (!DecodePng(file_buffer_, type, size, out, &why)) {
    *error = path + ": " + why;
    return false;
  }
  return true;
}

bool SequenceReader::Read(int index, WorldFrame* out, std::string* error) {
  return ReadFrame(index, /*truth=*/true, out, error);
}

bool SequenceReader::ReadFrame(int index, bool truth, WorldFrame* out, std::string* error) {
  if (index < 0 || index >= NumFrames()) {
    *error = dir_ + ": frame " + std::to_string(index) + " is outside the sequence (" +
             std::to_string(NumFrames()) + " frame(s))";
    return false;
  }
  const bool with_truth = truth && has_ground_truth_;
  const std::vector<std::string> names = CameraNames();
  if (with_truth) {
    gt_.seekg(gt_line_offsets_[index]);
    json j;
    std::string message;
    if (!std::getline(gt_, line_buffer_) || !ParseLine(line_buffer_, &j, &message) ||
        !FrameTruthFromJson(j, names, out, &message)) {
      gt_.clear();
      *error = AtLine(gt_path_, index + 1) + (message.empty() ? "read failed" : message);
      return false;
    }
  } else {
    out->people.clear();
  }
  const FramePoses& poses = frames_[index];
  out->index = index;
  out->time_s = poses.time_s;
  out->cameras.resize(cameras_.size());
  for (std::size_t ci = 0; ci < cameras_.size(); ++ci) {
    const SequenceCamera& sc = cameras_[ci];
    CameraFrame& c = out->cameras[ci];
    const cv::Size size(common::Width(sc.model), common::Height(sc.model));
    c.name = sc.name;
    c.model = sc.model;
    // cameras.jsonl has full precision; the ground truth's copy is rounded.
    c.T_world_camera = poses.T_world_camera[ci];
    c.tilt_rad = poses.tilt_rad[ci];
    if (!ReadPng(FramePath(sc.name, "color", index), CV_8UC3, size, &c.bgr, error)) return false;
    if (sc.depth) {
      if (!ReadRawF32(FramePath(sc.name, "depth_m", index), size, &c.depth_m, error)) return false;
    } else {
      c.depth_m.release();
    }
    c.detections = detections_[ci][static_cast<std::size_t>(index)];
    c.exact.bgr.release();
    if (with_truth) {
      if (sc.depth) {
        if (!ReadRawF32(FramePath(sc.name, "truth_depth_m", index), size, &c.exact.depth_m, error))
          return false;
      } else {
        c.exact.depth_m.release();
      }
      if (!ReadPng(FramePath(sc.name, "part_id", index), CV_8UC1, size, &c.exact.part_id, error) ||
          !ReadPng(FramePath(sc.name, "person_id", index), CV_8UC1, size, &c.exact.person_id,
                   error)) {
        return false;
      }
      if (has_object_ids_) {
        if (!ReadPng(FramePath(sc.name, "object_id", index), CV_8UC1, size, &c.exact.object_id, error)) return false;
      } else {
        c.exact.object_id.release();
      }
    } else {
      c.exact.depth_m.release();
      c.exact.part_id.release();
      c.exact.person_id.release();
      c.exact.object_id.release();
    }
  }
  return true;
}

bool SequenceReader::ReadBackground(common::Background* out, std::string* error) {
  out->cameras.clear();
  bool any = false;
  for (const SequenceCamera& c : cameras_) any = any || c.background_frames > 0;
  if (!any) return true;
  out->cameras.resize(cameras_.size());
  for (std::size_t ci = 0; ci < cameras_.size(); ++ci) {
    const SequenceCamera& sc = cameras_[ci];
    const cv::Size size(common::Width(sc.model), common::Height(sc.model));
    for (int k = 0; k < sc.background_frames; ++k) {
      common::CameraObservation o;
      o.name = sc.name;
      o.model = sc.model;
      // The empty scene is recorded from the pose the camera has at t = 0 (frame 0's).
      if (!frames_.empty()) o.T_world_camera = frames_.front().T_world_camera[ci];
      if (!ReadPng(BackgroundPath(sc.name, "color", k), CV_8UC3, size, &o.bgr, error)) return false;
      if (sc.depth && !ReadRawF32(BackgroundPath(sc.name, "depth_m", k), size, &o.depth_m, error))
        return false;
      out->cameras[ci].push_back(std::move(o));
    }
  }
  return true;
}

bool SequenceReader::ComputeObservationHash(std::string* hash, std::string* error) {
  Sha256 sha;
  {
    common::Background background;
    if (!ReadBackground(&background, error)) return false;
    HashBackground(background, &sha);
  }
  WorldFrame frame;
  for (int i = 0; i < NumFrames(); ++i) {
    if (!ReadFrame(i, /*truth=*/false, &frame, error)) return false;
    HashFrameObservation(frame, &sha);
  }
  *hash = sha.HexDigest();
  return true;
}

}  // namespace posebench::sim
