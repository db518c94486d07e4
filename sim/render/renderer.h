// Off-screen OpenGL renderer: colour, z-depth, part-id, person-id and object-id images of a scene of
// rigid and skinned meshes, seen by a pinhole (with or without distortion) or a Kannala-Brandt
// fish-eye camera (fields of view up to and beyond 180 degrees).
//
// Frames and units. World: right-handed, +Y up, metres. Camera: T_world_camera maps OpenCV
// camera coordinates (x right, y down, z forward) to world. Pixel (0, 0) is the centre of the
// top-left pixel; image row 0 is the top. Depth is z-depth in metres (see RenderedFrame).
//
// Geometry is exact with respect to common::PinholeCamera::Project and
// common::FisheyeCamera::Project: an ideal pinhole is rasterised with a projection built from
// K, so a 3D point lands on the pixel centre Project gives. Distorted pinholes and fish-eyes
// are rasterised as ideal pinholes (one covering the distorted field, or the cube faces around
// the camera centre that the field of view sees) and resampled on the CPU through a per-pixel
// look-up table computed once per camera: nearest sample for colour, labels and depth, so every
// output pixel shows one rendered sample and its colour, labels and depth belong together.
//
// Shading: albedo = vertex colour (sRGB) * texture (sRGB; uv (0, 0) = top-left texel of the
// image, glTF convention), lit in linear light as ambient + directional * max(N.L, 0) * shadow,
// encoded back to sRGB. Textures are filtered (bilinear, nearest mip level of a chain averaged
// in linear light) on their sRGB codes and then decoded, within one 8-bit code of the exact
// curve: llvmpipe's fast texture path takes only UNORM formats. Shadows: one orthographic depth
// map from the directional light over Lighting's region, on a texel grid fixed in the world (no
// shimmer as people move), one nearest depth-compare sample per pixel; each frame only the part
// under the shadow casters is cleared and drawn (into a 256^2 window texture on the same texel
// grid when it fits, the full map if not).
// An item may name a coarser shadow-caster proxy (DrawItem::shadow_mesh) that the shadow pass
// draws instead of its mesh: llvmpipe's depth pass costs ~70 ns per caster triangle, which for a
// detailed avatar is most of a small frame. Back faces are culled, also in the shadow pass:
// meshes wind counter-clockwise seen from outside and should be closed (an open sheet casts from
// its front side only).
//
// Depth precision: reversed z into a 32-bit float depth buffer (glClipControl, GL 4.5 or
// ARB_clip_control), so z-depth is exact to ~1e-7 relative at any distance; without clip
// control the classic mapping is used (about 1e-4 m at 5 m).
//
// Determinism: the same inputs give byte-identical images across runs and processes, and
// between EGL and OSMesa when both run Mesa's llvmpipe (all state is set explicitly, no
// multisampling; llvmpipe's output does not depend on LP_NUM_THREADS either, checked).
//
// Process-wide side effects of creating the first renderer (documented because they touch the
// whole process): glibc malloc is tuned (mallopt M_MMAP_THRESHOLD 64 MiB, M_TRIM_THRESHOLD
// 256 MiB, M_TOP_PAD 64 MiB) because llvmpipe re-allocates multi-megabyte buffers every frame,
// which measured 2.5-7x slower with glibc's defaults; and LP_NUM_THREADS is set to 0 (render on
// the calling thread) when unset, which measured faster and steadier with one renderer per core.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <opencv2/core.hpp>

#include "algorithms/common/camera.h"
#include "sim/mesh.h"
#include "sim/skinning.h"

namespace posebench::sim {

enum class GlBackend { kAuto, kEgl, kOsMesa };

/// "auto", "egl", "osmesa".
const char* GlBackendName(GlBackend backend);
std::optional<GlBackend> GlBackendFromName(std::string_view name);

struct RendererOptions {
  /// kAuto: EGL surfaceless first, OSMesa if EGL does not start. The environment variable
  /// POSEBENCH_GL=egl|osmesa overrides kAuto (and only kAuto).
  GlBackend backend = GlBackend::kAuto;
  /// Directional-light shadow map; its side in texels (16..8192).
  bool shadows = true;
  int shadow_map_size_px = 1024;
  /// Clip planes along the camera's z axis, metres: nothing nearer than near_m or further than
  /// far_m is drawn (0 < near_m < far_m).
  double near_m = 0.05;
  double far_m = 30.0;
  /// Fish-eye only: side of the cube faces in pixels; 0 = chosen so that a face pixel is no
  /// larger than a fish-eye pixel anywhere in the image (2 * f * max dtheta_d/dtheta). 8..8192.
  int cube_face_px = 0;

  bool IsValid(std::string* error) const;
};

/// The light, in the world frame (+Y up, metres). Colours are linear RGB multipliers.
struct Lighting {
  Eigen::Vector3f ambient_rgb{0.35f, 0.35f, 0.35f};
  Eigen::Vector3f directional_rgb{0.75f, 0.75f, 0.72f};
  /// Unit vector towards the light (normalised inside).
  Eigen::Vector3f direction_to_light_world{0.3f, 1.0f, 0.5f};
  /// The shadow map covers a sphere of this radius (metres) around this point, orthographic
  /// along the light direction; outside it nothing is shadowed.
  Eigen::Vector3f shadow_center_world{0.0f, 0.0f, 0.0f};
  float shadow_radius_m = 6.0f;
};

/// Index of an uploaded mesh, per Renderer.
using MeshId = int;

struct DrawItem {
  MeshId mesh = -1;
  /// Rigid meshes: mesh frame -> world.
  Eigen::Isometry3f T_world_mesh = Eigen::Isometry3f::Identity();
  /// Skinned meshes: per-joint matrices of sim/skinning.h (rest frame -> world); when set,
  /// T_world_mesh is ignored. Must outlive the Render call. The matrices must be rigid (they
  /// are for skeleton poses); view culling relies on it.
  const SkinningMatrices* skinning = nullptr;
  /// Written to the person-id image; 0 = not a person.
  std::uint8_t person_id = 0;
  /// Written to the object-id image; 0 = not a tracked object (sim/world.h gives bottles ids).
  std::uint8_t object_id = 0;
  /// Whether the item draws into the shadow map.
  bool casts_shadow = true;
  /// Shadow-caster proxy: when >= 0 the shadow pass draws this mesh instead of `mesh`, placed
  /// the same way (T_world_mesh, or the same skinning matrices: a proxy of a skinned item must
  /// be skinned on the same skeleton's joints, and a proxy of a rigid one rigid). The main pass
  /// still draws `mesh`. Shadow passes cost about linearly in caster triangles on llvmpipe, so
  /// a coarse copy of a detailed body (Avatar::shadow_mesh) saves most of that pass. It should
  /// lie on or just inside `mesh`'s surface: a proxy poking outside shadows the lit side of the
  /// body itself (acne). Only its positions (and skin) matter; colours, uvs and texture unused.
  MeshId shadow_mesh = -1;
};

struct RenderedFrame {
  /// CV_8UC3, BGR, sRGB-encoded. Black where nothing was hit or outside a fish-eye's circle.
  cv::Mat bgr;
  /// CV_32F, metres: the hit point's z coordinate in the camera frame (z-depth along the optical
  /// axis, not ray length); 0 = nothing hit. Fish-eye: the same definition, so points more than
  /// 90 degrees off-axis have z < 0 and keep that negative value (never 0, which means no hit).
  cv::Mat depth_m;
  /// CV_8U: the mesh's per-vertex part_ids (common::Segment values), flat per triangle (its
  /// provoking, i.e. last, vertex; no interpolation); 0 = none or a mesh without part ids.
  cv::Mat part_id;
  /// CV_8U: DrawItem::person_id; 0 = background or not a person.
  cv::Mat person_id;
  /// CV_8U: DrawItem::object_id of the visible surface; 0 = none. Carried in the colour
  /// target's alpha, so it costs no extra target or read-back.
  cv::Mat object_id;
};

/// Not thread-safe. One GL context per Renderer: Create leaves it current nowhere, the first
/// Upload or Render makes it current on its thread, and it stays there, so use a renderer from
/// one thread (which need not be the one that created it). Several renderers may share a
/// process and a thread; each makes its own context current as needed.
class Renderer {
 public:
  virtual ~Renderer();

  /// nullptr and a message naming what failed (for kAuto, both backends' errors) when the
  /// options are invalid or no backend starts.
  static std::unique_ptr<Renderer> Create(const RendererOptions& options, std::string* error);

  /// The backend that started (never kAuto).
  virtual GlBackend backend() const = 0;
  /// "backend; GL_VENDOR; GL_RENDERER; GL_VERSION" (the version names Mesa's): recorded with
  /// image hashes, which are only comparable between identical descriptions.
  virtual std::string Description() const = 0;

  /// Copies the mesh to static GPU buffers (skin joints and weights as vertex attributes,
  /// colours converted to linear, the texture with its mip chain; a texture without uvs is
  /// ignored). Asserts mesh.IsValid.
  /// Ids count from 0 per renderer; meshes stay until the renderer is destroyed.
  virtual MeshId Upload(const Mesh& mesh) = 0;

  /// Renders items seen by camera at T_world_camera into out. out's images are (re)allocated
  /// only when the camera size changes; GL buffers and look-up tables are reused across
  /// frames, so steady-state frames allocate nothing. An item whose mesh is not an id of this
  /// renderer is an assertion (skipped in release builds).
  virtual void Render(const std::vector<DrawItem>& items, const Lighting& lighting,
                      const common::CameraModel& camera, const Eigen::Isometry3d& T_world_camera,
                      RenderedFrame* out) = 0;
};

}  // namespace posebench::sim
