// How the renderer turns one camera model into ideal-pinhole rasterisations plus a per-pixel
// look-up table. Internal to the renderer; exposed for tests.
//
// A "view" is an ideal pinhole at the camera centre, rotated by R_camera_view (OpenCV axes in
// both frames), with intrinsics (fx, fy, cx, cy) and size width x height. Views are packed side
// by side into one atlas image (view i occupies columns [atlas_x, atlas_x + width), rows
// [0, height)); the table names, per output pixel, the atlas pixel whose sample it shows.
#pragma once

#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "algorithms/common/camera.h"

namespace posebench::sim::render {

struct PinholeView {
  Eigen::Matrix3d R_camera_view = Eigen::Matrix3d::Identity();
  double fx_px = 1, fy_px = 1, cx_px = 0, cy_px = 0;
  int width_px = 0, height_px = 0;
  int atlas_x_px = 0;
};

struct CameraLut {
  std::vector<PinholeView> views;
  int atlas_width_px = 0, atlas_height_px = 0;
  int width_px = 0, height_px = 0;  ///< output image size
  /// True for an ideal pinhole: the single view is the output image, no table.
  bool direct = false;
  /// Per output pixel (row-major): atlas pixel index (row * atlas_width_px + column), or -1
  /// outside the image circle.
  std::vector<std::int32_t> source_index;
  /// Per output pixel: multiplies the sampled view z-depth into output z-depth (the z of the
  /// sampled 3D point in the output camera frame); 1 for pinholes, may be <= 0 for fish-eyes.
  std::vector<float> depth_scale;
};

/// cube_face_px as RendererOptions::cube_face_px (0 = automatic).
CameraLut BuildCameraLut(const common::CameraModel& camera, int cube_face_px);

/// The automatic cube-face size for a fish-eye (see RendererOptions::cube_face_px).
int AutoCubeFacePx(const common::FisheyeCamera& camera);

}  // namespace posebench::sim::render
