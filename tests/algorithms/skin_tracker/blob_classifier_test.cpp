#include "algorithms/skin_tracker/blob_classifier.h"

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

namespace posebench::skin_tracker {
namespace {

using common::BlobClass;

// A hand-made track: an axis-aligned ellipse of pixels (semi-axes a, b px) at (x, y).
BlobTrack Track(int id, double x, double y, double a, double b, Eigen::Vector2d velocity = Eigen::Vector2d::Zero()) {
  BlobTrack t;
  t.id = id;
  for (int dy = -static_cast<int>(b); dy <= static_cast<int>(b); ++dy) {
    for (int dx = -static_cast<int>(a); dx <= static_cast<int>(a); ++dx) {
      if ((dx * dx) / (a * a) + (dy * dy) / (b * b) <= 1.0) t.pixels.emplace_back(static_cast<int>(x) + dx, static_cast<int>(y) + dy);
    }
  }
  PixelMoments(t.pixels, &t.mean_px, &t.shape_cov_px2);
  t.state << t.mean_px, velocity;
  t.frames_seen = 1;
  return t;
}

// A person facing the camera: an upright face with its neck at the top, a hand on each side
// of the chest below it (the person's right hand on the image's left).
std::vector<BlobTrack> Person(double x, int first_id) {
  return {Track(first_id, x, 100, 22, 30), Track(first_id + 1, x - 45, 230, 12, 14, {30, -20}),
          Track(first_id + 2, x + 45, 235, 12, 14, {-25, 30})};
}

TEST(BlobClassifierTest, FaceAboveHandsOnEachSideOfIt) {
  BlobClassifier classifier;
  const std::vector<BlobTrack> tracks = Person(300, 1);
  for (int f = 0; f < 15; ++f) classifier.Update(tracks);
  EXPECT_EQ(classifier.ClassOf(1), BlobClass::kFace);
  EXPECT_EQ(classifier.ClassOf(2), BlobClass::kRightHand);
  EXPECT_EQ(classifier.ClassOf(3), BlobClass::kLeftHand);
  EXPECT_GT(classifier.BeliefOf(1)[0], 0.9);
  EXPECT_EQ(classifier.FaceOf(tracks, 1), 0);
  EXPECT_EQ(classifier.FaceOf(tracks, 2), 0);
}

TEST(BlobClassifierTest, TwoPeopleSideBySideEachKeepTheirFace) {
  BlobClassifier classifier;
  std::vector<BlobTrack> tracks = Person(200, 1);
  for (BlobTrack& t : Person(420, 4)) tracks.push_back(std::move(t));
  // The second person is taller: their face is higher than the first's, but not above it.
  for (BlobTrack& t : tracks) t.mean_px.y() -= t.id >= 4 ? 20.0 : 0.0;
  for (int f = 0; f < 15; ++f) classifier.Update(tracks);
  EXPECT_EQ(classifier.ClassOf(1), BlobClass::kFace);
  EXPECT_EQ(classifier.ClassOf(4), BlobClass::kFace);
  EXPECT_EQ(classifier.ClassOf(2), BlobClass::kRightHand);
  EXPECT_EQ(classifier.ClassOf(6), BlobClass::kLeftHand);
  EXPECT_EQ(classifier.FaceOf(tracks, 5), 3);  // the hand between them goes to its own face
}

TEST(BlobClassifierTest, ARaisedHandDoesNotTakeOverAFaceItsBeliefIsBuiltOn) {
  BlobClassifier classifier;
  std::vector<BlobTrack> tracks = Person(300, 1);
  for (int f = 0; f < 30; ++f) classifier.Update(tracks);
  // The right hand is raised above the head and waves: for 3 s it is the top blob.
  tracks[1] = Track(2, 240, 20, 10, 20, {80, 0});
  for (int f = 0; f < 45; ++f) {
    tracks[1].state.tail<2>() = Eigen::Vector2d(f % 6 < 3 ? 80 : -80, 0);
    classifier.Update(tracks);
  }
  EXPECT_EQ(classifier.ClassOf(1), BlobClass::kFace);
  EXPECT_EQ(classifier.ClassOf(2), BlobClass::kRightHand);
}

// Two compact, upright, still blobs of one size, neither above the other: a face on its own
// and a hand resting in front of a body whose face is not a skin blob (a pale face on a pale
// wall). Only the foreground above them tells them apart: the first has hair and then
// background above it, the second the torso and head of its person. Both still look more like
// faces than hands (compact, upright, still, no skin above), so the test is that the
// silhouette moves the second's belief towards the hands by its likelihood ratio in a frame,
// and leaves the first's a face. (Over many frames both reach the belief floor.)
TEST(BlobClassifierTest, ABlobUnderTheSilhouetteLeansToAHandAndTheTopOfOneToAFace) {
  const std::vector<BlobTrack> tracks = {Track(1, 100, 200, 15, 18), Track(2, 300, 200, 15, 18)};
  cv::Mat foreground = cv::Mat::zeros(400, 400, CV_8U);
  cv::rectangle(foreground, cv::Rect(80, 170, 41, 60), 255, cv::FILLED);   // hair, face, neck
  cv::rectangle(foreground, cv::Rect(260, 40, 81, 200), 255, cv::FILLED);  // a body up to y 40
  BlobClassifier classifier;
  classifier.Update(tracks, foreground);
  const Belief top = classifier.BeliefOf(1), under = classifier.BeliefOf(2);
  EXPECT_EQ(classifier.ClassOf(1), BlobClass::kFace);
  // One frame: the hand-to-face odds of the blob under the silhouette are (0.8 / 0.1)^0.3 /
  // (0.2 / 0.9)^0.3 = 2.65 times the top one's (the floor mixes in 1 %: 2.5 is safe).
  const double odds_top = (top[1] + top[2]) / top[0], odds_under = (under[1] + under[2]) / under[0];
  EXPECT_GT(odds_under, 2.5 * odds_top);
  for (int f = 1; f < 15; ++f) classifier.Update(tracks, foreground);
  EXPECT_GT(classifier.BeliefOf(1)[0], 0.9);

  // Without the mask the two are alike: the same belief, whatever it is.
  BlobClassifier blind;
  for (int f = 0; f < 15; ++f) blind.Update(tracks);
  EXPECT_NEAR(blind.BeliefOf(1)[0], blind.BeliefOf(2)[0], 1e-12);
}

// The silhouette's height above a blob is judged against its width there, not the blob's size:
// a face turned to profile is a small skin blob (the cheek) under the same hair, and is still
// the top of its silhouette; a hand before a striped shirt, whose pale stripes leave 2-px gaps
// in the foreground, is still under it.
TEST(BlobClassifierTest, AProfilesSmallBlobUnderItsHairIsTheTopAndAStripedTorsoStillCovers) {
  const std::vector<BlobTrack> tracks = {Track(1, 100, 200, 6, 8), Track(2, 300, 200, 6, 8)};
  cv::Mat foreground = cv::Mat::zeros(400, 400, CV_8U);
  cv::rectangle(foreground, cv::Rect(80, 172, 41, 60), 255, cv::FILLED);   // hair 20 px over a 41 px head
  cv::rectangle(foreground, cv::Rect(260, 40, 81, 200), 255, cv::FILLED);  // a torso and head above
  for (int y = 60; y < 188; y += 8) foreground.rowRange(y, y + 2).colRange(260, 341).setTo(0);  // 2-px stripes
  BlobClassifier classifier;
  classifier.Update(tracks, foreground);
  const Belief top = classifier.BeliefOf(1), under = classifier.BeliefOf(2);
  // As in the test above: one frame moves the second's hand odds 2.65 times the first's.
  EXPECT_GT((under[1] + under[2]) / under[0], 2.5 * (top[1] + top[2]) / top[0]);
}

// A near person's hand hangs low beside a far neighbour's small face: in pixels the
// neighbour's face is nearer, in face sizes (and with the drop below a face counting less than
// a reach to the side) the hand's own is.
TEST(BlobClassifierTest, AHangingHandBelongsToItsOwnLargeFaceNotANearerSmallOne) {
  std::vector<BlobTrack> tracks = {Track(1, 100, 100, 30, 36), Track(2, 240, 150, 14, 17),
                                   Track(3, 190, 340, 10, 12)};
  BlobClassifier classifier;
  for (int f = 0; f < 15; ++f) classifier.Update(tracks);
  ASSERT_EQ(classifier.ClassOf(1), BlobClass::kFace);
  ASSERT_EQ(classifier.ClassOf(2), BlobClass::kFace);
  ASSERT_LT((tracks[2].mean_px - tracks[1].mean_px).norm(), (tracks[2].mean_px - tracks[0].mean_px).norm());
  EXPECT_EQ(classifier.FaceOf(tracks, 2), 0);
  EXPECT_EQ(classifier.ClassOf(3), BlobClass::kLeftHand);  // on the image's right of its face
}

TEST(BlobClassifierTest, EndedTracksAreForgottenAndUnknownOnesUniform) {
  BlobClassifier classifier;
  classifier.Update(Person(300, 1));
  classifier.Update({});
  const Belief b = classifier.BeliefOf(1);
  EXPECT_DOUBLE_EQ(b[0], 1.0 / 3.0);
  EXPECT_DOUBLE_EQ(b[1], 1.0 / 3.0);
}

TEST(BlobClassifierTest, OptionsAreChecked) {
  std::string error;
  BlobClassifierOptions o;
  EXPECT_TRUE(o.IsValid(&error));
  o.face_top_probability = 1.0;
  EXPECT_FALSE(o.IsValid(&error));
  o = {};
  o.likelihood_weight = 0.0;
  EXPECT_FALSE(o.IsValid(&error));
}

}  // namespace
}  // namespace posebench::skin_tracker
