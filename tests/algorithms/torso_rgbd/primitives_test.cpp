// Paper 000's primitives: the bounded sphere fit and the ellipsoid of eq. 1-2 with its ray
// pseudo-distance (eq. 3-5) and adaptive-step fit, against shapes built by hand.
#include "algorithms/torso_rgbd/primitives.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "algorithms/common/random.h"
#include "algorithms/common/rotation.h"

namespace posebench::torso_rgbd {
namespace {

Eigen::Matrix3d YawPitch(double yaw_rad, double pitch_rad) {
  return (Eigen::AngleAxisd(yaw_rad, Eigen::Vector3d::UnitY()) * Eigen::AngleAxisd(pitch_rad, Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

// Points on the part of an ellipsoid's surface a camera at the origin sees (normals towards
// it), with Gaussian noise of sigma_m along each axis.
std::vector<Eigen::Vector3d> VisibleSurface(const Ellipsoid& e, int n, double sigma_m, common::Random* random) {
  std::vector<Eigen::Vector3d> points;
  const Eigen::Matrix3d axes = e.R.transpose();
  while (static_cast<int>(points.size()) < n) {
    const double u = random->Uniform(-1.0, 1.0), phi = random->Uniform(-common::kPi, common::kPi);
    const double s = std::sqrt(1.0 - u * u);
    const Eigen::Vector3d unit(s * std::cos(phi), s * std::sin(phi), u);
    const Eigen::Vector3d local = unit.cwiseProduct(e.semi_axes_m);
    const Eigen::Vector3d p = e.centre_m + axes * local;
    const Eigen::Vector3d normal = axes * unit.cwiseQuotient(e.semi_axes_m.cwiseProduct(e.semi_axes_m));
    if (normal.dot(-p) <= 0.0) continue;  // facing away from the camera
    points.push_back(p + Eigen::Vector3d(random->Normal(), random->Normal(), random->Normal()) * sigma_m);
  }
  return points;
}

TEST(EllipsoidTest, KIsOneOnTheSurfaceAndThePseudoDistanceIsEquationFive) {
  Ellipsoid e;
  e.centre_m = Eigen::Vector3d(0.1, -0.2, 2.0);
  e.R = YawPitch(0.4, -0.2).transpose();
  e.semi_axes_m = Eigen::Vector3d(0.2, 0.3, 0.1);
  const Eigen::Matrix3d axes = e.R.transpose();
  const Eigen::Vector3d on = e.centre_m + axes * Eigen::Vector3d(0.0, 0.3, 0.0);
  EXPECT_NEAR(e.K(on), 1.0, 1e-12);
  // Hand-made point: twice as far from C as the surface along the b axis. K = 4, t = 1 - 1/2,
  // the ray meets the surface half way to C: distance |P - C| / 2 = 0.3.
  const Eigen::Vector3d p = e.centre_m + axes * Eigen::Vector3d(0.0, 0.6, 0.0);
  EXPECT_NEAR(e.K(p), 4.0, 1e-12);
  EXPECT_NEAR(PseudoDistance(e, p), 0.3, 1e-12);
  EXPECT_LE((PseudoClosestPoint(e, p) - on).norm(), 1e-12);
  // Inside: K = 1/4 at a quarter of the way along c... (0, 0, 0.05): K = 0.25, t = 1 - 2 = -1,
  // the point beyond P away from C: distance |P - C| = 0.05.
  const Eigen::Vector3d q = e.centre_m + axes * Eigen::Vector3d(0.0, 0.0, 0.05);
  EXPECT_NEAR(e.K(q), 0.25, 1e-12);
  EXPECT_NEAR(PseudoDistance(e, q), 0.05, 1e-12);
  EXPECT_NEAR(e.K(PseudoClosestPoint(e, q)), 1.0, 1e-12);
  // Eq. 5 for a general point: t = 1 - sqrt(1/K), X = P + t (C - P) lies on the surface.
  const Eigen::Vector3d g(0.35, 0.1, 1.7);
  const double t = 1.0 - std::sqrt(1.0 / e.K(g));
  const Eigen::Vector3d x = g + t * (e.centre_m - g);
  EXPECT_NEAR(e.K(x), 1.0, 1e-12);
  EXPECT_NEAR(PseudoDistance(e, g), (x - g).norm(), 1e-12);
  EXPECT_NEAR(PseudoDistanceCost(e, {p, q}), 0.3 * 0.3 + 0.05 * 0.05, 1e-12);
}

TEST(EllipsoidFitTest, RecoversAKnownTorsoFromItsVisibleSurface) {
  common::Random random_stream(7);
  common::Random* random = &random_stream;
  Ellipsoid truth;
  truth.centre_m = Eigen::Vector3d(0.05, 0.1, 2.5);
  truth.R = YawPitch(0.25, 0.1).transpose();
  truth.semi_axes_m = Eigen::Vector3d(0.17, 0.30, 0.11);
  const std::vector<Eigen::Vector3d> points = VisibleSurface(truth, 600, 0.004, random);

  // The start: 0.1 rad off in yaw, 3 cm off in place, sizes 10 % off.
  Ellipsoid start = truth;
  start.R = YawPitch(0.15, 0.05).transpose();
  start.centre_m += Eigen::Vector3d(0.03, -0.02, 0.03);
  start.semi_axes_m *= 1.1;
  EllipsoidFitOptions options;
  options.max_iterations = 40;
  const EllipsoidFitSummary fit = FitEllipsoid(points, start, options);
  ASSERT_TRUE(fit.Usable());
  EXPECT_LT(fit.final_cost_m2, fit.initial_cost_m2);
  // The depth noise is 4 mm: the fit's RMS is about that, the model exact.
  EXPECT_LT(fit.rms_m, 0.006);
  const Eigen::Vector3d a_fit = fit.ellipsoid.Axis(0), a_true = truth.Axis(0);
  EXPECT_GT(std::abs(a_fit.dot(a_true)), std::cos(common::DegToRad(3.0)));
  EXPECT_LT((fit.ellipsoid.centre_m - truth.centre_m).norm(), 0.02);
}

// The rotation prior holds the fit to the start's orientation in proportion to its weight:
// none recovers a torso turned 0.3 rad from the start; a heavy one (a turn costing every point
// far more than its noise) keeps it near the start; a light one ends between. The summary's
// costs are eq. 3's alone, prior or not.
TEST(EllipsoidFitTest, TheRotationPriorHoldsTheTurnNearTheStart) {
  common::Random random(11);
  Ellipsoid truth;
  truth.centre_m = Eigen::Vector3d(0.0, 0.1, 2.5);
  truth.R = YawPitch(0.3, 0.0).transpose();
  truth.semi_axes_m = Eigen::Vector3d(0.17, 0.30, 0.11);
  const std::vector<Eigen::Vector3d> points = VisibleSurface(truth, 600, 0.004, &random);
  Ellipsoid start = truth;
  start.R = YawPitch(0.0, 0.0).transpose();
  // The angle between the fit's axes and the start's (which are the camera's).
  auto turned_rad = [&](const Ellipsoid& e) { return Eigen::AngleAxisd(e.R.transpose()).angle(); };
  EllipsoidFitOptions options;
  options.max_iterations = 40;
  const EllipsoidFitSummary free = FitEllipsoid(points, start, options);
  EXPECT_NEAR(turned_rad(free.ellipsoid), 0.3, 0.05);
  options.rotation_prior_m_per_rad = 1.0;  // 0.1 rad costs every point 10 cm
  const EllipsoidFitSummary held = FitEllipsoid(points, start, options);
  EXPECT_LT(turned_rad(held.ellipsoid), 0.05);
  options.rotation_prior_m_per_rad = 0.01;
  const EllipsoidFitSummary light = FitEllipsoid(points, start, options);
  EXPECT_GT(turned_rad(light.ellipsoid), turned_rad(held.ellipsoid) + 0.02);
  EXPECT_LT(turned_rad(light.ellipsoid), turned_rad(free.ellipsoid) - 0.02);
  // Held off the points' best turn, the fit fits them worse; its reported cost is eq. 3's.
  EXPECT_GT(held.final_cost_m2, free.final_cost_m2);
  EXPECT_NEAR(held.final_cost_m2, PseudoDistanceCost(held.ellipsoid, points), 1e-12);
  EXPECT_NEAR(held.initial_cost_m2, PseudoDistanceCost(start, points), 1e-12);
  options.rotation_prior_m_per_rad = -0.1;
  std::string error;
  EXPECT_FALSE(options.IsValid(&error));
  EXPECT_NE(error.find("rotation_prior_m_per_rad"), std::string::npos) << error;
}

TEST(EllipsoidFitTest, TooFewPointsIsNoFit) {
  Ellipsoid start;
  const EllipsoidFitSummary fit = FitEllipsoid({Eigen::Vector3d::Zero(), Eigen::Vector3d::Ones()}, start, {});
  EXPECT_EQ(fit.termination, EllipsoidFitTermination::kTooFewPoints);
  EXPECT_FALSE(fit.Usable());
}

TEST(SphereFitTest, RecoversAShoulderFromTheCapACameraSees) {
  common::Random random_stream(3);
  common::Random* random = &random_stream;
  const Eigen::Vector3d centre(0.2, -0.3, 2.2);
  const double radius = 0.05;
  std::vector<Eigen::Vector3d> points;
  const Eigen::Vector3d view = centre.normalized();
  // The cap within 60 degrees of the camera-facing pole, 2 mm noise.
  while (points.size() < 300) {
    Eigen::Vector3d d(random->Normal(), random->Normal(), random->Normal());
    d.normalize();
    if (d.dot(-view) < std::cos(common::DegToRad(60.0))) continue;
    points.push_back(centre + d * radius + Eigen::Vector3d(random->Normal(), random->Normal(), random->Normal()) * 0.002);
  }
  SphereFitOptions options;
  options.min_radius_m = 0.03;
  options.max_radius_m = 0.08;
  const SphereFit fit = FitSphere(points, view, options);
  ASSERT_TRUE(fit.ok);
  EXPECT_LT((fit.centre_m - centre).norm(), 0.01);
  EXPECT_NEAR(fit.radius_m, radius, 0.01);
  EXPECT_LT(fit.rms_m, 0.004);
}

TEST(SphereFitTest, AFlatPatchGivesABoundedSphereBehindIt) {
  // A plane 2 m away: no sphere fits; the radius is held at its bound and the centre stays
  // behind the patch, not slid along it.
  std::vector<Eigen::Vector3d> points;
  for (int i = -5; i <= 5; ++i)
    for (int j = -5; j <= 5; ++j) points.emplace_back(0.01 * i, 0.01 * j, 2.0);
  SphereFitOptions options;
  options.min_radius_m = 0.03;
  options.max_radius_m = 0.06;
  const SphereFit fit = FitSphere(points, Eigen::Vector3d::UnitZ(), options);
  ASSERT_TRUE(fit.ok);
  EXPECT_TRUE(fit.radius_clamped);
  EXPECT_NEAR(fit.radius_m, 0.06, 1e-12);
  EXPECT_GT(fit.centre_m.z(), 2.0);
  EXPECT_LT(std::hypot(fit.centre_m.x(), fit.centre_m.y()), 0.02);
}

TEST(SphereFitTest, FewerThanFourPointsIsNoFit) {
  EXPECT_FALSE(FitSphere({Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY()},
                         Eigen::Vector3d::UnitZ(), {})
                   .ok);
}

}  // namespace
}  // namespace posebench::torso_rgbd
