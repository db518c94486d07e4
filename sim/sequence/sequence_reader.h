// Reads a sequence folder written by SequenceWriter (`posebench render` or `posebench export`)
// back into WorldFrames, so that an estimator cannot tell a sequence on disk from a live one:
// colour comes from the lossless PNGs, depth from the raw float32 files, intrinsics from each
// camera's calibration.yaml and extrinsics and timestamps from cameras.jsonl, all bit for bit
// what the renderer gave. With ground truth (render without --no-ground-truth) the people,
// exact depth and label images are read too; ground_truth.jsonl is rounded to 1e-6.
//
// Detector channels (sim/sequence/detections_json.h): <camera>/kinect_skeleton.jsonl and every
// *_keypoints.json of <camera>/openpose_body25/ (taken in the order of the frame number before
// "_keypoints.json", as OpenPose numbers its output), read when the manifest lists them or when
// they are there, so that a real detector's output can replace or join the simulated one.
//
// Open checks the whole folder up front (manifest, calibrations, every line of cameras.jsonl,
// ground_truth.jsonl and kinect_skeleton.jsonl, every keypoints file, and that every frame's
// files exist with the right sizes), so that a
// truncated copy fails at once with a message naming the file, the line and what was expected,
// not half-way through a run. Read can still fail on a file that does not decode.
//
// Not thread-safe: a reader keeps an open ground-truth file and decode buffers. Use one per
// thread.
#pragma once

#include <Eigen/Geometry>
#include <fstream>
#include <memory>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "algorithms/common/camera.h"
#include "sim/world.h"

namespace posebench::sim {

/// One camera of a sequence, as its calibration gives it.
struct SequenceCamera {
  std::string name;
  common::CameraModel model;  ///< from <camera>/calibration.yaml
  bool depth = false;         ///< the camera gives depth (depth_m/ and depth_mm/ exist)
  /// Empty-scene frames in <camera>/background/ (manifest cameras[i].background_frames; 0
  /// when the manifest has none, as in sequences written before they existed).
  int background_frames = 0;
  /// The detector channels read for this camera (common::kKinectSkeletonName, ...): those the
  /// manifest's cameras[i].detectors lists (their files must exist) and any whose files are
  /// there although the manifest does not list them (a real detector's output put in).
  std::vector<std::string> detectors;
};

class SequenceReader {
 public:
  ~SequenceReader();

  /// Reads and checks the folder. nullptr with *error set when it is not a sequence ("DIR: not
  /// a posebench sequence (no manifest.json)") or a file in it is missing or malformed
  /// ("DIR/cameras.jsonl:4: cameras[0].T_world_camera: expected 4 rows of 4 numbers ...").
  static std::unique_ptr<SequenceReader> Open(const std::string& dir, std::string* error);

  const std::string& dir() const { return dir_; }
  const std::string& scenario_name() const { return scenario_name_; }
  double fps() const { return fps_; }
  int NumFrames() const { return static_cast<int>(frames_.size()); }
  const std::vector<SequenceCamera>& cameras() const { return cameras_; }
  std::vector<std::string> CameraNames() const;
  /// True for `posebench render` output, false for `posebench export` (observations only).
  bool has_ground_truth() const { return has_ground_truth_; }
  /// The renderer that made the frames; hashes compare only between equal descriptions.
  const std::string& renderer_description() const { return renderer_description_; }
  /// The manifest's hashes (sim/sequence/sequence_writer.h). For an export they are equal.
  const std::string& sequence_hash() const { return sequence_hash_; }
  const std::string& observation_hash() const { return observation_hash_; }

  /// Reads frame `index` (0-based) into out, reusing its buffers. Fills out->index, time_s
  /// and, per camera, name, model, T_world_camera, tilt_rad, bgr (CV_8UC3) and depth_m
  /// (CV_32F metres; empty for a camera without depth) and detections (the channels
  /// SequenceCamera::detectors names, nullopt for the others). With ground truth also
  /// out->people, out->objects and exact.depth_m (depth cameras), exact.part_id,
  /// exact.person_id and (a sequence with bottles) exact.object_id; exact.bgr stays empty (the
  /// noise-free colour is not stored). Without ground truth out->people is empty
  /// and so is exact.
  bool Read(int index, WorldFrame* out, std::string* error);

  /// Reads every camera's background frames (the empty scene before the sequence) into out as
  /// World's BackgroundOf gives them live: name, model, T_world_camera (frame 0's pose), bgr
  /// and depth_m, each Mat its own buffer; out->cameras is empty when no camera has any.
  bool ReadBackground(common::Background* out, std::string* error);

  /// Reads the background and every frame's observation and hashes them as the writer does
  /// (HashBackground, then HashFrameObservation per frame): equal to the hash of the same
  /// frames rendered live, and to observation_hash() unless a file was changed after writing.
  bool ComputeObservationHash(std::string* hash, std::string* error);

 private:
  struct FramePoses {
    double time_s = 0.0;
    std::vector<Eigen::Isometry3d> T_world_camera;  ///< per camera
    std::vector<double> tilt_rad;
  };

  SequenceReader() = default;
  bool ReadFrame(int index, bool truth, WorldFrame* out, std::string* error);
  bool ReadPng(const std::string& path, int type, const cv::Size& size, cv::Mat* out,
               std::string* error);
  std::string FramePath(const std::string& camera, const char* kind, int index) const;
  /// <camera>/background/<kind>/NNNNNN.(png|f32).
  std::string BackgroundPath(const std::string& camera, const char* kind, int k) const;

  std::string dir_;
  std::string scenario_name_;
  double fps_ = 0.0;
  std::vector<SequenceCamera> cameras_;
  bool has_ground_truth_ = false;
  bool has_object_ids_ = false;  ///< <camera>/object_id/ exists (a sequence with bottles)
  std::string renderer_description_, sequence_hash_, observation_hash_;
  std::vector<FramePoses> frames_;
  /// detections_[camera][frame], read and checked by Open.
  std::vector<std::vector<common::Detections>> detections_;
  std::string gt_path_;
  std::ifstream gt_;
  std::vector<std::streamoff> gt_line_offsets_;  ///< byte offset of each frame's line
  std::vector<unsigned char> file_buffer_;       ///< encoded PNG bytes, reused
  std::string line_buffer_;
};

}  // namespace posebench::sim
