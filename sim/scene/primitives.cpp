#include "sim/scene/primitives.h"

#include <array>
#include <cassert>
#include <cmath>
#include <cstdint>
#include <map>
#include <tuple>

namespace posebench::sim {
namespace {

constexpr float kPi = 3.14159265358979323846f;

std::uint32_t AddVertex(const Eigen::Vector3f& p, const Eigen::Vector3f& n,
                        const Eigen::Vector3f& color, const Eigen::Vector2f& uv, Mesh* mesh) {
  const auto index = static_cast<std::uint32_t>(mesh->positions.size());
  mesh->positions.push_back(p);
  mesh->normals.push_back(n);
  mesh->colors.push_back(color);
  mesh->uvs.push_back(uv);
  return index;
}

void AddTriangle(std::uint32_t a, std::uint32_t b, std::uint32_t c, Mesh* mesh) {
  mesh->indices.push_back(a);
  mesh->indices.push_back(b);
  mesh->indices.push_back(c);
}

Eigen::Vector2f UvAt(const Surface& s, float fu, float fv_from_top) {
  return {s.uv_min.x() + (s.uv_max.x() - s.uv_min.x()) * fu,
          s.uv_min.y() + (s.uv_max.y() - s.uv_min.y()) * fv_from_top};
}

}  // namespace

Surface WhiteSurface(const Eigen::Vector3f& color, const Eigen::Vector2f& white_uv) {
  Surface s;
  s.color = color;
  s.uv_min = white_uv;
  s.uv_max = white_uv;
  return s;
}

Aabb Bounds(const Mesh& mesh) {
  assert(!mesh.positions.empty());
  Aabb box;
  box.min = box.max = mesh.positions.front();
  for (const auto& p : mesh.positions) {
    box.min = box.min.cwiseMin(p);
    box.max = box.max.cwiseMax(p);
  }
  return box;
}

void AddQuad(const Eigen::Vector3f& p0, const Eigen::Vector3f& p1, const Eigen::Vector3f& p2,
             const Eigen::Vector3f& p3, const Surface& surface, Mesh* mesh) {
  // Both diagonals' cross products summed: robust for slightly non-planar or thin quads.
  Eigen::Vector3f n = (p1 - p0).cross(p2 - p0) + (p2 - p0).cross(p3 - p0);
  assert(n.norm() > 0.0f);
  n.normalize();
  const auto a = AddVertex(p0, n, surface.color, UvAt(surface, 0.0f, 1.0f), mesh);
  const auto b = AddVertex(p1, n, surface.color, UvAt(surface, 1.0f, 1.0f), mesh);
  const auto c = AddVertex(p2, n, surface.color, UvAt(surface, 1.0f, 0.0f), mesh);
  const auto d = AddVertex(p3, n, surface.color, UvAt(surface, 0.0f, 0.0f), mesh);
  AddTriangle(a, b, c, mesh);
  AddTriangle(a, c, d, mesh);
}

void AddBoxFaces(const Eigen::Isometry3f& T, const Eigen::Vector3f& size_m,
                 const Surface (&surfaces)[6], Mesh* mesh, bool inward, unsigned skip_faces) {
  const Eigen::Vector3f h = 0.5f * size_m;
  auto corner = [&](float sx, float sy, float sz) -> Eigen::Vector3f {
    return T * Eigen::Vector3f(sx * h.x(), sy * h.y(), sz * h.z());
  };
  // Each face as (bottom-left, bottom-right, top-right, top-left) seen from outside; "up" on
  // the side faces is +Y, on the top face -Z, on the bottom face +Z.
  const std::array<std::array<Eigen::Vector3f, 4>, 6> faces = {{
      {corner(1, -1, 1), corner(1, -1, -1), corner(1, 1, -1), corner(1, 1, 1)},      // +X
      {corner(-1, -1, -1), corner(-1, -1, 1), corner(-1, 1, 1), corner(-1, 1, -1)},  // -X
      {corner(-1, 1, 1), corner(1, 1, 1), corner(1, 1, -1), corner(-1, 1, -1)},      // +Y
      {corner(-1, -1, -1), corner(1, -1, -1), corner(1, -1, 1), corner(-1, -1, 1)},  // -Y
      {corner(-1, -1, 1), corner(1, -1, 1), corner(1, 1, 1), corner(-1, 1, 1)},      // +Z
      {corner(1, -1, -1), corner(-1, -1, -1), corner(-1, 1, -1), corner(1, 1, -1)},  // -Z
  }};
  for (int f = 0; f < 6; ++f) {
    if (skip_faces & (1u << f)) continue;
    const auto& q = faces[f];
    if (inward) {
      // Mirror left and right so the face reads the right way round from inside.
      AddQuad(q[1], q[0], q[3], q[2], surfaces[f], mesh);
    } else {
      AddQuad(q[0], q[1], q[2], q[3], surfaces[f], mesh);
    }
  }
}

void AddBox(const Eigen::Isometry3f& T, const Eigen::Vector3f& size_m, const Surface& surface,
            Mesh* mesh, bool inward, unsigned skip_faces) {
  const Surface all[6] = {surface, surface, surface, surface, surface, surface};
  AddBoxFaces(T, size_m, all, mesh, inward, skip_faces);
}

void AddRevolved(const Eigen::Isometry3f& T, const std::vector<Eigen::Vector2f>& profile,
                 int segments, const Surface& surface, Mesh* mesh) {
  assert(profile.size() >= 2 && segments >= 3);
  const int n = static_cast<int>(profile.size());
  std::vector<Eigen::Vector2f> seg_normal(n - 1, Eigen::Vector2f::Zero());
  std::vector<bool> seg_ok(n - 1, false);
  std::vector<float> arc(n, 0.0f);
  for (int i = 0; i + 1 < n; ++i) {
    const Eigen::Vector2f t = profile[i + 1] - profile[i];
    const float len = t.norm();
    arc[i + 1] = arc[i] + len;
    if (len > 1e-9f) {
      seg_normal[i] = Eigen::Vector2f(t.y(), -t.x()) / len;
      seg_ok[i] = true;
    }
  }
  const float total_arc = arc[n - 1] > 0.0f ? arc[n - 1] : 1.0f;
  const Eigen::Matrix3f R = T.linear();

  std::vector<std::uint32_t> ring_start(n);
  for (int i = 0; i < n; ++i) {
    Eigen::Vector2f nrm = Eigen::Vector2f::Zero();
    if (i > 0 && seg_ok[i - 1]) nrm += seg_normal[i - 1];
    if (i + 1 < n && seg_ok[i]) nrm += seg_normal[i];
    if (nrm.norm() < 1e-9f) nrm = Eigen::Vector2f(1.0f, 0.0f);
    nrm.normalize();
    const float fv = 1.0f - arc[i] / total_arc;
    ring_start[i] = static_cast<std::uint32_t>(mesh->positions.size());
    for (int j = 0; j <= segments; ++j) {
      // j == segments repeats j == 0 with u = 1 so the texture seam is clean.
      const float phi = 2.0f * kPi * static_cast<float>(j % segments) / static_cast<float>(segments);
      const float s = std::sin(phi), c = std::cos(phi);
      const float r = profile[i].x();
      const Eigen::Vector3f p = T * Eigen::Vector3f(r * s, profile[i].y(), r * c);
      const Eigen::Vector3f nn = (R * Eigen::Vector3f(nrm.x() * s, nrm.y(), nrm.x() * c)).normalized();
      AddVertex(p, nn, surface.color, UvAt(surface, static_cast<float>(j) / segments, fv), mesh);
    }
  }
  for (int i = 0; i + 1 < n; ++i) {
    if (!seg_ok[i]) continue;
    const bool lower_pole = profile[i].x() <= 0.0f;
    const bool upper_pole = profile[i + 1].x() <= 0.0f;
    if (lower_pole && upper_pole) continue;
    for (int j = 0; j < segments; ++j) {
      const std::uint32_t a = ring_start[i] + j, b = ring_start[i] + j + 1;
      const std::uint32_t c = ring_start[i + 1] + j + 1, d = ring_start[i + 1] + j;
      if (!lower_pole) AddTriangle(a, b, c, mesh);
      if (!upper_pole) AddTriangle(a, c, d, mesh);
    }
  }
}

void AddCylinder(const Eigen::Isometry3f& T, float radius_m, float height_m, int segments,
                 const Surface& surface, Mesh* mesh) {
  const std::vector<Eigen::Vector2f> profile = {
      {0.0f, 0.0f},      {radius_m, 0.0f},     {radius_m, 0.0f},
      {radius_m, height_m}, {radius_m, height_m}, {0.0f, height_m}};
  AddRevolved(T, profile, segments, surface, mesh);
}

void AppendMesh(const Mesh& src, const Eigen::Isometry3f& T, Mesh* dst) {
  const auto offset = static_cast<std::uint32_t>(dst->positions.size());
  const Eigen::Matrix3f R = T.linear();
  for (std::size_t i = 0; i < src.positions.size(); ++i) {
    dst->positions.push_back(T * src.positions[i]);
    dst->normals.push_back((R * src.normals[i]).normalized());
    dst->colors.push_back(src.colors[i]);
    dst->uvs.push_back(src.uvs.empty() ? Eigen::Vector2f(0.0f, 0.0f) : src.uvs[i]);
  }
  for (auto idx : src.indices) dst->indices.push_back(idx + offset);
}

void FinishMesh(Mesh* mesh) {
  if (mesh->texture.empty()) mesh->uvs.clear();
  mesh->part_ids.clear();
  mesh->skin.clear();
}

bool IsClosedSurface(const Mesh& mesh, float weld_eps_m, std::string* why) {
  using Key = std::tuple<long long, long long, long long>;
  std::map<Key, std::uint32_t> welded;
  std::vector<std::uint32_t> id(mesh.positions.size());
  for (std::size_t i = 0; i < mesh.positions.size(); ++i) {
    const auto& p = mesh.positions[i];
    const Key k{std::llround(p.x() / weld_eps_m), std::llround(p.y() / weld_eps_m),
                std::llround(p.z() / weld_eps_m)};
    auto it = welded.emplace(k, static_cast<std::uint32_t>(welded.size())).first;
    id[i] = it->second;
  }
  std::map<std::pair<std::uint32_t, std::uint32_t>, int> directed;
  for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
    const std::uint32_t v[3] = {id[mesh.indices[t]], id[mesh.indices[t + 1]], id[mesh.indices[t + 2]]};
    if (v[0] == v[1] || v[1] == v[2] || v[2] == v[0]) continue;
    for (int e = 0; e < 3; ++e) ++directed[{v[e], v[(e + 1) % 3]}];
  }
  for (const auto& [edge, count] : directed) {
    auto it = directed.find({edge.second, edge.first});
    const int back = it == directed.end() ? 0 : it->second;
    if (back != count) {
      if (why) {
        // Report the first vertex's position so the offending place can be found.
        for (std::size_t i = 0; i < id.size(); ++i) {
          if (id[i] == edge.first) {
            const auto& p = mesh.positions[i];
            *why = "edge at (" + std::to_string(p.x()) + ", " + std::to_string(p.y()) + ", " +
                   std::to_string(p.z()) + ") used " + std::to_string(count) + " times one way, " +
                   std::to_string(back) + " the other";
            break;
          }
        }
      }
      return false;
    }
  }
  return true;
}

}  // namespace posebench::sim
