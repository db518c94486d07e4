// Paper 000's shoulders (section 2.2, with paper 002's II-E): the face area's line test against
// the ellipse's support function, the detector on a hand-made upper body whose shoulders are
// spheres (synthetic_person.h), and the anthropometric choice of the pair on hand-made
// candidates.
#include "algorithms/torso_rgbd/shoulders.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <set>

#include "tests/algorithms/torso_rgbd/synthetic_person.h"

namespace posebench::torso_rgbd {
namespace {

// The world's up in the camera frame of a level camera (OpenCV: y down).
const Eigen::Vector3d kCameraUp(0.0, -1.0, 0.0);

constexpr double kPi = 3.14159265358979323846;

Eigen::Vector2d Perp(const Eigen::Vector2d& d) { return {-d.y(), d.x()}; }

// A face blob with standard deviations (sx, sy) along axes turned by `angle`.
FaceArea TurnedFace(const Eigen::Vector2d& centre, double sx, double sy, double angle) {
  FaceArea f;
  f.centre_px = centre;
  const Eigen::Matrix2d R = Eigen::Rotation2Dd(angle).toRotationMatrix();
  f.cov_px2 = R * Eigen::Vector2d(sx * sx, sy * sy).asDiagonal() * R.transpose();
  return f;
}

TEST(FaceAreaTest, ALineMeetsTheFaceWhenItPassesWithinTheEllipsesSupport) {
  // Independent of the whitening the method uses: a convex set's support function. The ellipse
  // (x - c)^T cov^-1 (x - c) <= (2 s)^2 reaches h(n) = 2 s sqrt(n^T cov n) along a unit normal
  // n; a line with that normal meets it when its offset from c is at most h(n).
  for (const double angle : {0.0, 0.4, -1.1}) {
    const FaceArea face = TurnedFace(Eigen::Vector2d(320.0, 120.0), 8.0, 12.0, angle);
    for (const double scale : {1.0, 1.5}) {
      for (int k = 0; k < 12; ++k) {
        const Eigen::Vector2d d(std::cos(kPi * k / 12.0), std::sin(kPi * k / 12.0));
        const Eigen::Vector2d n = Perp(d);
        const double h = 2.0 * scale * std::sqrt(n.dot(face.cov_px2 * n));
        // Through the centre; tangent (just inside); just missing; far off; either side.
        for (const double sign : {1.0, -1.0}) {
          EXPECT_TRUE(face.LineIntersects(face.centre_px + 30.0 * d, d, scale));
          EXPECT_TRUE(face.LineIntersects(face.centre_px + sign * n * h * 0.999, d, scale)) << angle << " " << k;
          EXPECT_FALSE(face.LineIntersects(face.centre_px + sign * n * h * 1.001, d, scale)) << angle << " " << k;
          EXPECT_FALSE(face.LineIntersects(face.centre_px + sign * n * 3.0 * h, d, scale));
          // The line, not the ray or the segment: any point on it and either direction, of any
          // length.
          EXPECT_TRUE(face.LineIntersects(face.centre_px + sign * n * h * 0.999 - 500.0 * d, -3.0 * d, scale));
        }
      }
    }
  }
}

TEST(FaceAreaTest, TangentAtTwoSigmaOnTheBlobsOwnEllipseAndDegenerateCases) {
  // An upright face, sigma 10 px across and 15 px along: at scale 1 its ellipse has semi-axes
  // 20 and 30 px. A horizontal line 30 px below the centre touches it; the tests straddle.
  FaceArea face;
  face.centre_px = Eigen::Vector2d(100.0, 50.0);
  face.cov_px2 = Eigen::Vector2d(100.0, 225.0).asDiagonal();
  const Eigen::Vector2d x(1.0, 0.0), y(0.0, 1.0);
  EXPECT_TRUE(face.LineIntersects(Eigen::Vector2d(0.0, 50.0), x, 1.0));    // through the centre
  EXPECT_TRUE(face.LineIntersects(Eigen::Vector2d(0.0, 79.99), x, 1.0));   // tangent, inside
  EXPECT_FALSE(face.LineIntersects(Eigen::Vector2d(0.0, 80.01), x, 1.0));  // just below
  EXPECT_TRUE(face.LineIntersects(Eigen::Vector2d(119.99, 0.0), y, 1.0));  // vertical tangent at 2 sigma_x
  EXPECT_FALSE(face.LineIntersects(Eigen::Vector2d(120.01, 0.0), y, 1.0));
  EXPECT_TRUE(face.LineIntersects(Eigen::Vector2d(0.0, 80.01), x, 1.5));   // the larger area
  EXPECT_FALSE(face.LineIntersects(Eigen::Vector2d(0.0, 95.01), x, 1.5));  // 1.5 x 30 px = 45 px
  // The width is the ellipse's extent along x: twice 2 sigma_x.
  EXPECT_DOUBLE_EQ(face.WidthPx(), 40.0);
  // No direction, or no face (a covariance that is not positive definite): nothing meets it.
  EXPECT_FALSE(face.LineIntersects(Eigen::Vector2d(100.0, 50.0), Eigen::Vector2d::Zero(), 1.0));
  FaceArea flat = face;
  flat.cov_px2 = Eigen::Matrix2d::Zero();
  EXPECT_FALSE(flat.LineIntersects(Eigen::Vector2d(100.0, 50.0), x, 1.0));
}

// ---------------------------------------------------------------------------------------------

PairScoringOptions PaperRatios();

class ShoulderDetectorTest : public ::testing::Test {
 protected:
  void SetUp() override {
    rays.Update(scene.camera);
    window = scene.Window() & cv::Rect(0, 0, depth.cols, depth.rows);
  }
  const Silhouette& ExtractSilhouette() {
    return extractor.Extract(depth, scene.FacePx(), scene.FaceDepthM(), window, face.WidthPx());
  }
  Eigen::Vector3d FaceM() const {
    const Eigen::Vector2d f = scene.FacePx();
    return rays.Point(static_cast<int>(std::lround(f.x())), static_cast<int>(std::lround(f.y())), scene.FaceDepthM());
  }

  synthetic::PersonScene scene;
  cv::Mat depth = scene.Depth();
  FaceArea face = scene.Face();
  cv::Rect window;
  CameraRays rays;
  SilhouetteExtractor extractor{SilhouetteOptions{}};
  ShoulderDetector detector{ShoulderDetectionOptions{}};
};

TEST_F(ShoulderDetectorTest, FindsTheNeckOnBothSidesAndASphereAtEachShoulder) {
  const Silhouette& silhouette = ExtractSilhouette();
  ASSERT_TRUE(silhouette.ok) << silhouette.failure;
  const UserScale scale = scene.Scale();
  const ShoulderDetection& d = detector.Detect(silhouette, face, scale, depth, rays);

  for (int side = 0; side < 2; ++side) {
    ASSERT_TRUE(d.neck_found[side]) << side;
    ASSERT_GE(d.neck_index[side], 0);
    ASSERT_LT(d.neck_index[side], static_cast<int>(silhouette.points_px.size()));
    // The most concave point beside the face is the neck's corner with the shoulder line (its
    // spline sample is pulled off the corner's pixel by the smoothing; measured: 1.8 and 2.3 px).
    const Eigen::Vector2d neck = silhouette.points_px[static_cast<std::size_t>(d.neck_index[side])];
    EXPECT_LT((neck - scene.NeckCornerPx(side)).norm(), 4.0) << side << ": " << neck.transpose();
    EXPECT_GT(silhouette.curvature[static_cast<std::size_t>(d.neck_index[side])], 0.0);
  }
  EXPECT_GT(d.points_tested, 0);

  // Every candidate's bookkeeping: its side is where it is, its area points are its own slice
  // of area_points_m, and they are the back-projections of the depth image's pixels.
  int total = 0;
  for (const ShoulderCandidate& c : d.candidates) {
    EXPECT_EQ(c.image_side, c.point_px.x() < face.centre_px.x() ? -1 : 1);
    EXPECT_EQ(c.point_px, silhouette.points_px[static_cast<std::size_t>(c.outline_index)]);
    EXPECT_EQ(c.curvature, silhouette.curvature[static_cast<std::size_t>(c.outline_index)]);
    EXPECT_EQ(c.first_point, total);
    EXPECT_GE(c.area_points, ShoulderDetectionOptions{}.min_area_points);
    total += c.area_points;
    ASSERT_LE(total, static_cast<int>(d.area_points_m.size()));
    EXPECT_TRUE(c.sphere.ok);
    EXPECT_GE(c.sphere.radius_m, ShoulderDetectionOptions{}.min_sphere_radius_h * scale.height_m - 1e-12);
    EXPECT_LE(c.sphere.radius_m, ShoulderDetectionOptions{}.max_sphere_radius_h * scale.height_m + 1e-12);
    if (c.kind == ShoulderPointKind::kAcromial) {
      EXPECT_LE(c.curvature, -ShoulderDetectionOptions{}.acromial_min_curvature);
    } else {
      EXPECT_GE(c.curvature, ShoulderDetectionOptions{}.axillary_min_curvature);
    }
    const double radius_px = scale.Px(ShoulderDetectionOptions{}.shoulder_area_radius_h);
    for (int k = c.first_point; k < c.first_point + c.area_points; ++k) {
      const Eigen::Vector3d& p = d.area_points_m[static_cast<std::size_t>(k)];
      const Eigen::Vector2d px = scene.Pixel(p);
      const cv::Point q(static_cast<int>(std::lround(px.x())), static_cast<int>(std::lround(px.y())));
      ASSERT_LT((px - Eigen::Vector2d(q.x, q.y)).norm(), 1e-4);    // a pixel's own ray
      EXPECT_NEAR(p.z(), depth.at<float>(q), 1e-6);                // at that pixel's depth
      EXPECT_NE(silhouette.mask.at<std::uint8_t>(q), 0);           // one of the user's pixels
      EXPECT_LE((px - c.area_centre_px).norm(), radius_px + 1.0);  // within the area's disk
    }
  }
  EXPECT_EQ(total, static_cast<int>(d.area_points_m.size()));

  // On each side an acromial candidate on the shoulder sphere's rounded corner, its sphere
  // where the shoulder's is. The area's disk takes in some of the plane round the sphere's rim,
  // which pulls the fit back and widens it (measured: 1.1 cm off, radius 5.8 cm for 5 cm).
  for (int side = 0; side < 2; ++side) {
    const synthetic::Sphere& truth = scene.shoulder[side];
    const Eigen::Vector2d centre_px = scene.Pixel(truth.centre_m);
    const double r_px = truth.radius_m * scene.Fx() / truth.centre_m.z();
    const ShoulderCandidate* found = nullptr;
    for (const ShoulderCandidate& c : d.candidates) {
      if (c.kind != ShoulderPointKind::kAcromial || c.image_side != (side == 0 ? -1 : 1)) continue;
      if ((c.sphere.centre_m - truth.centre_m).norm() < 0.02) found = &c;
    }
    ASSERT_NE(found, nullptr) << "no acromial candidate at shoulder " << side;
    // On the quarter circle: about the sphere's image radius from its centre, above it and out.
    const Eigen::Vector2d off = found->point_px - centre_px;
    EXPECT_NEAR(off.norm(), r_px, 2.0) << side;
    EXPECT_LT(off.y(), 0.0) << side;
    EXPECT_GT(off.x() * (side == 0 ? -1.0 : 1.0), 0.0) << side;
    EXPECT_NEAR(found->sphere.radius_m, truth.radius_m, 0.01) << side;
    // The sphere fits the shoulder's points well (the model is exact there; the plane's points
    // at the rim are what is left; measured: 2.4 mm).
    EXPECT_LT(found->sphere.rms_m, 0.005) << side;
  }

  // The anthropometric choice among all the candidates (the head's sides are some) is the
  // shoulders' pair, with the paper's ratios (the scene's: 0.22 H apart, 0.15 H from the face).
  const ShoulderPair pair = ChoosePair(d.candidates, FaceM(), kCameraUp, scale.height_m, PaperRatios());
  ASSERT_TRUE(pair.found);
  const ShoulderCandidate& right = d.candidates[static_cast<std::size_t>(pair.right)];
  const ShoulderCandidate& left = d.candidates[static_cast<std::size_t>(pair.left)];
  EXPECT_EQ(right.image_side, -1);  // the user's right is on the image's left
  EXPECT_EQ(left.image_side, 1);
  EXPECT_LT((right.sphere.centre_m - scene.shoulder[0].centre_m).norm(), 0.02);
  EXPECT_LT((left.sphere.centre_m - scene.shoulder[1].centre_m).norm(), 0.02);
  // The scene is a mirror image about the principal point's column: so are the two shoulders'
  // spheres (up to where the spline's knots fall on either side; measured: equal to 0.1 mm).
  EXPECT_LT((right.sphere.centre_m - Eigen::Vector3d(-1.0, 1.0, 1.0).cwiseProduct(left.sphere.centre_m)).norm(), 0.005);
}

TEST_F(ShoulderDetectorTest, AFailedSilhouetteGivesAnEmptyDetectionAfterAGoodOne) {
  ASSERT_FALSE(detector.Detect(ExtractSilhouette(), face, scene.Scale(), depth, rays).candidates.empty());
  const Silhouette none;  // not ok
  const ShoulderDetection& d = detector.Detect(none, face, scene.Scale(), depth, rays);
  EXPECT_FALSE(d.neck_found[0]);
  EXPECT_FALSE(d.neck_found[1]);
  EXPECT_EQ(d.neck_index[0], -1);
  EXPECT_EQ(d.neck_index[1], -1);
  EXPECT_TRUE(d.candidates.empty());
  EXPECT_TRUE(d.area_points_m.empty());
  EXPECT_EQ(d.points_tested, 0);
}

TEST_F(ShoulderDetectorTest, AreasTooSmallForASphereGiveNoCandidates) {
  ShoulderDetectionOptions options;
  options.min_area_points = 100000;
  ShoulderDetector strict(options);
  const ShoulderDetection& d = strict.Detect(ExtractSilhouette(), face, scene.Scale(), depth, rays);
  EXPECT_TRUE(d.neck_found[0] && d.neck_found[1]);
  EXPECT_TRUE(d.candidates.empty());
  EXPECT_TRUE(d.area_points_m.empty());
}

// ---------------------------------------------------------------------------------------------

ShoulderCandidate At(int image_side, const Eigen::Vector3d& centre_m) {
  ShoulderCandidate c;
  c.image_side = image_side;
  c.sphere.ok = true;
  c.sphere.centre_m = centre_m;
  c.sphere.radius_m = 0.05;
  return c;
}

// Paper 000's ratios, set here rather than taken from the defaults (which users tune): for
// H = 1.7 m, shoulders 0.25 H = 0.425 m apart, their midpoint 0.18 H = 0.306 m from the face;
// sigmas 0.04 H.
PairScoringOptions PaperRatios() {
  PairScoringOptions o;
  o.torso_width_h = 0.25;
  o.face_to_shoulders_h = 0.18;
  o.width_sigma_h = 0.04;
  o.face_distance_sigma_h = 0.04;
  o.min_score = 0.05;
  return o;
}

constexpr double kHeight = 1.7;
const Eigen::Vector3d kFace(0.0, -0.40, 2.0);
const double kHalfWidth = 0.5 * 0.25 * kHeight, kDrop = 0.18 * kHeight;

TEST(ChoosePairTest, PicksThePairThatFitsTheRatiosOutOfDistractors) {
  const double y = kFace.y() + kDrop;
  std::vector<ShoulderCandidate> candidates = {
      At(-1, {-0.10, y, 2.0}),               // 0: too close in (an armpit)
      At(1, {kHalfWidth, y + 0.15, 2.0}),    // 1: too low (an elbow)
      At(-1, {-kHalfWidth, y, 2.0}),         // 2: the right shoulder
      At(1, {kHalfWidth, y, 2.0}),           // 3: the left shoulder
      At(1, {kHalfWidth + 0.12, y, 2.05}),   // 4: too far out (a hand)
      At(-1, {-kHalfWidth, y - 0.12, 2.0}),  // 5: too high (the head's side)
  };
  const PairScoringOptions options = PaperRatios();
  const ShoulderPair pair = ChoosePair(candidates, kFace, kCameraUp, kHeight, options);
  ASSERT_TRUE(pair.found);
  EXPECT_EQ(pair.right, 2);
  EXPECT_EQ(pair.left, 3);
  EXPECT_NEAR(pair.width_m, 2.0 * kHalfWidth, 1e-12);
  EXPECT_NEAR(pair.face_distance_m, kDrop, 1e-12);
  EXPECT_NEAR(pair.score, 1.0, 1e-12);

  // The score is the product of the two Gaussians, for a pair that is off in both.
  std::vector<ShoulderCandidate> off = {At(-1, {-0.20, y + 0.03, 2.0}), At(1, {0.17, y + 0.01, 2.02})};
  const ShoulderPair p = ChoosePair(off, kFace, kCameraUp, kHeight, options);
  ASSERT_TRUE(p.found);
  const Eigen::Vector3d a = off[0].sphere.centre_m, b = off[1].sphere.centre_m;
  const double width = (a - b).norm(), distance = (kFace - 0.5 * (a + b)).norm();
  const double ew = (width - 0.25 * kHeight) / (0.04 * kHeight), ed = (distance - 0.18 * kHeight) / (0.04 * kHeight);
  EXPECT_NEAR(p.width_m, width, 1e-12);
  EXPECT_NEAR(p.face_distance_m, distance, 1e-12);
  EXPECT_NEAR(p.score, std::exp(-0.5 * ew * ew) * std::exp(-0.5 * ed * ed), 1e-12);

  // The same choice whatever the candidates' order.
  std::vector<ShoulderCandidate> reversed(candidates.rbegin(), candidates.rend());
  const ShoulderPair r = ChoosePair(reversed, kFace, kCameraUp, kHeight, options);
  ASSERT_TRUE(r.found);
  EXPECT_EQ(r.right, 5 - 2);
  EXPECT_EQ(r.left, 5 - 3);
}

TEST(ChoosePairTest, APairTiltedFurtherThanMaxRollIsNoPair) {
  // Side on: a candidate on the head's outline and one on the near arm, as wide apart as the
  // shoulders and their midpoint where the shoulders' is, but their line tilted 60 deg.
  const double y = kFace.y() + 0.18 * kHeight;
  const double rise = 0.5 * 0.25 * kHeight * std::sin(60.0 * std::numbers::pi / 180.0);
  const double run = 0.5 * 0.25 * kHeight * std::cos(60.0 * std::numbers::pi / 180.0);
  const std::vector<ShoulderCandidate> steep = {At(-1, {-run, y + rise, 2.0}), At(1, {run, y - rise, 2.0})};
  PairScoringOptions options = PaperRatios();
  options.max_roll_deg = 90.0;
  const ShoulderPair loose = ChoosePair(steep, kFace, kCameraUp, kHeight, options);
  ASSERT_TRUE(loose.found);
  EXPECT_NEAR(loose.score, 1.0, 1e-9);  // the ratios alone cannot tell
  options.max_roll_deg = 50.0;
  EXPECT_FALSE(ChoosePair(steep, kFace, kCameraUp, kHeight, options).found);
  options.max_roll_deg = 61.0;
  EXPECT_TRUE(ChoosePair(steep, kFace, kCameraUp, kHeight, options).found);
  // The tilt is from the world's horizontal: the same pair seen by a camera rolled 60 deg
  // the other way is level.
  const double r = 60.0 * std::numbers::pi / 180.0;
  const Eigen::Vector3d rolled_up(-std::sin(r), -std::cos(r), 0.0);
  options.max_roll_deg = 5.0;
  EXPECT_TRUE(ChoosePair(steep, kFace, rolled_up, kHeight, options).found);
  EXPECT_FALSE(ChoosePair(steep, kFace, kCameraUp, kHeight, options).found);
}

TEST(ChoosePairTest, OnlyAllowedCandidatesPair) {
  // What the tracked user's filters admit: with the best right shoulder (index 0) not allowed,
  // the best pair among the rest; with none allowed on one side, no pair.
  const double y = kFace.y() + kDrop;
  const std::vector<ShoulderCandidate> candidates = {At(-1, {-kHalfWidth, y, 2.0}), At(1, {kHalfWidth, y, 2.0}),
                                                     At(-1, {-kHalfWidth + 0.03, y + 0.02, 2.0})};
  const ShoulderPair all = ChoosePair(candidates, kFace, kCameraUp, kHeight, PaperRatios());
  ASSERT_TRUE(all.found);
  EXPECT_EQ(all.right, 0);
  const std::vector<bool> not_first = {false, true, true};
  const ShoulderPair rest = ChoosePair(candidates, kFace, kCameraUp, kHeight, PaperRatios(), &not_first);
  ASSERT_TRUE(rest.found);
  EXPECT_EQ(rest.right, 2);
  EXPECT_EQ(rest.left, 1);
  EXPECT_LT(rest.score, all.score);
  const std::vector<bool> no_left = {true, false, true};
  EXPECT_FALSE(ChoosePair(candidates, kFace, kCameraUp, kHeight, PaperRatios(), &no_left).found);
  const std::vector<bool> every = {true, true, true};
  EXPECT_EQ(ChoosePair(candidates, kFace, kCameraUp, kHeight, PaperRatios(), &every).right, 0);
}

TEST(ChoosePairTest, TheRatiosAreTheOptions) {
  // A narrower build: with torso_width_h = 0.2 the close-in pair is the better one.
  const double y = kFace.y() + kDrop;
  std::vector<ShoulderCandidate> candidates = {At(-1, {-kHalfWidth, y, 2.0}), At(-1, {-0.17, y, 2.0}),
                                               At(1, {0.17, y, 2.0})};
  PairScoringOptions narrow = PaperRatios();
  narrow.torso_width_h = 0.2;  // 0.34 m
  const ShoulderPair pair = ChoosePair(candidates, kFace, kCameraUp, kHeight, narrow);
  ASSERT_TRUE(pair.found);
  EXPECT_EQ(pair.right, 1);
  EXPECT_EQ(pair.left, 2);
  EXPECT_EQ(ChoosePair(candidates, kFace, kCameraUp, kHeight, PaperRatios()).right, 0);
  // And face_to_shoulders_h: with 0.25 H (0.425 m) a pair lower down wins.
  std::vector<ShoulderCandidate> drops = {At(-1, {-kHalfWidth, y, 2.0}), At(1, {kHalfWidth, y, 2.0}),
                                          At(-1, {-kHalfWidth, kFace.y() + 0.425, 2.0}),
                                          At(1, {kHalfWidth, kFace.y() + 0.425, 2.0})};
  PairScoringOptions low = PaperRatios();
  low.face_to_shoulders_h = 0.25;
  const ShoulderPair lower = ChoosePair(drops, kFace, kCameraUp, kHeight, low);
  ASSERT_TRUE(lower.found);
  EXPECT_EQ(lower.right, 2);
  EXPECT_EQ(lower.left, 3);
  const ShoulderPair upper = ChoosePair(drops, kFace, kCameraUp, kHeight, PaperRatios());
  EXPECT_EQ(upper.right, 0);
  EXPECT_EQ(upper.left, 1);
}

TEST(ChoosePairTest, NoPairFromOneSideOnlyOrBelowTheMinimumScore) {
  const double y = kFace.y() + kDrop;
  // A perfect width and drop, but both on the image's left: not a pair.
  const ShoulderPair one_side =
      ChoosePair({At(-1, {-kHalfWidth, y, 2.0}), At(-1, {kHalfWidth, y, 2.0})}, kFace, kCameraUp, kHeight, PaperRatios());
  EXPECT_FALSE(one_side.found);
  EXPECT_FALSE(
      ChoosePair({At(1, {-kHalfWidth, y, 2.0}), At(1, {kHalfWidth, y, 2.0})}, kFace, kCameraUp, kHeight, PaperRatios()).found);
  EXPECT_FALSE(ChoosePair({}, kFace, kCameraUp, kHeight, PaperRatios()).found);
  // Twice the width and far below the face: every pair scores below min_score.
  const ShoulderPair far =
      ChoosePair({At(-1, {-2.0 * kHalfWidth, y + 0.2, 2.0}), At(1, {2.0 * kHalfWidth, y + 0.2, 2.0})}, kFace, kCameraUp, kHeight,
                 PaperRatios());
  EXPECT_FALSE(far.found);
  EXPECT_EQ(far.right, -1);
  EXPECT_EQ(far.left, -1);
  // A pair a sigma off in width scores exp(-1/2) = 0.61: found by default, not with
  // min_score = 0.7.
  const std::vector<ShoulderCandidate> sigma_off = {At(-1, {-kHalfWidth - 0.02 * kHeight, y, 2.0}),
                                                    At(1, {kHalfWidth + 0.02 * kHeight, y, 2.0})};
  const ShoulderPair ok = ChoosePair(sigma_off, kFace, kCameraUp, kHeight, PaperRatios());
  ASSERT_TRUE(ok.found);
  EXPECT_NEAR(ok.score, std::exp(-0.5), 1e-9);
  PairScoringOptions strict = PaperRatios();
  strict.min_score = 0.7;
  EXPECT_FALSE(ChoosePair(sigma_off, kFace, kCameraUp, kHeight, strict).found);
}

TEST(ShoulderOptionsTest, DefaultsAreValidAndBadValuesAreRejected) {
  std::string error;
  EXPECT_TRUE(ShoulderDetectionOptions{}.IsValid(&error)) << error;
  EXPECT_TRUE(PairScoringOptions{}.IsValid(&error)) << error;
  ShoulderDetectionOptions d;
  d.pixel_stride = 0;
  EXPECT_FALSE(d.IsValid(&error));
  EXPECT_NE(error.find("pixel_stride"), std::string::npos) << error;
  d = {};
  d.max_sphere_radius_h = 0.5 * d.min_sphere_radius_h;
  EXPECT_FALSE(d.IsValid(&error));
  EXPECT_NE(error.find("max_sphere_radius_h"), std::string::npos) << error;
  PairScoringOptions p;
  p.min_score = 1.5;
  EXPECT_FALSE(p.IsValid(&error));
  EXPECT_NE(error.find("min_score"), std::string::npos) << error;
}

}  // namespace
}  // namespace posebench::torso_rgbd
