#include "algorithms/common/rotation.h"

#include <gtest/gtest.h>

#include "algorithms/common/random.h"

namespace posebench::common {
namespace {

Eigen::Matrix3d R(int axis, double angle) {
  return Eigen::AngleAxisd(angle, Eigen::Vector3d::Unit(axis)).toRotationMatrix();
}

TEST(RotationTest, TaitBryanRoundTripsForAllSixOrders) {
  const int orders[6][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
  Random rng(11);
  for (const auto& o : orders) {
    for (int t = 0; t < 100; ++t) {
      const Eigen::Vector3d a(rng.Uniform(-3.1, 3.1), rng.Uniform(-1.5, 1.5), rng.Uniform(-3.1, 3.1));
      const Eigen::Matrix3d m = R(o[0], a[0]) * R(o[1], a[1]) * R(o[2], a[2]);
      const Eigen::Vector3d b = DecomposeTaitBryan(m, o[0], o[1], o[2]);
      EXPECT_LT((b - a).cwiseAbs().maxCoeff(), 1e-9);
    }
  }
}

TEST(RotationTest, GimbalLockStillReproducesTheRotation) {
  const Eigen::Matrix3d m = R(0, 0.3) * R(2, kPi / 2) * R(1, 0.2);
  const Eigen::Vector3d b = DecomposeTaitBryan(m, 0, 2, 1);
  EXPECT_LT((R(0, b[0]) * R(2, b[1]) * R(1, b[2]) - m).norm(), 1e-9);
}

TEST(RotationTest, TwistAngleAndWrap) {
  const Eigen::Vector3d axis = Eigen::Vector3d::UnitX();
  const Eigen::Quaterniond twist(Eigen::AngleAxisd(0.8, axis));
  const Eigen::Quaterniond swing(Eigen::AngleAxisd(0.5, Eigen::Vector3d::UnitY()));
  EXPECT_NEAR(TwistAngle(twist, axis), 0.8, 1e-12);
  EXPECT_NEAR(TwistAngle(Eigen::Quaterniond(Eigen::AngleAxisd(-2.5, axis)), axis), -2.5, 1e-12);
  // The swing part about a perpendicular axis adds no twist.
  EXPECT_NEAR(TwistAngle(swing, axis), 0.0, 1e-12);
  EXPECT_NEAR(WrapAngle(3 * kPi / 2), -kPi / 2, 1e-12);
  EXPECT_NEAR(WrapAngle(-kPi), kPi, 1e-12);
  EXPECT_NEAR(WrapAngle(kPi), kPi, 1e-12);
}

TEST(RandomTest, StreamsAreDeterministicAndIndependent) {
  Random a = Random::Stream(42, "noise");
  Random b = Random::Stream(42, "noise");
  Random c = Random::Stream(42, "motion");
  bool differs = false;
  for (int i = 0; i < 100; ++i) {
    const auto x = a.NextU32();
    EXPECT_EQ(x, b.NextU32());
    differs |= x != c.NextU32();
  }
  EXPECT_TRUE(differs);
}

TEST(RandomTest, NormalHasUnitMomentsAndUniformIsInRange) {
  Random rng(5);
  double sum = 0, sum2 = 0;
  const int n = 200000;
  for (int i = 0; i < n; ++i) {
    const double x = rng.Normal();
    sum += x;
    sum2 += x * x;
  }
  // 200k samples: the standard error of the mean is 0.0022, of the variance about 0.003.
  EXPECT_NEAR(sum / n, 0.0, 0.01);
  EXPECT_NEAR(sum2 / n, 1.0, 0.015);
  for (int i = 0; i < 1000; ++i) {
    const double u = rng.Uniform();
    EXPECT_GE(u, 0.0);
    EXPECT_LT(u, 1.0);
    EXPECT_LT(rng.UniformInt(7), 7u);
  }
}

}  // namespace
}  // namespace posebench::common
