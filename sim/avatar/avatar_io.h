// Avatar files: posebench's own glTF 2.0 (written and read with tinygltf) and users' rigged
// meshes in any format assimp reads (FBX, DAE, glTF, ...).
//
// The glTF written here is a standard skinned mesh that Blender and three.js open: 17 joint
// nodes named by common::JointName in the H-anim hierarchy, with their rest translations and
// identity rotations; inverseBindMatrices; POSITION, NORMAL, TEXCOORD_0, COLOR_0 (linear, as glTF
// requires; posebench's sRGB colours are converted both ways), JOINTS_0, WEIGHTS_0; a material
// whose base-colour texture is the avatar's atlas (PNG, embedded). posebench extras:
//   attribute "_PART_ID" (FLOAT scalar, a common::Segment value per vertex), and on the mesh node
//   extras.posebench = {format_version, name, height_m, global_scale, width_factor, overrides_m,
//   rest_root_height_m}.
// A path ending in ".glb" gives binary glTF; anything else gives one .gltf with embedded buffers.
#pragma once

#include <string>

#include "algorithms/common/anthropometry.h"
#include "sim/avatar/avatar.h"

namespace posebench::sim {

bool SaveAvatarGltf(const Avatar& avatar, const std::string& path, std::string* error);

/// Reads a file written by SaveAvatarGltf: positions, topology, skin, part ids, colours, uvs,
/// texture, skeleton offsets and body parameters come back as they were (floats exactly;
/// colours within 1e-6 after the linear/sRGB round trip).
bool LoadAvatarGltf(const std::string& path, Avatar* out, std::string* error);

/// Loads a user's rigged mesh through assimp. The mesh must stand in its file's frame as
/// posebench's rest pose does: Y up, facing +Z, arms hanging, feet on Y = 0, in metres (a figure 50..250 units
/// tall is taken as centimetres). Bone names are mapped to H-anim joints; accepted spellings
/// (case, '_', '.', '-', ' ' and any "prefix:" ignored) include the H-anim names (l_hip),
/// Mixamo and CMU/BVH (Hips, LeftUpLeg, LeftLeg, LeftFoot, Spine, Neck, Head, LeftArm,
/// LeftForeArm, LeftHand), Unreal (pelvis, thigh_l, calf_l, spine_01, upperarm_l, lowerarm_l,
/// hand_l) and Blender metarig (thigh.L, shin.L, upper_arm.L, forearm.L). The skeleton is taken
/// from the bones' bind positions (sacroiliac defaults to the root); weights of unmapped bones
/// (fingers, clavicles, extra spine bones) go to their nearest mapped ancestor, then the top four
/// are renormalised; part ids come from each vertex's dominant joint. `body` supplies the
/// anthropometry recorded with the avatar and the lengths the rig does not define.
bool LoadRiggedMeshAssimp(const std::string& path, const common::Anthropometry& body, Avatar* out,
                          std::string* error);

}  // namespace posebench::sim
