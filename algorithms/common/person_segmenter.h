// Finds the one person in a depth observation, without labels or ground truth, and returns
// their 3D points in the world frame (+Y up, floor at Y = 0). Shared numerics: every estimator
// that starts from the person's depth points (torso_pca, floor_centroid) uses this one.
//
// The method, per frame:
//  1. back-projects every pixel_stride-th valid depth pixel of the first camera that has depth
//     into the world with the camera model and T_world_camera;
//  2. keeps the points between min_height_m and max_height_m above the floor (the floor itself,
//     the ceiling and the top of the walls go);
//  3. bins them on a floor-plane occupancy grid of cell_m cells and labels its 8-connected
//     components;
//  4. rejects components that cannot be a person: a footprint too long or too wide (walls, the
//     clutter and furniture along them), a top too low or too high, too few points;
//  5. keeps, once a person has been found, the candidate nearest the last position (within
//     max_jump_m); otherwise acquires the candidate nearest the camera whose top is not as
//     wide and solid as its body (a box: a cupboard, a chair's back, a panel; a person's top
//     is a head or hands), upright ones (standing or sitting) before lower ones.
//
// Per-frame work reuses its buffers: after the first frame (and the largest scene) it does not
// allocate. The segmenter keeps the last position across frames; Reset forgets it.
#pragma once

#include <bitset>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "algorithms/common/camera.h"
#include "algorithms/common/estimate.h"
#include "algorithms/common/observation.h"
#include "algorithms/common/option_fields.h"

namespace posebench::common {

struct PersonSegmenterOptions {
  /// Use every pixel_stride-th pixel along x and y (1 = every pixel). Pixels.
  int pixel_stride = 2;
  /// Depths outside [min_depth_m, max_depth_m] are ignored (sensor range). Metres, z-depth.
  double min_depth_m = 0.3;
  double max_depth_m = 8.0;
  /// Points lower than this above the floor are floor (and the soles of the feet). Metres.
  double min_height_m = 0.06;
  /// Points higher than this are ceiling or the top of the walls (rooms are 3 m high; the
  /// tallest avatar's raised hands reach about 2.4 m). Metres.
  double max_height_m = 2.6;
  /// Side of a floor-grid cell. 8-connected cells join surfaces up to a cell apart: an arm a
  /// few centimetres beside or in front of the torso stays with the body, a person 0.2 m or
  /// more from a table stays apart. Metres.
  double cell_m = 0.10;
  /// Cell of the grid that splits a height band into connected parts (BandCluster), at least
  /// cell_m. Metres.
  double band_cell_m = 0.10;
  /// A cell with fewer points than this is empty (isolated noise). Points.
  int min_cell_points = 1;
  /// Longest and widest footprint a person can have (the tallest avatar lying with an arm out:
  /// 1.9 m by 1.2 m). Longer ones are walls, or furniture and clutter along them. Metres.
  double max_footprint_length_m = 2.5;
  double max_footprint_width_m = 1.4;
  /// A person's top (head, a raised hand) is between these heights above the floor: lying
  /// low, standing tall. Metres.
  double min_top_height_m = 0.15;
  double max_top_height_m = 2.5;
  /// Fewest points for a person (at the default stride, a person at 4.5 m gives about 1500).
  int min_points = 200;
  /// Box test, for acquiring a person (not for keeping one): a component taller than
  /// box_test_min_height_m is a box (a cupboard, a chair's back, a bookcase, a bare table, a
  /// panel) when its points in the top box_top_band_m spread along the footprint's long axis
  /// over at least box_top_ratio of the whole footprint, solidly: at least box_top_fill of
  /// that span occupied. A person's top is a head or hands, narrower or with gaps between.
  double box_test_min_height_m = 0.5;
  double box_top_band_m = 0.15;
  double box_top_ratio = 0.8;
  double box_top_fill = 0.8;
  /// Acquisition prefers candidates whose top is at least this high: a person standing or
  /// sitting (the shortest avatar seated: about 1.2 m) over a person lying or furniture (a
  /// table with bottles on it: about 1.0 m). Metres.
  double upright_min_top_m = 1.1;
  /// Between frames a person moves at most this far; nearer candidates keep the track. Metres.
  double max_jump_m = 0.8;

  bool IsValid(std::string* error) const;
  /// IsValid as the estimators embed these options: the message names "segmenter.FIELD".
  bool IsValidAsMember(std::string* error) const;
  /// Field names as given here (the estimators prefix them with "segmenter.").
  std::vector<OptionField> Fields();
};

/// The person found in one frame. Points and buffers are reused from frame to frame.
struct PersonPoints {
  bool found = false;
  /// Why nothing was found, with this frame's particulars (the detail is empty when found).
  Failure failure = Failure::kUnspecified;
  std::string failure_detail;
  /// Index into Observation::cameras of the camera the points come from; -1 if none.
  int camera_index = -1;
  /// The camera centre in the world frame, metres.
  Eigen::Vector3d camera_center_world_m = Eigen::Vector3d::Zero();
  /// The person's points, world frame, metres.
  std::vector<Eigen::Vector3f> points_world_m;
  /// Mean of points_world_m, metres.
  Eigen::Vector3d centroid_world_m = Eigen::Vector3d::Zero();
  /// Highest point above the floor, metres.
  double top_height_m = 0.0;
  /// Footprint on the floor: the principal axes of the points' (x, z), extents along them.
  /// major_axis_xz is a unit (x, z) direction. Metres.
  Eigen::Vector2d major_axis_xz = Eigen::Vector2d::UnitX();
  double footprint_length_m = 0.0;
  double footprint_width_m = 0.0;
  /// Components that passed the size tests this frame (0 when nothing was found).
  int num_candidates = 0;
};

class PersonSegmenter {
 public:
  explicit PersonSegmenter(const PersonSegmenterOptions& options);

  /// Finds the person in `observation`; the result refers into this segmenter's buffers and is
  /// valid until the next call. Never throws: problems are `found = false` with a failure.
  const PersonPoints& Find(const Observation& observation);
  /// Find, and the start every estimator built on it shares: when no person is found the
  /// estimate fails with the segmenter's failure and the result is nullptr.
  const PersonPoints* FindFor(const Observation& observation, Estimate* estimate);
  /// The points of the person last found whose height above the floor is in [low_m, high_m]
  /// and that form the largest 8-connected part of that band on the floor grid: a slice of the
  /// torso without a chair's back or a table's edge that touch the person elsewhere. Valid
  /// until the next call of Find or BandCluster; empty when no person was found.
  const std::vector<Eigen::Vector3f>& BandCluster(double low_m, double high_m);
  /// Forgets the last position (a new sequence starts).
  void Reset();

  const PersonSegmenterOptions& options() const { return options_; }

 private:
  // Why a component is not a person.
  enum class Reject : std::uint8_t {
    kNone,
    kFewPoints,
    kTooLow,
    kTooHigh,
    kTooLong,
    kTooWide,
    kBox
  };
  // Per-component statistics, accumulated over its points.
  struct Component {
    Reject reject = Reject::kNone;
    int num_points = 0;
    double max_y = 0.0;
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    Eigen::Matrix2d xz_second_moment = Eigen::Matrix2d::Zero();  // sum of (x, z)(x, z)^T
    Eigen::Vector2d axis = Eigen::Vector2d::UnitX();             // major footprint axis
    double major_min = 0, major_max = 0, minor_min = 0, minor_max = 0;
    double top_major_min = 0, top_major_max = 0;  // spread of the top band along the axis
    bool has_top = false;
    std::bitset<64> top_bins;  // occupied stretches of the top band along the axis
    std::string Describe() const;
  };

  // Rays (x/z, y/z, 1) of the sampled pixels, rebuilt when the camera or stride changes.
  void UpdateRays(const CameraModel& camera, int stride);
  // Labels the 8-connected components of the cells `points` occupy (at least min_cell_points
  // each): fills point_cell_, cell_count_ and cell_label_; returns the number of components.
  int LabelComponents(const std::vector<Eigen::Vector3f>& points, double cell_m,
                      int min_cell_points);
  // Sets c->reject from the size tests; the box test is kept apart (see Find).
  void TestComponent(Component* c) const;
  bool LooksLikeBox(const Component& c) const;
  double TopBinM(const Component& c) const;  // bin size of Component::top_bins

  PersonSegmenterOptions options_;
  std::optional<Eigen::Vector3d> last_centroid_world_m_;

  // Ray cache.
  CameraModel ray_camera_;
  int ray_stride_ = 0;
  bool rays_valid_ = false;
  std::vector<Eigen::Vector3f> rays_;    // per sampled pixel; z = 0 when it has no ray
  std::vector<std::int32_t> ray_pixel_;  // row-major pixel index of each sampled pixel

  // Per-frame buffers.
  std::vector<Eigen::Vector3f> points_;   // kept points, world frame
  std::vector<std::int32_t> point_cell_;  // grid cell of each kept point
  std::vector<std::int32_t> cell_count_;  // points per cell
  std::vector<std::int32_t> cell_label_;  // component of each cell, -1 = none
  std::vector<std::int32_t> stack_;       // flood fill
  std::vector<Component> components_;
  PersonPoints result_;
  // BandCluster buffers.
  std::vector<Eigen::Vector3f> band_points_, band_cluster_;
  std::vector<std::int32_t> band_counts_;
};

}  // namespace posebench::common
