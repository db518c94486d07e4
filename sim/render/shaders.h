// GLSL 330 core sources of the renderer's two programs. Internal.
#pragma once

namespace posebench::sim::render {

// Vertex attribute locations shared by both programs and the vertex layout in renderer.cpp.
inline constexpr int kAttribPosition = 0;
inline constexpr int kAttribNormal = 1;
inline constexpr int kAttribColor = 2;
inline constexpr int kAttribUv = 3;
inline constexpr int kAttribWeights = 4;
inline constexpr int kAttribJoints = 5;
inline constexpr int kAttribPart = 6;

// Skinning shared by both vertex shaders. Rigid meshes carry joint 0 with weight 1 and get
// T_world_mesh in bone 0, so one branch-free path serves both (llvmpipe runs both sides of a
// branch under a mask, so a branch would cost the blend anyway). POSEBENCH_INFLUENCES (1, 2 or
// 4) is the most non-zero weights any vertex of the mesh has (they come first, see Upload):
// every bone read is a per-vertex gather in llvmpipe, so the unused ones are not read. Bones are
// the top three rows of the rest -> world matrices (the fourth is 0 0 0 1): 12 gathered floats
// per influence instead of 16.
inline constexpr const char* kSkinningGlsl = R"(
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
layout(location = 4) in vec4 a_weights;
layout(location = 5) in uvec4 a_joints;
uniform vec4 u_bones[3 * 17];
vec4 r0, r1, r2;
void BlendBones() {
  uint j = 3u * a_joints.x;
  r0 = a_weights.x * u_bones[j];
  r1 = a_weights.x * u_bones[j + 1u];
  r2 = a_weights.x * u_bones[j + 2u];
#if POSEBENCH_INFLUENCES >= 2
  j = 3u * a_joints.y;
  r0 += a_weights.y * u_bones[j];
  r1 += a_weights.y * u_bones[j + 1u];
  r2 += a_weights.y * u_bones[j + 2u];
#endif
#if POSEBENCH_INFLUENCES >= 4
  j = 3u * a_joints.z;
  r0 += a_weights.z * u_bones[j];
  r1 += a_weights.z * u_bones[j + 1u];
  r2 += a_weights.z * u_bones[j + 2u];
  j = 3u * a_joints.w;
  r0 += a_weights.w * u_bones[j];
  r1 += a_weights.w * u_bones[j + 1u];
  r2 += a_weights.w * u_bones[j + 2u];
#endif
}
vec3 SkinPoint(vec3 p) {
  vec4 h = vec4(p, 1.0);
  return vec3(dot(r0, h), dot(r1, h), dot(r2, h));
}
vec3 SkinVector(vec3 v) { return vec3(dot(r0.xyz, v), dot(r1.xyz, v), dot(r2.xyz, v)); }
)";

inline constexpr const char* kMainVertexGlsl = R"(
layout(location = 2) in vec3 a_color;
layout(location = 3) in vec2 a_uv;
layout(location = 6) in uint a_part;
uniform mat4 u_view_proj;      // world -> clip
uniform mat4 u_light_tex;      // world -> shadow-map texture coordinates and depth
uniform float u_normal_offset_m;
out vec3 v_color;
out vec2 v_uv;
out vec3 v_normal;
out vec3 v_shadow;
flat out uint v_part;
void main() {
  BlendBones();
  vec3 world = SkinPoint(a_position);
  vec3 n = normalize(SkinVector(a_normal));
  gl_Position = u_view_proj * vec4(world, 1.0);
  // Normal offset keeps lit surfaces from shadowing themselves (acne) without a large bias.
  v_shadow = (u_light_tex * vec4(world + n * u_normal_offset_m, 1.0)).xyz;
  v_normal = n;
  v_color = a_color;  // linear, converted once at upload
  v_uv = a_uv;
  v_part = a_part;
}
)";

inline constexpr const char* kMainFragmentGlsl = R"(
in vec3 v_color;
in vec2 v_uv;
in vec3 v_normal;
in vec3 v_shadow;
flat in uint v_part;
#ifdef POSEBENCH_TEXTURED
// Texels hold sRGB codes in a UNORM texture, filtered as codes and decoded here: llvmpipe
// filters 8-bit UNORM textures on its fast fixed-point path but sRGB textures in float, which
// measured ~0.4 ms more per 640x480 frame. The quartic (fitted to the sRGB curve, weighted by
// the encoding's slope) stays within one 8-bit code of the exact decode on all 256 codes
// (tests/sim/render/renderer_test.cpp); pow() here would cost what the fast path saves.
uniform sampler2D u_texture;
vec3 SrgbDecode(vec3 c) {
  return c * (0.050857177 + c * (0.445261693 + c * (0.726175383 - 0.225609476 * c)));
}
#endif
uniform vec3 u_ambient;
uniform vec3 u_directional;
uniform vec3 u_dir_to_light;
uniform uint u_person;
uniform uint u_object;
#ifdef POSEBENCH_SHADOWS
// Every texel of the map outside this frame's casters holds the clear depth 1 and beyond the
// map the border is 1 (see ShadowPass), so one unconditional lookup is right everywhere; the
// reference depth is capped at 1 so that receivers past the map's far plane stay lit.
uniform sampler2DShadow u_shadow_map;
#endif
layout(location = 0) out vec4 o_color;
layout(location = 1) out uvec2 o_label;
void main() {
  vec3 albedo = v_color;
#ifdef POSEBENCH_TEXTURED
  albedo *= SrgbDecode(texture(u_texture, v_uv).rgb);
#endif
  float ndl = max(dot(normalize(v_normal), u_dir_to_light), 0.0);
  float lit = 1.0;
#ifdef POSEBENCH_SHADOWS
  lit = texture(u_shadow_map, vec3(v_shadow.xy, min(v_shadow.z, 1.0)));
#endif
  vec3 c = albedo * (u_ambient + u_directional * (ndl * lit));
  // Linear; the sRGB colour buffer (GL_FRAMEBUFFER_SRGB) encodes it. Alpha, which sRGB leaves
  // linear and nothing blends with, carries the object id: code u_object once stored as UNORM8
  // (rounded to nearest), at no cost of another target or read-back.
  o_color = vec4(c, float(u_object) / 255.0);
  o_label = uvec2(v_part, u_person);
}
)";

inline constexpr const char* kShadowVertexGlsl = R"(
uniform mat4 u_light_clip;  // world -> light clip space (orthographic)
void main() {
  BlendBones();
  gl_Position = u_light_clip * vec4(SkinPoint(a_position), 1.0);
}
)";

inline constexpr const char* kShadowFragmentGlsl = R"(
void main() {}
)";

}  // namespace posebench::sim::render
