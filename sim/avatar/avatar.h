// The avatar body: a skinned, textured, closed triangle mesh generated from an AvatarPreset.
//
// The shape is a smooth union of per-segment distance fields (ellipsoid head, tapered trunk with
// chest, waist and hips, round-cone limbs, flattened hands, shoe-shaped feet, a hair cap),
// laid out on the skeleton of common::MakeSkeleton in the rest frame of sim/skinning.h, and
// polygonised once by marching cubes. The marching-cubes table is derived at start-up with one
// fixed rule for ambiguous faces (inside corners are always kept apart), so neighbouring cells
// agree on every shared face and the surface is a closed, consistently oriented 2-manifold.
//
// Cost: 0.1-0.4 s per avatar at Release on one core with the default options (measured on the
// 2-core CI machine; measure it with the caller's clock, sim/ reads none). Deterministic: the
// same preset and options give the same bytes.
#pragma once

#include <string>

#include "algorithms/common/anthropometry.h"
#include "algorithms/common/skeleton.h"
#include "sim/avatar/avatar_preset.h"
#include "sim/mesh.h"

namespace posebench::sim {

struct AvatarMeshOptions {
  /// Marching-cubes cell edge in metres. 0 = automatic: stature (g * H) / 90, which gives about
  /// 12k triangles for the default body (11k-13k over the presets, about s times that for
  /// others); smaller cells give quadratically more triangles. The renderer's cost grows with
  /// the triangles even where they are smaller than a pixel (llvmpipe shades each in 4x4-pixel
  /// blocks): H / 110 (18k) measured ~15 % slower per 640x480 frame and looked the same in a
  /// 1 m close-up of the head.
  double voxel_m = 0.0;
  /// Taubin (lambda = 0.5, mu = -0.53) smoothing passes after polygonisation; each pass removes
  /// marching-cubes terracing without shrinking the body. 0 keeps the raw iso-surface.
  int smoothing_iterations = 2;
  /// Secant steps that move each marching-cubes vertex from its linear guess onto the field's
  /// zero set along the cell edge (0 = linear interpolation only).
  int refine_iterations = 2;
  /// Edge of the square texture atlas in texels (power of two, 128..4096).
  int texture_size = 512;
  /// Shadow-caster proxy (Avatar::shadow_mesh): marching cubes of the same body on cells this
  /// many times voxel_m (1..8; 0 = build none). 2.5 gives about 1.7k triangles for the default
  /// body, against ~12k for the mesh.
  double shadow_proxy_voxel_scale = 2.5;
  /// How far inside the body's surface the proxy lies, in proxy cells (0..1; 0.1 = 5 mm for the
  /// default body). Its vertices lie on that inset level set and its flat facets inside convex
  /// parts; the inset keeps the facets across hollows (armpits, crotch, fillets) from cutting
  /// outside the true surface, where they would shadow the body's own lit side (acne). Every
  /// millimetre also shrinks the floor shadow by one, hence small (measured: 0.1 gives no
  /// darker body pixel and ~0.2% of a 640x480 frame changed, 0.5 visibly thinner shadows).
  double shadow_proxy_inset_cells = 0.1;

  bool IsValid(std::string* error) const;
};

struct Avatar {
  std::string name;
  common::Anthropometry body;
  common::SegmentLengths lengths;
  common::SkeletonModel skeleton;
  /// humanoid_root height in the rest frame (sim/skinning.h), metres.
  double rest_root_height_m = 0.0;
  /// Rest frame, skinned (Mesh::skin), part_ids (common::Segment values), colours, uvs, texture.
  Mesh mesh;
  /// A coarse copy of the body for the renderer's shadow pass (DrawItem::shadow_mesh): rest
  /// frame, skinned on the same joints with weights computed as for `mesh`, slightly inside its
  /// surface; white, no uvs, part ids or texture. Empty when none was built (avatars loaded from
  /// files, or AvatarMeshOptions::shadow_proxy_voxel_scale = 0): cast with `mesh` then.
  Mesh shadow_mesh;
};

struct AvatarBuildSummary {
  int vertices = 0;
  int triangles = 0;
  bool closed = false;  ///< every edge shared by exactly two triangles, in opposite directions
  double voxel_m = 0.0;  ///< the cell size used
  int shadow_triangles = 0;  ///< of Avatar::shadow_mesh (0: none)
  std::string message;  ///< one line for logs
};

/// Builds the avatar of a preset. Fails (with a message naming the preset and the field) when the
/// body or the options are invalid; the outputs are then unchanged.
bool BuildAvatar(const AvatarPreset& preset, const AvatarMeshOptions& options, Avatar* out,
                 AvatarBuildSummary* summary, std::string* error);

// IsClosedManifold and SignedVolume live in sim/mesh.h.

/// Where the texture atlas keeps what (uv, glTF convention: v = 0 is the image's top row).
/// The final albedo is vertex colour times texel. Head, hair and neck sample white texels (plus
/// darker face features) and carry their colour in the vertex; clothing, and the bare forearms,
/// hands and shoes that share the sleeves' and trouser legs' charts, are white vertices whose
/// colour is in the texture, so that sleeve ends and hems are as sharp as the texture.
struct AvatarAtlas {
  // The torso's chart borders the trousers' (no foreign texels along the waist) and the
  // sleeves' (along the shoulders).
  static constexpr float kShirtArmU0 = 0.0f, kShirtArmU1 = 0.2f;
  static constexpr float kShirtTorsoU0 = 0.2f, kShirtTorsoU1 = 0.5f;
  static constexpr float kTrousersPelvisV1 = 0.15f, kTrousersLegV1 = 0.5f;
  static constexpr float kHeadCenterU = 0.75f, kHeadCenterV = 0.75f, kHeadRadius = 0.24f;
  static constexpr float kWhiteSkinU = 0.505f, kWhiteSkinV = 0.995f;
};

}  // namespace posebench::sim
