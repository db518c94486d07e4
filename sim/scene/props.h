// Scene props as rigid meshes: floor, room walls, background clutter, furniture, hand-held
// objects, bottles, a calibration chessboard and a stand-in service-robot body.
//
// Every prop is built in its own frame: metres, right-handed, +Y up, the origin on the floor
// (y = 0) at the centre of the prop's footprint, the prop's front facing +Z (so "left" as seen
// from the front is -X). A scenario places it with T_world_prop. Meshes are rigid (no skin,
// part_ids empty: props are no body parts), colours sRGB in [0, 1], triangles counter-clockwise
// seen from outside (from inside for the room's walls), flat faces with their own vertices so
// normals are crisp. Textured props carry a BGR8 texture and one uv per vertex (glTF
// convention, v down, see primitives.h); untextured props carry no uvs.
//
// Every options struct documents its defaults and has IsValid(std::string*), which names the
// offending field.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "sim/mesh.h"

namespace posebench::sim {

// ---------------------------------------------------------------------------------------------
// Room

struct FloorOptions {
  enum class Pattern { kPlanks, kTiles };
  double size_x_m = 8.0;           ///< extent along x, centred on the origin
  double size_z_m = 8.0;           ///< extent along z
  Pattern pattern = Pattern::kPlanks;
  double tile_period_m = 2.0;      ///< the texture repeats every this many metres (one quad each)
  int texels_per_m = 256;          ///< texture resolution
  double plank_width_m = 0.16;     ///< planks run along x
  double tile_size_m = 0.40;       ///< square tiles
  Eigen::Vector3f color = Eigen::Vector3f(0.62f, 0.45f, 0.30f);  ///< base colour (oak)
  std::uint64_t seed = 1;          ///< variation between planks

  bool IsValid(std::string* error) const;
};
/// The floor plane y = 0, normal +Y, textured; one quad per tile period (so the texture repeats
/// without relying on the renderer's wrap mode).
Mesh MakeFloor(const FloorOptions& options = {});

struct WallsOptions {
  double size_x_m = 8.0;    ///< inner width, walls at x = +-size_x_m / 2
  double size_z_m = 8.0;    ///< inner depth, walls at z = +-size_z_m / 2
  double height_m = 3.0;
  bool ceiling = false;     ///< add the ceiling (y = height_m, facing down)
  bool floor = false;       ///< add a plain floor (usually MakeFloor gives it instead)
  bool baseboards = true;   ///< 8 cm skirting boards
  bool window = true;       ///< a window (frame, sill, bright pane) on the -X wall
  bool door = true;         ///< a door (frame and leaf) on the -Z wall, off-centre
  Eigen::Vector3f color = Eigen::Vector3f(0.86f, 0.84f, 0.78f);  ///< wall paint

  bool IsValid(std::string* error) const;
};
/// The room box seen from inside: normals point into the room.
Mesh MakeWalls(const WallsOptions& options = {});

struct BackgroundClutterOptions {
  double width_m = 4.0;        ///< the stretch of wall to dress, centred on x = 0
  double height_m = 2.5;       ///< no item reaches higher
  int posters = 3;             ///< framed pictures at 1.2-2 m height
  int shelves = 1;             ///< shelves with books and boxes
  int panels = 2;              ///< tall textured panels standing against the wall
  std::uint64_t seed = 7;      ///< which variety; the same seed gives the same mesh

  bool IsValid(std::string* error) const;
};
/// Dressing for one wall: items stand against the plane z = 0 (the wall, behind them) and
/// stick out towards +Z by at most 0.35 m; one texture atlas holds every picture.
Mesh MakeBackgroundClutter(const BackgroundClutterOptions& options = {});

// ---------------------------------------------------------------------------------------------
// Furniture

struct TableOptions {
  double height_m = 0.75;      ///< to the top surface
  double size_x_m = 1.2;
  double size_z_m = 0.8;
  double top_thickness_m = 0.03;
  double leg_width_m = 0.05;
  Eigen::Vector3f color = Eigen::Vector3f(0.55f, 0.38f, 0.24f);

  bool IsValid(std::string* error) const;
};
Mesh MakeTable(const TableOptions& options = {});

struct ChairOptions {
  double seat_height_m = 0.45;   ///< top of the seat: where the sit clip's pelvis rests
  double seat_size_m = 0.45;     ///< square seat
  double seat_thickness_m = 0.04;
  double back_height_m = 0.45;   ///< back rest above the seat
  double leg_width_m = 0.035;
  Eigen::Vector3f color = Eigen::Vector3f(0.35f, 0.22f, 0.14f);

  bool IsValid(std::string* error) const;
};
/// A chair facing +Z (a person sitting on it faces +Z); the back rest is at -Z.
Mesh MakeChair(const ChairOptions& options = {});
/// The centre of the seat's top surface in the chair's frame.
Eigen::Vector3f ChairSeatTop(const ChairOptions& options = {});

struct CupboardOptions {
  double size_x_m = 0.8;
  double size_y_m = 1.8;
  double size_z_m = 0.45;          ///< depth of the body (without the door)
  double panel_thickness_m = 0.018;
  int shelves = 3;                 ///< inner shelves
  bool hinge_on_left = true;       ///< hinge at -X (seen from the front)
  double door_angle_rad = 0.0;     ///< for MakeProp's placement of the door; 0 = closed
  double max_door_angle_rad = 1.9198621771937625;  ///< 110 deg
  Eigen::Vector3f color = Eigen::Vector3f(0.80f, 0.78f, 0.72f);

  bool IsValid(std::string* error) const;
};

/// A prop with a door on a vertical hinge.
struct ArticulatedProp {
  Mesh body;               ///< in the prop frame
  Mesh door;               ///< in the door frame (the hinge frame at angle 0)
  /// The hinge frame in the body frame: origin on the hinge axis at the bottom of the door,
  /// axes parallel to the body's.
  Eigen::Isometry3f T_body_hinge = Eigen::Isometry3f::Identity();
  /// The hinge axis in the hinge frame (unit): positive angles open the door outwards (+Z).
  Eigen::Vector3f hinge_axis = Eigen::Vector3f::UnitY();
  float max_angle_rad = 0.0f;

  /// The door frame in the body frame at an opening angle (radians, 0 = closed); the door
  /// mesh's vertices v map to T_body_door(a) * v. Not clamped.
  Eigen::Isometry3f T_body_door(float angle_rad) const;
};
/// A cupboard (the body open at the front, shelves inside) with a full-front door.
ArticulatedProp MakeCupboard(const CupboardOptions& options = {});

// ---------------------------------------------------------------------------------------------
// Small objects

struct SmallObjectOptions {
  enum class Kind { kCup, kRemote };
  Kind kind = Kind::kCup;          ///< cup: 10 cm tall, 8 cm across; remote: 15 x 2.2 x 4.5 cm
  Eigen::Vector3f color = Eigen::Vector3f(0.15f, 0.35f, 0.75f);

  bool IsValid(std::string* error) const;
};
/// A hand-held object standing on its footprint (a remote lies flat, its long side along z).
Mesh MakeSmallObject(const SmallObjectOptions& options = {});

struct BottleOptions {
  double height_m = 0.25;          ///< to the top of the cap
  double radius_m = 0.035;
  Eigen::Vector3f color = Eigen::Vector3f(0.10f, 0.55f, 0.20f);  ///< the glass/plastic colour
  Eigen::Vector3f cap_color = Eigen::Vector3f(0.92f, 0.92f, 0.92f);
  bool label = true;               ///< a white label band

  bool IsValid(std::string* error) const;
};
/// A bottle: a revolved profile (body, shoulder, neck) with a cap.
Mesh MakeBottle(const BottleOptions& options = {});
Mesh MakeBottle(const Eigen::Vector3f& color);

// ---------------------------------------------------------------------------------------------
// Calibration targets and the robot

struct ChessboardOptions {
  int inner_cols = 9;              ///< inner corners per row (OpenCV's pattern width)
  int inner_rows = 6;              ///< inner corners per column (pattern height)
  double square_m = 0.05;
  double border_m = 0.05;          ///< white margin around the squares
  double thickness_m = 0.005;
  double bottom_m = 0.0;           ///< height of the board's lower edge above the prop origin

  bool IsValid(std::string* error) const;
};
/// An upright board in the plane z = thickness/2 (front face, +Z), its lower edge at y =
/// bottom_m, centred on x = 0. (inner_cols + 1) x (inner_rows + 1) squares, the top-left one
/// (seen from the front) black, each square its own quad with crisp colours.
Mesh MakeChessboard(const ChessboardOptions& options = {});
/// The inner corners on the front face, prop frame, in OpenCV's findChessboardCorners order
/// for an upright board seen from the front: row by row from the top, each row left (-X) to
/// right (+X). (OpenCV may return a symmetric board's corners reversed; compare both ways.)
std::vector<Eigen::Vector3f> ChessboardCorners(const ChessboardOptions& options = {});

struct RobotBodyOptions {
  double height_m = 1.3;           ///< to the top of the head
  double base_radius_m = 0.25;
  double base_height_m = 0.25;     ///< top deck of the base
  double column_radius_m = 0.05;
  double head_width_m = 0.36;      ///< the screen head
  double head_height_m = 0.26;
  double marker_size_m = 0.06;     ///< side of a 2x2-square marker
  Eigen::Vector3f color = Eigen::Vector3f(0.90f, 0.90f, 0.88f);

  bool IsValid(std::string* error) const;
};

/// A service-robot stand-in (paper 003's Giraff): base cylinder, thin column, screen head in a
/// dark frame. Markers are 2x2 black/white checker squares with a white margin (an X-corner at
/// each centre, which corner detectors find to sub-pixel accuracy), on the base's top deck
/// (visible to a head camera tilted down) and on the column's front plate.
struct RobotBody {
  Mesh mesh;
  std::vector<Eigen::Vector3f> marker_centers_m;  ///< X-corner positions, prop frame
  std::vector<Eigen::Vector3f> marker_normals;    ///< unit, the side each marker faces
};
RobotBody MakeRobotBody(const RobotBodyOptions& options = {});

// ---------------------------------------------------------------------------------------------
// Registry: what a scenario's `kind:` names.

/// One mesh of a prop with where it sits in the prop frame.
struct PropPart {
  Mesh mesh;
  Eigen::Isometry3f T_prop_part = Eigen::Isometry3f::Identity();
};

struct PropMeshes {
  std::vector<PropPart> parts;
  /// Known points in the prop frame: a chessboard's inner corners, a robot's marker centres.
  std::vector<Eigen::Vector3f> points_m;
  /// For a cupboard: the door is parts[door_part] and its pose follows hinge.T_body_door(a)
  /// (the other fields of `hinge` hold the geometry, its meshes are left empty).
  std::optional<int> door_part;
  ArticulatedProp hinge;
};

/// The kinds MakeProp knows, sorted.
std::vector<std::string> PropKinds();
/// The numeric parameters a kind takes (sorted), e.g. "height_m"; angles end in _deg, counts
/// and flags (0/1) are numbers too.
std::vector<std::string> PropParams(const std::string& kind);

/// Builds a prop by name with numeric parameters (scenario units: metres, degrees where the
/// key ends in _deg) and an optional main colour (sRGB 0..1). On error (unknown kind or
/// parameter, a value out of range, a colour for a kind that has none) returns false and
/// names the problem and the valid choices.
bool MakeProp(const std::string& kind, const std::map<std::string, double>& params,
              const std::optional<Eigen::Vector3d>& color, PropMeshes* out, std::string* error);

}  // namespace posebench::sim
