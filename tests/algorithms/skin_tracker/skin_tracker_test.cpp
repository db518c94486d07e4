#include "algorithms/skin_tracker/skin_tracker.h"

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

namespace posebench::skin_tracker {
namespace {

constexpr int kWidth = 320, kHeight = 240;
// A lit cheek of skin type III as the renderer shows it (sRGB BGR), and a grey shirt (a blue
// one would be the bar's blue glass to the object colour classes).
const cv::Scalar kSkin(82, 103, 129);
const cv::Scalar kShirt(90, 90, 90);

cv::Mat Room() {
  cv::Mat bgr(kHeight, kWidth, CV_8UC3, cv::Scalar(170, 185, 190));  // a pale wall
  cv::rectangle(bgr, cv::Rect(0, 180, kWidth, 60), cv::Scalar(40, 70, 110), cv::FILLED);  // floor
  return bgr;
}

// A person: shirt, a face with its neck, and two hands.
cv::Mat WithPerson(cv::Mat bgr, int x) {
  cv::rectangle(bgr, cv::Rect(x - 30, 90, 60, 110), kShirt, cv::FILLED);
  cv::ellipse(bgr, cv::Point(x, 65), cv::Size(16, 22), 0, 0, 360, kSkin, cv::FILLED);
  cv::circle(bgr, cv::Point(x - 42, 170), 8, kSkin, cv::FILLED);
  cv::circle(bgr, cv::Point(x + 42, 172), 8, kSkin, cv::FILLED);
  return bgr;
}

common::Observation Observe(const cv::Mat& bgr, int frame) {
  common::Observation o;
  o.frame_index = frame;
  o.time_s = frame / 15.0;
  common::CameraObservation& c = o.cameras.emplace_back();
  c.name = "kinect";
  c.bgr = bgr;
  return o;
}

common::Background EmptyRoom(int frames) {
  common::Background b;
  b.cameras.emplace_back();
  for (int k = 0; k < frames; ++k) b.cameras[0].push_back(Observe(Room(), 0).cameras[0]);
  return b;
}

TEST(SkinTrackerTest, DeclaresColourInBlobsOut) {
  SkinTrackerEstimator e{Options{}};
  EXPECT_EQ(e.Name(), "skin_tracker");
  EXPECT_EQ(e.Needs(), common::Input::kRgb | common::Input::kEmptyScene);
  EXPECT_EQ(e.Gives(), static_cast<common::Outputs>(common::Output::kBlobs));
}

TEST(SkinTrackerTest, FindsAndClassifiesAPersonsFaceAndHands) {
  SkinTrackerEstimator e{Options{}};
  e.Reset(EmptyRoom(5));
  common::Estimate last;
  for (int f = 0; f < 20; ++f) last = e.Process(Observe(WithPerson(Room(), 160), f));
  ASSERT_TRUE(last.valid) << common::FailureText(last.failure, last.failure_detail);
  ASSERT_EQ(last.blobs.size(), 3u);
  int faces = 0;
  for (const common::TrackedBlob& b : last.blobs) {
    if (b.blob_class == common::BlobClass::kFace) {
      ++faces;
      EXPECT_NEAR(b.centre_px.x(), 160, 2);
      EXPECT_NEAR(b.centre_px.y(), 65, 2);
    } else {
      // The person's right hand is on the image's left.
      EXPECT_EQ(b.blob_class, b.centre_px.x() < 160 ? common::BlobClass::kRightHand : common::BlobClass::kLeftHand);
    }
  }
  EXPECT_EQ(faces, 1);
  ASSERT_EQ(last.people.size(), 1u);
  ASSERT_TRUE(last.people[0].head_px.has_value());
  EXPECT_NEAR(last.people[0].head_px->x(), 160, 2);
}

TEST(SkinTrackerTest, NoSkinAnEmptySceneAndABlackImageGiveNoEstimateWithTheReason) {
  // The empty room after its own empty frames: nothing in the foreground.
  SkinTrackerEstimator e{Options{}};
  e.Reset(EmptyRoom(5));
  common::Estimate empty = e.Process(Observe(Room(), 0));
  EXPECT_FALSE(empty.valid);
  EXPECT_EQ(empty.failure, common::Failure::kNoPersonFound);
  EXPECT_NE(empty.failure_detail.find("no skin blob"), std::string::npos);
  // A person in a grey shirt with no skin showing: foreground, but not skin.
  cv::Mat shirt_only = Room();
  cv::rectangle(shirt_only, cv::Rect(130, 60, 60, 140), kShirt, cv::FILLED);
  for (int f = 1; f < 4; ++f) {
    const common::Estimate no_skin = e.Process(Observe(shirt_only, f));
    EXPECT_FALSE(no_skin.valid);
    EXPECT_EQ(no_skin.failure, common::Failure::kNoPersonFound);
    EXPECT_NE(no_skin.failure_detail.find("0 of them skin-coloured"), std::string::npos) << no_skin.failure_detail;
  }
  // A black image (lens cap on): all foreground, nothing bright enough to have a colour.
  const common::Estimate black = e.Process(Observe(cv::Mat::zeros(kHeight, kWidth, CV_8UC3), 4));
  EXPECT_FALSE(black.valid);
  EXPECT_EQ(black.failure, common::Failure::kNoPersonFound);
  // Without empty-scene frames the first frame is the background: nothing is foreground.
  SkinTrackerEstimator fresh{Options{}};
  fresh.Reset(common::Background{});
  EXPECT_FALSE(fresh.Process(Observe(WithPerson(Room(), 160), 0)).valid);
}

TEST(SkinTrackerTest, MissingOrWrongColourImagesAreFailuresNotCrashes) {
  SkinTrackerEstimator e{Options{}};
  e.Reset(common::Background{});
  common::Observation no_colour = Observe(cv::Mat(), 0);
  EXPECT_EQ(e.Process(no_colour).failure, common::Failure::kMissingInput);
  common::Observation grey = Observe(cv::Mat::zeros(kHeight, kWidth, CV_8U), 1);
  EXPECT_EQ(e.Process(grey).failure, common::Failure::kBadInput);
}

TEST(SkinTrackerTest, HandCentreIsTheFarEndOfABareForearm) {
  // A forearm with its hand hanging below a chest point: the hand is the lower end.
  BlobTrack arm;
  for (int y = 100; y < 180; ++y) {
    for (int x = 50; x < 62; ++x) arm.pixels.emplace_back(x, y);
  }
  PixelMoments(arm.pixels, &arm.mean_px, &arm.shape_cov_px2);
  const Eigen::Vector2d chest(80, 90);
  const Eigen::Vector2d hand = HandCentre(arm, &chest);
  EXPECT_NEAR(hand.x(), 55.5, 1e-9);
  EXPECT_GT(hand.y(), 160);
  // Raised above the chest, the hand is the upper end.
  const Eigen::Vector2d low_chest(80, 250);
  EXPECT_LT(HandCentre(arm, &low_chest).y(), 120);
}

TEST(SkinTrackerTest, BottlesOfTheBarStockAreObjectBlobsOfTheirClass) {
  // A green bottle put out on the bar after the empty room was recorded, and a person.
  const ColourClassModel model;
  int green = -1;
  for (int k = 0; k < model.NumObjectClasses(); ++k) {
    if (model.ClassName(k) == "green_glass") green = k;
  }
  ASSERT_GE(green, 0);
  auto scene = [] {
    cv::Mat bgr = WithPerson(Room(), 100);
    cv::rectangle(bgr, cv::Rect(240, 120, 16, 50), cv::Scalar(51, 128, 26), cv::FILLED);  // sRGB (0.1, 0.5, 0.2)
    return bgr;
  };
  SkinTrackerEstimator e{Options{}};
  e.Reset(EmptyRoom(5));
  common::Estimate last;
  for (int f = 0; f < 10; ++f) last = e.Process(Observe(scene(), f));
  ASSERT_TRUE(last.valid) << common::FailureText(last.failure, last.failure_detail);
  int objects = 0, skin = 0;
  for (const common::TrackedBlob& b : last.blobs) {
    if (b.blob_class != common::BlobClass::kObject) {
      ++skin;
      EXPECT_EQ(b.colour_class, -1);
      EXPECT_LT(b.track_id, kObjectTrackIdStride);
      continue;
    }
    ++objects;
    EXPECT_EQ(b.colour_class, green);
    EXPECT_GE(b.track_id, (green + 1) * kObjectTrackIdStride);
    EXPECT_NEAR(b.centre_px.x(), 247.5, 1.0);
    EXPECT_NEAR(b.centre_px.y(), 144.5, 1.0);
  }
  EXPECT_EQ(objects, 1);
  EXPECT_EQ(skin, 3);
  EXPECT_EQ(last.people.size(), 1u);  // a bottle is not a person

  // The bottle alone is still reported (a valid estimate with nobody in it); with objects
  // off, the same frame has no blob at all.
  cv::Mat bottle_only = Room();
  cv::rectangle(bottle_only, cv::Rect(240, 120, 16, 50), cv::Scalar(51, 128, 26), cv::FILLED);
  SkinTrackerEstimator alone{Options{}};
  alone.Reset(EmptyRoom(5));
  for (int f = 0; f < 5; ++f) last = alone.Process(Observe(bottle_only, f));
  ASSERT_TRUE(last.valid);
  ASSERT_EQ(last.blobs.size(), 1u);
  EXPECT_TRUE(last.people.empty());
  Options off;
  off.track_objects = false;
  SkinTrackerEstimator skin_only{off};
  skin_only.Reset(EmptyRoom(5));
  for (int f = 0; f < 5; ++f) last = skin_only.Process(Observe(bottle_only, f));
  EXPECT_FALSE(last.valid);
  EXPECT_EQ(last.failure, common::Failure::kNoPersonFound);
}

TEST(SkinTrackerTest, OptionsAreCheckedWithTheirPrefix) {
  Options o;
  std::string error;
  EXPECT_TRUE(o.IsValid(&error));
  o.tracking.cell_px = 0;
  EXPECT_FALSE(o.IsValid(&error));
  EXPECT_EQ(error.rfind("tracking.", 0), 0u) << error;
  Options q;
  q.object_detection.min_blob_area_px = -1;
  EXPECT_FALSE(q.IsValid(&error));
  EXPECT_EQ(error.rfind("object_detection.", 0), 0u) << error;
  // Every field can be set by name.
  Options p;
  std::vector<common::OptionField> fields = p.Fields();
  EXPECT_TRUE(common::SetOptionField(fields, "colour.gamma", "0.7", &error)) << error;
  EXPECT_DOUBLE_EQ(p.colour.gamma, 0.7);
}

}  // namespace
}  // namespace posebench::skin_tracker
