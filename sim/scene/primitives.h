// Mesh-building primitives shared by every scene prop: boxes, cylinders, lathe (revolved)
// profiles and textured quads, plus the checks the tests use (bounds, closedness).
//
// Units: metres, in the frame given by each call's transform T_mesh_primitive. Colours are
// sRGB in [0, 1]. Triangles wind counter-clockwise seen from the side the normal points to.
//
// Texture coordinates follow glTF: u to the right, v down, (0, 0) the top-left corner of the
// texture image (row 0 of the cv::Mat). The builders always write one uv per vertex; a prop
// without a texture calls FinishMesh, which clears them, so untextured meshes carry no uvs.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "sim/mesh.h"

namespace posebench::sim {

/// How a face looks: a colour (multiplied with the texture, if any) and the rectangle of the
/// texture that the face's [0, 1]^2 parameter square maps to. Untextured faces of a textured
/// mesh use a rectangle of zero size on a white texel (see WhiteSurface).
struct Surface {
  Eigen::Vector3f color = Eigen::Vector3f(1.0f, 1.0f, 1.0f);
  Eigen::Vector2f uv_min = Eigen::Vector2f(0.0f, 0.0f);  ///< texture coords of the face's top-left
  Eigen::Vector2f uv_max = Eigen::Vector2f(0.0f, 0.0f);  ///< ... and bottom-right
};

/// A plain-coloured surface whose uvs all sit on `white_uv` (a white texel of the mesh's
/// texture), so that the colour shows unchanged on a textured mesh.
Surface WhiteSurface(const Eigen::Vector3f& color, const Eigen::Vector2f& white_uv = {0.0f, 0.0f});

struct Aabb {
  Eigen::Vector3f min = Eigen::Vector3f::Constant(0.0f);
  Eigen::Vector3f max = Eigen::Vector3f::Constant(0.0f);
  Eigen::Vector3f Size() const { return max - min; }
  Eigen::Vector3f Center() const { return 0.5f * (min + max); }
};

/// Axis-aligned bounds of the positions; the mesh must have vertices.
Aabb Bounds(const Mesh& mesh);

/// A planar quad p0 p1 p2 p3, counter-clockwise seen from the front (p0 bottom-left, p1
/// bottom-right, p2 top-right, p3 top-left as seen from the front); the normal is computed.
/// The texture rectangle maps top-left to p3 and bottom-right to p1.
void AddQuad(const Eigen::Vector3f& p0, const Eigen::Vector3f& p1, const Eigen::Vector3f& p2,
             const Eigen::Vector3f& p3, const Surface& surface, Mesh* mesh);

/// Faces of a box, in this order: +X, -X, +Y, -Y, +Z, -Z.
enum BoxFace { kBoxPosX, kBoxNegX, kBoxPosY, kBoxNegY, kBoxPosZ, kBoxNegZ };

/// A box of the given size (x, y, z extents) centred on T's origin, axes along T's. Each face
/// has its own four vertices so that flat shading is crisp. `inward` flips normals and winding
/// (a room seen from inside). Faces whose bit (1u << BoxFace) is set in skip_faces are left
/// out (an open-fronted carcass, a room without floor).
void AddBox(const Eigen::Isometry3f& T_mesh_box, const Eigen::Vector3f& size_m,
            const Surface& surface, Mesh* mesh, bool inward = false, unsigned skip_faces = 0);
/// The same with one surface per face (indexed by BoxFace).
void AddBoxFaces(const Eigen::Isometry3f& T_mesh_box, const Eigen::Vector3f& size_m,
                 const Surface (&surfaces)[6], Mesh* mesh, bool inward = false,
                 unsigned skip_faces = 0);

/// A body of revolution about T's +Y axis. `profile_ry` lists (radius, y) from bottom to top;
/// radius >= 0, and a point of radius 0 closes the surface there (a pole). Normals are smooth
/// along the profile except where a point is repeated, which makes a crease. The surface faces
/// outward for a profile that goes up on the outside (normal = (dy, -dr) rotated about Y).
/// The texture's u runs once around, starting (and seaming) at +Z and turning towards +X; v
/// runs from the top of the profile (uv_min.y) to its bottom (uv_max.y) by arc length.
void AddRevolved(const Eigen::Isometry3f& T_mesh_lathe, const std::vector<Eigen::Vector2f>& profile_ry,
                 int segments, const Surface& surface, Mesh* mesh);

/// A closed cylinder (side and both caps) of the given radius, from T's origin up its +Y.
void AddCylinder(const Eigen::Isometry3f& T_mesh_cylinder, float radius_m, float height_m,
                 int segments, const Surface& surface, Mesh* mesh);

/// Appends src (transformed) to dst; dst keeps its texture (src's uvs are copied as they are,
/// so they must refer to the same texture or to a white texel).
void AppendMesh(const Mesh& src, const Eigen::Isometry3f& T_dst_src, Mesh* dst);

/// Clears the uvs of a mesh without texture, so that untextured props carry none.
void FinishMesh(Mesh* mesh);

/// True when every edge (vertices welded by position within weld_eps_m) is shared by exactly
/// two triangles that traverse it in opposite directions: a closed, consistently oriented
/// surface (several closed pieces are fine). Degenerate triangles (two welded corners) are
/// ignored. On false, *why names an offending edge.
bool IsClosedSurface(const Mesh& mesh, float weld_eps_m = 1e-5f, std::string* why = nullptr);

// SignedVolume lives in sim/mesh.h.

}  // namespace posebench::sim
