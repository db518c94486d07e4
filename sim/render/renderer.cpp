#include "sim/render/renderer.h"

#include <algorithm>
#include <array>
#include <cassert>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <utility>

#include <opencv2/core/hal/intrin.hpp>
#include <opencv2/imgproc.hpp>  // cvtColor and resize for texture upload only

#include "sim/render/camera_lut.h"
#include "sim/render/gl_api.h"
#include "sim/render/gl_context.h"
#include "sim/render/shaders.h"
#include "sim/srgb.h"

namespace posebench::sim {

const char* GlBackendName(GlBackend backend) {
  switch (backend) {
    case GlBackend::kAuto: return "auto";
    case GlBackend::kEgl: return "egl";
    case GlBackend::kOsMesa: return "osmesa";
  }
  return "unknown";
}

std::optional<GlBackend> GlBackendFromName(std::string_view name) {
  if (name == "auto") return GlBackend::kAuto;
  if (name == "egl") return GlBackend::kEgl;
  if (name == "osmesa") return GlBackend::kOsMesa;
  return std::nullopt;
}

bool RendererOptions::IsValid(std::string* error) const {
  auto fail = [&](const char* m) {
    if (error) *error = m;
    return false;
  };
  if (backend != GlBackend::kAuto && backend != GlBackend::kEgl && backend != GlBackend::kOsMesa) {
    return fail("backend must be auto, egl or osmesa");
  }
  if (shadows && (shadow_map_size_px < 16 || shadow_map_size_px > 8192)) {
    return fail("shadow_map_size_px must be between 16 and 8192");
  }
  if (!std::isfinite(near_m) || !(near_m > 0.0)) return fail("near_m must be positive");
  if (!std::isfinite(far_m) || !(far_m > near_m)) return fail("far_m must be larger than near_m");
  if (cube_face_px != 0 && (cube_face_px < 8 || cube_face_px > 8192)) {
    return fail("cube_face_px must be 0 (automatic) or between 8 and 8192");
  }
  return true;
}

Renderer::~Renderer() = default;

namespace {

using render::CameraLut;
using render::GlApi;
using render::GlContext;
using render::PinholeView;

// Interleaved static vertex; rigid meshes carry joint 0 with weight 1 so one layout serves all.
struct Vertex {
  float position[3];
  float normal[3];
  float color[3];
  float uv[2];
  float weights[4];
  std::uint8_t joints[4];
  std::uint8_t part;
  std::uint8_t pad[3];
};
static_assert(sizeof(Vertex) == 68, "vertex layout is shared with the VAO setup");

// Set while a renderer whose context could not be made current is being destroyed: its names
// must not be deleted in whatever context is current instead (destroying the context frees
// them anyway).
thread_local bool t_skip_gl_deletes = false;

// Owns one GL object name; the deleter runs with the owning renderer's context current (the
// renderer makes it current in its destructor, and its context outlives these members).
class GlName {
 public:
  using Deleter = void (*)(const GlApi&, GLuint);
  GlName() = default;
  GlName(const GlApi* gl, GLuint id, Deleter del) : gl_(gl), id_(id), del_(del) {}
  GlName(const GlName&) = delete;
  GlName& operator=(const GlName&) = delete;
  GlName(GlName&& o) noexcept
      : gl_(o.gl_), id_(std::exchange(o.id_, 0)), del_(o.del_) {}
  GlName& operator=(GlName&& o) noexcept {
    std::swap(gl_, o.gl_);
    std::swap(id_, o.id_);
    std::swap(del_, o.del_);
    return *this;
  }
  ~GlName() {
    if (id_ != 0 && !t_skip_gl_deletes) del_(*gl_, id_);
  }
  GLuint get() const { return id_; }

 private:
  const GlApi* gl_ = nullptr;
  GLuint id_ = 0;
  Deleter del_ = nullptr;
};

// One owner-making function for every kind of GL name: Gen and Delete are GlApi's members.
template <auto Gen, auto Delete>
GlName MakeName(const GlApi& gl) {
  GLuint id = 0;
  (gl.*Gen)(1, &id);
  return GlName(&gl, id, [](const GlApi& g, GLuint i) { (g.*Delete)(1, &i); });
}
GlName MakeBuffer(const GlApi& gl) { return MakeName<&GlApi::GenBuffers, &GlApi::DeleteBuffers>(gl); }
GlName MakeVertexArray(const GlApi& gl) {
  return MakeName<&GlApi::GenVertexArrays, &GlApi::DeleteVertexArrays>(gl);
}
GlName MakeTexture(const GlApi& gl) { return MakeName<&GlApi::GenTextures, &GlApi::DeleteTextures>(gl); }
GlName MakeFramebuffer(const GlApi& gl) {
  return MakeName<&GlApi::GenFramebuffers, &GlApi::DeleteFramebuffers>(gl);
}
GlName MakeRenderbuffer(const GlApi& gl) {
  return MakeName<&GlApi::GenRenderbuffers, &GlApi::DeleteRenderbuffers>(gl);
}

// Shader variants by the most non-zero skin weights a vertex has (see kSkinningGlsl).
constexpr int kInfluenceVariants = 3;
constexpr int kInfluences[kInfluenceVariants] = {1, 2, 4};

struct GpuMesh {
  GlName vao, vbo, ebo, texture;
  GLsizei index_count = 0;
  bool skinned = false;
  /// Index into kInfluences: the shader variant that reads as many bones as the mesh needs.
  int variant = 0;
  /// Bounding sphere in the mesh (rest) frame, for view culling.
  Eigen::Vector3f center = Eigen::Vector3f::Zero();
  float radius = 0.0f;
  /// Joints with a non-zero weight somewhere (skinned meshes).
  std::vector<int> joints;
};

// Colour (RGBA8: sRGB colour, alpha the object id), labels (RG8UI: part, person) and depth
// (32-bit float) render buffers.
struct RenderTarget {
  int width = 0, height = 0;
  GlName fbo, color, labels, depth;
};

struct LutCacheEntry {
  std::vector<double> key;
  std::unique_ptr<CameraLut> lut;
};

// Fills key (cleared first; no allocation once it has grown) with everything a table depends on.
void CameraKey(const common::CameraModel& camera, int cube_face_px, std::vector<double>* key) {
  std::vector<double>& k = *key;
  k.clear();
  if (const auto* p = std::get_if<common::PinholeCamera>(&camera)) {
    for (double v : {0.0, double(p->width_px), double(p->height_px), p->fx_px, p->fy_px, p->cx_px,
                     p->cy_px}) {
      k.push_back(v);
    }
    k.insert(k.end(), p->distortion.begin(), p->distortion.end());
  } else {
    const auto& f = std::get<common::FisheyeCamera>(camera);
    for (double v : {1.0, double(f.width_px), double(f.height_px), f.fx_px, f.fy_px, f.cx_px,
                     f.cy_px, f.max_theta_rad, double(cube_face_px)}) {
      k.push_back(v);
    }
    k.insert(k.end(), f.distortion.begin(), f.distortion.end());
  }
}

Eigen::Matrix4d ProjectionFromK(const PinholeView& v, double n, double f, bool reversed_z) {
  // Rows 0 and 1 put the point Project() gives at the GL pixel centre (u + 0.5, v + 0.5), with
  // GL row v holding image row v: glReadPixels then returns rows top-first and no flip is needed.
  Eigen::Matrix4d p = Eigen::Matrix4d::Zero();
  p(0, 0) = 2.0 * v.fx_px / v.width_px;
  p(0, 2) = (2.0 * v.cx_px + 1.0) / v.width_px - 1.0;
  p(1, 1) = 2.0 * v.fy_px / v.height_px;
  p(1, 2) = (2.0 * v.cy_px + 1.0) / v.height_px - 1.0;
  if (reversed_z) {
    // Window depth n (f - z) / (z (f - n)): 1 at near, 0 at far. With float depth this keeps
    // ~1e-7 relative precision at every distance.
    p(2, 2) = -n / (f - n);
    p(2, 3) = n * f / (f - n);
  } else {
    p(2, 2) = (f + n) / (f - n);
    p(2, 3) = -2.0 * f * n / (f - n);
  }
  p(3, 2) = 1.0;
  return p;
}

// RGBA -> BGR and the object plane (alpha), and (part, person) pairs -> two planes, 16 pixels
// at a time where OpenCV's universal intrinsics exist (SSE2 on every x86-64), byte for byte the
// same as the tail loop.
void SplitColorAndLabels(const std::uint8_t* rgba, const std::uint8_t* labels, std::size_t count,
                         std::uint8_t* bgr, std::uint8_t* part, std::uint8_t* person,
                         std::uint8_t* object) {
  std::size_t i = 0;
#if CV_SIMD128
  for (; i + 16 <= count; i += 16) {
    cv::v_uint8x16 r, g, b, a, p, q;
    cv::v_load_deinterleave(rgba + 4 * i, r, g, b, a);
    cv::v_store_interleave(bgr + 3 * i, b, g, r);
    cv::v_store(object + i, a);
    cv::v_load_deinterleave(labels + 2 * i, p, q);
    cv::v_store(part + i, p);
    cv::v_store(person + i, q);
  }
#endif
  for (; i < count; ++i) {
    bgr[3 * i] = rgba[4 * i + 2];
    bgr[3 * i + 1] = rgba[4 * i + 1];
    bgr[3 * i + 2] = rgba[4 * i];
    object[i] = rgba[4 * i + 3];
    part[i] = labels[2 * i];
    person[i] = labels[2 * i + 1];
  }
}

// A BGR8 sRGB texture as RGBA8 sRGB levels, level 0 the image itself and each next level half
// the size (GL's rounding down, at least 1) down to 1x1, area-averaged in linear light.
std::vector<cv::Mat> SrgbMipChain(const cv::Mat& bgr) {
  assert(bgr.type() == CV_8UC3);
  std::array<float, 256> to_linear;
  for (int k = 0; k < 256; ++k) to_linear[k] = SrgbToLinear(static_cast<float>(k) / 255.0f);
  std::vector<cv::Mat> levels(1);
  cv::cvtColor(bgr, levels[0], cv::COLOR_BGR2RGBA);
  cv::Mat linear(bgr.rows, bgr.cols, CV_32FC4);
  for (int r = 0; r < bgr.rows; ++r) {
    const std::uint8_t* in = levels[0].ptr<std::uint8_t>(r);
    float* out = linear.ptr<float>(r);
    for (int i = 0; i < 4 * bgr.cols; ++i) out[i] = to_linear[in[i]];
  }
  while (linear.cols > 1 || linear.rows > 1) {
    cv::Mat half;
    cv::resize(linear, half, cv::Size(std::max(1, linear.cols / 2), std::max(1, linear.rows / 2)),
               0, 0, cv::INTER_AREA);
    cv::Mat codes(half.rows, half.cols, CV_8UC4);
    for (int r = 0; r < half.rows; ++r) {
      const float* in = half.ptr<float>(r);
      std::uint8_t* out = codes.ptr<std::uint8_t>(r);
      for (int i = 0; i < 4 * half.cols; ++i) out[i] = LinearToSrgbCode(in[i]);
    }
    levels.push_back(codes);
    linear = half;
  }
  return levels;
}

class GlRenderer final : public Renderer {
 public:
  GlRenderer(const RendererOptions& options, std::unique_ptr<GlContext> context, GlBackend backend)
      : options_(options), context_(std::move(context)), backend_(backend), gl_(context_->gl()) {}

  ~GlRenderer() override {
    // Members holding GL names are destroyed after this body, with this context current
    // (end_of_names_ clears the flag once they are gone).
    if (!context_->MakeCurrent()) t_skip_gl_deletes = true;
  }

  /// Leaves the creating thread without a current context, so the first call on any thread
  /// can take it.
  void ReleaseContext() { context_->Release(); }

  bool Init(std::string* error) {
    GLint major = 0, minor = 0;
    gl_.GetIntegerv(GL_MAJOR_VERSION, &major);
    gl_.GetIntegerv(GL_MINOR_VERSION, &minor);
    if (major * 10 + minor < 33) {
      if (error) *error = "OpenGL 3.3 core is required, got " + std::to_string(major) + "." +
                          std::to_string(minor);
      return false;
    }
    auto str = [&](GLenum e) {
      const GLubyte* s = gl_.GetString(e);
      return s ? std::string(reinterpret_cast<const char*>(s)) : std::string("?");
    };
    description_ = std::string(context_->BackendName()) + "; " + str(GL_VENDOR) + "; " +
                   str(GL_RENDERER) + "; " + str(GL_VERSION);
    // GetProcAddress returns stubs for unknown names, so the version or extension decides.
    bool clip_control = major * 10 + minor >= 45;
    GLint num_ext = 0;
    gl_.GetIntegerv(GL_NUM_EXTENSIONS, &num_ext);
    for (GLint i = 0; i < num_ext && !clip_control; ++i) {
      const GLubyte* e = gl_.GetStringi(GL_EXTENSIONS, static_cast<GLuint>(i));
      if (e && std::strcmp(reinterpret_cast<const char*>(e), "GL_ARB_clip_control") == 0) {
        clip_control = true;
      }
    }
    reversed_z_ = clip_control && gl_.ClipControl != nullptr;
    if (reversed_z_) gl_.ClipControl(GL_LOWER_LEFT, GL_ZERO_TO_ONE);

    const std::string shadows = options_.shadows ? "#define POSEBENCH_SHADOWS\n" : "";
    for (int variant = 0; variant < kInfluenceVariants; ++variant) {
      const std::string influences =
          "#define POSEBENCH_INFLUENCES " + std::to_string(kInfluences[variant]) + "\n";
      const std::string vs_head = influences + shadows + render::kSkinningGlsl;
      for (int textured = 0; textured < 2; ++textured) {
        MainProgram& m = main_[2 * variant + textured];
        const std::string defines = shadows + (textured ? "#define POSEBENCH_TEXTURED\n" : "");
        if (!BuildProgram(vs_head + render::kMainVertexGlsl, defines + render::kMainFragmentGlsl,
                          &m.program, error)) {
          return false;
        }
        const GLuint mp = m.program.get();
        m.bones = gl_.GetUniformLocation(mp, "u_bones");
        m.view_proj = gl_.GetUniformLocation(mp, "u_view_proj");
        m.light_tex = gl_.GetUniformLocation(mp, "u_light_tex");
        m.normal_offset = gl_.GetUniformLocation(mp, "u_normal_offset_m");
        m.ambient = gl_.GetUniformLocation(mp, "u_ambient");
        m.directional = gl_.GetUniformLocation(mp, "u_directional");
        m.dir_to_light = gl_.GetUniformLocation(mp, "u_dir_to_light");
        m.person = gl_.GetUniformLocation(mp, "u_person");
        m.object = gl_.GetUniformLocation(mp, "u_object");
        gl_.UseProgram(mp);
        if (textured) gl_.Uniform1i(gl_.GetUniformLocation(mp, "u_texture"), 0);
        if (options_.shadows) gl_.Uniform1i(gl_.GetUniformLocation(mp, "u_shadow_map"), 1);
      }
      ShadowProgram& sp = shadow_[variant];
      if (!BuildProgram(vs_head + render::kShadowVertexGlsl, shadows + render::kShadowFragmentGlsl,
                        &sp.program, error)) {
        return false;
      }
      sp.bones = gl_.GetUniformLocation(sp.program.get(), "u_bones");
      sp.light_clip = gl_.GetUniformLocation(sp.program.get(), "u_light_clip");
    }

    if (options_.shadows) {
      const int s = options_.shadow_map_size_px;
      if (!MakeShadowTarget(s, &shadow_full_, error)) return false;
      if (ShadowWindowPx() < s && !MakeShadowTarget(ShadowWindowPx(), &shadow_window_, error)) {
        return false;
      }
    }
    // Fixed state, identical for every backend.
    gl_.PixelStorei(GL_PACK_ALIGNMENT, 1);
    gl_.PixelStorei(GL_UNPACK_ALIGNMENT, 1);
    gl_.Enable(GL_DEPTH_TEST);
    gl_.Disable(GL_BLEND);
    gl_.Disable(GL_DITHER);
    gl_.Disable(GL_MULTISAMPLE);
    gl_.Disable(GL_FRAMEBUFFER_SRGB);
    gl_.CullFace(GL_BACK);
    if (gl_.GetError() != GL_NO_ERROR) {
      if (error) *error = "OpenGL reported an error while setting up the renderer";
      return false;
    }
    return true;
  }

  GlBackend backend() const override { return backend_; }
  std::string Description() const override { return description_; }

  MeshId Upload(const Mesh& mesh) override {
    std::string why;
    assert(mesh.IsValid(&why) && "Renderer::Upload needs a valid mesh");
    (void)why;
    [[maybe_unused]] const bool current = context_->MakeCurrent();
    assert(current && "the renderer's context is current on another thread");
    const std::size_t n = mesh.positions.size();
    std::vector<Vertex> vertices(n);
    GpuMesh g;
    g.skinned = mesh.IsSkinned();
    std::vector<bool> used(common::kNumJoints, false);
    int max_influences = 1;
    Eigen::Vector3f lo = mesh.positions[0], hi = mesh.positions[0];
    for (std::size_t i = 0; i < n; ++i) {
      Vertex& v = vertices[i];
      std::memset(&v, 0, sizeof(v));
      for (int k = 0; k < 3; ++k) {
        v.position[k] = mesh.positions[i][k];
        v.normal[k] = mesh.normals[i][k];
        // Linear once here rather than per vertex and pass in the shader.
        v.color[k] = SrgbToLinear(std::clamp(mesh.colors[i][k], 0.0f, 1.0f));
      }
      if (!mesh.uvs.empty()) {
        v.uv[0] = mesh.uvs[i].x();
        v.uv[1] = mesh.uvs[i].y();
      }
      if (g.skinned) {
        // Non-zero weights first (in their order), so the shader reads only those.
        int count = 0;
        for (int k = 0; k < 4; ++k) {
          assert(mesh.skin[i].joint[k] < common::kNumJoints);
          if (mesh.skin[i].weight[k] == 0.0f) continue;
          v.joints[count] = mesh.skin[i].joint[k];
          v.weights[count] = mesh.skin[i].weight[k];
          used[v.joints[count]] = true;
          ++count;
        }
        max_influences = std::max(max_influences, count);
      } else {
        v.weights[0] = 1.0f;
      }
      v.part = mesh.part_ids.empty() ? 0 : mesh.part_ids[i];
      lo = lo.cwiseMin(mesh.positions[i]);
      hi = hi.cwiseMax(mesh.positions[i]);
    }
    g.variant = 0;
    while (kInfluences[g.variant] < max_influences) ++g.variant;
    g.center = 0.5f * (lo + hi);
    for (const auto& p : mesh.positions) g.radius = std::max(g.radius, (p - g.center).norm());
    g.radius *= 1.0001f;
    for (int j = 0; j < common::kNumJoints; ++j) {
      if (used[j]) g.joints.push_back(j);
    }

    g.vao = MakeVertexArray(gl_);
    gl_.BindVertexArray(g.vao.get());
    g.vbo = MakeBuffer(gl_);
    gl_.BindBuffer(GL_ARRAY_BUFFER, g.vbo.get());
    gl_.BufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(n * sizeof(Vertex)), vertices.data(),
                   GL_STATIC_DRAW);
    g.ebo = MakeBuffer(gl_);
    gl_.BindBuffer(GL_ELEMENT_ARRAY_BUFFER, g.ebo.get());
    gl_.BufferData(GL_ELEMENT_ARRAY_BUFFER,
                   static_cast<GLsizeiptr>(mesh.indices.size() * sizeof(std::uint32_t)),
                   mesh.indices.data(), GL_STATIC_DRAW);
    g.index_count = static_cast<GLsizei>(mesh.indices.size());
    auto attrib = [&](int loc, int count, std::size_t offset) {
      gl_.EnableVertexAttribArray(loc);
      gl_.VertexAttribPointer(loc, count, GL_FLOAT, GL_FALSE, sizeof(Vertex),
                              reinterpret_cast<const void*>(offset));
    };
    attrib(render::kAttribPosition, 3, offsetof(Vertex, position));
    attrib(render::kAttribNormal, 3, offsetof(Vertex, normal));
    attrib(render::kAttribColor, 3, offsetof(Vertex, color));
    attrib(render::kAttribUv, 2, offsetof(Vertex, uv));
    attrib(render::kAttribWeights, 4, offsetof(Vertex, weights));
    gl_.EnableVertexAttribArray(render::kAttribJoints);
    gl_.VertexAttribIPointer(render::kAttribJoints, 4, GL_UNSIGNED_BYTE, sizeof(Vertex),
                             reinterpret_cast<const void*>(offsetof(Vertex, joints)));
    gl_.EnableVertexAttribArray(render::kAttribPart);
    gl_.VertexAttribIPointer(render::kAttribPart, 1, GL_UNSIGNED_BYTE, sizeof(Vertex),
                             reinterpret_cast<const void*>(offsetof(Vertex, part)));
    gl_.BindVertexArray(0);

    if (!mesh.texture.empty() && !mesh.uvs.empty()) {
      // sRGB codes in a UNORM texture (decoded in the shader, see kMainFragmentGlsl), with a
      // mip chain averaged in linear light here, as GL would for an sRGB texture.
      const std::vector<cv::Mat> levels = SrgbMipChain(mesh.texture);
      g.texture = render_texture(GL_RGBA8, levels[0].cols, levels[0].rows, GL_RGBA,
                                 GL_UNSIGNED_BYTE, levels[0].data);
      for (std::size_t l = 1; l < levels.size(); ++l) {
        gl_.TexImage2D(GL_TEXTURE_2D, static_cast<GLint>(l), GL_RGBA8, levels[l].cols,
                       levels[l].rows, 0, GL_RGBA, GL_UNSIGNED_BYTE, levels[l].data);
      }
      gl_.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, static_cast<GLint>(levels.size() - 1));
      gl_.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_NEAREST);
      gl_.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
      gl_.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
      gl_.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT);
    }
    meshes_.push_back(std::move(g));
    return static_cast<MeshId>(meshes_.size() - 1);
  }

  void Render(const std::vector<DrawItem>& items, const Lighting& lighting,
              const common::CameraModel& camera, const Eigen::Isometry3d& T_world_camera,
              RenderedFrame* out) override {
    assert(out != nullptr);
    assert(common::IsValid(camera, nullptr));
    if (!context_->MakeCurrent()) {
      assert(false && "the renderer's context is current on another thread");
      BlankFrame(common::Width(camera), common::Height(camera), out);
      return;
    }
    const CameraLut& lut = GetLut(camera);
    ComputeItemBounds(items);

    Eigen::Matrix4d light_clip = Eigen::Matrix4d::Identity();
    Eigen::Matrix4d light_tex = Eigen::Matrix4d::Identity();
    Eigen::Vector3f to_light = lighting.direction_to_light_world;
    to_light = to_light.norm() > 0 ? to_light.normalized() : Eigen::Vector3f(0, 1, 0);
    GLuint shadow_texture = 0;
    if (options_.shadows) {
      LightMatrices(lighting, to_light.cast<double>(), &light_clip, &light_tex);
      shadow_texture = ShadowPass(items, light_clip, &light_tex);
    }

    EnsureTarget(lut.atlas_width_px, lut.atlas_height_px);
    gl_.BindFramebuffer(GL_FRAMEBUFFER, target_.fbo.get());
    gl_.Disable(GL_SCISSOR_TEST);
    gl_.Viewport(0, 0, lut.atlas_width_px, lut.atlas_height_px);
    const float black[4] = {0, 0, 0, 0};  // alpha: object id 0
    const GLuint zero_labels[4] = {0, 0, 0, 0};
    const float clear_depth = reversed_z_ ? 0.0f : 1.0f;
    gl_.DepthMask(GL_TRUE);
    gl_.Enable(GL_FRAMEBUFFER_SRGB);
    gl_.ClearBufferfv(GL_COLOR, 0, black);
    gl_.ClearBufferuiv(GL_COLOR, 1, zero_labels);
    gl_.ClearBufferfv(GL_DEPTH, 0, &clear_depth);
    gl_.DepthFunc(reversed_z_ ? GL_GREATER : GL_LESS);
    gl_.Enable(GL_CULL_FACE);
    // The view projection maps image rows top-down onto GL rows bottom-up, a mirror: outside
    // faces, counter-clockwise in the image, are clockwise in GL window coordinates.
    gl_.FrontFace(GL_CW);
    gl_.Enable(GL_SCISSOR_TEST);

    const float normal_offset =
        options_.shadows ? 1.5f * 2.0f * lighting.shadow_radius_m / options_.shadow_map_size_px
                         : 0.0f;
    const Eigen::Matrix4f light_tex_f = light_tex.cast<float>();
    for (MainProgram& m : main_) {
      gl_.UseProgram(m.program.get());
      gl_.Uniform1f(m.normal_offset, normal_offset);
      gl_.UniformMatrix4fv(m.light_tex, 1, GL_FALSE, light_tex_f.data());
      gl_.Uniform3fv(m.ambient, 1, lighting.ambient_rgb.data());
      gl_.Uniform3fv(m.directional, 1, lighting.directional_rgb.data());
      gl_.Uniform3fv(m.dir_to_light, 1, to_light.data());
    }
    if (options_.shadows) {
      gl_.ActiveTexture(GL_TEXTURE1);
      gl_.BindTexture(GL_TEXTURE_2D, shadow_texture);
    }
    gl_.ActiveTexture(GL_TEXTURE0);

    const Eigen::Isometry3d T_camera_world = T_world_camera.inverse();
    for (const PinholeView& view : lut.views) {
      gl_.Viewport(view.atlas_x_px, 0, view.width_px, view.height_px);
      gl_.Scissor(view.atlas_x_px, 0, view.width_px, view.height_px);
      Eigen::Isometry3d T_view_world = Eigen::Isometry3d::Identity();
      T_view_world.linear() = view.R_camera_view.transpose();
      T_view_world = T_view_world * T_camera_world;
      const Eigen::Matrix4f view_proj =
          (ProjectionFromK(view, options_.near_m, options_.far_m, reversed_z_) *
           T_view_world.matrix())
              .cast<float>();
      for (MainProgram& m : main_) {
        gl_.UseProgram(m.program.get());
        gl_.UniformMatrix4fv(m.view_proj, 1, GL_FALSE, view_proj.data());
      }
      int current = kNumMainPrograms - 1;  // in use after the loop above
      for (std::size_t i = 0; i < items.size(); ++i) {
        if (!SphereInView(view, T_view_world, bounds_[i])) continue;
        const DrawItem& item = items[i];
        const GpuMesh& mesh = meshes_[item.mesh];
        const int textured = mesh.texture.get() != 0 ? 1 : 0;
        const int program = 2 * mesh.variant + textured;
        if (program != current) {
          gl_.UseProgram(main_[program].program.get());
          current = program;
        }
        SetBones(item, mesh, main_[program].bones);
        gl_.Uniform1ui(main_[program].person, item.person_id);
        gl_.Uniform1ui(main_[program].object, item.object_id);
        if (textured) gl_.BindTexture(GL_TEXTURE_2D, mesh.texture.get());
        gl_.BindVertexArray(mesh.vao.get());
        gl_.DrawElements(GL_TRIANGLES, mesh.index_count, GL_UNSIGNED_INT, nullptr);
      }
    }
    gl_.BindVertexArray(0);
    // Off before reading: the bytes wanted are the stored sRGB codes, not a decoded copy.
    gl_.Disable(GL_FRAMEBUFFER_SRGB);
    ReadBack(lut, out);
  }

 private:
  struct Sphere {
    Eigen::Vector3d center;
    double radius;
  };

  bool BuildProgram(const std::string& vs, const std::string& fs, GlName* program,
                    std::string* error) {
    auto compile = [&](GLenum type, const std::string& body, GLuint* shader) {
      const std::string src = "#version 330 core\n" + body;
      const char* p = src.c_str();
      *shader = gl_.CreateShader(type);
      gl_.ShaderSource(*shader, 1, &p, nullptr);
      gl_.CompileShader(*shader);
      GLint ok = 0;
      gl_.GetShaderiv(*shader, GL_COMPILE_STATUS, &ok);
      if (!ok) {
        char log[2048] = {};
        gl_.GetShaderInfoLog(*shader, sizeof(log) - 1, nullptr, log);
        if (error) *error = std::string("shader compilation failed: ") + log;
        gl_.DeleteShader(*shader);
        return false;
      }
      return true;
    };
    GLuint v = 0, f = 0;
    if (!compile(GL_VERTEX_SHADER, vs, &v)) return false;
    if (!compile(GL_FRAGMENT_SHADER, fs, &f)) {
      gl_.DeleteShader(v);
      return false;
    }
    const GLuint p = gl_.CreateProgram();
    *program = GlName(&gl_, p, [](const GlApi& g, GLuint i) { g.DeleteProgram(i); });
    gl_.AttachShader(p, v);
    gl_.AttachShader(p, f);
    gl_.LinkProgram(p);
    gl_.DeleteShader(v);
    gl_.DeleteShader(f);
    GLint ok = 0;
    gl_.GetProgramiv(p, GL_LINK_STATUS, &ok);
    if (!ok) {
      char log[2048] = {};
      gl_.GetProgramInfoLog(p, sizeof(log) - 1, nullptr, log);
      if (error) *error = std::string("shader link failed: ") + log;
      return false;
    }
    return true;
  }

  GlName render_texture(GLenum internal, int w, int h, GLenum format, GLenum type,
                        const void* data = nullptr) {
    GlName t = MakeTexture(gl_);
    gl_.BindTexture(GL_TEXTURE_2D, t.get());
    gl_.TexImage2D(GL_TEXTURE_2D, 0, static_cast<GLint>(internal), w, h, 0, format, type, data);
    return t;
  }

  const CameraLut& GetLut(const common::CameraModel& camera) {
    std::vector<double>& key = key_scratch_;
    CameraKey(camera, options_.cube_face_px, &key);
    for (const LutCacheEntry& e : lut_cache_) {
      if (e.key == key) return *e.lut;
    }
    // A handful of cameras per renderer is the use (one per sensor); evict the oldest beyond.
    if (lut_cache_.size() >= 8) lut_cache_.erase(lut_cache_.begin());
    lut_cache_.push_back(
        {key, std::make_unique<CameraLut>(render::BuildCameraLut(camera, options_.cube_face_px))});
    return *lut_cache_.back().lut;
  }

  void ComputeItemBounds(const std::vector<DrawItem>& items) {
    bounds_.resize(items.size());
    shadow_bounds_.resize(items.size());
    for (std::size_t i = 0; i < items.size(); ++i) {
      const DrawItem& item = items[i];
      assert(ValidMesh(item) && "DrawItem::mesh is not an id this renderer returned");
      assert((item.shadow_mesh < 0 || ValidId(item.shadow_mesh)) &&
             "DrawItem::shadow_mesh is not an id this renderer returned");
      if (!ValidMesh(item)) {  // release builds: draw nothing for it (an empty sphere)
        bounds_[i] = shadow_bounds_[i] = {Eigen::Vector3d::Zero(), -1.0};
        continue;
      }
      bounds_[i] = MeshBounds(item, meshes_[item.mesh]);
      if (item.shadow_mesh < 0) {
        shadow_bounds_[i] = bounds_[i];
      } else if (!ValidId(item.shadow_mesh)) {
        shadow_bounds_[i] = {Eigen::Vector3d::Zero(), -1.0};  // release builds: no shadow
      } else {
        const GpuMesh& proxy = meshes_[item.shadow_mesh];
        assert((item.skinning == nullptr || proxy.skinned == meshes_[item.mesh].skinned) &&
               "a skinned item's shadow_mesh must be skinned too (and a rigid item's rigid)");
        shadow_bounds_[i] = MeshBounds(item, proxy);
      }
    }
  }

  // The world-space bounding sphere of mesh m placed as item places its mesh.
  static Sphere MeshBounds(const DrawItem& item, const GpuMesh& m) {
    const Eigen::Vector3d c = m.center.cast<double>();
    if (item.skinning == nullptr || !m.skinned) {
      return {item.T_world_mesh.cast<double>() * c, m.radius};
    }
    // World points are convex blends of rigid images M_j v, each within radius of M_j c.
    Eigen::Vector3d mean = Eigen::Vector3d::Zero();
    for (int j : m.joints) {
      const Eigen::Matrix4d mj = (*item.skinning)[j].cast<double>();
      mean += mj.topLeftCorner<3, 3>() * c + mj.topRightCorner<3, 1>();
    }
    mean /= std::max<std::size_t>(1, m.joints.size());
    double spread = 0;
    for (int j : m.joints) {
      const Eigen::Matrix4d mj = (*item.skinning)[j].cast<double>();
      spread = std::max(spread,
                        (mj.topLeftCorner<3, 3>() * c + mj.topRightCorner<3, 1>() - mean).norm());
    }
    return {mean, m.radius + spread};
  }

  bool ValidId(MeshId id) const { return id >= 0 && id < static_cast<int>(meshes_.size()); }
  // The mesh the shadow pass draws for item (valid once shadow_bounds_ is non-empty for it).
  static MeshId ShadowMeshId(const DrawItem& item) {
    return item.shadow_mesh >= 0 ? item.shadow_mesh : item.mesh;
  }

  bool ValidMesh(const DrawItem& item) const {
    return item.mesh >= 0 && item.mesh < static_cast<int>(meshes_.size());
  }

  bool SphereInView(const PinholeView& v, const Eigen::Isometry3d& T_view_world,
                    const Sphere& s) const {
    if (s.radius < 0) return false;
    const Eigen::Vector3d p = T_view_world * s.center;
    const double r = s.radius * 1.001 + 1e-4;
    if (p.z() < options_.near_m - r || p.z() > options_.far_m + r) return false;
    const double ax0 = (-0.5 - v.cx_px) / v.fx_px, ax1 = (v.width_px - 0.5 - v.cx_px) / v.fx_px;
    const double ay0 = (-0.5 - v.cy_px) / v.fy_px, ay1 = (v.height_px - 0.5 - v.cy_px) / v.fy_px;
    if ((p.x() - ax0 * p.z()) < -r * std::sqrt(1 + ax0 * ax0)) return false;
    if ((ax1 * p.z() - p.x()) < -r * std::sqrt(1 + ax1 * ax1)) return false;
    if ((p.y() - ay0 * p.z()) < -r * std::sqrt(1 + ay0 * ay0)) return false;
    if ((ay1 * p.z() - p.y()) < -r * std::sqrt(1 + ay1 * ay1)) return false;
    return true;
  }

  // Uploads the top three rows of each joint's matrix (see kSkinningGlsl).
  void SetBones(const DrawItem& item, const GpuMesh& mesh, GLint u_bones) {
    auto rows = [&](const Eigen::Matrix4f& m, int j) {
      float* r = bone_rows_.data() + 12 * j;
      for (int i = 0; i < 3; ++i) {
        for (int c = 0; c < 4; ++c) r[4 * i + c] = m(i, c);
      }
    };
    if (item.skinning != nullptr && mesh.skinned) {
      for (int j : mesh.joints) rows((*item.skinning)[j], j);
      gl_.Uniform4fv(u_bones, 3 * common::kNumJoints, bone_rows_.data());
      return;
    }
    const Eigen::Matrix4f m = item.T_world_mesh.matrix();
    if (!mesh.skinned) {  // every vertex is on joint 0
      rows(m, 0);
      gl_.Uniform4fv(u_bones, 3, bone_rows_.data());
      return;
    }
    // A skinned mesh drawn rigidly: every joint moves with T_world_mesh.
    for (int j : mesh.joints) rows(m, j);
    gl_.Uniform4fv(u_bones, 3 * common::kNumJoints, bone_rows_.data());
  }

  void LightMatrices(const Lighting& lighting, const Eigen::Vector3d& L,
                     Eigen::Matrix4d* clip, Eigen::Matrix4d* tex) const {
    const Eigen::Vector3d helper =
        std::abs(L.y()) < 0.99 ? Eigen::Vector3d(0, 1, 0) : Eigen::Vector3d(1, 0, 0);
    const Eigen::Vector3d x = helper.cross(L).normalized();
    const Eigen::Vector3d y = L.cross(x);
    const Eigen::Vector3d c = lighting.shadow_center_world.cast<double>();
    const double r = std::max(1e-3, static_cast<double>(lighting.shadow_radius_m));
    // Depth covers twice the radius along the light so tall occluders above the region count.
    const double rd = 2.0 * r;
    Eigen::Matrix4d light = Eigen::Matrix4d::Identity();  // world -> (x/r, y/r, depth in [0,1])
    light.block<1, 3>(0, 0) = x.transpose() / r;
    light(0, 3) = -x.dot(c) / r;
    light.block<1, 3>(1, 0) = y.transpose() / r;
    light(1, 3) = -y.dot(c) / r;
    light.block<1, 3>(2, 0) = -L.transpose() / (2 * rd);
    light(2, 3) = 0.5 + L.dot(c) / (2 * rd);
    *clip = light;
    if (!reversed_z_) {  // GL's default clip depth is [-1, 1]
      clip->row(2) = 2.0 * light.row(2) - Eigen::RowVector4d(0, 0, 0, 1);
    }
    Eigen::Matrix4d to_tex = Eigen::Matrix4d::Identity();
    to_tex(0, 0) = to_tex(1, 1) = 0.5;
    to_tex(0, 3) = to_tex(1, 3) = 0.5;
    // A 5 mm constant bias on top of the normal offset.
    to_tex(2, 3) = -0.005 / (2 * rd);
    *tex = to_tex * light;
  }

  // A texel rectangle [x0, x1) x [y0, y1) of a shadow target; empty when x1 <= x0.
  struct TexelRect {
    int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
    bool empty() const { return x1 <= x0 || y1 <= y0; }
  };
  struct ShadowTarget {
    GlName texture, fbo;
    int size = 0;
    // Where casters were last drawn; every other texel holds the clear depth 1 (ShadowPass).
    TexelRect drawn;
  };
  static constexpr int kShadowWindowPx = 256;
  // The small depth texture that the casters are drawn into when they fit (see ShadowPass).
  int ShadowWindowPx() const {
    return std::min(options_.shadow_map_size_px, kShadowWindowPx);
  }

  bool MakeShadowTarget(int size, ShadowTarget* t, std::string* error) {
    t->size = size;
    t->texture = render_texture(GL_DEPTH_COMPONENT32F, size, size, GL_DEPTH_COMPONENT, GL_FLOAT);
    gl_.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    gl_.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    gl_.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_BORDER);
    gl_.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_BORDER);
    const float border[4] = {1, 1, 1, 1};  // outside the map: lit
    gl_.TexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, border);
    gl_.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_MODE, GL_COMPARE_REF_TO_TEXTURE);
    gl_.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_FUNC, GL_LEQUAL);
    t->fbo = MakeFramebuffer(gl_);
    gl_.BindFramebuffer(GL_FRAMEBUFFER, t->fbo.get());
    gl_.FramebufferTexture2D(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_TEXTURE_2D,
                             t->texture.get(), 0);
    gl_.DrawBuffer(GL_NONE);
    gl_.ReadBuffer(GL_NONE);
    if (gl_.CheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) {
      if (error) *error = "the shadow-map framebuffer is incomplete";
      return false;
    }
    gl_.Disable(GL_SCISSOR_TEST);
    gl_.DepthMask(GL_TRUE);
    const float one = 1.0f;
    gl_.ClearBufferfv(GL_DEPTH, 0, &one);  // the invariant ShadowTarget::drawn relies on
    t->drawn = TexelRect{};
    return true;
  }

  // Clears rect of target t, scissored, leaving the scissor test on and t's framebuffer bound.
  void ClearShadowRect(const ShadowTarget& t, const TexelRect& rect) {
    gl_.BindFramebuffer(GL_FRAMEBUFFER, t.fbo.get());
    gl_.Viewport(0, 0, t.size, t.size);
    gl_.Enable(GL_SCISSOR_TEST);
    gl_.Scissor(rect.x0, rect.y0, rect.x1 - rect.x0, rect.y1 - rect.y0);
    gl_.DepthMask(GL_TRUE);
    const float one = 1.0f;
    gl_.ClearBufferfv(GL_DEPTH, 0, &one);
  }

  // Draws the casters into the part of the shadow map they cover and returns the texture to
  // sample. The projection stays the whole region's, so texels keep fixed world positions; the
  // scissor only saves clearing and rasterising the rest (a person covers a few percent of a
  // 12 m region, and a full 1024^2 pass cost more than the frame).
  //
  // The texel grid is the whole region's (shadow_map_size_px texels across), fixed in the world.
  // When the casters' part fits in kShadowWindowPx texels it is drawn into a small texture of
  // that size whose texel (0, 0) is the grid's texel (x0, y0): the same texels at the same world
  // positions, but llvmpipe's depth pass costs more on a larger render target (1024^2 measured
  // ~0.2-0.5 ms more per frame than 256^2 for the same triangles on the 2-core bench machine).
  // *light_tex is moved onto the texture used.
  //
  // Invariant: every texel of a target outside its `drawn` rectangle holds the clear depth 1,
  // so the main pass samples without a bounds test (which llvmpipe would evaluate on every
  // fragment): each pass clears the union of the last and the new rectangle, then draws.
  GLuint ShadowPass(const std::vector<DrawItem>& items, const Eigen::Matrix4d& light_clip,
                    Eigen::Matrix4d* light_tex) {
    const int s = options_.shadow_map_size_px;
    int x0 = s, y0 = s, x1 = 0, y1 = 0;
    const double sx = light_clip.block<1, 3>(0, 0).norm(), sy = light_clip.block<1, 3>(1, 0).norm();
    for (std::size_t i = 0; i < items.size(); ++i) {
      const Sphere& b = shadow_bounds_[i];
      if (!items[i].casts_shadow || b.radius < 0) continue;
      const Eigen::Vector4d q = light_clip * b.center.homogeneous();
      const double rx = b.radius * sx, ry = b.radius * sy;
      // NDC -> texels, widened by two texels for rounding.
      x0 = std::min(x0, static_cast<int>(std::floor((q.x() - rx + 1.0) * 0.5 * s)) - 2);
      x1 = std::max(x1, static_cast<int>(std::ceil((q.x() + rx + 1.0) * 0.5 * s)) + 2);
      y0 = std::min(y0, static_cast<int>(std::floor((q.y() - ry + 1.0) * 0.5 * s)) - 2);
      y1 = std::max(y1, static_cast<int>(std::ceil((q.y() + ry + 1.0) * 0.5 * s)) + 2);
    }
    x0 = std::max(x0, 0);
    y0 = std::max(y0, 0);
    x1 = std::min(x1, s);
    y1 = std::min(y1, s);
    if (x1 - x0 < 3 || y1 - y0 < 3) {
      // Nothing casts: the full map, cleared where it was drawn, is lit everywhere.
      if (!shadow_full_.drawn.empty()) ClearShadowRect(shadow_full_, shadow_full_.drawn);
      shadow_full_.drawn = TexelRect{};
      return shadow_full_.texture.get();
    }
    const int w = ShadowWindowPx();
    const bool windowed = w < s && x1 - x0 <= w && y1 - y0 <= w;
    ShadowTarget& target = windowed ? shadow_window_ : shadow_full_;
    const int size = target.size;
    const int ox = windowed ? x0 : 0, oy = windowed ? y0 : 0;  // grid texel of target texel 0
    // Grid NDC -> target NDC and grid texture coordinates -> target texture coordinates.
    Eigen::Matrix4d to_clip = Eigen::Matrix4d::Identity(), to_tex = Eigen::Matrix4d::Identity();
    const double k = static_cast<double>(s) / size;
    to_clip(0, 0) = to_clip(1, 1) = k;
    to_clip(0, 3) = (s - 2.0 * ox) / size - 1.0;
    to_clip(1, 3) = (s - 2.0 * oy) / size - 1.0;
    to_tex(0, 0) = to_tex(1, 1) = k;
    to_tex(0, 3) = -static_cast<double>(ox) / size;
    to_tex(1, 3) = -static_cast<double>(oy) / size;
    *light_tex = to_tex * *light_tex;
    const TexelRect rect{x0 - ox, y0 - oy, x1 - ox, y1 - oy};
    TexelRect clear = rect;
    if (!target.drawn.empty()) {
      clear.x0 = std::min(clear.x0, target.drawn.x0);
      clear.y0 = std::min(clear.y0, target.drawn.y0);
      clear.x1 = std::max(clear.x1, target.drawn.x1);
      clear.y1 = std::max(clear.y1, target.drawn.y1);
    }
    ClearShadowRect(target, clear);
    gl_.Scissor(rect.x0, rect.y0, rect.x1 - rect.x0, rect.y1 - rect.y0);
    target.drawn = rect;
    gl_.DepthFunc(GL_LESS);
    // Closed casters only need their light-facing side; culling the rest halves the triangles
    // llvmpipe sets up. The light's projection is not mirrored, hence counter-clockwise.
    gl_.Enable(GL_CULL_FACE);
    gl_.FrontFace(GL_CCW);
    const Eigen::Matrix4f m = (to_clip * light_clip).cast<float>();
    for (ShadowProgram& sp : shadow_) {
      gl_.UseProgram(sp.program.get());
      gl_.UniformMatrix4fv(sp.light_clip, 1, GL_FALSE, m.data());
    }
    int current = kInfluenceVariants - 1;
    for (std::size_t i = 0; i < items.size(); ++i) {
      const DrawItem& item = items[i];
      if (!item.casts_shadow || shadow_bounds_[i].radius < 0) continue;
      const GpuMesh& mesh = meshes_[ShadowMeshId(item)];
      if (mesh.variant != current) {
        gl_.UseProgram(shadow_[mesh.variant].program.get());
        current = mesh.variant;
      }
      SetBones(item, mesh, shadow_[mesh.variant].bones);
      gl_.BindVertexArray(mesh.vao.get());
      gl_.DrawElements(GL_TRIANGLES, mesh.index_count, GL_UNSIGNED_INT, nullptr);
    }
    gl_.BindVertexArray(0);
    return target.texture.get();
  }

  void EnsureTarget(int w, int h) {
    if (target_.width == w && target_.height == h) return;
    RenderTarget t;
    t.width = w;
    t.height = h;
    t.fbo = MakeFramebuffer(gl_);
    gl_.BindFramebuffer(GL_FRAMEBUFFER, t.fbo.get());
    auto rb = [&](GLenum format, GLenum attachment) {
      GlName r = MakeRenderbuffer(gl_);
      gl_.BindRenderbuffer(GL_RENDERBUFFER, r.get());
      gl_.RenderbufferStorage(GL_RENDERBUFFER, format, w, h);
      gl_.FramebufferRenderbuffer(GL_FRAMEBUFFER, attachment, GL_RENDERBUFFER, r.get());
      return r;
    };
    t.color = rb(GL_SRGB8_ALPHA8, GL_COLOR_ATTACHMENT0);
    t.labels = rb(GL_RG8UI, GL_COLOR_ATTACHMENT1);
    t.depth = rb(GL_DEPTH_COMPONENT32F, GL_DEPTH_ATTACHMENT);
    const GLenum buffers[2] = {GL_COLOR_ATTACHMENT0, GL_COLOR_ATTACHMENT1};
    gl_.DrawBuffers(2, buffers);
    [[maybe_unused]] const GLenum status = gl_.CheckFramebufferStatus(GL_FRAMEBUFFER);
    assert(status == GL_FRAMEBUFFER_COMPLETE);
    target_ = std::move(t);
  }

  static void BlankFrame(int w, int h, RenderedFrame* out) {
    out->bgr.create(h, w, CV_8UC3);
    out->bgr.setTo(0);
    out->depth_m.create(h, w, CV_32F);
    out->depth_m.setTo(0);
    out->part_id.create(h, w, CV_8U);
    out->part_id.setTo(0);
    out->person_id.create(h, w, CV_8U);
    out->person_id.setTo(0);
    out->object_id.create(h, w, CV_8U);
    out->object_id.setTo(0);
  }

  void ReadBack(const CameraLut& lut, RenderedFrame* out) {
    const int w = lut.width_px, h = lut.height_px;
    const int aw = lut.atlas_width_px, ah = lut.atlas_height_px;
    out->bgr.create(h, w, CV_8UC3);
    out->depth_m.create(h, w, CV_32F);
    out->part_id.create(h, w, CV_8U);
    out->person_id.create(h, w, CV_8U);
    out->object_id.create(h, w, CV_8U);
    rgba_.create(ah, aw, CV_8UC4);
    labels_.create(ah, aw, CV_8UC2);
    const bool direct = lut.direct;
    if (!direct) depth_raw_.create(ah, aw, CV_32F);
    cv::Mat& depth = direct ? out->depth_m : depth_raw_;
    assert(rgba_.isContinuous() && labels_.isContinuous() && depth.isContinuous());

    gl_.ReadBuffer(GL_COLOR_ATTACHMENT0);
    gl_.ReadPixels(0, 0, aw, ah, GL_RGBA, GL_UNSIGNED_BYTE, rgba_.data);
    gl_.ReadBuffer(GL_COLOR_ATTACHMENT1);
    gl_.ReadPixels(0, 0, aw, ah, GL_RG_INTEGER, GL_UNSIGNED_BYTE, labels_.data);
    gl_.ReadPixels(0, 0, aw, ah, GL_DEPTH_COMPONENT, GL_FLOAT, depth.data);

    const float n = static_cast<float>(options_.near_m), f = static_cast<float>(options_.far_m);
    const float nf = n * f, fmn = f - n;
    const bool rev = reversed_z_;
    auto linear = [=](float d) -> float {
      if (rev) return d <= 0.0f ? 0.0f : nf / (d * fmn + n);
      return d >= 1.0f ? 0.0f : nf / (f - d * fmn);
    };
    if (direct) {
      // Hand-written rather than cv::cvtColor / cv::split: those fan out to OpenCV's thread
      // pool, which competes with the renderer on the other core.
      const std::size_t count = static_cast<std::size_t>(w) * h;
      SplitColorAndLabels(rgba_.data, labels_.data, count, out->bgr.data, out->part_id.data,
                          out->person_id.data, out->object_id.data);
      float* z = out->depth_m.ptr<float>();
      // The background is exactly the clear value, so an integer mask on the bits replaces a
      // float compare; without it GCC (trapping math) keeps a branch and does not vectorise.
      const std::uint32_t background = rev ? 0u : 0x3f800000u;  // 0.0f or 1.0f
      for (std::size_t i = 0; i < count; ++i) {
        const float d = z[i];
        const float v = rev ? nf / (d * fmn + n) : nf / (f - d * fmn);
        std::uint32_t db, vb;
        std::memcpy(&db, &d, 4);
        std::memcpy(&vb, &v, 4);
        vb &= 0u - static_cast<std::uint32_t>(db != background);
        std::memcpy(&z[i], &vb, 4);
      }
      return;
    }
    const std::int32_t* src = lut.source_index.data();
    const float* scale = lut.depth_scale.data();
    const std::uint8_t* rgba = rgba_.data;
    const std::uint8_t* lab = labels_.data;
    const float* dr = depth_raw_.ptr<float>();
    std::uint8_t* bgr = out->bgr.data;
    std::uint8_t* part = out->part_id.data;
    std::uint8_t* person = out->person_id.data;
    std::uint8_t* object = out->object_id.data;
    float* z = out->depth_m.ptr<float>();
    const std::size_t count = static_cast<std::size_t>(w) * h;
    for (std::size_t i = 0; i < count; ++i) {
      const std::int32_t s = src[i];
      if (s < 0) {
        bgr[3 * i] = bgr[3 * i + 1] = bgr[3 * i + 2] = 0;
        part[i] = person[i] = object[i] = 0;
        z[i] = 0.0f;
        continue;
      }
      const std::uint8_t* c = rgba + 4 * static_cast<std::size_t>(s);
      bgr[3 * i] = c[2];
      bgr[3 * i + 1] = c[1];
      bgr[3 * i + 2] = c[0];
      object[i] = c[3];
      part[i] = lab[2 * static_cast<std::size_t>(s)];
      person[i] = lab[2 * static_cast<std::size_t>(s) + 1];
      const float zl = linear(dr[s]);
      // Keep "no hit" at 0 even where the scale is 0 or negative (beyond 90 degrees).
      z[i] = zl == 0.0f ? 0.0f : zl * scale[i];
    }
  }

  struct EndOfNames {
    ~EndOfNames() { t_skip_gl_deletes = false; }
  };

  RendererOptions options_;
  std::unique_ptr<GlContext> context_;  // first: outlives every GL name below
  EndOfNames end_of_names_;             // destroyed after every GL name, before the context
  GlBackend backend_;
  const GlApi& gl_;
  std::string description_;
  bool reversed_z_ = false;
  // The main program without and with a texture (separate programs because llvmpipe would
  // sample under a uniform branch anyway), per influence variant.
  struct MainProgram {
    GlName program;
    GLint bones = -1, view_proj = -1, light_tex = -1, normal_offset = -1, ambient = -1,
          directional = -1, dir_to_light = -1, person = -1, object = -1;
  };
  // Indexed 2 * influence variant + textured.
  static constexpr int kNumMainPrograms = 2 * kInfluenceVariants;
  MainProgram main_[kNumMainPrograms];
  struct ShadowProgram {
    GlName program;
    GLint bones = -1, light_clip = -1;
  };
  ShadowProgram shadow_[kInfluenceVariants];
  // SetBones' upload: three rows of four floats per joint (unused joints stay zero).
  std::array<float, 12 * common::kNumJoints> bone_rows_{};
  ShadowTarget shadow_full_, shadow_window_;
  std::vector<GpuMesh> meshes_;
  RenderTarget target_;
  std::vector<LutCacheEntry> lut_cache_;
  std::vector<double> key_scratch_;
  std::vector<Sphere> bounds_;
  std::vector<Sphere> shadow_bounds_;  // of the mesh each item casts with (ShadowMeshId)
  cv::Mat rgba_, labels_, depth_raw_;
};

std::unique_ptr<Renderer> TryBackend(const RendererOptions& options, GlBackend backend,
                                     std::string* error) {
  std::unique_ptr<GlContext> context = backend == GlBackend::kEgl
                                           ? render::CreateEglContext(error)
                                           : render::CreateOsMesaContext(error);
  if (!context) return nullptr;
  auto renderer = std::make_unique<GlRenderer>(options, std::move(context), backend);
  if (!renderer->Init(error)) return nullptr;
  renderer->ReleaseContext();
  return renderer;
}

}  // namespace

std::unique_ptr<Renderer> Renderer::Create(const RendererOptions& options, std::string* error) {
  std::string why;
  if (!options.IsValid(&why)) {
    if (error) *error = "invalid renderer options: " + why;
    return nullptr;
  }
  GlBackend backend = options.backend;
  if (backend == GlBackend::kAuto) {
    if (const char* env = std::getenv("POSEBENCH_GL"); env != nullptr && *env != '\0') {
      const std::optional<GlBackend> b = GlBackendFromName(env);
      if (!b) {
        if (error) *error = std::string("POSEBENCH_GL=") + env + ": expected egl, osmesa or auto";
        return nullptr;
      }
      backend = *b;
    }
  }
  if (backend != GlBackend::kAuto) {
    std::unique_ptr<Renderer> r = TryBackend(options, backend, &why);
    if (!r && error) *error = std::string(GlBackendName(backend)) + " renderer failed: " + why;
    return r;
  }
  std::string egl_error, osmesa_error;
  if (auto r = TryBackend(options, GlBackend::kEgl, &egl_error)) return r;
  if (auto r = TryBackend(options, GlBackend::kOsMesa, &osmesa_error)) return r;
  if (error) {
    *error = "no OpenGL backend started: EGL: " + egl_error + "; OSMesa: " + osmesa_error;
  }
  return nullptr;
}

}  // namespace posebench::sim
