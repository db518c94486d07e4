#include "sim/skinning.h"

namespace posebench::sim {

common::BodyPose RestPose(double rest_root_height_m) {
  common::BodyPose pose;
  pose.root_position_m = Eigen::Vector3d(0.0, rest_root_height_m, 0.0);
  pose.root_rotation = Eigen::Quaterniond::Identity();
  pose.dof_rad.fill(0.0);
  return pose;
}

SkinningMatrices ComputeSkinningMatrices(const common::SkeletonModel& model,
                                         double rest_root_height_m,
                                         const common::SkeletonState& posed) {
  const common::SkeletonState rest = common::ForwardKinematics(model, RestPose(rest_root_height_m));
  SkinningMatrices m;
  for (int j = 0; j < common::kNumJoints; ++j) {
    m[j] = (posed.T_world_joint[j] * rest.T_world_joint[j].inverse()).matrix().cast<float>();
  }
  return m;
}

void SkinMesh(const Mesh& rest, const SkinningMatrices& matrices,
              std::vector<Eigen::Vector3f>* positions, std::vector<Eigen::Vector3f>* normals) {
  const std::size_t n = rest.positions.size();
  positions->resize(n);
  normals->resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    Eigen::Matrix4f blended = Eigen::Matrix4f::Zero();
    if (rest.skin.empty()) {
      blended = matrices[0];
    } else {
      const SkinInfluence& s = rest.skin[i];
      for (int k = 0; k < 4; ++k) {
        if (s.weight[k] != 0.0f) blended += s.weight[k] * matrices[s.joint[k]];
      }
    }
    const Eigen::Vector3f& p = rest.positions[i];
    (*positions)[i] = blended.topLeftCorner<3, 3>() * p + blended.topRightCorner<3, 1>();
    // Blended matrices are near-rigid; the normal uses the linear part, renormalised.
    (*normals)[i] = (blended.topLeftCorner<3, 3>() * rest.normals[i]).normalized();
  }
}

}  // namespace posebench::sim
