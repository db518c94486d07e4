#include "sim/mesh.h"

#include <map>

#include <Eigen/Geometry>
#include <utility>

namespace posebench::sim {

bool Mesh::IsValid(std::string* error) const {
  auto fail = [&](const std::string& m) {
    if (error) *error = "mesh '" + name + "': " + m;
    return false;
  };
  const std::size_t n = positions.size();
  if (n == 0) return fail("no vertices");
  if (normals.size() != n) return fail("normals must match positions");
  if (colors.size() != n) return fail("colors must match positions");
  if (!uvs.empty() && uvs.size() != n) return fail("uvs must be empty or match positions");
  if (!part_ids.empty() && part_ids.size() != n) return fail("part_ids must be empty or match positions");
  if (!skin.empty() && skin.size() != n) return fail("skin must be empty or match positions");
  if (indices.size() % 3 != 0) return fail("index count is not a multiple of 3");
  for (auto i : indices) {
    if (i >= n) return fail("index out of range");
  }
  if (!texture.empty() && texture.type() != CV_8UC3) return fail("texture must be BGR8");
  return true;
}

bool IsClosedManifold(const Mesh& mesh, std::string* error) {
  std::map<std::pair<std::uint32_t, std::uint32_t>, int> directed;
  for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
    for (int e = 0; e < 3; ++e) {
      const std::uint32_t a = mesh.indices[t + e], b = mesh.indices[t + (e + 1) % 3];
      if (a == b) {
        if (error) *error = "degenerate triangle " + std::to_string(t / 3);
        return false;
      }
      if (++directed[{a, b}] > 1) {
        if (error) *error = "edge " + std::to_string(a) + "-" + std::to_string(b) + " used twice in one direction";
        return false;
      }
    }
  }
  for (const auto& [e, count] : directed) {
    if (!directed.count({e.second, e.first})) {
      if (error) *error = "boundary edge " + std::to_string(e.first) + "-" + std::to_string(e.second);
      return false;
    }
  }
  return !directed.empty();
}

double SignedVolume(const Mesh& mesh) {
  double v = 0.0;
  for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
    const Eigen::Vector3d a = mesh.positions[mesh.indices[t]].cast<double>();
    const Eigen::Vector3d b = mesh.positions[mesh.indices[t + 1]].cast<double>();
    const Eigen::Vector3d c = mesh.positions[mesh.indices[t + 2]].cast<double>();
    v += a.dot(b.cross(c));
  }
  return v / 6.0;
}

}  // namespace posebench::sim
