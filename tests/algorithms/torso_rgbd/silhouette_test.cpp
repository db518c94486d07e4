// Paper 000's silhouette (section 2.1) and its curvature (section 2.2): the closed cubic spline
// against shapes whose curvature is known in closed form, and the extractor on a hand-made
// depth image of an upper body (synthetic_person.h) whose outline, neck and shoulders are known.
#include "algorithms/torso_rgbd/silhouette.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "tests/algorithms/torso_rgbd/synthetic_person.h"

namespace posebench::torso_rgbd {
namespace {

constexpr double kPi = 3.14159265358979323846;

// n samples of a circle, counter-clockwise in (x, y) (a positive shoelace area), or clockwise.
std::vector<Eigen::Vector2d> Circle(const Eigen::Vector2d& centre, double radius, int n, bool counter_clockwise) {
  std::vector<Eigen::Vector2d> points;
  for (int i = 0; i < n; ++i) {
    const double a = 2.0 * kPi * i / n * (counter_clockwise ? 1.0 : -1.0);
    points.push_back(centre + radius * Eigen::Vector2d(std::cos(a), std::sin(a)));
  }
  return points;
}

TEST(FitClosedSplineTest, ACircleHasCurvatureOneOverRadiusWithTheOrientationsSign) {
  const Eigen::Vector2d centre(120.0, 90.0);
  const double radius = 40.0;
  for (const bool ccw : {true, false}) {
    const std::vector<Eigen::Vector2d> outline = Circle(centre, radius, 251, ccw);  // about one per pixel
    const SplineSamples s = FitClosedSpline(outline, 20);
    ASSERT_EQ(s.points.size(), outline.size());
    ASSERT_EQ(s.tangents.size(), outline.size());
    ASSERT_EQ(s.curvature.size(), outline.size());
    // The shoelace area of the 251-gon: pi R^2 less the polygon's shortfall (0.01 %).
    EXPECT_NEAR(s.signed_area, (ccw ? 1.0 : -1.0) * kPi * radius * radius, 0.001 * kPi * radius * radius);
    const double sign = ccw ? 1.0 : -1.0;
    for (std::size_t i = 0; i < outline.size(); ++i) {
      // A uniform cubic B-spline with 20 spans (18 degrees each) is within a few thousandths of
      // a pixel of a circle of 40 px, and its curvature within a few per cent of 1 / R, the
      // second derivative being what a cubic approximates worst (measured: 6e-4 px, 0.8 %).
      EXPECT_NEAR((s.points[i] - centre).norm(), radius, 0.01) << i;
      // Each sample is the spline at its own outline point's parameter, in the outline's order.
      EXPECT_LT((s.points[i] - outline[i]).norm(), 0.02) << i;
      EXPECT_NEAR(s.curvature[i], sign / radius, 0.02 / radius) << i;
      // The tangent is the unit direction of travel: perpendicular to the radius, along the
      // chord to the next sample.
      EXPECT_NEAR(s.tangents[i].norm(), 1.0, 1e-12);
      EXPECT_NEAR(s.tangents[i].dot((s.points[i] - centre).normalized()), 0.0, 1e-3) << i;
      EXPECT_GT(s.tangents[i].dot(outline[(i + 1) % outline.size()] - outline[i]), 0.0) << i;
    }
  }
}

TEST(FitClosedSplineTest, APixelCircleFromOpenCvHasCurvatureNearOneOverRadius) {
  // What the extractor fits: the outline pixels cv::findContours gives of a filled disk.
  cv::Mat mask = cv::Mat::zeros(200, 200, CV_8U);
  cv::circle(mask, cv::Point(100, 100), 40, cv::Scalar(255), cv::FILLED);
  std::vector<std::vector<cv::Point>> contours;
  cv::findContours(mask, contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_NONE);
  ASSERT_EQ(contours.size(), 1u);
  std::vector<Eigen::Vector2d> outline;
  for (const cv::Point& p : contours[0]) outline.emplace_back(p.x, p.y);
  const SplineSamples s = FitClosedSpline(outline, 20);
  ASSERT_EQ(s.points.size(), outline.size());
  const double sign = s.signed_area > 0.0 ? 1.0 : -1.0;
  double mean = 0.0, worst_k = 0.0, worst_r = 0.0;
  for (std::size_t i = 0; i < outline.size(); ++i) {
    worst_k = std::max(worst_k, std::abs(sign * s.curvature[i] * 40.0 - 1.0));
    worst_r = std::max(worst_r, std::abs((s.points[i] - Eigen::Vector2d(100, 100)).norm() - 40.0));
    mean += sign * s.curvature[i];
  }
  mean /= static_cast<double>(outline.size());
  // The contour runs through the boundary pixels' centres, so on the circle to within the
  // staircase (measured: 0.74 px). Its diagonal and straight steps make the arc-length
  // parameter uneven, which ripples the curvature at the knots' scale (measured: 19 % at
  // worst); on average it is 1 / R.
  EXPECT_LT(worst_r, 1.0);
  EXPECT_LT(worst_k, 0.25);
  EXPECT_NEAR(mean, 1.0 / 40.0, 0.03 / 40.0);
  EXPECT_NEAR(mean, 1.0 / 40.0, 0.03 / 40.0);
}

// A square of side 2 h centred at c with corners rounded to radius r, sampled about every
// pixel, counter-clockwise in (x, y); `corners` gets the middle of each rounded corner.
std::vector<Eigen::Vector2d> RoundedSquare(const Eigen::Vector2d& c, double h, double r,
                                           std::vector<Eigen::Vector2d>* corners) {
  std::vector<Eigen::Vector2d> points;
  const double straight = 2.0 * (h - r);
  const int n_straight = static_cast<int>(std::lround(straight));
  const int n_arc = static_cast<int>(std::lround(0.5 * kPi * r));
  // Corner centres in counter-clockwise order, starting at (+, +); each side runs from the
  // previous corner's arc end.
  const Eigen::Vector2d centres[4] = {c + Eigen::Vector2d(h - r, h - r), c + Eigen::Vector2d(-(h - r), h - r),
                                      c + Eigen::Vector2d(-(h - r), -(h - r)), c + Eigen::Vector2d(h - r, -(h - r))};
  for (int k = 0; k < 4; ++k) {
    const double a0 = 0.5 * kPi * k;  // corner k's arc from angle a0 to a0 + 90 degrees
    for (int i = 0; i < n_arc; ++i) {
      const double a = a0 + 0.5 * kPi * i / n_arc;
      points.push_back(centres[k] + r * Eigen::Vector2d(std::cos(a), std::sin(a)));
    }
    corners->push_back(centres[k] + r * Eigen::Vector2d(std::cos(a0 + 0.25 * kPi), std::sin(a0 + 0.25 * kPi)));
    // The side from this arc's end to the next corner's arc start.
    const Eigen::Vector2d from = centres[k] + r * Eigen::Vector2d(std::cos(a0 + 0.5 * kPi), std::sin(a0 + 0.5 * kPi));
    const Eigen::Vector2d dir(std::cos(a0 + kPi), std::sin(a0 + kPi));
    for (int i = 0; i < n_straight; ++i) points.push_back(from + dir * (straight * i / n_straight));
  }
  return points;
}

TEST(FitClosedSplineTest, ARoundedSquaresCurvaturePeaksAtItsCornersAndIsFlatOnItsSides) {
  std::vector<Eigen::Vector2d> corners;
  const Eigen::Vector2d centre(100.0, 100.0);
  const double h = 40.0, r = 8.0;
  const std::vector<Eigen::Vector2d> outline = RoundedSquare(centre, h, r, &corners);
  double perimeter = 0.0;
  for (std::size_t i = 0; i < outline.size(); ++i) perimeter += (outline[(i + 1) % outline.size()] - outline[i]).norm();
  // Knots 4 px apart: the 12.6 px corner arcs span three of them.
  const SplineSamples s = FitClosedSpline(outline, static_cast<int>(std::lround(perimeter / 4.0)));
  ASSERT_EQ(s.curvature.size(), outline.size());
  ASSERT_GT(s.signed_area, 0.0);
  double max_k = 0.0;
  for (const double k : s.curvature) max_k = std::max(max_k, std::abs(k));
  for (const Eigen::Vector2d& corner : corners) {
    // The peak nearest each corner: at it, convex (the orientation's sign) and about 1 / r
    // (the spline cannot follow the jump from 0 to 1 / r exactly and overshoots it; measured:
    // 14 to 19 % above).
    int peak = -1;
    for (int i = 0; i < static_cast<int>(outline.size()); ++i) {
      if ((outline[static_cast<std::size_t>(i)] - corner).norm() > 12.0) continue;
      if (peak < 0 || s.curvature[static_cast<std::size_t>(i)] > s.curvature[static_cast<std::size_t>(peak)]) peak = i;
    }
    ASSERT_GE(peak, 0);
    // Within a knot span (4 px) of the corner's middle: where the peak falls depends on where
    // the knots fall on the corner (measured: 3.4 px at two corners, less at the others).
    EXPECT_LT((s.points[static_cast<std::size_t>(peak)] - corner).norm(), 4.5);
    EXPECT_NEAR(s.curvature[static_cast<std::size_t>(peak)], 1.0 / r, 0.3 / r);
  }
  for (std::size_t i = 0; i < outline.size(); ++i) {
    double to_corner = 1e9;
    for (const Eigen::Vector2d& corner : corners) to_corner = std::min(to_corner, (outline[i] - corner).norm());
    if (to_corner > 20.0) {
      // The middle of the sides: straight, so the curvature is a small fraction of the corners'
      // (the least-squares fit rings a little after each corner; measured: 2.0 % at most).
      EXPECT_LT(std::abs(s.curvature[i]), 0.05 * max_k) << i;
    }
  }
}

TEST(FitClosedSplineTest, TooFewPointsGiveNothing) {
  const SplineSamples s = FitClosedSpline({{0, 0}, {1, 0}, {1, 1}}, 8);
  EXPECT_TRUE(s.points.empty());
  EXPECT_TRUE(s.curvature.empty());
  // All in one place: no length to parametrise.
  EXPECT_TRUE(FitClosedSpline(std::vector<Eigen::Vector2d>(10, Eigen::Vector2d(3, 4)), 8).points.empty());
}

// ---------------------------------------------------------------------------------------------

class SilhouetteExtractorTest : public ::testing::Test {
 protected:
  synthetic::PersonScene scene;
  cv::Mat depth = scene.Depth();
  cv::Mat body = scene.BodyMask(depth);
  FaceArea face = scene.Face();
  // The window ProcessUser would search, clipped to the image as Extract clips it.
  cv::Rect window = scene.Window() & cv::Rect(0, 0, depth.cols, depth.rows);
  double face_width_px = face.WidthPx();
};

TEST_F(SilhouetteExtractorTest, TheMaskIsThePersonAndNotTheWallAndTheOutlineGoesAroundIt) {
  SilhouetteExtractor extractor{SilhouetteOptions{}};
  const Silhouette& s = extractor.Extract(depth, scene.FacePx(), scene.FaceDepthM(), window, face_width_px);
  ASSERT_TRUE(s.ok) << s.failure;
  EXPECT_EQ(s.window, window);
  // Extract clips a window larger than the image itself.
  SilhouetteExtractor other{SilhouetteOptions{}};
  EXPECT_EQ(other.Extract(depth, scene.FacePx(), scene.FaceDepthM(), scene.Window(), face_width_px).window, window);
  ASSERT_EQ(s.mask.size(), depth.size());
  ASSERT_EQ(s.mask.type(), CV_8U);
  // Exactly the body's pixels inside the window: all of them (one connected surface) and no
  // wall pixel (2 m behind).
  cv::Mat expected = cv::Mat::zeros(depth.size(), CV_8U);
  body(window).copyTo(expected(window));
  cv::Mat diff;
  cv::compare(s.mask, expected, diff, cv::CMP_NE);
  EXPECT_EQ(cv::countNonZero(diff), 0);
  EXPECT_EQ(s.area_px, cv::countNonZero(expected));
  EXPECT_GT(s.area_px, 30000);  // the head, neck and the body to 0.45 m below the face: not a sliver

  // One outline sample per pixel of OpenCV's outer contour of the mask.
  std::vector<std::vector<cv::Point>> contours;
  cv::findContours(expected.clone(), contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_NONE);
  ASSERT_EQ(contours.size(), 1u);
  ASSERT_EQ(s.points_px.size(), contours[0].size());
  ASSERT_EQ(s.tangents.size(), s.points_px.size());
  ASSERT_EQ(s.curvature.size(), s.points_px.size());
  // The samples lie on the mask's boundary: distance to the nearest contour pixel. The spline
  // cuts the square neck corners and the window's corners a little (measured: at most 1 px,
  // 0.06 px on average).
  cv::Mat boundary = cv::Mat::zeros(depth.size(), CV_8U);
  cv::drawContours(boundary, contours, 0, cv::Scalar(255), 1);
  cv::Mat dist;
  cv::distanceTransform(255 - boundary, dist, cv::DIST_L2, cv::DIST_MASK_PRECISE);
  double total = 0.0;
  std::vector<cv::Point2f> polygon;
  for (const Eigen::Vector2d& p : s.points_px) {
    const cv::Point q(static_cast<int>(std::lround(p.x())), static_cast<int>(std::lround(p.y())));
    ASSERT_TRUE(cv::Rect(0, 0, depth.cols, depth.rows).contains(q));
    const double d = dist.at<float>(q);
    EXPECT_LT(d, 2.0) << p.transpose();
    total += d;
    polygon.emplace_back(static_cast<float>(p.x()), static_cast<float>(p.y()));
  }
  EXPECT_LT(total / static_cast<double>(s.points_px.size()), 0.3);
  // It goes around the person: the face is inside, the wall beside the arms outside, and it
  // encloses the mask's area (less the half-pixel band between the boundary pixels' centres
  // and the mask's edge).
  const Eigen::Vector2d f = scene.FacePx();
  EXPECT_GT(cv::pointPolygonTest(polygon, cv::Point2f(static_cast<float>(f.x()), static_cast<float>(f.y())), false), 0);
  const Eigen::Vector2d wall = scene.PlanePixel(0.40, 0.0);
  EXPECT_LT(
      cv::pointPolygonTest(polygon, cv::Point2f(static_cast<float>(wall.x()), static_cast<float>(wall.y())), false), 0);
  const double perimeter = cv::arcLength(contours[0], true);
  // (Measured: 16 px^2 off, for a perimeter of 862 px.)
  EXPECT_NEAR(cv::contourArea(polygon), s.area_px - 0.5 * perimeter, 0.1 * perimeter);
  // Unit tangents along the direction of travel (measured: cosine 0.9987 at worst with the
  // chord over four samples).
  const std::size_t n = s.points_px.size();
  for (std::size_t i = 0; i < n; ++i) {
    EXPECT_NEAR(s.tangents[i].norm(), 1.0, 1e-9);
    const Eigen::Vector2d chord = s.points_px[(i + 2) % n] - s.points_px[(i + n - 2) % n];
    EXPECT_GT(s.tangents[i].dot(chord.normalized()), 0.95) << i;
  }
}

TEST_F(SilhouetteExtractorTest, TheNeckIsConcaveAndTheShouldersAndTheHeadConvex) {
  SilhouetteExtractor extractor{SilhouetteOptions{}};
  const Silhouette& s = extractor.Extract(depth, scene.FacePx(), scene.FaceDepthM(), window, face_width_px);
  ASSERT_TRUE(s.ok) << s.failure;
  // The header's convention: concave > 0, convex < 0, times the face width, whichever way the
  // contour runs.
  const double shoulder_radius_px = scene.shoulder[0].radius_m * scene.Fx() / scene.body_z_m;
  for (int side = 0; side < 2; ++side) {
    const int neck = synthetic::NearestIndex(s.points_px, scene.NeckCornerPx(side));
    ASSERT_GE(neck, 0);
    EXPECT_LT((s.points_px[static_cast<std::size_t>(neck)] - scene.NeckCornerPx(side)).norm(), 3.0);
    // A right-angle corner: strongly concave (measured: 12 and 10 face widths^-1, a radius of
    // 4 px); the sign is what matters, the bound only says it is no ripple.
    const double neck_k = s.curvature[static_cast<std::size_t>(neck)];
    EXPECT_GT(neck_k, 3.0) << "side " << side;

    const int shoulder = synthetic::NearestIndex(s.points_px, scene.ShoulderCornerPx(side));
    EXPECT_LT((s.points_px[static_cast<std::size_t>(shoulder)] - scene.ShoulderCornerPx(side)).norm(), 2.0);
    // The quarter circle of the shoulder sphere: -face width / its radius in pixels (-3.0),
    // within the pixel staircase's ripple (the pixel circle's: 20 %; measured: 1.2 of it on
    // either side).
    const double shoulder_k = s.curvature[static_cast<std::size_t>(shoulder)];
    EXPECT_LT(shoulder_k, -0.6 * face_width_px / shoulder_radius_px) << "side " << side;
    EXPECT_GT(shoulder_k, -1.5 * face_width_px / shoulder_radius_px) << "side " << side;

    // Between them the shoulder line is straight: no corner of either sign, only the
    // least-squares fit's ringing between the corners, 4 cm (12 px) clear of each (measured:
    // below 0.12 of the neck's peak, 0.35 of the shoulder's).
    const Eigen::Vector2d from = scene.PlanePixel(side == 0 ? -0.10 : 0.10, -0.20);
    const Eigen::Vector2d to = scene.PlanePixel(side == 0 ? -0.15 : 0.15, -0.20);
    const int a = synthetic::NearestIndex(s.points_px, from), b = synthetic::NearestIndex(s.points_px, to);
    for (int i = std::min(a, b); i <= std::max(a, b); ++i) {
      EXPECT_LT(std::abs(s.curvature[static_cast<std::size_t>(i)]), 0.2 * neck_k) << "side " << side << " at " << i;
      EXPECT_LT(std::abs(s.curvature[static_cast<std::size_t>(i)]), 0.5 * std::abs(shoulder_k)) << "side " << side;
    }
  }
  const Eigen::Vector2d top = scene.Pixel(scene.head.centre_m - Eigen::Vector3d(0.0, scene.head.radius_m, 0.0));
  const int head_top = synthetic::NearestIndex(s.points_px, top);
  EXPECT_LT(s.curvature[static_cast<std::size_t>(head_top)], 0.0);
}

TEST_F(SilhouetteExtractorTest, ASeedOnAHoleStartsFromTheNearestValidPixel) {
  // A 5 x 5 hole in the depth at the face centre: the seed search steps out to the ring round
  // it, and the silhouette is the person less the hole.
  const Eigen::Vector2d f = scene.FacePx();
  const cv::Rect hole(static_cast<int>(std::lround(f.x())) - 2, static_cast<int>(std::lround(f.y())) - 2, 5, 5);
  cv::Mat holed = depth.clone();
  holed(hole).setTo(0.0f);
  SilhouetteExtractor extractor{SilhouetteOptions{}};
  const Silhouette& s = extractor.Extract(holed, f, scene.FaceDepthM(), window, face_width_px);
  ASSERT_TRUE(s.ok) << s.failure;
  EXPECT_EQ(cv::countNonZero(s.mask(hole)), 0);
  cv::Mat expected = cv::Mat::zeros(depth.size(), CV_8U);
  body(window).copyTo(expected(window));
  expected(hole).setTo(0);
  cv::Mat diff;
  cv::compare(s.mask, expected, diff, cv::CMP_NE);
  EXPECT_EQ(cv::countNonZero(diff), 0);
}

TEST(SilhouetteExtractorSeedTest, TheSeedSearchTakesTheNearestValidPixelNotTheFirstInScanOrder) {
  // Two surfaces at the face's depth either side of a band without depth, not connected: the
  // seed's own column and the next are holes; surface A starts 2 px right of the seed, surface
  // B 3 px left of it. The nearest valid pixel is A's, though a scan from the left meets B's
  // column first.
  cv::Mat depth(120, 160, CV_32F, cv::Scalar(0.0f));
  const int sx = 80, sy = 60;
  depth(cv::Rect(sx + 2, 10, 60, 100)).setTo(2.0f);        // A
  depth(cv::Rect(sx - 3 - 59, 10, 60, 100)).setTo(2.02f);  // B
  SilhouetteExtractor extractor{SilhouetteOptions{}};
  const Silhouette& s = extractor.Extract(depth, Eigen::Vector2d(sx, sy), 2.0, cv::Rect(0, 0, 160, 120), 30.0);
  ASSERT_TRUE(s.ok) << s.failure;
  EXPECT_EQ(s.area_px, 60 * 100);
  EXPECT_EQ(cv::countNonZero(s.mask(cv::Rect(sx + 2, 10, 60, 100))), 60 * 100);
  EXPECT_EQ(cv::countNonZero(s.mask(cv::Rect(0, 0, sx, 120))), 0);
}

TEST_F(SilhouetteExtractorTest, NoDepthInTheSeedsNeighbourhoodIsNoSilhouette) {
  SilhouetteExtractor extractor{SilhouetteOptions{}};
  // First a good one, so that the failure below must also clear what it left.
  ASSERT_TRUE(extractor.Extract(depth, scene.FacePx(), scene.FaceDepthM(), window, face_width_px).ok);
  // The window is a 41 x 41 square of zeros round the face in an image that has the person
  // elsewhere.
  const Eigen::Vector2d f = scene.FacePx();
  const cv::Rect blank(static_cast<int>(std::lround(f.x())) - 20, static_cast<int>(std::lround(f.y())) - 20, 41, 41);
  cv::Mat holed = depth.clone();
  holed(blank).setTo(0.0f);
  const Silhouette& s = extractor.Extract(holed, f, scene.FaceDepthM(), blank, face_width_px);
  EXPECT_FALSE(s.ok);
  EXPECT_EQ(s.failure, "no depth at the face");
  EXPECT_EQ(cv::countNonZero(s.mask), 0);
  EXPECT_TRUE(s.points_px.empty());
  EXPECT_TRUE(s.curvature.empty());
  EXPECT_EQ(s.area_px, 0);
}

TEST_F(SilhouetteExtractorTest, OtherFailuresSayWhy) {
  SilhouetteExtractor extractor{SilhouetteOptions{}};
  // A seed outside the window (and the image).
  const Silhouette& outside = extractor.Extract(depth, Eigen::Vector2d(-5, 10), 2.0, window, face_width_px);
  EXPECT_FALSE(outside.ok);
  EXPECT_EQ(outside.failure, "face centre outside the image");
  // Depth there, but nothing within the band of the seed's depth: the wall is 2 m behind.
  const Silhouette& off = extractor.Extract(depth, scene.FacePx(), 3.0, window, face_width_px);
  EXPECT_FALSE(off.ok);
  EXPECT_EQ(off.failure, "no depth at the face");
  // A surface smaller than min_area_px.
  SilhouetteOptions options;
  options.min_area_px = 1000000;
  SilhouetteExtractor strict{options};
  const Silhouette& small = strict.Extract(depth, scene.FacePx(), scene.FaceDepthM(), window, face_width_px);
  EXPECT_FALSE(small.ok);
  EXPECT_NE(small.failure.find("min_area_px"), std::string::npos) << small.failure;
}

// Side on, the near shoulder stands in front of the neck: the head's neighbours below are the
// body's top edge at a depth jump no step joins, and the sensor drops a pixel band along it.
TEST_F(SilhouetteExtractorTest, ATrackedBodySeedJoinsTheBodyBehindADepthJumpIntoOneOutline) {
  synthetic::PersonScene side = scene;
  for (synthetic::PlaneRect& r : side.rects) {
    if (r.y0 > -0.25) r.z_m = 1.8;  // torso and arms 0.2 m nearer than the neck and head
  }
  side.shoulder[0].centre_m.z() = side.shoulder[1].centre_m.z() = 1.8;
  cv::Mat jumped = side.Depth();
  // The dropout band: the two rows where the neck meets the body's top edge.
  const int top_row = static_cast<int>(std::lround(side.Pixel(Eigen::Vector3d(0.0, -0.20, 1.8)).y()));
  jumped.rowRange(top_row - 1, top_row + 1).setTo(0.0f);
  const SilhouetteOptions options;
  ASSERT_GT(0.2, options.max_depth_step_m + options.depth_step_per_m2 * 4.0) << "the jump must be more than a step";

  SilhouetteExtractor extractor{options};
  const Silhouette& head_only = extractor.Extract(jumped, side.FacePx(), side.FaceDepthM(), window, face_width_px);
  ASSERT_TRUE(head_only.ok) << head_only.failure;
  const int head_area = head_only.area_px;
  const Eigen::Vector2d chest_px = side.Pixel(Eigen::Vector3d(0.0, 0.0, 1.8));
  EXPECT_EQ(head_only.mask.at<std::uint8_t>(static_cast<int>(chest_px.y()), static_cast<int>(chest_px.x())), 0);

  // The seed is where a tracker predicts the chest: the joints' depth, behind the surface.
  const SilhouetteExtractor::BodySeed seed{chest_px, 1.9, 0.25};
  const Silhouette& joined = extractor.Extract(jumped, side.FacePx(), side.FaceDepthM(), window, face_width_px, &seed);
  ASSERT_TRUE(joined.ok) << joined.failure;
  EXPECT_EQ(joined.mask.at<std::uint8_t>(static_cast<int>(chest_px.y()), static_cast<int>(chest_px.x())), 255);
  EXPECT_GT(joined.area_px, 5 * head_area);
  // One outline around head and body: it reaches from above the face to the window's bottom.
  double top = 1e9, bottom = -1e9;
  for (const Eigen::Vector2d& p : joined.points_px) {
    top = std::min(top, p.y());
    bottom = std::max(bottom, p.y());
  }
  EXPECT_LT(top, side.FacePx().y() - 0.05 * side.Fx() / 2.0);
  EXPECT_GT(bottom, window.y + window.height - 3);

  // A seed whose depth nothing near it has is no seed: the head alone again.
  const SilhouetteExtractor::BodySeed far_seed{chest_px, 3.0, 0.25};
  EXPECT_EQ(extractor.Extract(jumped, side.FacePx(), side.FaceDepthM(), window, face_width_px, &far_seed).area_px, head_area);
}

TEST(SilhouetteOptionsTest, DefaultsAreValidAndBadValuesAreNamed) {
  std::string error;
  EXPECT_TRUE(SilhouetteOptions{}.IsValid(&error)) << error;
  SilhouetteOptions o;
  o.depth_band_m = 0.0;
  EXPECT_FALSE(o.IsValid(&error));
  EXPECT_NE(error.find("depth_band_m"), std::string::npos) << error;
  o = {};
  o.min_area_px = 0;
  EXPECT_FALSE(o.IsValid(&error));
  EXPECT_NE(error.find("min_area_px"), std::string::npos) << error;
}

}  // namespace
}  // namespace posebench::torso_rgbd
