#include "algorithms/skin_tracker/blob_classifier.h"

#include <gtest/gtest.h>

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
