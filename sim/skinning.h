// Linear blend skinning.
//
// A skinned mesh is authored in the "rest frame": the zero pose (common::BodyPose with all
// angles 0 and identity root rotation) with humanoid_root at (0, rest_root_height_m, 0), so the
// figure stands on the floor at the origin facing +Z. The skinning matrix of joint j is
//   M_j = T_world_joint_j(pose) * inverse(T_world_joint_j(rest)),
// mapping rest-frame points to world points; a vertex goes to sum_i w_i M_{j_i} v.
// The renderer applies the same matrices on the GPU; SkinMesh is the CPU reference.
#pragma once

#include <array>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "algorithms/common/skeleton.h"
#include "sim/mesh.h"

namespace posebench::sim {

using SkinningMatrices = std::array<Eigen::Matrix4f, common::kNumJoints>;

/// The rest pose whose FK the mesh was authored in.
common::BodyPose RestPose(double rest_root_height_m);

SkinningMatrices ComputeSkinningMatrices(const common::SkeletonModel& model,
                                         double rest_root_height_m,
                                         const common::SkeletonState& posed);

/// Skins positions and normals on the CPU. Output vectors are resized (no reallocation after
/// the first call with the same mesh).
void SkinMesh(const Mesh& rest_mesh, const SkinningMatrices& matrices,
              std::vector<Eigen::Vector3f>* positions, std::vector<Eigen::Vector3f>* normals);

}  // namespace posebench::sim
