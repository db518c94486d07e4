#include "sim/scene/props.h"

#include <cmath>
#include <optional>

#include <gtest/gtest.h>

#include "sim/scene/primitives.h"

namespace posebench::sim {
namespace {

using Eigen::Vector3f;

void ExpectRigidValid(const Mesh& mesh) {
  std::string err;
  EXPECT_TRUE(mesh.IsValid(&err)) << err;
  EXPECT_TRUE(mesh.part_ids.empty()) << mesh.name;
  EXPECT_TRUE(mesh.skin.empty()) << mesh.name;
  EXPECT_GT(mesh.NumTriangles(), 0u) << mesh.name;
  EXPECT_EQ(mesh.uvs.empty(), mesh.texture.empty()) << mesh.name << ": uvs exactly when textured";
  for (const auto& n : mesh.normals) ASSERT_NEAR(n.norm(), 1.0f, 1e-4f) << mesh.name;
  for (const auto& c : mesh.colors) {
    ASSERT_TRUE((c.array() >= 0.0f).all() && (c.array() <= 1.0f).all()) << mesh.name;
  }
  // Each triangle's winding agrees with its vertex normals (counter-clockwise seen from the
  // side the normals face).
  for (std::size_t t = 0; t < mesh.indices.size(); t += 3) {
    const Vector3f& a = mesh.positions[mesh.indices[t]];
    const Vector3f& b = mesh.positions[mesh.indices[t + 1]];
    const Vector3f& c = mesh.positions[mesh.indices[t + 2]];
    const Vector3f face = (b - a).cross(c - a);
    if (face.norm() < 1e-12f) continue;
    const Vector3f n = mesh.normals[mesh.indices[t]] + mesh.normals[mesh.indices[t + 1]] +
                       mesh.normals[mesh.indices[t + 2]];
    ASSERT_GT(face.dot(n), 0.0f) << mesh.name << " triangle " << t / 3;
  }
}

void ExpectClosed(const Mesh& mesh) {
  std::string why;
  EXPECT_TRUE(IsClosedSurface(mesh, 1e-5f, &why)) << mesh.name << ": " << why;
  EXPECT_GT(SignedVolume(mesh), 0.0) << mesh.name << ": outward normals enclose a positive volume";
}

void ExpectBounds(const Mesh& mesh, const Vector3f& lo, const Vector3f& hi, float tol = 1e-4f) {
  const Aabb box = Bounds(mesh);
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(box.min[i], lo[i], tol) << mesh.name << " axis " << i;
    EXPECT_NEAR(box.max[i], hi[i], tol) << mesh.name << " axis " << i;
  }
}

TEST(Primitives, BoxIsClosedWithCrispFaces) {
  Mesh m;
  AddBox(Eigen::Isometry3f::Identity(), {1, 2, 3}, WhiteSurface({1, 0, 0}), &m);
  FinishMesh(&m);
  ExpectRigidValid(m);
  ExpectClosed(m);
  EXPECT_EQ(m.positions.size(), 24u);  // four per face
  EXPECT_NEAR(SignedVolume(m), 6.0, 1e-5);
  Mesh inward;
  AddBox(Eigen::Isometry3f::Identity(), {1, 2, 3}, WhiteSurface({1, 0, 0}), &inward, true);
  EXPECT_NEAR(SignedVolume(inward), -6.0, 1e-5);
}

TEST(Primitives, CylinderAndRevolvedAreClosed) {
  Mesh m;
  AddCylinder(Eigen::Isometry3f::Identity(), 0.5f, 2.0f, 64, WhiteSurface({1, 1, 1}), &m);
  FinishMesh(&m);
  ExpectRigidValid(m);
  ExpectClosed(m);
  // A 64-gon's area times the height.
  const double expected = 0.5 * 64 * 0.25 * std::sin(2 * M_PI / 64) * 2.0;
  EXPECT_NEAR(SignedVolume(m), expected, 1e-4);
  ExpectBounds(m, {-0.5f, 0, -0.5f}, {0.5f, 2, 0.5f});
}

TEST(Props, FloorIsTexturedPlane) {
  FloorOptions o;
  o.size_x_m = 5.0;  // not a multiple of the 2 m tile period
  o.size_z_m = 3.0;
  const Mesh m = MakeFloor(o);
  ExpectRigidValid(m);
  ExpectBounds(m, {-2.5f, 0, -1.5f}, {2.5f, 0, 1.5f});
  for (const auto& n : m.normals) EXPECT_NEAR(n.y(), 1.0f, 1e-6f);
  EXPECT_EQ(m.texture.type(), CV_8UC3);
  for (const auto& uv : m.uvs) {
    EXPECT_GE(uv.minCoeff(), 0.0f);
    EXPECT_LE(uv.maxCoeff(), 1.0f);
  }
  // Visible but not busy: the texture varies, but stays near the base colour.
  cv::Scalar mean, stddev;
  cv::meanStdDev(m.texture, mean, stddev);
  EXPECT_GT(stddev[0], 3.0);
  EXPECT_LT(stddev[0], 40.0);
  o.pattern = FloorOptions::Pattern::kTiles;
  ExpectRigidValid(MakeFloor(o));
  // Deterministic.
  const Mesh again = MakeFloor(FloorOptions{});
  const Mesh first = MakeFloor(FloorOptions{});
  EXPECT_EQ(cv::norm(again.texture, first.texture, cv::NORM_INF), 0.0);
}

TEST(Props, WallsFaceInward) {
  WallsOptions o;
  const Mesh m = MakeWalls(o);
  ExpectRigidValid(m);
  ExpectBounds(m, {-4, 0, -4}, {4, 3, 4});
  // The wall quads (built first, four vertices each) face the room's centre. (Trim boxes
  // against the walls have hidden back faces in the wall planes, facing out.)
  int inward = 0;
  for (std::size_t i = 0; i < 16; ++i) {
    const Vector3f& p = m.positions[i];
    if (std::fabs(std::fabs(p.x()) - 4.0f) < 1e-5f && std::fabs(m.normals[i].x()) > 0.99f) {
      EXPECT_LT(p.x() * m.normals[i].x(), 0.0f);
      ++inward;
    }
  }
  EXPECT_GE(inward, 8);
  WallsOptions bad;
  bad.height_m = 0.1;
  std::string err;
  EXPECT_FALSE(bad.IsValid(&err));
  EXPECT_NE(err.find("height_m"), std::string::npos) << err;
}

TEST(Props, BackgroundClutterIsSeededAndTextured) {
  BackgroundClutterOptions o;
  const Mesh a = MakeBackgroundClutter(o);
  ExpectRigidValid(a);
  EXPECT_FALSE(a.texture.empty());
  const Aabb box = Bounds(a);
  EXPECT_GE(box.min.x(), -2.0f - 1e-4f);
  EXPECT_LE(box.max.x(), 2.0f + 1e-4f);
  EXPECT_GE(box.min.y(), -1e-4f);
  EXPECT_LE(box.max.y(), 2.5f + 1e-4f);
  EXPECT_GE(box.min.z(), -1e-4f);
  EXPECT_LE(box.max.z(), 0.35f);
  const Mesh b = MakeBackgroundClutter(o);
  EXPECT_EQ(a.positions, b.positions);
  EXPECT_EQ(cv::norm(a.texture, b.texture, cv::NORM_INF), 0.0);
  o.seed = 8;
  const Mesh c = MakeBackgroundClutter(o);
  EXPECT_TRUE(a.positions != c.positions || cv::norm(a.texture, c.texture, cv::NORM_INF) > 0.0);
}

TEST(Props, TableAndChairSizes) {
  const Mesh table = MakeTable();
  ExpectRigidValid(table);
  ExpectClosed(table);
  ExpectBounds(table, {-0.6f, 0, -0.4f}, {0.6f, 0.75f, 0.4f});

  const ChairOptions co;
  const Mesh chair = MakeChair(co);
  ExpectRigidValid(chair);
  ExpectClosed(chair);
  ExpectBounds(chair, {-0.225f, 0, -0.225f}, {0.225f, 0.90f, 0.225f});
  EXPECT_FLOAT_EQ(ChairSeatTop(co).y(), 0.45f);
  // The highest upward face below the back rest is the seat, at the seat height, full width.
  float seat_top = 0, seat_width = 0;
  for (std::size_t i = 0; i < chair.positions.size(); ++i) {
    const Vector3f& p = chair.positions[i];
    if (chair.normals[i].y() > 0.99f && p.y() < 0.5f && p.y() >= seat_top) {
      seat_width = p.y() > seat_top ? std::fabs(p.x()) : std::max(seat_width, std::fabs(p.x()));
      seat_top = p.y();
    }
  }
  EXPECT_NEAR(seat_top, 0.45f, 1e-5f);
  EXPECT_NEAR(seat_width, 0.225f, 1e-5f);
}

TEST(Props, CupboardDoorRotatesAboutHinge) {
  for (bool left : {true, false}) {
    CupboardOptions o;
    o.hinge_on_left = left;
    const ArticulatedProp c = MakeCupboard(o);
    ExpectRigidValid(c.body);
    ExpectRigidValid(c.door);
    ExpectClosed(c.body);
    ExpectBounds(c.body, {-0.4f, 0, -0.225f}, {0.4f, 1.8f, 0.225f});
    // Closed: the door covers the front.
    Mesh closed;
    AppendMesh(c.door, c.T_body_door(0.0f), &closed);
    const Aabb door_box = Bounds(closed);
    EXPECT_NEAR(door_box.min.x(), -0.4f, 1e-4f);
    EXPECT_NEAR(door_box.max.x(), 0.4f, 1e-4f);
    EXPECT_NEAR(door_box.min.z(), 0.225f, 1e-4f);
    // The hinge line stays put at any angle; the free edge swings out to +Z.
    const Vector3f hinge_lo = c.T_body_hinge * Vector3f(0, 0, 0);
    const Vector3f hinge_hi = c.T_body_hinge * Vector3f(0, 1.8f, 0);
    const float free_x = left ? 0.8f : -0.8f;
    for (float a : {0.3f, 1.0f, 1.57f, 1.9f}) {
      const Eigen::Isometry3f T = c.T_body_door(a);
      EXPECT_LT((T * Vector3f(0, 0, 0) - hinge_lo).norm(), 1e-6f);
      EXPECT_LT((T * Vector3f(0, 1.8f, 0) - hinge_hi).norm(), 1e-5f);
      const Vector3f free_edge = T * Vector3f(free_x, 0, 0);
      EXPECT_NEAR((free_edge - hinge_lo).norm(), 0.8f, 1e-5f);
      EXPECT_NEAR(free_edge.z() - hinge_lo.z(), 0.8f * std::sin(a), 1e-5f) << a;
      // The door never cuts into the body: every door vertex stays in front of the body's front
      // or outside its side.
      for (const auto& v : c.door.positions) {
        const Vector3f p = T * v;
        ASSERT_TRUE(p.z() >= 0.225f - 1e-4f || std::fabs(p.x()) >= 0.4f - 1e-4f) << a;
      }
    }
  }
}

TEST(Props, SmallObjectAndBottleSizes) {
  const Mesh cup = MakeSmallObject();
  ExpectRigidValid(cup);
  ExpectClosed(cup);
  const Aabb cb = Bounds(cup);
  EXPECT_NEAR(cb.Size().y(), 0.10f, 1e-4f);
  EXPECT_NEAR(cb.min.y(), 0.0f, 1e-6f);
  EXPECT_LT(cb.Size().maxCoeff(), 0.13f);

  SmallObjectOptions ro;
  ro.kind = SmallObjectOptions::Kind::kRemote;
  const Mesh remote = MakeSmallObject(ro);
  ExpectRigidValid(remote);
  ExpectClosed(remote);
  EXPECT_NEAR(Bounds(remote).Size().z(), 0.15f, 1e-4f);

  const Mesh bottle = MakeBottle(Vector3f(0.8f, 0.1f, 0.1f));
  ExpectRigidValid(bottle);
  ExpectClosed(bottle);
  const Aabb bb = Bounds(bottle);
  EXPECT_NEAR(bb.min.y(), 0.0f, 1e-6f);
  EXPECT_NEAR(bb.max.y(), 0.25f, 1e-4f);
  EXPECT_NEAR(bb.Size().x(), 0.07f, 0.002f);
  EXPECT_EQ(bottle.colors.front(), Vector3f(0.8f, 0.1f, 0.1f));
}

// The colour of the chessboard's front face at (x, y), from the triangle containing it.
std::optional<Vector3f> FrontColor(const Mesh& m, float x, float y, float z_front) {
  for (std::size_t t = 0; t < m.indices.size(); t += 3) {
    const Vector3f& a = m.positions[m.indices[t]];
    const Vector3f& b = m.positions[m.indices[t + 1]];
    const Vector3f& c = m.positions[m.indices[t + 2]];
    if (std::fabs(a.z() - z_front) > 1e-6f || std::fabs(b.z() - z_front) > 1e-6f ||
        std::fabs(c.z() - z_front) > 1e-6f)
      continue;
    auto cross = [&](const Vector3f& p, const Vector3f& q) {
      return (q.x() - p.x()) * (y - p.y()) - (q.y() - p.y()) * (x - p.x());
    };
    const float d0 = cross(a, b), d1 = cross(b, c), d2 = cross(c, a);
    if ((d0 >= 0 && d1 >= 0 && d2 >= 0) || (d0 <= 0 && d1 <= 0 && d2 <= 0)) return m.colors[m.indices[t]];
  }
  return std::nullopt;
}

TEST(Props, ChessboardCornersOrderSpacingAndSquares) {
  ChessboardOptions o;
  o.inner_cols = 7;
  o.inner_rows = 5;
  o.square_m = 0.04;
  o.border_m = 0.03;
  const Mesh board = MakeChessboard(o);
  ExpectRigidValid(board);
  const float w = 8 * 0.04f + 0.06f, h = 6 * 0.04f + 0.06f;
  ExpectBounds(board, {-w / 2, 0, -0.0025f}, {w / 2, h, 0.0025f});

  const auto corners = ChessboardCorners(o);
  ASSERT_EQ(corners.size(), 35u);
  const float s = 0.04f, e = 0.25f * s, z = 0.0025f;
  for (int r = 0; r < 5; ++r) {
    for (int c = 0; c < 7; ++c) {
      const Vector3f& p = corners[r * 7 + c];
      EXPECT_NEAR(p.z(), z, 1e-6f);
      if (c > 0) {  // left to right within a row
        EXPECT_NEAR(p.x() - corners[r * 7 + c - 1].x(), s, 1e-5f);
        EXPECT_NEAR(p.y(), corners[r * 7 + c - 1].y(), 1e-6f);
      }
      if (r > 0) {  // top to bottom
        EXPECT_NEAR(corners[(r - 1) * 7 + c].y() - p.y(), s, 1e-5f);
      }
      // The four squares around the corner alternate: diagonal neighbours equal, adjacent differ.
      const auto tl = FrontColor(board, p.x() - e, p.y() + e, z), tr = FrontColor(board, p.x() + e, p.y() + e, z);
      const auto bl = FrontColor(board, p.x() - e, p.y() - e, z), br = FrontColor(board, p.x() + e, p.y() - e, z);
      ASSERT_TRUE(tl && tr && bl && br);
      EXPECT_EQ(*tl, *br);
      EXPECT_EQ(*tr, *bl);
      EXPECT_GT((*tl - *tr).norm(), 1.0f);
    }
  }
  // The first corner is the top-left one: above-left of it is the (black) top-left square.
  const auto first_tl = FrontColor(board, corners[0].x() - e, corners[0].y() + e, z);
  EXPECT_LT(first_tl->norm(), 0.1f);
  // And the squares' outer ring meets the white border one square out.
  const auto border = FrontColor(board, corners[0].x() - s - e, corners[0].y() + s + e, z);
  EXPECT_GT(border->minCoeff(), 0.9f);
  EXPECT_GT(corners[0].x(), corners[6].x() - 7 * s);
}

TEST(Props, RobotBodyMarkers) {
  const RobotBody robot = MakeRobotBody();
  ExpectRigidValid(robot.mesh);
  ExpectClosed(robot.mesh);
  const Aabb box = Bounds(robot.mesh);
  EXPECT_NEAR(box.max.y(), 1.3f, 1e-3f);
  EXPECT_NEAR(box.min.y(), 0.0f, 1e-6f);
  EXPECT_LE(box.Size().x(), 0.51f + 1e-3f);
  ASSERT_GE(robot.marker_centers_m.size(), 6u);
  ASSERT_EQ(robot.marker_centers_m.size(), robot.marker_normals.size());
  int facing_up = 0;
  for (std::size_t i = 0; i < robot.marker_centers_m.size(); ++i) {
    EXPECT_NEAR(robot.marker_normals[i].norm(), 1.0f, 1e-5f);
    if (robot.marker_normals[i].y() > 0.99f) {
      ++facing_up;
      EXPECT_NEAR(robot.marker_centers_m[i].y(), 0.25f, 0.01f);  // on the base's deck
    }
    // Each centre lies on the mesh's surface: some vertex within a marker's half size.
    float nearest = 1e9f;
    for (const auto& p : robot.mesh.positions) nearest = std::min(nearest, (p - robot.marker_centers_m[i]).norm());
    EXPECT_LT(nearest, 0.031f);
  }
  EXPECT_GE(facing_up, 3);
}

TEST(PropRegistry, BuildsEveryKindAndNamesErrors) {
  const auto kinds = PropKinds();
  ASSERT_GE(kinds.size(), 10u);
  for (const auto& k : kinds) {
    PropMeshes out;
    std::string err;
    ASSERT_TRUE(MakeProp(k, {}, std::nullopt, &out, &err)) << k << ": " << err;
    ASSERT_FALSE(out.parts.empty()) << k;
    for (const auto& p : out.parts) ExpectRigidValid(p.mesh);
  }
  PropMeshes out;
  std::string err;
  EXPECT_FALSE(MakeProp("sofa", {}, std::nullopt, &out, &err));
  EXPECT_NE(err.find("sofa"), std::string::npos) << err;
  EXPECT_NE(err.find("bottle"), std::string::npos) << "lists the valid kinds: " << err;

  EXPECT_FALSE(MakeProp("bottle", {{"hieght_m", 0.3}}, std::nullopt, &out, &err));
  EXPECT_NE(err.find("hieght_m"), std::string::npos) << err;
  EXPECT_NE(err.find("height_m"), std::string::npos) << "lists the valid params: " << err;

  EXPECT_FALSE(MakeProp("bottle", {{"height_m", -1}}, std::nullopt, &out, &err));
  EXPECT_NE(err.find("height_m"), std::string::npos) << err;
  EXPECT_FALSE(MakeProp("chessboard", {}, Eigen::Vector3d(1, 0, 0), &out, &err));
  EXPECT_NE(err.find("color"), std::string::npos) << err;
  EXPECT_FALSE(MakeProp("chessboard", {{"inner_cols", 6.5}}, std::nullopt, &out, &err));
  EXPECT_NE(err.find("inner_cols"), std::string::npos) << err;

  ASSERT_TRUE(MakeProp("bottle", {{"height_m", 0.3}}, Eigen::Vector3d(0.8, 0.1, 0.1), &out, &err)) << err;
  EXPECT_NEAR(Bounds(out.parts[0].mesh).max.y(), 0.3f, 1e-4f);
  EXPECT_NEAR(out.parts[0].mesh.colors.front().x(), 0.8f, 1e-6f);

  ASSERT_TRUE(MakeProp("cupboard", {{"door_angle_deg", 90}}, std::nullopt, &out, &err)) << err;
  ASSERT_TRUE(out.door_part.has_value());
  const Eigen::Isometry3f T = out.parts[*out.door_part].T_prop_part;
  EXPECT_TRUE(T.isApprox(out.hinge.T_body_door(static_cast<float>(M_PI / 2))));

  ASSERT_TRUE(MakeProp("chessboard", {{"inner_cols", 8}, {"inner_rows", 5}}, std::nullopt, &out, &err)) << err;
  EXPECT_EQ(out.points_m.size(), 40u);
}

}  // namespace
}  // namespace posebench::sim
