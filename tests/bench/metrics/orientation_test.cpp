#include "bench/metrics/orientation.h"

#include <gtest/gtest.h>

#include <cmath>

#include "algorithms/common/rotation.h"

namespace posebench::bench::metrics {
namespace {

using common::DegToRad;
constexpr double kTolDeg = 1e-9;

TEST(MetricsOrientation, AngleErrorWrapsAroundPlusMinus180) {
  // 179 vs -179: difference 358 deg wraps to -2 deg; error 2 deg.
  EXPECT_NEAR(common::RadToDeg(AngleErrorRad(DegToRad(179), DegToRad(-179))), 2.0, kTolDeg);
  EXPECT_NEAR(common::RadToDeg(AngleErrorRad(DegToRad(-179), DegToRad(179))), 2.0, kTolDeg);
  // Opposite directions: 180 deg, the largest error.
  EXPECT_NEAR(common::RadToDeg(AngleErrorRad(DegToRad(90), DegToRad(-90))), 180.0, kTolDeg);
  // Angles outside (-180, 180] are fine too: 370 vs 5 -> 5 deg.
  EXPECT_NEAR(common::RadToDeg(AngleErrorRad(DegToRad(370), DegToRad(5))), 5.0, kTolDeg);
}

// est {10, --, 179, -172} deg against truth {0, 0, -179, 170}:
// errors 10, (missing), |wrap(358)| = 2, |wrap(-342)| = 18.
// mean (10 + 2 + 18) / 3 = 10; deviations 0, -8, 8; population var 128 / 3; median 10; max 18.
std::vector<std::optional<double>> Est() {
  return {DegToRad(10), std::nullopt, DegToRad(179), DegToRad(-172)};
}
std::vector<double> Truth() { return {0.0, 0.0, DegToRad(-179), DegToRad(170)}; }

TEST(MetricsOrientation, MeanStdMedianMaxOverEstimatedFramesOnly) {
  const AngleErrorSummary s = OrientationError(Est(), Truth());
  EXPECT_EQ(s.frames_total, 4);
  EXPECT_EQ(s.frames_used, 3);
  EXPECT_NEAR(s.mean_error_deg, 10.0, kTolDeg);
  EXPECT_NEAR(s.std_error_deg, std::sqrt(128.0 / 3.0), kTolDeg);
  EXPECT_NEAR(s.median_error_deg, 10.0, kTolDeg);
  EXPECT_NEAR(s.max_error_deg, 18.0, kTolDeg);
}

TEST(MetricsOrientation, TorsoOrientationCountsMissingFramesAgainstDp) {
  // 3 of 4 frames estimated: DP 75 %; the error is over those 3 only.
  const OrientationSummary s = TorsoOrientation(Est(), Truth());
  EXPECT_EQ(s.detection.frames_total, 4);
  EXPECT_EQ(s.detection.frames_detected, 3);
  EXPECT_DOUBLE_EQ(s.detection.dp_percent, 75.0);
  EXPECT_EQ(s.error.frames_used, 3);
  EXPECT_NEAR(s.error.mean_error_deg, 10.0, kTolDeg);
}

TEST(MetricsOrientation, DetectionPercentageOverAllFrames) {
  // 2 of 5 frames: 40 %.
  const DetectionSummary s = DetectionPercentage({true, false, false, true, false});
  EXPECT_EQ(s.frames_total, 5);
  EXPECT_EQ(s.frames_detected, 2);
  EXPECT_DOUBLE_EQ(s.dp_percent, 40.0);
  EXPECT_EQ(s.false_detections, 0);
}

TEST(MetricsOrientation, DetectionPercentageWithPersonPresent) {
  // present in frames 0, 1, 3 (3 frames); detected there in 0 and 3: 2 / 3; the detection in
  // frame 2 (nobody there) is a false detection.
  const DetectionSummary s =
      DetectionPercentage({true, false, true, true}, {true, true, false, true});
  EXPECT_EQ(s.frames_total, 3);
  EXPECT_EQ(s.frames_detected, 2);
  EXPECT_DOUBLE_EQ(s.dp_percent, 200.0 / 3.0);
  EXPECT_EQ(s.false_detections, 1);
}

TEST(MetricsOrientation, EmptyInputIsNaNWithZeroCounts) {
  const OrientationSummary s = TorsoOrientation({}, {});
  EXPECT_EQ(s.detection.frames_total, 0);
  EXPECT_TRUE(std::isnan(s.detection.dp_percent));
  EXPECT_EQ(s.error.frames_total, 0);
  EXPECT_EQ(s.error.frames_used, 0);
  EXPECT_TRUE(std::isnan(s.error.mean_error_deg));
  EXPECT_TRUE(std::isnan(s.error.std_error_deg));
  EXPECT_TRUE(std::isnan(s.error.median_error_deg));
  EXPECT_TRUE(std::isnan(s.error.max_error_deg));
}

TEST(MetricsOrientation, NoEstimatesGiveDpZeroAndNaNErrors) {
  const OrientationSummary s = TorsoOrientation({std::nullopt, std::nullopt}, {0.0, 1.0});
  EXPECT_DOUBLE_EQ(s.detection.dp_percent, 0.0);
  EXPECT_EQ(s.error.frames_total, 2);
  EXPECT_EQ(s.error.frames_used, 0);
  EXPECT_TRUE(std::isnan(s.error.mean_error_deg));
}

OrientationSummary Row(double dp, double mean, double std_dev) {
  OrientationSummary s;
  s.detection.frames_total = 100;
  s.detection.frames_detected = dp > 0 ? 1 : 0;
  s.detection.dp_percent = dp;
  s.error.frames_used = dp > 0 ? 1 : 0;
  s.error.mean_error_deg = dp > 0 ? mean : kNaN;
  s.error.std_error_deg = dp > 0 ? std_dev : kNaN;
  return s;
}

TEST(MetricsOrientation, AverageReproducesPaper000Table1) {
  // "Ours" columns of paper 000 Table 1, test cases 1-6; the paper's Average row is
  // 96.80 %, 6.23, 5.73: (99.43+97.06+92.30+99.47+98.83+93.76)/6 = 580.85/6 = 96.808,
  // (6.73+6.69+4.88+6.70+3.48+8.92)/6 = 37.40/6 = 6.233, (6.64+8.40+3.15+4.49+2.94+8.80)/6 =
  // 34.42/6 = 5.737.
  const OrientationAverage ours = AverageOverSequences(
      {Row(99.43, 6.73, 6.64), Row(97.06, 6.69, 8.40), Row(92.30, 4.88, 3.15),
       Row(99.47, 6.70, 4.49), Row(98.83, 3.48, 2.94), Row(93.76, 8.92, 8.80)});
  EXPECT_EQ(ours.sequences_total, 6);
  EXPECT_EQ(ours.sequences_used, 6);
  EXPECT_NEAR(ours.dp_percent, 580.85 / 6, 1e-9);
  EXPECT_NEAR(ours.mean_error_deg, 37.40 / 6, 1e-9);
  EXPECT_NEAR(ours.std_error_deg, 34.42 / 6, 1e-9);
  EXPECT_NEAR(ours.dp_percent, 96.80, 0.01);
  EXPECT_NEAR(ours.mean_error_deg, 6.23, 0.005);
  EXPECT_NEAR(ours.std_error_deg, 5.73, 0.01);
  // OpenNI columns: cases 5-6 have DP 0 % and are left out of the average, as the paper does:
  // (88.07+25.35+83.81+77.02)/4 = 274.25/4 = 68.5625 (paper 68.56 %), (9.98+12.31+7.91+10.42)/4
  // = 40.62/4 = 10.155 (paper 10.15), (8.31+8.39+7.13+6.11)/4 = 29.94/4 = 7.485 (paper 7.48).
  const OrientationAverage openni = AverageOverSequences(
      {Row(88.07, 9.98, 8.31), Row(25.35, 12.31, 8.39), Row(83.81, 7.91, 7.13),
       Row(77.02, 10.42, 6.11), Row(0.0, 0.0, 0.0), Row(0.0, 0.0, 0.0)});
  EXPECT_EQ(openni.sequences_total, 6);
  EXPECT_EQ(openni.sequences_used, 4);
  EXPECT_NEAR(openni.dp_percent, 274.25 / 4, 1e-9);
  EXPECT_NEAR(openni.mean_error_deg, 40.62 / 4, 1e-9);
  EXPECT_NEAR(openni.std_error_deg, 29.94 / 4, 1e-9);
}

TEST(MetricsOrientation, AverageOfNothingIsNaN) {
  const OrientationAverage a = AverageOverSequences({Row(0.0, 0.0, 0.0)});
  EXPECT_EQ(a.sequences_used, 0);
  EXPECT_TRUE(std::isnan(a.dp_percent));
  EXPECT_TRUE(std::isnan(a.mean_error_deg));
}

TEST(MetricsOrientationDeathTest, MismatchedLengthsAbort) {
  EXPECT_DEATH(OrientationError({0.0, 0.0}, {0.0}), "");
  EXPECT_DEATH(DetectionPercentage({true}, {true, false}), "");
}

}  // namespace
}  // namespace posebench::bench::metrics
