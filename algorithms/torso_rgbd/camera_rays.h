// Back-projection of a depth image's pixels into the camera's OpenCV frame (x right, y down,
// z forward; metres): the ray (x/z, y/z, 1) of every pixel, undistorted once per camera model
// with common::PinholeCamera::Unproject, so that a camera with lens distortion gives true 3D
// points. The table is rebuilt only when the model changes.
#pragma once

#include <vector>

#include <Eigen/Core>

#include "algorithms/common/camera.h"

namespace posebench::torso_rgbd {

class CameraRays {
 public:
  /// Rebuilds the table when `camera` differs from the last one (a new size or intrinsics).
  void Update(const common::PinholeCamera& camera);
  /// The 3D point of pixel (x, y) at z-depth z_m. x, y must be inside the image.
  Eigen::Vector3d Point(int x, int y, double z_m) const {
    const Eigen::Vector2f& r = rays_[static_cast<std::size_t>(y) * static_cast<std::size_t>(width_) + static_cast<std::size_t>(x)];
    return {r.x() * z_m, r.y() * z_m, z_m};
  }
  const common::PinholeCamera& camera() const { return camera_; }

 private:
  common::PinholeCamera camera_;
  bool valid_ = false;
  int width_ = 0;
  std::vector<Eigen::Vector2f> rays_;
};

}  // namespace posebench::torso_rgbd
