// Writes a rendered sequence to a folder other tools can read:
//
//   DIR/manifest.json            schema, scenario, frames, fps, cameras, renderer, sequence and
//                                observation hashes
//   DIR/cameras.jsonl            one JSON object per frame, always written (extrinsics are an
//                                observation: a robot knows them from calibration and encoders):
//                                {"frame":i,"time_s":t,"cameras":[{"name":..,"T_world_camera":
//                                4x4 rows,"tilt_deg":..}]}, cameras in scenario order, numbers
//                                at full precision (the live values bit for bit)
//   DIR/ground_truth.jsonl       one JSON object per frame (sim/sequence/ground_truth_json.h)
//   DIR/<camera>/calibration.yaml  OpenCV FileStorage: camera_matrix, distortion_coefficients,
//                                image_width, image_height, camera_model
//   DIR/<camera>/color/NNNNNN.png        BGR8 observation (with sensor noise)
//   DIR/<camera>/depth_mm/NNNNNN.png     16-bit depth in millimetres, 0 = no measurement
//   DIR/<camera>/depth_m/NNNNNN.f32      raw float32 little-endian metres, row-major, W*H
//   DIR/<camera>/truth_depth_m/NNNNNN.f32  exact depth (ground truth)
//   DIR/<camera>/part_id/NNNNNN.png, person_id/NNNNNN.png   8-bit labels (ground truth)
//   DIR/<camera>/object_id/NNNNNN.png    8-bit object ids (ObjectTruth::object_id, 0 = none;
//                                ground truth), only for a scenario with bottles
//   DIR/<camera>/background/color/NNNNNN.png     the camera's empty-scene frames (scenario
//   DIR/<camera>/background/depth_mm/NNNNNN.png  background_frames: N; World::RenderBackground),
//   DIR/<camera>/background/depth_m/NNNNNN.f32   k = 0..N-1, in the frames' formats; depth only
//                                for a depth camera, no ground-truth images (no one is in them),
//                                and no background/ folder at all when N = 0. The manifest's
//                                cameras[i].background_frames gives N (0 when absent).
//   DIR/<camera>/kinect_skeleton.jsonl   the camera's detectors (scenario detectors:), one line
//   DIR/<camera>/openpose_body25/NNNNNNNNNNNN_keypoints.json   per frame / one file per frame
//                                (sim/sequence/detections_json.h); the manifest's
//                                cameras[i].detectors lists them
//   DIR/movie.avi                Poser-style movie of the first camera, true skeleton drawn
//                                (only with ground truth)
//   DIR/contact_sheet.png        thumbnails of evenly spaced frames
//
// The folder appears whole or not at all: everything is written to a temporary sibling and
// renamed at Finish(); a writer destroyed before Finish() removes its temporary folder.
//
// The sequence hash is SHA-256 over, first, the background frames (per camera in order, per
// k, HashCameraObservation: colour then depth), then, per frame and camera in order, the raw
// bytes of colour, depth, exact depth and label images (part, person, and object ids when the
// scenario has bottles), then the frame's ground-truth line; it
// does not depend on the PNG encoder. The observation hash covers only what an estimator sees:
// the background frames as above (HashBackground), then per frame HashFrameObservation (each
// camera's images, then each camera's detections; the sequence hash takes the detections after
// the frame's images too, before its ground-truth line). A sequence without background frames
// or detectors hashes exactly as it did before they existed. Without ground truth (posebench
// export) the two are equal; the manifest records both, so that estimates made on an export
// can be matched with a live render of the same scenario.
#pragma once

#include <cstdint>
#include <fstream>
#include <memory>
#include <string>
#include <vector>

#include <opencv2/core.hpp>
#include <opencv2/videoio.hpp>

#include "sim/sequence/sha256.h"
#include "sim/sequence/staged_folder.h"
#include "sim/world.h"

namespace posebench::sim {

struct SequenceWriterOptions {
  /// Files and folders the render reads (scenario, suite, BVH, meshes): the output folder may
  /// be none of them, nor hold or lie inside one.
  std::vector<std::string> inputs;
  bool ground_truth = true;        ///< false: only what a sensor gives (posebench export)
  bool movie = true;
  cv::Size movie_size{320, 240};   ///< paper 004's Poser movies are 320x240
  bool contact_sheet = true;
  int contact_sheet_frames = 12;   ///< thumbnails on the sheet
  int png_compression = 1;         ///< 0-9; 1 is fast and still about 2x smaller than raw
  bool overwrite = false;          ///< replace an existing DIR (only at Finish)
  std::string renderer_description;  ///< recorded in the manifest
  /// Per person, where the motion comes from (World::MotionSources: clip names, "bvh:FILE
  /// (scheme S)"); recorded with the ground truth in the manifest.
  std::vector<std::string> motion_sources;
  std::string producer;              ///< posebench version string
  bool IsValid(std::string* error) const;
};

/// About how many bytes a sequence of scenario.frames frames takes on disk (what Open checks
/// against the free space).
std::uint64_t EstimatedSequenceBytes(const Scenario& scenario, const SequenceWriterOptions& options);

class SequenceWriter {
 public:
  ~SequenceWriter();
  /// Creates the temporary folder. Fails when DIR exists and overwrite is false.
  static std::unique_ptr<SequenceWriter> Open(const std::string& dir, const Scenario& scenario,
                                              const SequenceWriterOptions& options,
                                              std::string* error);
  /// Writes the empty-scene frames (World's BackgroundOf): one list per scenario camera, or an
  /// empty Background for none. At most once, and before the first Write (they come first in
  /// the hashes); each camera's list must hold its scenario background_frames frames, of the
  /// camera's size and with depth exactly when the camera gives depth.
  bool WriteBackground(const common::Background& background, std::string* error);
  bool Write(const WorldFrame& frame, std::string* error);
  /// Writes the manifest, closes the movie and moves the folder into place.
  bool Finish(std::string* error);
  /// The hashes (final after Finish; empty before).
  const std::string& sequence_hash() const { return hash_; }
  const std::string& observation_hash() const { return observation_hash_; }

 private:
  SequenceWriter() = default;
  std::unique_ptr<StagedFolder> folder_;
  std::string tmp_dir_;  ///< folder_->staging_path()
  Scenario scenario_;
  SequenceWriterOptions options_;
  Sha256 sha_;
  Sha256 observation_sha_;
  std::string hash_, observation_hash_;
  int frames_written_ = 0;
  bool background_written_ = false;
  std::vector<int> background_frames_;  ///< per camera, as written (0 until WriteBackground)
  bool finished_ = false;
  cv::VideoWriter movie_;
  std::vector<cv::Mat> thumbnails_;
  std::vector<int> thumbnail_frames_;
  std::string gt_path_, cameras_path_;
  std::unique_ptr<std::ofstream> gt_, cameras_;
  /// Per camera: its kinect_skeleton.jsonl (null without that detector) and path.
  std::vector<std::unique_ptr<std::ofstream>> kinect_;
  std::vector<std::string> kinect_paths_;
};

/// Adds what one camera gave an estimator to a hash: the raw bytes of the colour image
/// (CV_8UC3, row-major), then of the depth image (CV_32F metres) when it is not empty.
void HashCameraObservation(const cv::Mat& bgr, const cv::Mat& depth_m, Sha256* sha);
/// Adds one camera's detector outputs to a hash, in a canonical byte form (bench/PROTOCOL.md,
/// "Hashes"): per channel present, kinect_skeleton then openpose_body25, the channel's name
/// (its ASCII bytes), the number of people (uint64), then per person: kinect_skeleton its
/// user_id (int64) and per NiTE joint x, y, z, confidence; openpose_body25 per BODY_25 keypoint
/// x, y, confidence (float64); integers and doubles little-endian. Adds nothing for a camera
/// without detectors.
void HashDetections(const common::Detections& detections, Sha256* sha);
/// What an estimator sees of one frame, as the observation hash covers it: HashCameraObservation
/// for each camera in order, then HashDetections for each camera in order (nothing more for a
/// frame without detectors). The same bytes for a live frame and its observation.
void HashFrameObservation(const WorldFrame& frame, Sha256* sha);
void HashFrameObservation(const common::Observation& observation, Sha256* sha);
/// HashCameraObservation for each background frame, per camera in order, oldest first; adds
/// nothing for an empty Background. The observation hash starts with it.
void HashBackground(const common::Background& background, Sha256* sha);
/// The frame's line of cameras.jsonl (without the newline): time and every camera's pose,
/// at full precision so that a sequence read back gives the live values bit for bit.
std::string CameraPosesLine(const WorldFrame& frame);

/// Draws a person's true 2D skeleton (bones between visible-or-not joints, joints coloured by
/// visibility) onto an image; scale maps camera pixels to image pixels.
void DrawSkeleton(const PersonView& view, double scale, cv::Mat* image);

}  // namespace posebench::sim
