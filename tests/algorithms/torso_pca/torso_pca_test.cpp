#include "algorithms/torso_pca/torso_pca.h"

#include <gtest/gtest.h>

#include "algorithms/common/rotation.h"
#include "tests/testing/synthetic_depth.h"

namespace posebench::torso_pca {
namespace {

using common::DegToRad;
using common::RadToDeg;
using testing::BoxPerson;
using testing::ObserveWithKinect;

double YawErrorDeg(double a_rad, double b_rad) {
  return RadToDeg(std::abs(common::WrapAngle(a_rad - b_rad)));
}

TEST(TorsoPcaTest, DeclaresDepthInTorsoYawOut) {
  TorsoPcaEstimator estimator{TorsoPcaEstimator::Options{}};
  EXPECT_EQ(estimator.Name(), "torso_pca");
  EXPECT_EQ(estimator.Needs(), static_cast<common::Inputs>(common::Input::kDepth));
  EXPECT_EQ(estimator.Gives(), common::Output::kTorsoYaw | common::Output::kFloorPosition);
}

// A flat person (a cardboard cut-out, 5 cm thick): the visible surface is the shoulders' line
// itself, so its principal axis is the answer.
std::vector<testing::Box> FlatPerson(double yaw_rad) {
  return BoxPerson(0.0, 0.0, yaw_rad, 1.75, 0.25);
}

TEST(TorsoPcaTest, FlatPersonTurningFacingTheCameraGivesItsYawWithTheSign) {
  TorsoPcaEstimator estimator{TorsoPcaEstimator::Options{}};
  // The camera is on world +Z, so the yaw relative to it is the heading itself; + is a turn to
  // the person's own left (towards +X, counter-clockwise seen from above).
  for (const double yaw_deg : {-75.0, -45.0, -20.0, 0.0, 10.0, 30.0, 60.0}) {
    const common::Estimate e = estimator.Process(ObserveWithKinect(FlatPerson(DegToRad(yaw_deg))));
    ASSERT_TRUE(e.valid) << yaw_deg << ": " << common::FailureText(e);
    ASSERT_TRUE(e.people.at(0).torso_yaw_rad.has_value());
    EXPECT_EQ(e.people.at(0).camera_index, 0);
    // Its 5 cm thickness still shows a little side as it turns (measured: 1.3 degrees at 45,
    // 3.2 at 75).
    EXPECT_LT(YawErrorDeg(*e.people.at(0).torso_yaw_rad, DegToRad(yaw_deg)),
              std::abs(yaw_deg) > 45.0 ? 4.0 : 2.0)
        << yaw_deg << " gave " << RadToDeg(*e.people.at(0).torso_yaw_rad);
    if (yaw_deg != 0.0) {
      EXPECT_EQ(*e.people.at(0).torso_yaw_rad > 0.0, yaw_deg > 0.0) << yaw_deg;
    }
  }
}

TEST(TorsoPcaTest, ThickBoxPersonIsPulledTowardsFacingTheCamera) {
  // A box torso shows its side as it turns, and the side's points pull the principal axis
  // towards the line of sight: the method under-reads the turn (the rounded avatar with its
  // arms much less; see reference_accuracy_test). The sign stays right.
  TorsoPcaEstimator estimator{TorsoPcaEstimator::Options{}};
  for (const double yaw_deg : {-70.0, -45.0, 30.0, 60.0}) {
    const auto e = estimator.Process(ObserveWithKinect(BoxPerson(0.0, 0.0, DegToRad(yaw_deg))));
    ASSERT_TRUE(e.valid) << common::FailureText(e);
    const double got_deg = RadToDeg(*e.people.at(0).torso_yaw_rad);
    EXPECT_EQ(got_deg > 0.0, yaw_deg > 0.0) << yaw_deg << " gave " << got_deg;
    EXPECT_LT(std::abs(got_deg), std::abs(yaw_deg)) << yaw_deg << " gave " << got_deg;
    // Measured: 7 to 21 degrees short (30 gives 23, 70 gives 49).
    EXPECT_LT(YawErrorDeg(*e.people.at(0).torso_yaw_rad, DegToRad(yaw_deg)), 25.0)
        << yaw_deg << " gave " << got_deg;
  }
}

TEST(TorsoPcaTest, YawIsRelativeToTheCameraWhereverItIs) {
  TorsoPcaEstimator estimator{TorsoPcaEstimator::Options{}};
  // Camera on +X looking at the person: a person heading +X (90 degrees) faces it; one heading
  // 120 degrees has turned 30 degrees to their left of it.
  const auto e = estimator.Process(
      ObserveWithKinect(BoxPerson(0.0, 0.0, DegToRad(120.0), 1.75, 0.25), {3.0, 0.0}));
  ASSERT_TRUE(e.valid) << common::FailureText(e);
  EXPECT_LT(YawErrorDeg(*e.people.at(0).torso_yaw_rad, DegToRad(30.0)), 3.0) << RadToDeg(*e.people.at(0).torso_yaw_rad);
}

TEST(TorsoPcaTest, ABackIsReportedAsTheFrontInTheCameraHemisphere) {
  // Depth cannot tell front from back: heading 210 (back to the camera, turned 30 degrees) is
  // reported as the mirror 30 degrees, |yaw| <= 90.
  TorsoPcaEstimator estimator{TorsoPcaEstimator::Options{}};
  const auto e = estimator.Process(ObserveWithKinect(FlatPerson(DegToRad(210.0))));
  ASSERT_TRUE(e.valid) << common::FailureText(e);
  EXPECT_LE(std::abs(*e.people.at(0).torso_yaw_rad), common::kPi / 2);
  EXPECT_LT(YawErrorDeg(*e.people.at(0).torso_yaw_rad, DegToRad(30.0)), 3.0) << RadToDeg(*e.people.at(0).torso_yaw_rad);
}

TEST(TorsoPcaTest, NoPersonOrTooFewTorsoPointsIsAnInvalidEstimateWithAReason) {
  TorsoPcaEstimator estimator{TorsoPcaEstimator::Options{}};
  const auto nobody = estimator.Process(ObserveWithKinect({}));
  EXPECT_FALSE(nobody.valid);
  EXPECT_FALSE(!nobody.people.empty());
  EXPECT_EQ(nobody.failure, common::Failure::kNoPersonFound) << common::FailureText(nobody);

  TorsoPcaEstimator::Options options;
  options.min_torso_points = 1000000;
  TorsoPcaEstimator strict(options);
  const auto few = strict.Process(ObserveWithKinect(BoxPerson(0.0, 0.0, 0.0)));
  EXPECT_FALSE(few.valid);
  EXPECT_EQ(few.failure, common::Failure::kTooFewPoints) << common::FailureText(few);
  EXPECT_NE(few.failure_detail.find("torso-band points"), std::string::npos) << few.failure_detail;

  const auto empty = estimator.Process(common::Observation{});
  EXPECT_FALSE(empty.valid);
  EXPECT_EQ(common::FailureText(empty), "missing input (no camera with depth)");
}

TEST(TorsoPcaTest, ResetForgetsTheTrackedPerson) {
  TorsoPcaEstimator estimator{TorsoPcaEstimator::Options{}};
  const auto far_person = BoxPerson(1.0, -1.0, DegToRad(40.0));
  auto both = far_person;
  for (const auto& b : BoxPerson(-1.0, 0.5, DegToRad(-40.0))) both.push_back(b);
  ASSERT_TRUE(estimator.Process(ObserveWithKinect(far_person)).valid);
  const auto tracked = estimator.Process(ObserveWithKinect(both));
  ASSERT_TRUE(tracked.valid);
  EXPECT_GT(*tracked.people.at(0).torso_yaw_rad, 0.0);  // still the far person, turned to their left
  estimator.Reset(common::Background{});
  const auto acquired = estimator.Process(ObserveWithKinect(both));
  ASSERT_TRUE(acquired.valid);
  EXPECT_LT(*acquired.people.at(0).torso_yaw_rad, 0.0);  // the nearest, turned to their right
}

TEST(TorsoPcaTest, OptionsAreSetByNameWithTheSegmenterPrefix) {
  TorsoPcaEstimator::Options options;
  const auto fields = options.Fields();
  std::string error;
  ASSERT_TRUE(common::SetOptionField(fields, "band_low", "0.5", &error)) << error;
  ASSERT_TRUE(common::SetOptionField(fields, "segmenter.cell_m", "0.04", &error)) << error;
  ASSERT_TRUE(common::SetOptionField(fields, "segmenter.pixel_stride", "3", &error)) << error;
  EXPECT_EQ(options.band_low, 0.5);
  EXPECT_EQ(options.segmenter.cell_m, 0.04);
  EXPECT_EQ(options.segmenter.pixel_stride, 3);

  EXPECT_FALSE(common::SetOptionField(fields, "cell_m", "0.04", &error));  // needs the prefix
  EXPECT_NE(error.find("unknown option 'cell_m'"), std::string::npos) << error;
  EXPECT_NE(error.find("segmenter.cell_m"), std::string::npos) << error;  // listed
  EXPECT_FALSE(common::SetOptionField(fields, "band_low", "half", &error));
  EXPECT_NE(error.find("band_low"), std::string::npos) << error;

  const TorsoPcaEstimator estimator(options);
  bool seen = false;
  for (const auto& [name, value] : estimator.OptionValues()) {
    if (name == "segmenter.cell_m") {
      EXPECT_EQ(value, "0.04");
      seen = true;
    }
  }
  EXPECT_TRUE(seen);
}

TEST(TorsoPcaTest, InvalidOptionsSayWhich) {
  std::string error;
  EXPECT_TRUE(TorsoPcaEstimator::Options{}.IsValid(&error)) << error;
  TorsoPcaEstimator::Options band;
  band.band_high = band.band_low;
  EXPECT_FALSE(band.IsValid(&error));
  EXPECT_NE(error.find("band_low"), std::string::npos) << error;
  TorsoPcaEstimator::Options few;
  few.min_torso_points = 2;
  EXPECT_FALSE(few.IsValid(&error));
  EXPECT_NE(error.find("min_torso_points"), std::string::npos) << error;
  TorsoPcaEstimator::Options segmenter;
  segmenter.segmenter.cell_m = 0.0;
  EXPECT_FALSE(segmenter.IsValid(&error));
  EXPECT_EQ(error.rfind("segmenter.cell_m", 0), 0u) << error;
}

}  // namespace
}  // namespace posebench::torso_pca
