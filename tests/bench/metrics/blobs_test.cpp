#include "bench/metrics/blobs.h"

#include <gtest/gtest.h>

#include <cmath>

namespace posebench::bench::metrics {
namespace {

using C = BlobClass;
using P = Eigen::Vector2d;

TrueBlob Box(int id, C c, double x0, double y0, double x1, double y1) {
  return {id, c, P(x0, y0), P(x1, y1)};
}
EstimatedBlob At(int track, C c, double x, double y) { return {track, c, P(x, y)}; }

TEST(MetricsBlobs, MatchIsGreedyByDistanceToBoxCentre) {
  // t0 box (0,0)-(10,10), centre (5,5); t1 box (4,0)-(20,10), centre (12,5).
  // e0 (6,5): d^2 to t0 = 1, to t1 = 36; e1 (9,5): d^2 to t0 = 16, to t1 = 9.
  // Sorted pairs: (1, t0, e0), (9, t1, e1), ... -> t0-e0 then t1-e1.
  const auto m = MatchBlobs({Box(1, C::kFace, 0, 0, 10, 10), Box(2, C::kFace, 4, 0, 20, 10)},
                            {At(7, C::kFace, 6, 5), At(8, C::kFace, 9, 5)});
  ASSERT_EQ(m.size(), 2u);
  EXPECT_EQ(m[0].truth_index, 0);
  EXPECT_EQ(m[0].estimate_index, 0);
  EXPECT_EQ(m[1].truth_index, 1);
  EXPECT_EQ(m[1].estimate_index, 1);
}

TEST(MetricsBlobs, MatchTiesGoToLowerIndex) {
  // Two estimates 1 px either side of the box centre: equal distance, e0 wins; e1 unmatched.
  const auto a = MatchBlobs({Box(1, C::kFace, 0, 0, 10, 10)},
                            {At(7, C::kFace, 4, 5), At(8, C::kFace, 6, 5)});
  ASSERT_EQ(a.size(), 1u);
  EXPECT_EQ(a[0].estimate_index, 0);
  // Two identical true boxes and one estimate: t0 wins.
  const auto b = MatchBlobs({Box(1, C::kFace, 0, 0, 10, 10), Box(2, C::kFace, 0, 0, 10, 10)},
                            {At(7, C::kFace, 5, 5)});
  ASSERT_EQ(b.size(), 1u);
  EXPECT_EQ(b[0].truth_index, 0);
  // Centre on the box edge is inside; just outside is not.
  EXPECT_EQ(MatchBlobs({Box(1, C::kFace, 0, 0, 10, 10)}, {At(7, C::kFace, 10, 10)}).size(), 1u);
  EXPECT_EQ(MatchBlobs({Box(1, C::kFace, 0, 0, 10, 10)}, {At(7, C::kFace, 10.5, 5)}).size(), 0u);
}

TEST(MetricsBlobs, SequenceByHand) {
  // A = id 1 face, box (0,0)-(10,10); B = id 2 left hand, box (20,0)-(30,10).
  const TrueBlob a = Box(1, C::kFace, 0, 0, 10, 10);
  const TrueBlob b = Box(2, C::kLeftHand, 20, 0, 30, 10);
  // f0: est 100 face (5,5) -> A ok; 200 right hand (26,5) -> B, wrong class; 300 (50,50) FP.
  // f1: no estimate: A and B missed.
  // f2: 100 (4,4) -> A; 201 left (25,5) -> B, track 200 -> 201: identity switch 1.
  // f3: empty answer: A and B missed.
  // f4: truth A only; 100 (5,5) d^2 0 and 999 (6,6) d^2 2 both in A: 100 matched, 999 FP.
  // f5: truth A; 555 face (5,5) -> A, track 100 -> 555: identity switch 2.
  // True 2+2+2+2+1+1 = 10; estimated 3+0+2+0+2+1 = 8; matched 2+0+2+0+1+1 = 6.
  // Detection 6/10 = 60 %; precision 6/8 = 75 %; missed 4; FP 2.
  // Classes: 5 of 6 matched right (B in f0 wrong): 83.33 %. Face: 6 true, 4 matched (f0, f2,
  // f4, f5) -> 66.67 %; left hand: 4 true, 2 matched -> 50 %; right hand: none -> NaN.
  const std::vector<std::vector<TrueBlob>> truth = {{a, b}, {a, b}, {a, b}, {a, b}, {a}, {a}};
  const std::vector<std::optional<std::vector<EstimatedBlob>>> est = {
      std::vector<EstimatedBlob>{At(100, C::kFace, 5, 5), At(200, C::kRightHand, 26, 5),
                                 At(300, C::kFace, 50, 50)},
      std::nullopt,
      std::vector<EstimatedBlob>{At(100, C::kFace, 4, 4), At(201, C::kLeftHand, 25, 5)},
      std::vector<EstimatedBlob>{},
      std::vector<EstimatedBlob>{At(100, C::kFace, 5, 5), At(999, C::kFace, 6, 6)},
      std::vector<EstimatedBlob>{At(555, C::kFace, 5, 5)},
  };
  const BlobTrackingSummary s = BlobTracking(est, truth);
  EXPECT_EQ(s.frames_total, 6);
  EXPECT_EQ(s.frames_with_estimate, 5);
  EXPECT_EQ(s.true_blobs, 10);
  EXPECT_EQ(s.estimated_blobs, 8);
  EXPECT_EQ(s.matched, 6);
  EXPECT_EQ(s.missed, 4);
  EXPECT_EQ(s.false_positives, 2);
  EXPECT_DOUBLE_EQ(s.detection_rate_percent, 60.0);
  EXPECT_DOUBLE_EQ(s.precision_percent, 75.0);
  EXPECT_EQ(s.correctly_classified, 5);
  EXPECT_DOUBLE_EQ(s.classification_accuracy_percent, 500.0 / 6.0);
  const int f = static_cast<int>(C::kFace), l = static_cast<int>(C::kLeftHand),
            r = static_cast<int>(C::kRightHand);
  EXPECT_EQ(s.confusion[f][f], 4);
  EXPECT_EQ(s.confusion[l][r], 1);
  EXPECT_EQ(s.confusion[l][l], 1);
  EXPECT_EQ(s.true_blobs_per_class[f], 6);
  EXPECT_EQ(s.matched_per_class[f], 4);
  EXPECT_DOUBLE_EQ(s.detection_rate_per_class_percent[f], 400.0 / 6.0);
  EXPECT_DOUBLE_EQ(s.detection_rate_per_class_percent[l], 50.0);
  EXPECT_TRUE(std::isnan(s.detection_rate_per_class_percent[r]));
  EXPECT_EQ(s.identity_switches, 2);
}

TEST(MetricsBlobs, GapDoesNotResetIdentity) {
  // A matched to 100 in f0, missed in f1, matched to 100 again in f2: no switch; then 101 in f3.
  const TrueBlob a = Box(1, C::kFace, 0, 0, 10, 10);
  const BlobTrackingSummary s = BlobTracking(
      {std::vector<EstimatedBlob>{At(100, C::kFace, 5, 5)}, std::vector<EstimatedBlob>{},
       std::vector<EstimatedBlob>{At(100, C::kFace, 5, 5)},
       std::vector<EstimatedBlob>{At(101, C::kFace, 5, 5)}},
      {{a}, {a}, {a}, {a}});
  EXPECT_EQ(s.identity_switches, 1);
  EXPECT_EQ(s.matched, 3);
}

TEST(MetricsBlobs, KeptCorrespondenceOutranksANearerTrack) {
  // CLEAR MOT's first step: the face keeps track 100 while 100's centre is still in its box,
  // though a hand track (200) passing over the face comes nearer the box centre; when 100
  // leaves the box the face takes 200 (one switch), and keeps it when 100 comes back.
  const TrueBlob a = Box(1, C::kFace, 0, 0, 10, 10);
  const BlobTrackingSummary s = BlobTracking(
      {std::vector<EstimatedBlob>{At(100, C::kFace, 4, 4)},
       std::vector<EstimatedBlob>{At(200, C::kRightHand, 5, 5), At(100, C::kFace, 8, 8)},
       std::vector<EstimatedBlob>{At(100, C::kFace, 9, 9), At(200, C::kRightHand, 5, 5)},
       std::vector<EstimatedBlob>{At(100, C::kFace, 12, 12), At(200, C::kRightHand, 5, 5)},
       std::vector<EstimatedBlob>{At(100, C::kFace, 5, 5), At(200, C::kRightHand, 6, 6)}},
      {{a}, {a}, {a}, {a}, {a}});
  EXPECT_EQ(s.identity_switches, 1);
  EXPECT_EQ(s.matched, 5);
  EXPECT_EQ(s.correctly_classified, 3);  // f0-f2 with 100; f3-f4 with the hand track
  EXPECT_EQ(s.matched_per_frame, (std::vector<int>{1, 1, 1, 1, 1}));
  // Without the history the nearest track wins, frame by frame.
  const auto greedy = MatchBlobs({a}, {At(200, C::kRightHand, 5, 5), At(100, C::kFace, 8, 8)});
  ASSERT_EQ(greedy.size(), 1u);
  EXPECT_EQ(greedy[0].estimate_index, 0);
}

TEST(MetricsBlobs, EmptyIsNaN) {
  const BlobTrackingSummary s = BlobTracking({}, {});
  EXPECT_EQ(s.frames_total, 0);
  EXPECT_TRUE(std::isnan(s.detection_rate_percent));
  EXPECT_TRUE(std::isnan(s.precision_percent));
  EXPECT_TRUE(std::isnan(s.classification_accuracy_percent));
  EXPECT_EQ(s.identity_switches, 0);
}

TEST(MetricsBlobsDeathTest, BadInputsAbort) {
  const TrueBlob a = Box(1, C::kFace, 0, 0, 10, 10);
  EXPECT_DEATH(BlobTracking({std::nullopt}, {}), "");
  EXPECT_DEATH(BlobTracking({std::nullopt}, {{a, a}}), "");  // duplicate true id in a frame
}

}  // namespace
}  // namespace posebench::bench::metrics

namespace posebench::bench::metrics {
namespace {

// One object's visible view in camera `camera`: box (x0, y0)-(x1, y1).
TrueBlob ObjectView(int object_id, int camera, double x0, double y0, double x1, double y1) {
  TrueBlob t;
  t.id = camera * 256 + object_id;
  t.blob_class = BlobClass::kObject;
  t.box_min_px = Eigen::Vector2d(x0, y0);
  t.box_max_px = Eigen::Vector2d(x1, y1);
  t.camera = camera;
  t.object_id = object_id;
  return t;
}
EstimatedBlob ObjectAt(int track, int camera, double x, double y) {
  return {track, BlobClass::kObject, Eigen::Vector2d(x, y), camera};
}

TEST(MetricsObjects, RatesPerViewAndPerObjectPrecisionAndSwitches) {
  // Bottle 1 in cameras 0 and 1, bottle 2 in camera 0 only, over four frames.
  const TrueBlob b1c0 = ObjectView(1, 0, 0, 0, 10, 30), b1c1 = ObjectView(1, 1, 50, 0, 60, 30);
  const TrueBlob b2c0 = ObjectView(2, 0, 100, 0, 110, 30);
  std::vector<std::vector<TrueBlob>> truth = {{b1c0, b1c1, b2c0}, {b1c0, b1c1, b2c0}, {b1c0, b2c0}, {b1c0, b2c0}};
  std::vector<std::optional<std::vector<EstimatedBlob>>> est(4);
  // Frame 0: bottle 1 found in both cameras (camera 1's centre in camera 1's box; the same
  // point in camera 0 would be no match), bottle 2 found; one blob far off.
  est[0] = std::vector<EstimatedBlob>{ObjectAt(5, 0, 5, 15), ObjectAt(6, 1, 55, 15), ObjectAt(7, 0, 105, 15),
                                      ObjectAt(8, 0, 300, 300)};
  // Frame 1: no estimate: three views missed.
  // Frame 2: bottle 1 found by another track (a switch); bottle 2 missed (its blob in camera 1).
  est[2] = std::vector<EstimatedBlob>{ObjectAt(9, 0, 5, 15), ObjectAt(7, 1, 105, 15)};
  // Frame 3: both found, bottle 1 by track 9 again (no new switch).
  est[3] = std::vector<EstimatedBlob>{ObjectAt(9, 0, 5, 15), ObjectAt(7, 0, 105, 15)};
  const ObjectTrackingSummary s = ObjectTracking(est, truth);
  EXPECT_EQ(s.true_views, 10);
  EXPECT_EQ(s.matched, 6);
  EXPECT_EQ(s.estimated_blobs, 8);
  EXPECT_DOUBLE_EQ(s.detection_rate_percent, 60.0);
  EXPECT_DOUBLE_EQ(s.precision_percent, 75.0);
  ASSERT_EQ(s.per_object.size(), 2u);
  EXPECT_EQ(s.per_object[0].object_id, 1);
  EXPECT_EQ(s.per_object[0].views, 6);
  EXPECT_EQ(s.per_object[0].matched, 4);
  EXPECT_EQ(s.per_object[1].views, 4);
  EXPECT_EQ(s.per_object[1].matched, 2);
  // The 95 % is per bottle: the least-tracked one is bottle 2, at 50 %.
  EXPECT_DOUBLE_EQ(s.worst_detection_rate_percent, 50.0);
  EXPECT_EQ(s.worst_object_id, 2);
  EXPECT_EQ(s.identity_switches, 1);
}

TEST(MetricsObjects, NothingVisibleGivesNaN) {
  const ObjectTrackingSummary s = ObjectTracking({std::nullopt, std::vector<EstimatedBlob>{}}, {{}, {}});
  EXPECT_EQ(s.true_views, 0);
  EXPECT_TRUE(std::isnan(s.detection_rate_percent));
  EXPECT_TRUE(std::isnan(s.worst_detection_rate_percent));
  EXPECT_TRUE(std::isnan(s.precision_percent));
  EXPECT_EQ(s.worst_object_id, 0);
}

}  // namespace
}  // namespace posebench::bench::metrics
