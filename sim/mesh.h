// Triangle meshes as the renderer, skinning and asset I/O exchange them.
//
// Units: metres, in the mesh's own frame (the avatar's body frame for skinned meshes: x left,
// y up, z forward, zero pose). Colours are sRGB in [0, 1]. Triangles wind counter-clockwise
// seen from outside.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <opencv2/core.hpp>

namespace posebench::sim {

/// Up to four bone influences per vertex; weights sum to one.
struct SkinInfluence {
  std::array<std::uint8_t, 4> joint{};  ///< common::Joint indices
  std::array<float, 4> weight{};
};

struct Mesh {
  std::string name;
  std::vector<Eigen::Vector3f> positions;
  std::vector<Eigen::Vector3f> normals;    ///< unit, one per position
  std::vector<Eigen::Vector3f> colors;     ///< per vertex, multiplied with the texture
  std::vector<Eigen::Vector2f> uvs;        ///< empty, or one per position (texture coords)
  std::vector<std::uint8_t> part_ids;      ///< empty, or per vertex: common::Segment value
  std::vector<SkinInfluence> skin;         ///< empty for rigid meshes
  std::vector<std::uint32_t> indices;      ///< three per triangle
  cv::Mat texture;                         ///< BGR8, or empty (white)

  std::size_t NumTriangles() const { return indices.size() / 3; }
  bool IsSkinned() const { return !skin.empty(); }
  /// Checks sizes and index ranges; names what is wrong.
  bool IsValid(std::string* error) const;
};

/// Edge-manifold check: every undirected edge is used by exactly two triangles, once in each
/// direction (which also proves consistent orientation). Degenerate triangles fail it; on
/// false, *error names the offending edge or triangle.
bool IsClosedManifold(const Mesh& mesh, std::string* error);

/// Signed volume enclosed by the mesh, m^3: the sum over triangles of a . (b x c) / 6, positive
/// for a closed surface wound counter-clockwise seen from outside.
double SignedVolume(const Mesh& mesh);

}  // namespace posebench::sim
