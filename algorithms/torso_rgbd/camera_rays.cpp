#include "algorithms/torso_rgbd/camera_rays.h"

namespace posebench::torso_rgbd {

void CameraRays::Update(const common::PinholeCamera& camera) {
  const bool same = valid_ && camera.width_px == camera_.width_px && camera.height_px == camera_.height_px &&
                    camera.fx_px == camera_.fx_px && camera.fy_px == camera_.fy_px && camera.cx_px == camera_.cx_px &&
                    camera.cy_px == camera_.cy_px && camera.distortion == camera_.distortion;
  if (same) return;
  camera_ = camera;
  width_ = camera.width_px;
  rays_.resize(static_cast<std::size_t>(camera.width_px) * static_cast<std::size_t>(camera.height_px));
  for (int y = 0; y < camera.height_px; ++y) {
    for (int x = 0; x < camera.width_px; ++x) {
      const Eigen::Vector3d ray = camera.Unproject(Eigen::Vector2d(x, y));
      rays_[static_cast<std::size_t>(y) * static_cast<std::size_t>(width_) + static_cast<std::size_t>(x)] =
          Eigen::Vector2f(static_cast<float>(ray.x()), static_cast<float>(ray.y()));
    }
  }
  valid_ = true;
}

}  // namespace posebench::torso_rgbd
