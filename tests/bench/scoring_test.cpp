#include "bench/scoring.h"

#include <gtest/gtest.h>

#include <cmath>

#include "algorithms/common/rotation.h"

namespace posebench::bench {
namespace {

using common::DegToRad;
using common::Output;

// One person, one camera; present unless mask_pixels is 0.
std::vector<sim::PersonTruth> Truth(double torso_yaw_deg, double x, double z, bool present = true,
                                    common::Posture posture = common::Posture::kStanding) {
  sim::PersonTruth p;
  // Eigen's fixed-size vectors are not zeroed by default; the truth copied around must be set.
  p.joints_world_m.fill(Eigen::Vector3d::Zero());
  p.end_sites_world_m.fill(Eigen::Vector3d::Zero());
  p.person_id = 1;
  p.floor_xz_m = Eigen::Vector2d(x, z);
  p.posture = posture;
  sim::PersonView v;
  v.joints_camera_m.fill(Eigen::Vector3d::Zero());
  v.joints_px.fill(Eigen::Vector2d::Zero());
  v.torso_yaw_rad = DegToRad(torso_yaw_deg);
  v.mask_pixels = present ? 500 : 0;
  p.views.push_back(v);
  return {p};
}

// The estimate's one person, added on first use (single-person estimates, as most tests make).
common::PersonEstimate& One(common::Estimate* e) {
  if (e->people.empty()) e->AddPerson();
  return e->people.front();
}

common::Estimate Yaw(double deg) {
  common::Estimate e;
  e.valid = true;
  One(&e).torso_yaw_rad = DegToRad(deg);
  return e;
}

// Adds a frame for an estimator given as many cameras as the truth has views; the estimates
// here all name a camera that exists.
void Add(SequenceScorer* s, int frame, const std::optional<common::Estimate>& estimate,
         const std::vector<sim::PersonTruth>& people) {
  std::string error;
  const int cameras = people.empty() ? 1 : static_cast<int>(people.front().views.size());
  EXPECT_TRUE(s->Add(frame, estimate, people, cameras, &error)) << error;
}

double FigureValue(const std::vector<Figure>& figures, const std::string& name) {
  for (const Figure& f : figures) {
    if (f.name == name) return f.value;
  }
  ADD_FAILURE() << "no figure " << name;
  return std::nan("");
}

TEST(ScoringTest, TorsoYawDetectionAndWrapAround) {
  SequenceScorer s(static_cast<common::Outputs>(Output::kTorsoYaw));
  Add(&s, 0, Yaw(179.0), Truth(-179.0, 0, 0));  // 2 deg across the wrap
  Add(&s, 1, Yaw(10.0), Truth(0.0, 0, 0));      // 10 deg
  Add(&s, 2, std::nullopt, Truth(0.0, 0, 0));   // missed: counts against DP, not in the mean
  common::Estimate failed;
  failed.Fail(common::Failure::kNoPersonFound);
  Add(&s, 3, failed, Truth(0.0, 0, 0));
  Add(&s, 4, Yaw(0.0), Truth(0.0, 0, 0, /*present=*/false));  // false detection, not scored
  const auto f = s.Summary();
  EXPECT_DOUBLE_EQ(FigureValue(f, "detection.dp_percent"), 50.0);  // 2 of 4 present frames
  EXPECT_DOUBLE_EQ(FigureValue(f, "detection.false_detections"), 1.0);
  EXPECT_NEAR(FigureValue(f, "torso_yaw.mean_error_deg"), 6.0, 1e-9);
  EXPECT_NEAR(FigureValue(f, "torso_yaw.std_error_deg"), 4.0, 1e-9);  // population SD of {2, 10}
  EXPECT_NEAR(FigureValue(f, "torso_yaw.max_error_deg"), 10.0, 1e-9);
  const auto failures = s.Failures();
  EXPECT_EQ(failures.at("no estimate"), 1);
  EXPECT_EQ(failures.at("no person found"), 1);
  const auto counts = s.CountsJson();
  EXPECT_EQ(counts["frames"], 5);
  EXPECT_EQ(counts["frames_person_present"], 4);
  EXPECT_EQ(counts["false_detections"], 1);
  const auto frames = s.FramesJson();
  ASSERT_EQ(frames.size(), 5u);
  EXPECT_NEAR(frames[0]["torso_yaw_error_deg"].get<double>(), 2.0, 1e-6);
  EXPECT_EQ(frames[3]["reason"], "no person found");
  EXPECT_FALSE(frames[2].contains("torso_yaw_deg"));
}

TEST(ScoringTest, FloorPositionAndPosture) {
  SequenceScorer s(Output::kFloorPosition | Output::kPosture);
  common::Estimate e;
  e.valid = true;
  One(&e).floor_position_world_m = Eigen::Vector3d(0.3, 5.0, 0.4);  // y is ignored
  One(&e).posture = common::Posture::kStanding;
  Add(&s, 0, e, Truth(0, 0, 0));
  One(&e).floor_position_world_m = Eigen::Vector3d(1.0, 0.0, 1.0);
  One(&e).posture = common::Posture::kStanding;
  Add(&s, 1, e, Truth(0, 1.0, 1.0, true, common::Posture::kSitting));
  const auto f = s.Summary();
  EXPECT_NEAR(FigureValue(f, "floor_position.mean_error_m"), 0.25, 1e-12);  // (0.5 + 0) / 2
  EXPECT_NEAR(FigureValue(f, "floor_position.max_error_m"), 0.5, 1e-12);
  EXPECT_DOUBLE_EQ(FigureValue(f, "posture.accuracy_percent"), 50.0);
}

TEST(ScoringTest, UndeclaredFieldsAreIgnoredAndNoFramesGiveNaN) {
  SequenceScorer s(static_cast<common::Outputs>(Output::kTorsoYaw));
  common::Estimate e = Yaw(5.0);
  One(&e).floor_position_world_m = Eigen::Vector3d::Zero();  // not declared: not scored
  Add(&s, 0, e, Truth(0, 3, 3, /*present=*/false));
  const auto f = s.Summary();
  for (const Figure& fig : f) EXPECT_EQ(fig.name.rfind("floor_position", 0), std::string::npos);
  EXPECT_TRUE(std::isnan(FigureValue(f, "detection.dp_percent")));
  EXPECT_TRUE(std::isnan(FigureValue(f, "torso_yaw.mean_error_deg")));
  // NaN is written as null, never as a number.
  EXPECT_TRUE(FiguresToJson(f)["torso_yaw.mean_error_deg"]["value"].is_null());
  EXPECT_EQ(FiguresToJson(f)["torso_yaw.mean_error_deg"]["better"], "lower");
  EXPECT_EQ(FiguresToJson(f)["detection.dp_percent"]["better"], "higher");
}

}  // namespace
}  // namespace posebench::bench

namespace posebench::bench {
namespace {

TEST(ScoringTest, LyingFramesAreNotScoredForYawAndFailuresGroupByKind) {
  SequenceScorer s(static_cast<common::Outputs>(Output::kTorsoYaw));
  Add(&s, 0, Yaw(0.0), Truth(0.0, 0, 0));
  Add(&s, 1, Yaw(0.0), Truth(90.0, 0, 0, true, common::Posture::kLying));  // yaw undefined: skipped
  common::Estimate failed;
  failed.Fail(common::Failure::kNoPersonFound, "3 objects; largest: 120 points");
  Add(&s, 2, failed, Truth(0.0, 0, 0));
  failed.Fail(common::Failure::kNoPersonFound, "5 objects; largest: 90 points");
  Add(&s, 3, failed, Truth(0.0, 0, 0));
  common::Estimate silent;  // invalid, and says no more
  Add(&s, 4, silent, Truth(0.0, 0, 0, /*present=*/false));
  const auto f = s.Summary();
  EXPECT_DOUBLE_EQ(FigureValue(f, "torso_yaw.mean_error_deg"), 0.0);
  EXPECT_NEAR(FigureValue(f, "torso_yaw.dp_percent"), 100.0 / 3.0, 1e-9);  // 1 of 3 upright frames
  EXPECT_DOUBLE_EQ(FigureValue(f, "detection.dp_percent"), 50.0);        // lying still counts here
  const auto failures = s.Failures();
  ASSERT_EQ(failures.size(), 2u);
  EXPECT_EQ(failures.at("no person found"), 2);
  EXPECT_EQ(failures.at("no reason given (person not in view)"), 1);
  // The frame keeps its details.
  EXPECT_EQ(s.FramesJson()[3]["reason"], "no person found (5 objects; largest: 90 points)");
  EXPECT_EQ(s.FramesJson()[4]["reason"], "no reason given");
  EXPECT_FALSE(s.FramesJson()[0].contains("reason"));
  EXPECT_TRUE(s.TrackFailures().empty());
}

// A user the method follows but cannot estimate while another is estimated leaves the frame
// valid: the track's failure is counted apart, by kind, and the frame keeps its details.
TEST(ScoringTest, TrackFailuresAreCountedByKindOnValidAndFailedFrames) {
  SequenceScorer s(static_cast<common::Outputs>(Output::kTorsoYaw));
  common::Estimate one_lost = Yaw(0.0);
  one_lost.track_failures.push_back({0, 7, common::Failure::kNoPersonFound, "no shoulder pair among 3 candidates"});
  Add(&s, 0, one_lost, Truth(0.0, 0, 0));
  common::Estimate both_lost;
  both_lost.Fail(common::Failure::kNoPersonFound, "face 7: no shoulder pair");
  both_lost.track_failures.push_back({0, 7, common::Failure::kNoPersonFound, "no shoulder pair"});
  both_lost.track_failures.push_back({0, 8, common::Failure::kTooFewPoints, "12 torso points"});
  Add(&s, 1, both_lost, Truth(0.0, 0, 0));
  common::Estimate nobody_there;
  nobody_there.Fail(common::Failure::kImplausible);
  nobody_there.track_failures.push_back({0, 9, common::Failure::kImplausible, ""});
  Add(&s, 2, nobody_there, Truth(0.0, 0, 0, /*present=*/false));
  Add(&s, 3, Yaw(0.0), Truth(0.0, 0, 0));
  const auto tracks = s.TrackFailures();
  ASSERT_EQ(tracks.size(), 3u);
  EXPECT_EQ(tracks.at("no person found"), 2);
  EXPECT_EQ(tracks.at("too few points"), 1);
  EXPECT_EQ(tracks.at("implausible (person not in view)"), 1);
  EXPECT_EQ(s.Failures().at("no person found"), 1);  // frame 1 only: frame 0 is valid
  const auto frames = s.FramesJson();
  EXPECT_TRUE(frames[0]["valid"].get<bool>());
  EXPECT_EQ(frames[0]["track_failures"].dump(),
            R"j([{"camera":0,"reason":"no person found (no shoulder pair among 3 candidates)","track_id":7}])j");
  EXPECT_EQ(frames[1]["track_failures"].size(), 2u);
  EXPECT_FALSE(frames[3].contains("track_failures"));
}

}  // namespace
}  // namespace posebench::bench

namespace posebench::bench {
namespace {

using common::BlobClass;

// A person with the given face and hand boxes in each camera (empty box: not seen there).
struct ViewBoxes {
  cv::Rect face, left_hand, right_hand;
};
sim::PersonTruth BlobPerson(int person_id, const std::vector<ViewBoxes>& views) {
  sim::PersonTruth p;
  p.joints_world_m.fill(Eigen::Vector3d::Zero());
  p.end_sites_world_m.fill(Eigen::Vector3d::Zero());
  p.person_id = person_id;
  for (const ViewBoxes& b : views) {
    sim::PersonView v;
    v.joints_camera_m.fill(Eigen::Vector3d::Zero());
    v.joints_px.fill(Eigen::Vector2d::Zero());
    v.face_box = b.face;
    v.left_hand_box = b.left_hand;
    v.right_hand_box = b.right_hand;
    v.mask_pixels = b.face.empty() && b.left_hand.empty() && b.right_hand.empty() ? 0 : 500;
    p.views.push_back(v);
  }
  return p;
}

common::Estimate Blobs(const std::vector<common::TrackedBlob>& blobs, int camera = 0) {
  common::Estimate e;
  e.valid = true;
  (void)camera;  // blobs name their own cameras
  e.blobs = blobs;
  return e;
}

// Person 1: face [100, 120] x [50, 70], hands [80, 90] and [130, 140] x [120, 130].
// Person 2: face [300, 320] x [50, 70], left hand [280, 290] x [120, 130], no right hand.
const ViewBoxes kPerson1{{100, 50, 20, 20}, {80, 120, 10, 10}, {130, 120, 10, 10}};
const ViewBoxes kPerson2{{300, 50, 20, 20}, {280, 120, 10, 10}, {}};

TEST(ScoringTest, BlobsOfEveryPersonAreScoredOverAllFrames) {
  SequenceScorer s(static_cast<common::Outputs>(Output::kBlobs));
  // Two cameras; camera 1 sees nobody.
  const std::vector<sim::PersonTruth> both = {BlobPerson(1, {kPerson1, ViewBoxes{}}),
                                              BlobPerson(2, {kPerson2, ViewBoxes{}})};
  // Frame 0: four matches (one of them classified as the wrong hand), person 2's left hand
  // missed, two false positives: one far off, and the blob in camera 1, which shows nobody
  // (a blob is matched only with the truth of its own camera).
  Add(&s, 0,
        Blobs({{1, 0, {110, 60}, BlobClass::kFace},
               {2, 0, {85, 125}, BlobClass::kLeftHand},
               {3, 0, {135, 125}, BlobClass::kLeftHand},
               {4, 0, {310, 60}, BlobClass::kFace},
               {5, 0, {500, 500}, BlobClass::kFace},
               {6, 1, {285, 125}, BlobClass::kLeftHand}}),
        both);
  // Frame 1: no estimate, all five true blobs missed.
  Add(&s, 1, std::nullopt, both);
  // Frame 2: person 1 out of view (no true blobs); person 2's face is now track 9 (an
  // identity switch) and its left hand is found.
  const std::vector<sim::PersonTruth> second_only = {BlobPerson(1, {ViewBoxes{}, ViewBoxes{}}),
                                                     BlobPerson(2, {kPerson2, ViewBoxes{}})};
  Add(&s, 2,
        Blobs({{9, 0, {310, 60}, BlobClass::kFace}, {6, 0, {285, 125}, BlobClass::kLeftHand}}),
        second_only);
  const auto f = s.Summary();
  EXPECT_DOUBLE_EQ(FigureValue(f, "blobs.detection_rate_percent"), 50.0);  // 6 of 5 + 5 + 2
  EXPECT_NEAR(FigureValue(f, "blobs.precision_percent"), 600.0 / 8.0, 1e-9);  // 6 of 6 + 2
  EXPECT_NEAR(FigureValue(f, "blobs.classification_accuracy_percent"), 500.0 / 6.0, 1e-9);
  EXPECT_DOUBLE_EQ(FigureValue(f, "blobs.identity_switches"), 1.0);
  const auto json = FiguresToJson(f);
  EXPECT_EQ(json["blobs.detection_rate_percent"]["better"], "higher");
  EXPECT_EQ(json["blobs.identity_switches"]["better"], "lower");
  EXPECT_EQ(json["blobs.identity_switches"]["unit"], "switches");
  const auto frames = s.FramesJson();
  ASSERT_EQ(frames.size(), 3u);
  EXPECT_EQ(frames[0]["blobs_true"], 5);
  EXPECT_EQ(frames[0]["blobs_matched"], 4);
  EXPECT_EQ(frames[1]["blobs_true"], 5);
  EXPECT_FALSE(frames[1].contains("blobs_matched"));  // no estimate
  EXPECT_EQ(frames[2]["blobs_true"], 2);
  EXPECT_EQ(frames[2]["blobs_matched"], 2);
}

TEST(ScoringTest, BlobsAreScoredInEveryCameraWhateverCameraTheEstimateNames) {
  SequenceScorer s(static_cast<common::Outputs>(Output::kBlobs));
  // Camera 0 sees person 1's face and hands; camera 1 only the face, at [0, 10] x [0, 10].
  const std::vector<sim::PersonTruth> people = {
      BlobPerson(1, {kPerson1, ViewBoxes{{0, 0, 10, 10}, {}, {}}})};
  // The estimate names camera 1, which hides nothing: camera 0's two hands still count as
  // missed, and its face blob is matched against camera 0's truth.
  Add(&s, 0,
        Blobs({{1, 1, {5, 5}, BlobClass::kFace}, {2, 0, {110, 60}, BlobClass::kFace}},
              /*camera=*/1),
        people);
  const auto f = s.Summary();
  EXPECT_DOUBLE_EQ(FigureValue(f, "blobs.detection_rate_percent"), 50.0);  // 2 of 3 + 1
  EXPECT_DOUBLE_EQ(FigureValue(f, "blobs.precision_percent"), 100.0);
  EXPECT_DOUBLE_EQ(FigureValue(f, "blobs.identity_switches"), 0.0);
  EXPECT_EQ(s.FramesJson()[0]["blobs_true"], 4);
  EXPECT_EQ(s.FramesJson()[0]["blobs_matched"], 2);
  // A camera-0 blob inside camera 1's face box is not a match there.
  SequenceScorer crossed(static_cast<common::Outputs>(Output::kBlobs));
  Add(&crossed, 0, Blobs({{1, 0, {5, 5}, BlobClass::kFace}}, 1), people);
  EXPECT_EQ(crossed.FramesJson()[0]["blobs_matched"], 0);
  // Without blobs declared there are no blob figures.
  SequenceScorer yaw_only(static_cast<common::Outputs>(Output::kTorsoYaw));
  Add(&yaw_only, 0, Blobs({{1, 1, {5, 5}, BlobClass::kFace}}, 1), people);
  for (const Figure& fig : yaw_only.Summary()) EXPECT_NE(fig.name.rfind("blobs.", 0), 0u);
  EXPECT_FALSE(yaw_only.FramesJson()[0].contains("blobs_true"));
}

}  // namespace
}  // namespace posebench::bench

namespace posebench::bench {
namespace {

// Two cameras: the person is seen only by camera `seen_by` (-1: by neither); torso yaw 0
// relative to both.
std::vector<sim::PersonTruth> SeenByOneOfTwo(int seen_by) {
  std::vector<sim::PersonTruth> people = Truth(0.0, 0, 0, /*present=*/seen_by == 0);
  sim::PersonView second = people[0].views[0];
  second.mask_pixels = seen_by == 1 ? 500 : 0;
  people[0].views.push_back(second);
  return people;
}

// Two people, scored per person: the estimates are matched on the floor (CLEAR MOT within
// the 1 m gate), each true person is scored against their own match, and the tracker's
// identities are counted.
std::vector<sim::PersonTruth> TwoPeople(double x1, double x2, bool second_present = true) {
  std::vector<sim::PersonTruth> people = Truth(0.0, x1, 0.0);
  people.push_back(Truth(90.0, x2, 0.0, second_present).front());
  people[1].person_id = 2;
  return people;
}

common::Estimate AtFloor(std::vector<std::pair<int, double>> tracks_and_x, double yaw_deg = 0.0) {
  common::Estimate e;
  e.valid = true;
  for (const auto& [track, x] : tracks_and_x) {
    common::PersonEstimate& p = e.AddPerson(0, track);
    p.floor_position_world_m = Eigen::Vector3d(x, 0.0, 0.0);
    p.torso_yaw_rad = DegToRad(yaw_deg);
  }
  return e;
}

TEST(ScoringTest, SeveralPeopleAreMatchedOnTheFloorAndScoredEach) {
  SequenceScorer s(Output::kFloorPosition | Output::kTorsoYaw);
  // Frame 0: both found, listed in the other order; person 2's estimate is 0.2 m off.
  Add(&s, 0, AtFloor({{8, 2.2}, {5, 0.0}}), TwoPeople(0.0, 2.0));
  // Frame 1: the tracker swaps its ids: two identity switches.
  Add(&s, 1, AtFloor({{8, 0.0}, {5, 2.0}}), TwoPeople(0.0, 2.0));
  // Frame 2: person 2 found 1.5 m away (outside the gate: a miss and a false positive).
  Add(&s, 2, AtFloor({{8, 0.0}, {5, 3.5}}), TwoPeople(0.0, 2.0));
  // Frame 3: person 2 out of view, nobody estimated for them: nothing missed.
  Add(&s, 3, AtFloor({{8, 0.0}}), TwoPeople(0.0, 2.0, /*second_present=*/false));
  const auto f = s.Summary();
  // 7 true people present, 6 matched.
  EXPECT_NEAR(FigureValue(f, "detection.dp_percent"), 600.0 / 7.0, 1e-9);
  EXPECT_DOUBLE_EQ(FigureValue(f, "detection.false_detections"), 1.0);
  EXPECT_DOUBLE_EQ(FigureValue(f, "tracking.identity_switches"), 2.0);
  // MOTA = 1 - (1 miss + 1 false positive + 2 switches) / 7.
  EXPECT_NEAR(FigureValue(f, "tracking.mota_percent"), 100.0 * (1.0 - 4.0 / 7.0), 1e-9);
  EXPECT_NEAR(FigureValue(f, "tracking.mota_2_people_percent"), 100.0 * (1.0 - 4.0 / 6.0), 1e-9);
  EXPECT_DOUBLE_EQ(FigureValue(f, "tracking.mota_1_person_percent"), 100.0);
  // Floor error over the 6 matches: 0.2 once, 0 otherwise.
  EXPECT_NEAR(FigureValue(f, "floor_position.mean_error_m"), 0.2 / 6.0, 1e-12);
  // Each person's yaw against their own truth: person 1 faces the camera (0 error), person 2
  // is turned 90 degrees (the estimates say 0: 90 degrees off), 4 + 2 matches.
  EXPECT_NEAR(FigureValue(f, "torso_yaw.mean_error_deg"), (4 * 0.0 + 2 * 90.0) / 6.0, 1e-9);
  const auto frames = s.FramesJson();
  ASSERT_TRUE(frames[0].contains("people"));
  EXPECT_EQ(frames[0]["people"][0]["person_id"], 2);
  EXPECT_EQ(frames[0]["people"][0]["track_id"], 8);
  EXPECT_NEAR(frames[0]["people"][0]["floor_error_m"].get<double>(), 0.2, 1e-6);
  EXPECT_EQ(frames[0]["track_id"], 5);  // person 1 at the top level, as single-person results
  EXPECT_EQ(frames[1]["identity_switches"], 2);
  EXPECT_EQ(frames[2]["false_positives"], 1);
  EXPECT_FALSE(frames[2]["people"][0].contains("floor_xz_m"));
  const auto counts = s.CountsJson();
  EXPECT_EQ(counts["people_present"], 7);
  EXPECT_EQ(counts["people_matched"], 6);
}

TEST(ScoringTest, ImageOnlyAndPositionlessPeopleAreMatchedAsDocumented) {
  SequenceScorer s(static_cast<common::Outputs>(Output::kTorsoYaw));
  std::vector<sim::PersonTruth> people = TwoPeople(0.0, 2.0);
  // Both stand 200 pixels tall in the image; heads at (100, 50) and (400, 60).
  for (int i = 0; i < 2; ++i) {
    sim::PersonView& v = people[i].views[0];
    v.in_view.fill(false);
    const int head = common::Index(common::Joint::kSkullbase), ankle = common::Index(common::Joint::kLAnkle);
    v.in_view[head] = v.in_view[ankle] = true;
    v.joints_px[head] = Eigen::Vector2d(i == 0 ? 100 : 400, i == 0 ? 50 : 60);
    v.joints_px[ankle] = v.joints_px[head] + Eigen::Vector2d(0, 200);
  }
  // The gate is 0.2 x 200 = 40 pixels: (130, 50) is person 1's, (400, 110) is nobody's.
  common::Estimate e;
  e.valid = true;
  e.AddPerson(0, 1).head_px = Eigen::Vector2d(130, 50);
  e.AddPerson(0, 2).head_px = Eigen::Vector2d(400, 110);
  Add(&s, 0, e, people);
  // Without any position, a person can only be matched when one person is present.
  Add(&s, 1, Yaw(0.0), people);
  Add(&s, 2, Yaw(0.0), TwoPeople(0.0, 2.0, /*second_present=*/false));
  const auto counts = s.CountsJson();
  EXPECT_EQ(counts["people_present"], 5);
  EXPECT_EQ(counts["people_matched"], 2);  // frame 0's person 1, frame 2's person 1
  EXPECT_EQ(counts["false_detections"], 2);  // frame 0's second head, frame 1's estimate
}

// Image joints (a 2D keypoint detector): PCK at 0.05 of the person's image height over the
// joints the estimate gives and the camera sees, and the pixel error.
TEST(ScoringTest, ImageJointsArePckOverGivenVisibleJoints) {
  SequenceScorer s(static_cast<common::Outputs>(Output::kImageJoints));
  std::vector<sim::PersonTruth> people = Truth(0.0, 0.0, 0.0);
  sim::PersonView& v = people[0].views[0];
  v.in_view.fill(true);
  v.visible.fill(true);
  v.visible[common::Index(common::Joint::kRKnee)] = false;  // hidden: not scored
  for (int k = 0; k < common::kNumJoints; ++k) v.joints_px[k] = Eigen::Vector2d(100.0, 10.0 * k);  // 160 px tall
  common::Estimate e;
  e.valid = true;
  common::PersonEstimate& p = e.AddPerson();
  p.head_px = v.joints_px[common::Index(common::Joint::kSkullbase)];
  std::array<Eigen::Vector2d, common::kNumJoints> joints;
  joints.fill(Eigen::Vector2d::Constant(std::nan("")));
  joints[common::Index(common::Joint::kLWrist)] = v.joints_px[common::Index(common::Joint::kLWrist)] + Eigen::Vector2d(3, 4);   // 5 px: within 8
  joints[common::Index(common::Joint::kRWrist)] = v.joints_px[common::Index(common::Joint::kRWrist)] + Eigen::Vector2d(0, 12);  // 12 px: not
  joints[common::Index(common::Joint::kRKnee)] = Eigen::Vector2d(0, 0);  // hidden in the truth
  p.joints_px = joints;
  Add(&s, 0, e, people);
  const auto f = s.Summary();
  EXPECT_DOUBLE_EQ(FigureValue(f, "image_joints.pck_percent"), 50.0);
  EXPECT_DOUBLE_EQ(FigureValue(f, "image_joints.mean_error_px"), 8.5);
  EXPECT_DOUBLE_EQ(s.FramesJson()[0]["image_joints_mean_error_px"].get<double>(), 8.5);
}

// The loophole of issue 8: "person present" was decided in the camera the estimate names, so
// an estimate naming a camera that shows nobody turned its frame into a false detection, out
// of DP and out of the error figures. Present is now wherever any camera sees the person.
TEST(ScoringTest, PresentWhereverAnyCameraTheEstimatorWasGivenSeesThePerson) {
  SequenceScorer s(static_cast<common::Outputs>(Output::kTorsoYaw));
  common::Estimate names_empty_camera = Yaw(30.0);
  One(&names_empty_camera).camera_index = 1;                 // camera 1 shows nobody
  Add(&s, 0, names_empty_camera, SeenByOneOfTwo(0));  // present: scored, 30 degrees off
  Add(&s, 1, Yaw(10.0), SeenByOneOfTwo(1));            // names camera 0, empty: still scored
  Add(&s, 2, std::nullopt, SeenByOneOfTwo(1));         // a miss where only camera 1 sees her
  Add(&s, 3, Yaw(0.0), SeenByOneOfTwo(-1));            // nobody anywhere: false detection
  const auto f = s.Summary();
  EXPECT_NEAR(FigureValue(f, "detection.dp_percent"), 200.0 / 3.0, 1e-9);  // 2 of 3 present
  EXPECT_DOUBLE_EQ(FigureValue(f, "detection.false_detections"), 1.0);
  EXPECT_NEAR(FigureValue(f, "torso_yaw.mean_error_deg"), 20.0, 1e-9);  // (30 + 10) / 2
  const auto counts = s.CountsJson();
  EXPECT_EQ(counts["frames_person_present"], 3);
  EXPECT_EQ(counts["frames_valid_person_present"], 2);
  const auto frames = s.FramesJson();
  EXPECT_EQ(frames[0]["present"], true);
  EXPECT_EQ(frames[0]["camera"], 1);
  EXPECT_EQ(s.Failures().at("no estimate"), 1);  // not "(person not in view)"
}

// The same for joints: a joint counts where any camera sees it, not only the named one.
TEST(ScoringTest, JointsAreScoredWhereAnyCameraSeesThem) {
  SequenceScorer s(static_cast<common::Outputs>(Output::kJoints));
  std::vector<sim::PersonTruth> people = SeenByOneOfTwo(1);
  people[0].views[1].visible.fill(true);  // camera 1 sees every joint, camera 0 none
  common::Estimate e;
  e.valid = true;
  One(&e).camera_index = 0;
  std::array<Eigen::Vector3d, common::kNumJoints> joints;
  joints.fill(Eigen::Vector3d(0.2, 0, 0));  // 0.2 m from the truth (all at the origin)
  One(&e).joints_world_m = joints;
  Add(&s, 0, e, people);
  EXPECT_NEAR(FigureValue(s.Summary(), "joints.ade_m"), 0.2, 1e-12);
}

TEST(ScoringTest, AnEstimateNamingACameraThatDoesNotExistIsRefused) {
  SequenceScorer s(static_cast<common::Outputs>(Output::kTorsoYaw));
  std::string error;
  common::Estimate e = Yaw(0.0);
  One(&e).camera_index = 2;
  EXPECT_FALSE(s.Add(7, e, SeenByOneOfTwo(0), 2, &error));
  EXPECT_NE(error.find("frame 7"), std::string::npos) << error;
  EXPECT_NE(error.find("camera 2"), std::string::npos) << error;
  EXPECT_NE(error.find("2 cameras"), std::string::npos) << error;
  One(&e).camera_index = -1;
  EXPECT_FALSE(s.Add(7, e, SeenByOneOfTwo(0), 2, &error));
  EXPECT_NE(error.find("camera -1"), std::string::npos) << error;
  // A blob in a camera that does not exist is refused too.
  One(&e).camera_index = 0;
  common::TrackedBlob blob;
  blob.track_id = 4;
  blob.camera_index = 3;
  e.blobs = {blob};
  EXPECT_FALSE(s.Add(7, e, SeenByOneOfTwo(0), 2, &error));
  EXPECT_NE(error.find("blob track 4"), std::string::npos) << error;
  EXPECT_NE(error.find("camera 3"), std::string::npos) << error;
  EXPECT_EQ(s.frames(), 0);  // nothing was added
  // An invalid estimate's fields are ignored, its camera index too.
  common::Estimate failed;
  failed.Fail(common::Failure::kNoPersonFound);
  One(&failed).camera_index = 9;
  EXPECT_TRUE(s.Add(8, failed, SeenByOneOfTwo(0), 2, &error)) << error;
  EXPECT_EQ(s.frames(), 1);
}

}  // namespace
}  // namespace posebench::bench

namespace posebench::bench {
namespace {

// One bottle (object id `id`), one camera: `pixels` visible in `box`.
sim::ObjectTruth Bottle(int id, bool in_empty_scene, const cv::Rect& box, int pixels) {
  sim::ObjectTruth o;
  o.object_id = id;
  o.prop_index = id;
  o.in_empty_scene = in_empty_scene;
  sim::ObjectView v;
  v.box = box;
  v.visible_pixels = pixels;
  o.views.push_back(v);
  return o;
}

common::TrackedBlob ObjectBlob(int track, double x, double y, int colour_class = 0) {
  common::TrackedBlob b;
  b.track_id = track;
  b.centre_px = Eigen::Vector2d(x, y);
  b.blob_class = common::BlobClass::kObject;
  b.colour_class = colour_class;
  return b;
}

bool HasFigure(const std::vector<Figure>& figures, const std::string& name) {
  for (const Figure& f : figures) {
    if (f.name == name) return true;
  }
  return false;
}

TEST(ScoringObjectsTest, ObjectFiguresLeaveTheSkinFiguresAlone) {
  const std::vector<sim::PersonTruth> person = {BlobPerson(1, {kPerson1})};
  const cv::Rect box(200, 100, 20, 60);
  std::vector<Figure> with_objects, without;
  for (const bool objects : {true, false}) {
    SequenceScorer s(static_cast<common::Outputs>(Output::kBlobs));
    for (int f = 0; f < 4; ++f) {
      // Frames 0-2 the bottle shows 1000 pixels, frame 3 only 30 (a sliver: not to be found).
      const std::vector<sim::ObjectTruth> bottles = {Bottle(1, false, box, f < 3 ? 1000 : 30),
                                                     Bottle(2, true, cv::Rect(400, 100, 20, 60), 1000)};
      common::Estimate e = Blobs({{1, 0, {110, 60}, BlobClass::kFace}});
      // The bottle found in frames 0 and 2 (track 3, then 4: a switch); in frame 1 its blob is
      // off the box; every frame a blob on bottle 2, which is in the empty scene: not scored,
      // a false positive.
      if (objects) {
        if (f != 1) e.blobs.push_back(ObjectBlob(f == 0 ? 3 : 4, 210, 130));
        if (f == 1) e.blobs.push_back(ObjectBlob(3, 260, 130));
        e.blobs.push_back(ObjectBlob(5, 410, 130, 1));
      }
      std::string error;
      ASSERT_TRUE(s.Add(f, e, person, objects ? bottles : std::vector<sim::ObjectTruth>{}, 1, &error)) << error;
    }
    (objects ? with_objects : without) = s.Summary();
    if (objects) {
      const auto frames = s.FramesJson();
      EXPECT_EQ(frames[0]["objects_true"], 1);
      EXPECT_EQ(frames[0]["objects_matched"], 1);
      EXPECT_EQ(frames[3]["objects_true"], 0);
    } else {
      EXPECT_FALSE(s.FramesJson()[0].contains("objects_true"));
    }
  }
  // The skin figures are the same figures with the same values either way.
  for (const Figure& f : without) {
    ASSERT_TRUE(HasFigure(with_objects, f.name)) << f.name;
    const double v = FigureValue(with_objects, f.name);
    EXPECT_TRUE(v == f.value || (std::isnan(v) && std::isnan(f.value))) << f.name;
  }
  EXPECT_FALSE(HasFigure(without, "objects.detection_rate_percent"));
  EXPECT_DOUBLE_EQ(FigureValue(with_objects, "objects.detection_rate_percent"), 200.0 / 3.0);  // 2 of 3
  EXPECT_DOUBLE_EQ(FigureValue(with_objects, "objects.worst_detection_rate_percent"), 200.0 / 3.0);
  EXPECT_DOUBLE_EQ(FigureValue(with_objects, "objects.precision_percent"), 25.0);  // 2 of 8
  EXPECT_DOUBLE_EQ(FigureValue(with_objects, "objects.identity_switches"), 1.0);
  EXPECT_EQ(FiguresToJson(with_objects)["objects.worst_detection_rate_percent"]["better"], "higher");
}

TEST(ScoringObjectsTest, NoObjectFiguresWhereEveryBottleIsInTheEmptyScene) {
  SequenceScorer s(static_cast<common::Outputs>(Output::kBlobs));
  const std::vector<sim::ObjectTruth> bottles = {Bottle(1, true, cv::Rect(200, 100, 20, 60), 1000)};
  std::string error;
  ASSERT_TRUE(s.Add(0, Blobs({ObjectBlob(1, 210, 130)}), {BlobPerson(1, {kPerson1})}, bottles, 1, &error)) << error;
  EXPECT_FALSE(HasFigure(s.Summary(), "objects.detection_rate_percent"));
  EXPECT_FALSE(s.FramesJson()[0].contains("objects_true"));
  // An estimator without blobs gets none either.
  SequenceScorer yaw(static_cast<common::Outputs>(Output::kTorsoYaw));
  const std::vector<sim::ObjectTruth> put_out = {Bottle(1, false, cv::Rect(200, 100, 20, 60), 1000)};
  ASSERT_TRUE(yaw.Add(0, Yaw(0), Truth(0, 0, 0), put_out, 1, &error)) << error;
  EXPECT_FALSE(HasFigure(yaw.Summary(), "objects.detection_rate_percent"));
}

TEST(ScoringObjectsTest, MinObjectPixelsIsChecked) {
  ScoringOptions o;
  std::string error;
  EXPECT_TRUE(o.IsValid(&error));
  o.min_object_pixels = 0;
  EXPECT_FALSE(o.IsValid(&error));
  EXPECT_NE(error.find("min_object_pixels"), std::string::npos);
}

}  // namespace
}  // namespace posebench::bench
