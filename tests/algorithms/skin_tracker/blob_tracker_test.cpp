#include "algorithms/skin_tracker/blob_tracker.h"

#include <functional>

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

namespace posebench::skin_tracker {
namespace {

constexpr double kFps = 15.0;

// A face (a disc of radius 24 px, still) and a hand (radius 11 px) that passes in front of it
// from left to right at 150 px/s: one blob while they overlap, two before and after.
struct Scene {
  Eigen::Vector2d face{320, 200};
  double face_radius = 24;
  double hand_radius = 11;
  Eigen::Vector2d Hand(int frame) const { return {200.0 + 10.0 * frame, 205.0}; }
  cv::Mat Probability(int frame) const {
    cv::Mat p = cv::Mat::zeros(480, 640, CV_8U);
    cv::circle(p, cv::Point(static_cast<int>(face.x()), static_cast<int>(face.y())), static_cast<int>(face_radius), 255, cv::FILLED);
    const Eigen::Vector2d h = Hand(frame);
    cv::circle(p, cv::Point(static_cast<int>(h.x()), static_cast<int>(h.y())), static_cast<int>(hand_radius), 255, cv::FILLED);
    return p;
  }
};

TEST(BlobTrackerTest, DetectBlobsUsesHysteresis) {
  cv::Mat p = cv::Mat::zeros(100, 100, CV_8U);
  cv::rectangle(p, cv::Rect(10, 10, 20, 20), 60, cv::FILLED);   // low only: no seed
  cv::rectangle(p, cv::Rect(50, 10, 20, 20), 60, cv::FILLED);   // low, with one seed pixel
  p.at<std::uint8_t>(20, 60) = 200;
  cv::rectangle(p, cv::Rect(10, 60, 3, 3), 255, cv::FILLED);    // seed, but too small
  BlobDetectionOptions options;
  options.close_radius_px = 0;
  options.open_radius_px = 0;  // exact pixel counts (the opening takes the squares' corners)
  SkinBlobs blobs;
  DetectBlobs(p, options, &blobs);
  ASSERT_EQ(blobs.blobs.size(), 1u);
  EXPECT_EQ(blobs.blobs[0].area_px, 400);
  EXPECT_NEAR(blobs.blobs[0].centroid_px.x(), 59.5, 1e-9);
  EXPECT_NEAR(blobs.blobs[0].centroid_px.y(), 19.5, 1e-9);
  EXPECT_EQ(blobs.pixels.size(), 400u);
  EXPECT_EQ(blobs.labels.at<int>(20, 60), 1);
  EXPECT_EQ(blobs.labels.at<int>(20, 20), 0);
}

// A face above a shirt whose pattern's blended edges pass for skin: a grid of 1-px lines,
// joined to the face's chin. The opening (after the closing) removes the grid, so the face is
// one compact blob and the grid no blob; a speckled hand (every other pixel skin, as camera
// noise leaves a far hand near the threshold) is closed into a solid blob first and survives.
TEST(BlobTrackerTest, DetectBlobsOpensAwayThinLinesButKeepsSpeckledSkin) {
  cv::Mat p = cv::Mat::zeros(240, 320, CV_8U);
  cv::circle(p, cv::Point(100, 50), 20, 255, cv::FILLED);
  for (int y = 70; y < 200; y += 12) cv::line(p, cv::Point(60, y), cv::Point(140, y), 255, 1);
  for (int x = 60; x <= 140; x += 12) cv::line(p, cv::Point(x, 70), cv::Point(x, 200), 255, 1);
  for (int y = 100; y < 124; ++y) {
    for (int x = 240; x < 260; ++x) {
      if ((x + y) % 2 == 0) p.at<std::uint8_t>(y, x) = 255;
    }
  }
  BlobDetectionOptions options;  // closing radius 2, then opening radius 1
  SkinBlobs blobs;
  DetectBlobs(p, options, &blobs);
  ASSERT_EQ(blobs.blobs.size(), 2u);
  const SkinBlobs::Blob& face = blobs.blobs[0];
  EXPECT_NEAR(face.centroid_px.x(), 100.0, 1.0);
  EXPECT_NEAR(face.centroid_px.y(), 50.0, 2.0);  // no grid pulling it down
  EXPECT_LT(face.box.y + face.box.height, 80);
  const SkinBlobs::Blob& hand = blobs.blobs[1];
  EXPECT_NEAR(hand.centroid_px.x(), 249.5, 1.0);
  EXPECT_GT(hand.area_px, 400);  // closed solid, not the 240 speckles

  // Without the opening the grid hangs from the face as one blob.
  options.open_radius_px = 0;
  DetectBlobs(p, options, &blobs);
  ASSERT_EQ(blobs.blobs.size(), 2u);
  EXPECT_GT(blobs.blobs[0].box.y + blobs.blobs[0].box.height, 190);
}

TEST(BlobTrackerTest, TracksKeepTheirIdentityThroughAMergeAndSplit) {
  const Scene scene;
  BlobTracker tracker;
  BlobDetectionOptions detection;
  SkinBlobs blobs;
  int face_id = 0, hand_id = 0;
  int merged_frames = 0;
  for (int f = 0; f <= 24; ++f) {
    DetectBlobs(scene.Probability(f), detection, &blobs);
    tracker.Track(f / kFps, blobs);
    if (blobs.blobs.size() == 1) ++merged_frames;
    // Every frame: two tracks seen, the first frame's, each where its object is (the hand
    // passes right over the face's centre, so only the identities can tell them apart).
    std::vector<const BlobTrack*> seen;
    for (const BlobTrack& t : tracker.tracks()) {
      if (t.Seen()) seen.push_back(&t);
    }
    ASSERT_EQ(seen.size(), 2u) << "frame " << f;
    if (f == 0) {
      const bool first_is_face = (seen[0]->Centre() - scene.face).norm() < 8.0;
      face_id = seen[first_is_face ? 0 : 1]->id;
      hand_id = seen[first_is_face ? 1 : 0]->id;
    }
    const BlobTrack* face = seen[0]->id == face_id ? seen[0] : seen[1];
    const BlobTrack* hand = seen[0]->id == hand_id ? seen[0] : seen[1];
    ASSERT_EQ(face->id, face_id) << "frame " << f;
    ASSERT_EQ(hand->id, hand_id) << "frame " << f;
    // Each centre follows its object within a few pixels. Merged, the hand lies inside a
    // uniform skin region that says nothing about where in it the hand is: the filter carries
    // it on its speed, and it must stay on the hand (within its radius).
    const double hand_tolerance = f < 2 ? 12.0 : blobs.blobs.size() == 1 ? scene.hand_radius : 6.0;
    EXPECT_LT((hand->Centre() - scene.Hand(f)).norm(), hand_tolerance) << "frame " << f;
    EXPECT_LT((face->Centre() - scene.face).norm(), 8.0) << "frame " << f;
    EXPECT_EQ(face->shares_blob, blobs.blobs.size() == 1) << "frame " << f;
  }
  EXPECT_GE(merged_frames, 5);  // the scene really merges
  // The Kalman velocity of the hand is its speed, 150 px / s to the right.
  for (const BlobTrack& t : tracker.tracks()) {
    if (t.id == hand_id) {
      EXPECT_NEAR(t.Velocity().x(), 150.0, 25.0);
    }
    if (t.id == face_id) {
      EXPECT_LT(t.Velocity().norm(), 25.0);
    }
  }
}

TEST(BlobTrackerTest, ATrackCoastsThroughAShortOcclusionAndEndsAfterALongOne) {
  BlobTracker tracker;
  BlobDetectionOptions detection;
  SkinBlobs blobs;
  cv::Mat p = cv::Mat::zeros(240, 320, CV_8U);
  cv::circle(p, cv::Point(100, 100), 15, 255, cv::FILLED);
  const cv::Mat none = cv::Mat::zeros(240, 320, CV_8U);
  double t = 0.0;
  for (int f = 0; f < 5; ++f, t += 1 / kFps) {
    DetectBlobs(p, detection, &blobs);
    tracker.Track(t, blobs);
  }
  ASSERT_EQ(tracker.tracks().size(), 1u);
  const int id = tracker.tracks()[0].id;
  for (int f = 0; f < 4; ++f, t += 1 / kFps) {  // 0.27 s hidden: coasts
    DetectBlobs(none, detection, &blobs);
    tracker.Track(t, blobs);
    ASSERT_EQ(tracker.tracks().size(), 1u);
    EXPECT_FALSE(tracker.tracks()[0].Seen());
  }
  DetectBlobs(p, detection, &blobs);
  tracker.Track(t, blobs);
  t += 1 / kFps;
  ASSERT_EQ(tracker.tracks().size(), 1u);
  EXPECT_EQ(tracker.tracks()[0].id, id);
  EXPECT_TRUE(tracker.tracks()[0].Seen());
  for (int f = 0; f < 12; ++f, t += 1 / kFps) {  // 0.8 s hidden: ends
    DetectBlobs(none, detection, &blobs);
    tracker.Track(t, blobs);
  }
  EXPECT_TRUE(tracker.tracks().empty());
}

// Two pieces of one forearm, a gap apart for the first frame, then joined, moving together for
// 2 s; MergeTogether with keep_apart after each frame. The tracks at the end.
std::vector<BlobTrack> TwoPiecesMovingTogether(
    const std::function<bool(const BlobTrack&, const BlobTrack&)>& keep_apart) {
  BlobTrackerOptions options;
  options.merge_after_s = 1.0;
  BlobTracker tracker(options);
  BlobDetectionOptions detection;
  detection.close_radius_px = 0;
  detection.open_radius_px = 0;  // the rectangles' corners stay: exact pixel counts
  SkinBlobs blobs;
  for (int f = 0; f < 30; ++f) {
    cv::Mat p = cv::Mat::zeros(240, 320, CV_8U);
    const int x = 60 + 2 * f;
    cv::rectangle(p, cv::Rect(x, 100, 30, 14), 255, cv::FILLED);
    cv::rectangle(p, cv::Rect(x + (f == 0 ? 34 : 30), 100, 30, 14), 255, cv::FILLED);
    DetectBlobs(p, detection, &blobs);
    tracker.Track(f / kFps, blobs);
    tracker.MergeTogether(f / kFps, keep_apart);
    if (f == 0) {
      EXPECT_EQ(tracker.tracks().size(), 2u);
    }
  }
  return tracker.tracks();
}

TEST(BlobTrackerTest, TwoPiecesOfOneObjectMovingTogetherBecomeOneTrack) {
  const std::vector<BlobTrack> tracks = TwoPiecesMovingTogether({});
  ASSERT_EQ(tracks.size(), 1u);
  EXPECT_EQ(tracks[0].id, 1);  // the older one stays
  EXPECT_EQ(tracks[0].pixels.size(), 60u * 14u);
}

TEST(BlobTrackerTest, APairTheCallerKeepsApartIsNotMerged) {
  EXPECT_EQ(TwoPiecesMovingTogether([](const BlobTrack&, const BlobTrack&) { return true; }).size(), 2u);
}

}  // namespace
}  // namespace posebench::skin_tracker
