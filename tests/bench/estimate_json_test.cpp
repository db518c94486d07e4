#include "bench/estimate_json.h"

#include <gtest/gtest.h>

#include "tests/testing/temp_dir.h"
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "algorithms/common/rotation.h"

namespace posebench::bench {
namespace {

namespace fs = std::filesystem;
using common::Output;

using testing::ReadText;

common::Estimate FullEstimate(double k) {
  common::Estimate e;
  e.valid = true;
  common::PersonEstimate& p = e.AddPerson(1);
  p.torso_yaw_rad = 0.3 * k;
  p.head_yaw_rad = -2.9;
  std::array<Eigen::Vector3d, common::kNumJoints> joints;
  for (int j = 0; j < common::kNumJoints; ++j)
    joints[j] = Eigen::Vector3d(0.01 * j, 1.0 + 0.0301 * j * k, -0.5);
  p.joints_world_m = joints;
  std::array<double, common::kNumArticulatedDof> dof;
  for (int d = 0; d < common::kNumArticulatedDof; ++d) dof[d] = 0.0123 * d - 0.1;
  p.dof_rad = dof;
  p.floor_position_world_m = Eigen::Vector3d(1.25, 0.0, -0.75);
  p.posture = common::Posture::kSitting;
  e.blobs.push_back({3, 0, Eigen::Vector2d(10.5, 20.0 * k), common::BlobClass::kFace});
  e.blobs.push_back({4, 1, Eigen::Vector2d(0.0, 1.25), common::BlobClass::kRightHand});
  return e;
}

constexpr common::Outputs kAll = Output::kTorsoYaw | Output::kHeadYaw | Output::kJoints |
                                 Output::kJointAngles | Output::kFloorPosition | Output::kPosture |
                                 Output::kBlobs;

// An upper-body method gives some joints (the rest NaN: not given) and figures of its own.
TEST(EstimateJsonTest, SomeJointsAndExtraFiguresRoundTrip) {
  const testing::TempDir dir;
  EstimatesFile file;
  file.estimator = "upper_body";
  file.outputs = Output::kTorsoYaw | Output::kJoints;
  common::Estimate e;
  e.valid = true;
  common::PersonEstimate& p = e.AddPerson(0, 5);
  p.torso_yaw_rad = 0.25;
  std::array<Eigen::Vector3d, common::kNumJoints> joints;
  joints.fill(Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN()));
  joints[common::Index(common::Joint::kLShoulder)] = Eigen::Vector3d(0.2, 1.4, 0.1);
  p.joints_world_m = joints;
  p.extra = {{"torso_pitch_deg", 12.5}, {"torso_a_m", 0.18}};
  file.frames = {e};
  std::string error;
  ASSERT_TRUE(WriteEstimatesFile((dir / "est.jsonl").string(), file, &error)) << error;
  const std::string text = ReadText(dir / "est.jsonl");
  EXPECT_NE(text.find(R"("joints_world_m":{"l_shoulder":[0.2,1.4,0.1]})"), std::string::npos) << text;
  EXPECT_NE(text.find(R"("extra":{"torso_pitch_deg":12.5,"torso_a_m":0.18})"), std::string::npos) << text;
  EstimatesFile read;
  ASSERT_TRUE(ReadEstimatesFile((dir / "est.jsonl").string(), 1, &read, &error)) << error;
  const common::PersonEstimate& b = read.frames[0]->people.at(0);
  for (int j = 0; j < common::kNumJoints; ++j) {
    EXPECT_EQ((*b.joints_world_m)[j].allFinite(), j == common::Index(common::Joint::kLShoulder)) << j;
  }
  EXPECT_EQ((*b.joints_world_m)[common::Index(common::Joint::kLShoulder)], Eigen::Vector3d(0.2, 1.4, 0.1));
  // Read back in name order.
  ASSERT_EQ(b.extra.size(), 2u);
  EXPECT_EQ(b.extra[0].first, "torso_a_m");
  EXPECT_EQ(b.extra[0].second, 0.18);
  EXPECT_EQ(b.extra[1].first, "torso_pitch_deg");
  EXPECT_EQ(b.extra[1].second, 12.5);
  // A name that is not lower_snake_case is refused on writing too.
  file.frames[0]->people[0].extra = {{"Pitch", 1.0}};
  EXPECT_FALSE(WriteEstimatesFile((dir / "bad.jsonl").string(), file, &error));
  EXPECT_NE(error.find("extra: \"Pitch\" is not a lower_snake_case name"), std::string::npos) << error;
  EXPECT_FALSE(fs::exists(dir / "bad.jsonl"));
}

TEST(EstimateJsonTest, FileRoundTripsWithinTheRounding) {
  const testing::TempDir dir;
  EstimatesFile file;
  file.estimator = "my_method";
  file.outputs = kAll;
  file.frames.resize(4);
  file.frames[0] = FullEstimate(1.0);
  file.frames[2] = FullEstimate(-2.0);
  file.frames[3] = common::Estimate{};
  file.frames[3]->Fail(common::Failure::kNoPersonFound, "3 objects");
  std::string error;
  ASSERT_TRUE(WriteEstimatesFile((dir / "est.jsonl").string(), file, &error)) << error;
  EXPECT_FALSE(fs::exists((dir / "est.jsonl").string() + ".tmp-" + std::to_string(::getpid())));

  EstimatesFile read;
  ASSERT_TRUE(ReadEstimatesFile((dir / "est.jsonl").string(), 4, &read, &error)) << error;
  EXPECT_EQ(read.estimator, "my_method");
  EXPECT_EQ(read.outputs, kAll);
  ASSERT_EQ(read.frames.size(), 4u);
  EXPECT_FALSE(read.frames[1]);
  ASSERT_TRUE(read.frames[3]);
  EXPECT_FALSE(read.frames[3]->valid);
  EXPECT_EQ(read.frames[3]->failure, common::Failure::kNoPersonFound);
  EXPECT_EQ(read.frames[3]->failure_detail, "3 objects");
  const double rad_tol = common::DegToRad(1e-6);
  for (int f : {0, 2}) {
    const common::Estimate& a_frame = *file.frames[f];
    const common::Estimate& b_frame = *read.frames[f];
    EXPECT_TRUE(b_frame.valid);
    ASSERT_EQ(b_frame.people.size(), 1u);
    const common::PersonEstimate& a = a_frame.people.front();
    const common::PersonEstimate& b = b_frame.people.front();
    EXPECT_EQ(b.track_id, 0);
    EXPECT_EQ(b.camera_index, a.camera_index);
    EXPECT_NEAR(*b.torso_yaw_rad, *a.torso_yaw_rad, rad_tol);
    EXPECT_NEAR(*b.head_yaw_rad, *a.head_yaw_rad, rad_tol);
    for (int j = 0; j < common::kNumJoints; ++j) {
      EXPECT_LE(((*a.joints_world_m)[j] - (*b.joints_world_m)[j]).cwiseAbs().maxCoeff(), 1e-6);
    }
    for (int d = 0; d < common::kNumArticulatedDof; ++d)
      EXPECT_NEAR((*a.dof_rad)[d], (*b.dof_rad)[d], rad_tol);
    EXPECT_NEAR(b.floor_position_world_m->x(), 1.25, 1e-12);
    EXPECT_NEAR(b.floor_position_world_m->z(), -0.75, 1e-12);
    EXPECT_EQ(*b.posture, common::Posture::kSitting);
    ASSERT_EQ(b_frame.blobs.size(), 2u);
    EXPECT_EQ(b_frame.blobs[1].track_id, 4);
    EXPECT_EQ(b_frame.blobs[1].camera_index, 1);
    EXPECT_EQ(b_frame.blobs[0].blob_class, common::BlobClass::kFace);
    EXPECT_EQ(b_frame.blobs[1].blob_class, common::BlobClass::kRightHand);
    EXPECT_EQ(b_frame.blobs[0].centre_px, a_frame.blobs[0].centre_px);
    EXPECT_EQ(b_frame.blobs[1].centre_px, Eigen::Vector2d(0.0, 1.25));
  }
  // Writing what was read gives the same bytes: the format is stable.
  const std::string first = ReadText(dir / "est.jsonl");
  ASSERT_TRUE(WriteEstimatesFile((dir / "again.jsonl").string(), read, &error)) << error;
  EXPECT_EQ(ReadText(dir / "again.jsonl"), first);
  EXPECT_EQ(
      first.substr(0, first.find('\n')),
      R"({"schema":"posebench.estimates/1","estimator":"my_method","outputs":["torso_yaw","head_yaw",)"
      R"("joints","joint_angles","floor_position","posture","blobs"]})");
  EXPECT_NE(
      first.find(R"({"frame":0,"valid":true,"camera":1,"torso_yaw_deg":17.188734,)"),
      std::string::npos)
      << first;
}

TEST(EstimateJsonTest, AReasonIsAFailureKindWithItsDetailOrOther) {
  const auto read = [](const std::string& reason) {
    int frame = -1;
    common::Estimate e;
    std::string error;
    EXPECT_TRUE(EstimateFromJson(nlohmann::json{{"frame", 0}, {"valid", false}, {"reason", reason}},
                                 static_cast<common::Outputs>(Output::kTorsoYaw), &frame, &e, &error))
        << error;
    return e;
  };
  EXPECT_EQ(read("no person found").failure, common::Failure::kNoPersonFound);
  EXPECT_EQ(read("no person found").failure_detail, "");
  const common::Estimate few = read("too few points (12 < 50)");
  EXPECT_EQ(few.failure, common::Failure::kTooFewPoints);
  EXPECT_EQ(few.failure_detail, "12 < 50");
  // Another method's own words count as "other", kept whole.
  for (const std::string text : {"lost the person behind the sofa", "no person found, really", "()"}) {
    const common::Estimate other = read(text);
    EXPECT_EQ(other.failure, common::Failure::kOther) << text;
    EXPECT_EQ(other.failure_detail, text);
    EXPECT_EQ(common::FailureText(other), "other (" + text + ")");
  }
  // Without a reason an invalid line says no more.
  int frame = -1;
  common::Estimate silent;
  std::string error;
  ASSERT_TRUE(EstimateFromJson(nlohmann::json{{"frame", 0}, {"valid", false}},
                               static_cast<common::Outputs>(Output::kTorsoYaw), &frame, &silent, &error));
  EXPECT_EQ(common::FailureText(silent), "no reason given");
}

// A track the method could not estimate keeps its id, camera and reason through a file, on a
// valid line (another person was estimated) as on an invalid one.
TEST(EstimateJsonTest, TrackFailuresRoundTripWithTheirReasons) {
  const auto outputs = static_cast<common::Outputs>(Output::kTorsoYaw);
  common::Estimate e;
  e.valid = true;
  e.AddPerson(0, 4).torso_yaw_rad = 0.25;
  e.track_failures.push_back({1, 7, common::Failure::kNoPersonFound, "no shoulder pair among 3 candidates"});
  e.track_failures.push_back({0, 9, common::Failure::kImplausible, ""});
  nlohmann::ordered_json line;
  std::string error;
  ASSERT_TRUE(EstimateToJson(5, e, outputs, &line, &error)) << error;
  EXPECT_EQ(line["track_failures"].dump(),
            R"j([{"track_id":7,"camera":1,"reason":"no person found (no shoulder pair among 3 candidates)"},)j"
            R"j({"track_id":9,"camera":0,"reason":"implausible"}])j");
  int frame = -1;
  common::Estimate back;
  ASSERT_TRUE(EstimateFromJson(nlohmann::json::parse(line.dump()), outputs, &frame, &back, &error)) << error;
  EXPECT_EQ(frame, 5);
  ASSERT_EQ(back.track_failures.size(), 2u);
  EXPECT_EQ(back.track_failures[0].track_id, 7);
  EXPECT_EQ(back.track_failures[0].camera_index, 1);
  EXPECT_EQ(back.track_failures[0].failure, common::Failure::kNoPersonFound);
  EXPECT_EQ(back.track_failures[0].detail, "no shoulder pair among 3 candidates");
  EXPECT_EQ(back.track_failures[1].failure, common::Failure::kImplausible);
  EXPECT_EQ(back.track_failures[1].detail, "");
  ASSERT_EQ(back.people.size(), 1u);
  EXPECT_EQ(back.people[0].track_id, 4);
  // Camera defaults to 0; another method's words are "other"; a line without any has none.
  ASSERT_TRUE(EstimateFromJson(
      nlohmann::json::parse(R"({"frame":0,"valid":false,"track_failures":[{"track_id":2,"reason":"lost it"}]})"),
      outputs, &frame, &back, &error))
      << error;
  ASSERT_EQ(back.track_failures.size(), 1u);
  EXPECT_EQ(back.track_failures[0].camera_index, 0);
  EXPECT_EQ(back.track_failures[0].failure, common::Failure::kOther);
  EXPECT_EQ(back.track_failures[0].detail, "lost it");
  ASSERT_TRUE(EstimateFromJson(nlohmann::json::parse(R"({"frame":1})"), outputs, &frame, &back, &error)) << error;
  EXPECT_TRUE(back.track_failures.empty());
  common::Estimate bad = e;
  bad.track_failures[0].camera_index = -1;
  EXPECT_FALSE(EstimateToJson(5, bad, outputs, &line, &error));
  EXPECT_NE(error.find("track_failures: track 7 has camera index -1"), std::string::npos) << error;
}

TEST(EstimateJsonTest, MinimalLinesAndDefaults) {
  const testing::TempDir dir;
  std::ofstream(dir / "est.jsonl")
      << R"({"schema":"posebench.estimates/1","estimator":"m","outputs":["torso_yaw"]})"
      << "\n\n"
      << R"({"frame":1,"torso_yaw_deg":270})"
      << "\r\n"
      << R"({"frame":5})"
      << "\n";
  EstimatesFile read;
  std::string error;
  ASSERT_TRUE(ReadEstimatesFile((dir / "est.jsonl").string(), 6, &read, &error)) << error;
  ASSERT_TRUE(read.frames[1]);
  EXPECT_TRUE(read.frames[1]->valid);  // a line is an estimate unless it says otherwise
  ASSERT_EQ(read.frames[1]->people.size(), 1u);
  EXPECT_EQ(read.frames[1]->people[0].camera_index, 0);
  EXPECT_NEAR(*read.frames[1]->people[0].torso_yaw_rad, common::DegToRad(-90.0), 1e-12);  // wrapped
  ASSERT_EQ(read.frames[5]->people.size(), 1u);  // a valid line is one person
  EXPECT_FALSE(read.frames[5]->people[0].torso_yaw_rad);
  // Without a frame count, the frames end at the last one given.
  ASSERT_TRUE(ReadEstimatesFile((dir / "est.jsonl").string(), -1, &read, &error)) << error;
  EXPECT_EQ(read.frames.size(), 6u);
}

// Reproduced with fuzz/estimates_fuzz.cpp: without a frame count, "frame": 2147483647 overflowed the
// frame + 1 the frames were resized to, and a large frame asked for an entry per frame below it.
TEST(EstimateJsonTest, WithoutAFrameCountFramesStayBelowTheMostAScenarioHas) {
  const testing::TempDir dir;
  EstimatesFile read;
  std::string error;
  for (const int frame : {kMaxUnboundedEstimateFrames, 100000000, 2147483647}) {
    std::ofstream(dir / "est.jsonl")
        << R"({"schema":"posebench.estimates/1","estimator":"m","outputs":["torso_yaw"]})" << "\n"
        << R"({"frame":)" << frame << "}\n";
    EXPECT_FALSE(ReadEstimatesFile((dir / "est.jsonl").string(), -1, &read, &error));
    EXPECT_NE(error.find("est.jsonl:2: frame: expected a frame from 0 to 99999, got " + std::to_string(frame)),
              std::string::npos) << error;
  }
  std::ofstream(dir / "est.jsonl")
      << R"({"schema":"posebench.estimates/1","estimator":"m","outputs":["torso_yaw"]})" << "\n"
      << R"({"frame":99999})" << "\n";
  ASSERT_TRUE(ReadEstimatesFile((dir / "est.jsonl").string(), -1, &read, &error)) << error;
  EXPECT_EQ(read.frames.size(), 100000u);
}

TEST(EstimateJsonTest, BlobsAreCentresWithAClassAndCameraDefaultsToZero) {
  const testing::TempDir dir;
  std::ofstream(dir / "est.jsonl")
      << R"({"schema":"posebench.estimates/1","estimator":"m","outputs":["blobs"]})" << "\n"
      << R"({"frame":0,"blobs":[{"track_id":7,"centre_px":[12.5,-3],"class":"left_hand"}]})"
      << "\n";
  EstimatesFile read;
  std::string error;
  ASSERT_TRUE(ReadEstimatesFile((dir / "est.jsonl").string(), 1, &read, &error)) << error;
  ASSERT_TRUE(read.frames[0]);
  ASSERT_EQ(read.frames[0]->blobs.size(), 1u);
  const common::TrackedBlob& b = read.frames[0]->blobs[0];
  EXPECT_EQ(b.track_id, 7);
  EXPECT_EQ(b.camera_index, 0);
  EXPECT_EQ(b.centre_px, Eigen::Vector2d(12.5, -3.0));
  EXPECT_EQ(b.blob_class, common::BlobClass::kLeftHand);
  nlohmann::ordered_json line;
  ASSERT_TRUE(EstimateToJson(0, *read.frames[0], read.outputs, &line, &error)) << error;
  EXPECT_EQ(line["blobs"].dump(),
            R"([{"track_id":7,"camera":0,"centre_px":[12.5,-3.0],"class":"left_hand"}])");
}

struct BadCase {
  const char* header;  // nullptr = the default header
  std::vector<const char*> lines;
  const char* expected;  // after "PATH:"
};

TEST(EstimateJsonTest, MalformedFilesNameFileLineAndKey) {
  const testing::TempDir dir;
  const std::string path = (dir / "est.jsonl").string();
  const char* header =
      R"({"schema":"posebench.estimates/1","estimator":"m","outputs":["torso_yaw","joints","joint_angles","posture","blobs"]})";
  const std::vector<BadCase> cases = {
      {nullptr,
       {R"({"frame":0,"torso_yaw_deg":"abc"})"},
       R"(2: torso_yaw_deg: expected a number, got "abc")"},
      {nullptr,
       {R"({"frame":0,"torso_yaw":1})"},
       "2: torso_yaw: unknown key (expected one of: frame, valid,"},
      {nullptr,
       {R"({"frame":0,"head_yaw_deg":1})"},
       R"(2: head_yaw_deg: "head_yaw" is not among the header's outputs)"},
      {nullptr, {R"({"torso_yaw_deg":1})"}, "2: frame: missing"},
      {nullptr, {R"({"frame":1.5})"}, "2: frame: expected an integer, got 1.5"},
      {nullptr, {R"({"frame":4})"}, "2: frame: expected 0 to 3 (the sequence has 4 frames), got 4"},
      {nullptr,
       {R"({"frame":2})", R"({"frame":2})"},
       "3: frame: expected a frame after 2 (frames in increasing order"},
      {nullptr, {R"({"frame":0,"valid":"yes"})"}, R"(2: valid: expected true or false, got "yes")"},
      {nullptr, {R"({"frame":0,"camera":-1})"}, "2: camera: expected a camera index >= 0, got -1"},
      {nullptr,
       {R"({"frame":0,"extra":{"Torso Pitch":1}})"},
       R"(2: extra.Torso Pitch: expected a lower_snake_case name)"},
      {nullptr,
       {R"({"frame":0,"extra":{"torso_pitch_deg":"up"}})"},
       R"(2: extra.torso_pitch_deg: expected a number, got "up")"},
      {nullptr,
       {R"({"frame":0,"joints_world_m":{"l_knee":[0,1]}})"},
       "2: joints_world_m.l_knee: expected an array of 3 numbers, got [0,1]"},
      {nullptr,
       {R"({"frame":0,"joints_world_m":{"l_toe":[0,1,2]}})"},
       "2: joints_world_m.l_toe: unknown name (expected the H-anim joints: humanoid_root,"},
      {nullptr,
       {R"({"frame":0,"dof_deg":{"vl5_flexion":3}})"},
       "2: dof_deg.vl5_flexion: unknown name (expected the articulated DOF: l_shoulder_flexion,"},
      {nullptr,
       {R"({"frame":0,"posture":"crouching"})"},
       R"(2: posture: expected "standing", "sitting" or "lying", got "crouching")"},
      {nullptr,
       {R"({"frame":0,"blobs":[{"track_id":1,"class":"face"}]})"},
       "2: blobs[0].centre_px: missing"},
      {nullptr,
       {R"({"frame":0,"blobs":[{"track_id":1,"centre_px":[3,4]}]})"},
       "2: blobs[0].class: missing"},
      {nullptr,
       {R"({"frame":0,"blobs":[{"centre_px":[3,4],"class":"face"}]})"},
       "2: blobs[0].track_id: missing"},
      {nullptr,
       {R"({"frame":0,"blobs":[{"track_id":1,"centre_px":[3,4],"class":"foot"}]})"},
       R"(2: blobs[0].class: expected one of face, left_hand, right_hand, object, got "foot")"},
      {nullptr,
       {R"({"frame":0,"blobs":[{"track_id":1,"centre_px":[3],"class":"face"}]})"},
       "2: blobs[0].centre_px: expected an array of 2 numbers, got [3]"},
      {nullptr,
       {R"({"frame":0,"blobs":[{"track_id":1,"centre_px":[3,4],"class":"face","camera":-2}]})"},
       "2: blobs[0].camera: expected a camera index >= 0, got -2"},
      {nullptr,
       {R"({"frame":0,"blobs":[{"track_id":1,"centre_px":[0,0],"class":"face","colour":1}]})"},
       "2: blobs[0].colour: unknown key"},
      {nullptr, {R"({"frame":0,"track_failures":{"track_id":1}})"}, "2: track_failures: expected an array of track failures"},
      {nullptr, {R"({"frame":0,"track_failures":[{"reason":"no person found"}]})"}, "2: track_failures[0].track_id: missing"},
      {nullptr, {R"({"frame":0,"track_failures":[{"track_id":1}]})"}, "2: track_failures[0].reason: missing"},
      {nullptr,
       {R"({"frame":0,"track_failures":[{"track_id":1,"reason":"lost","camera":-1}]})"},
       "2: track_failures[0].camera: expected a camera index >= 0, got -1"},
      {nullptr,
       {R"({"frame":0,"track_failures":[{"track_id":1,"reason":"lost","why":2}]})"},
       "2: track_failures[0].why: unknown key"},
      {nullptr, {R"({"frame":0,)"}, "2: not valid JSON: "},
      {nullptr, {R"([1,2])"}, "2: line: expected an object, got [1,2]"},
      {R"({"schema":"posebench.estimates/2","estimator":"m","outputs":["torso_yaw"]})",
       {},
       R"(1: schema: expected "posebench.estimates/1", got "posebench.estimates/2")"},
      {R"({"schema":"posebench.estimates/1","estimator":"m","outputs":["torso"]})",
       {},
       R"(1: outputs[0]: expected one of torso_yaw, head_yaw,)"},
      {R"({"schema":"posebench.estimates/1","estimator":"m","outputs":["posture","posture"]})",
       {},
       R"(1: outputs[1]: expected each output once)"},
      {R"({"schema":"posebench.estimates/1","estimator":"m","outputs":[]})",
       {},
       "1: outputs: expected a non-empty array"},
      {R"({"schema":"posebench.estimates/1","estimator":"my method","outputs":["posture"]})",
       {},
       "1: estimator: expected a name of letters"},
      {R"({"schema":"posebench.estimates/1","outputs":["posture"]})", {}, "1: estimator: missing"},
      {R"({"schema":"posebench.estimates/1","estimator":"m","outputs":["posture"],"version":2})",
       {},
       "1: version: unknown key"},
      {R"({"frame":0})", {}, "1: expected the header line first"},
  };
  for (const BadCase& c : cases) {
    {
      std::ofstream out(path, std::ios::trunc);
      out << (c.header ? c.header : header) << "\n";
      for (const char* l : c.lines) out << l << "\n";
    }
    EstimatesFile read;
    std::string error;
    EXPECT_FALSE(ReadEstimatesFile(path, 4, &read, &error)) << c.expected;
    EXPECT_EQ(error.rfind(path + ":" + c.expected, 0), 0u)
        << "expected: " << path << ":" << c.expected << "\n     got: " << error;
  }
  std::ofstream(path, std::ios::trunc) << "\n";
  EstimatesFile read;
  std::string error;
  EXPECT_FALSE(ReadEstimatesFile(path, 4, &read, &error));
  EXPECT_EQ(error.rfind(path + ": empty (expected the header line", 0), 0u) << error;
  EXPECT_FALSE(ReadEstimatesFile((dir / "missing.jsonl").string(), 4, &read, &error));
  EXPECT_EQ(error, (dir / "missing.jsonl").string() + ": cannot open");
}

// Several people: a line lists them under "people", each with its track id; one untracked
// person keeps the single-person form, so that files of single-person methods do not change.
TEST(EstimateJsonTest, SeveralPeopleRoundTripAsAListWithTrackIds) {
  const testing::TempDir dir;
  EstimatesFile file;
  file.estimator = "multi";
  file.outputs = Output::kTorsoYaw | Output::kFloorPosition;
  file.frames.resize(3);
  common::Estimate two;
  two.valid = true;
  common::PersonEstimate& first = two.AddPerson(0, 7);
  first.torso_yaw_rad = common::DegToRad(10.0);
  first.floor_position_world_m = Eigen::Vector3d(-0.5, 0.0, 1.0);
  common::PersonEstimate& second = two.AddPerson(1, 3);
  second.head_px = Eigen::Vector2d(320.25, 101.5);
  file.frames[0] = two;
  common::Estimate nobody;
  nobody.valid = true;  // looked, and saw no one
  file.frames[1] = nobody;
  std::string error;
  ASSERT_TRUE(WriteEstimatesFile((dir / "est.jsonl").string(), file, &error)) << error;
  const std::string text = ReadText(dir / "est.jsonl");
  EXPECT_NE(text.find(R"({"frame":0,"valid":true,"people":[{"track_id":7,"camera":0,"torso_yaw_deg":10.0,)"
                      R"("floor_xz_m":[-0.5,1.0]},{"track_id":3,"camera":1,"head_px":[320.25,101.5]}]})"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find(R"({"frame":1,"valid":true,"people":[]})"), std::string::npos) << text;

  EstimatesFile read;
  ASSERT_TRUE(ReadEstimatesFile((dir / "est.jsonl").string(), 3, &read, &error)) << error;
  ASSERT_EQ(read.frames[0]->people.size(), 2u);
  EXPECT_EQ(read.frames[0]->people[0].track_id, 7);
  EXPECT_EQ(read.frames[0]->people[1].track_id, 3);
  EXPECT_EQ(read.frames[0]->people[1].camera_index, 1);
  EXPECT_EQ(*read.frames[0]->people[1].head_px, Eigen::Vector2d(320.25, 101.5));
  EXPECT_FALSE(read.frames[0]->people[1].torso_yaw_rad);
  EXPECT_TRUE(read.frames[1]->valid);
  EXPECT_TRUE(read.frames[1]->people.empty());

  // A line gives its people one way or the other, and a person's keys are checked as a line's.
  const auto parse_error = [](const std::string& line) {
    int frame = 0;
    common::Estimate e;
    std::string why;
    EXPECT_FALSE(EstimateFromJson(nlohmann::json::parse(line), Output::kTorsoYaw | Output::kFloorPosition, &frame, &e, &why))
        << line;
    return why;
  };
  EXPECT_NE(parse_error(R"({"frame":0,"torso_yaw_deg":1,"people":[]})").find("not both"), std::string::npos);
  EXPECT_EQ(parse_error(R"({"frame":0,"people":[{"camera":0},{"camera":-1}]})"),
            "people[1].camera: expected a camera index >= 0, got -1");
  EXPECT_NE(parse_error(R"({"frame":0,"people":[{"frame":3}]})").find("people[0].frame: unknown key"), std::string::npos);
  EXPECT_NE(parse_error(R"({"frame":0,"people":[{"head_yaw_deg":3}]})").find("people[0].head_yaw_deg: \"head_yaw\" is not among"),
            std::string::npos);
  EXPECT_EQ(parse_error(R"({"frame":0,"people":{"camera":0}})"), R"(people: expected an array of person objects, got {"camera":0})");
}

// Image joints: any subset of the 17 joints by name; the rest stay NaN (not given).
TEST(EstimateJsonTest, ImageJointsAreASubsetByName) {
  const auto outputs = static_cast<common::Outputs>(Output::kImageJoints);
  common::Estimate e;
  e.valid = true;
  std::array<Eigen::Vector2d, common::kNumJoints> joints;
  joints.fill(Eigen::Vector2d::Constant(std::nan("")));
  joints[common::Index(common::Joint::kLWrist)] = Eigen::Vector2d(12.5, 300.25);
  e.AddPerson(0).joints_px = joints;
  nlohmann::ordered_json line;
  std::string error;
  ASSERT_TRUE(EstimateToJson(0, e, outputs, &line, &error)) << error;
  EXPECT_EQ(line.dump(), R"({"frame":0,"valid":true,"camera":0,"joints_px":{"l_wrist":[12.5,300.25]}})");
  int frame = -1;
  common::Estimate read;
  ASSERT_TRUE(EstimateFromJson(nlohmann::json::parse(line.dump()), outputs, &frame, &read, &error)) << error;
  const auto& got = *read.people.at(0).joints_px;
  EXPECT_EQ(got[common::Index(common::Joint::kLWrist)], Eigen::Vector2d(12.5, 300.25));
  EXPECT_TRUE(std::isnan(got[common::Index(common::Joint::kRWrist)].x()));
  EXPECT_FALSE(EstimateFromJson(nlohmann::json::parse(R"({"frame":0,"joints_px":{"l_toe":[1,2]}})"), outputs, &frame, &read, &error));
  EXPECT_NE(error.find("joints_px.l_toe: unknown name"), std::string::npos) << error;
}

TEST(EstimateJsonTest, WriterRefusesWhatTheReaderWouldRefuse) {
  const testing::TempDir dir;
  EstimatesFile file;
  file.estimator = "m";
  file.outputs = static_cast<common::Outputs>(Output::kTorsoYaw);
  file.frames.resize(3);
  file.frames[1] = FullEstimate(1.0);  // has joints, which are not declared
  std::string error;
  EXPECT_FALSE(WriteEstimatesFile((dir / "est.jsonl").string(), file, &error));
  EXPECT_NE(
      error.find("frame 1: head_yaw_rad is set but \"head_yaw\" is not among the declared outputs"),
      std::string::npos)
      << error;
  EXPECT_FALSE(fs::exists(dir / "est.jsonl"));

  file.frames[1] = common::Estimate{};
  file.frames[1]->AddPerson().torso_yaw_rad = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(WriteEstimatesFile((dir / "est.jsonl").string(), file, &error));
  EXPECT_NE(error.find("frame 1: torso_yaw_rad: not a finite number"), std::string::npos) << error;
  EXPECT_TRUE(fs::is_empty(dir));
}

}  // namespace
}  // namespace posebench::bench

namespace posebench::bench {
namespace {

TEST(EstimateJsonTest, ObjectBlobsCarryTheirColourClass) {
  const testing::TempDir dir;
  std::ofstream(dir / "est.jsonl")
      << R"({"schema":"posebench.estimates/1","estimator":"m","outputs":["blobs"]})" << "\n"
      << R"({"frame":0,"blobs":[{"track_id":7,"centre_px":[12.5,3],"class":"object","colour_class":2},)"
      << R"({"track_id":8,"centre_px":[1,2],"class":"face"}]})" << "\n";
  EstimatesFile read;
  std::string error;
  ASSERT_TRUE(ReadEstimatesFile((dir / "est.jsonl").string(), 1, &read, &error)) << error;
  ASSERT_EQ(read.frames[0]->blobs.size(), 2u);
  EXPECT_EQ(read.frames[0]->blobs[0].blob_class, common::BlobClass::kObject);
  EXPECT_EQ(read.frames[0]->blobs[0].colour_class, 2);
  EXPECT_EQ(read.frames[0]->blobs[1].colour_class, -1);
  nlohmann::ordered_json line;
  ASSERT_TRUE(EstimateToJson(0, *read.frames[0], read.outputs, &line, &error)) << error;
  // A skin blob's line is as it always was; an object's adds its colour class.
  EXPECT_EQ(line["blobs"].dump(),
            R"([{"track_id":7,"camera":0,"centre_px":[12.5,3.0],"class":"object","colour_class":2},)"
            R"({"track_id":8,"camera":0,"centre_px":[1.0,2.0],"class":"face"}])");

  const std::pair<const char*, const char*> bad[] = {
      {R"({"frame":0,"blobs":[{"track_id":1,"centre_px":[1,2],"class":"object"}]})", "blobs[0].colour_class: missing"},
      {R"({"frame":0,"blobs":[{"track_id":1,"centre_px":[1,2],"class":"object","colour_class":-1}]})",
       "blobs[0].colour_class: expected a colour class index >= 0"},
      {R"({"frame":0,"blobs":[{"track_id":1,"centre_px":[1,2],"class":"face","colour_class":0}]})",
       "blobs[0].colour_class: expected no colour_class (only object blobs have one)"},
      {R"({"frame":0,"blobs":[{"track_id":1,"centre_px":[1,2],"class":"bottle"}]})",
       "blobs[0].class: expected one of face, left_hand, right_hand, object"},
  };
  for (const auto& [text, message] : bad) {
    std::ofstream(dir / "bad.jsonl") << R"({"schema":"posebench.estimates/1","estimator":"m","outputs":["blobs"]})"
                                     << "\n" << text << "\n";
    EstimatesFile f;
    EXPECT_FALSE(ReadEstimatesFile((dir / "bad.jsonl").string(), 1, &f, &error)) << text;
    EXPECT_NE(error.find(message), std::string::npos) << error;
  }
  // The writer refuses an object without a colour class and a skin blob with one.
  common::Estimate e;
  e.valid = true;
  e.blobs.push_back({1, 0, Eigen::Vector2d(1, 2), common::BlobClass::kObject});
  EXPECT_FALSE(EstimateToJson(0, e, static_cast<common::Outputs>(Output::kBlobs), &line, &error));
  EXPECT_NE(error.find("needs its colour_class"), std::string::npos) << error;
  e.blobs[0] = {1, 0, Eigen::Vector2d(1, 2), common::BlobClass::kLeftHand, 3};
  EXPECT_FALSE(EstimateToJson(0, e, static_cast<common::Outputs>(Output::kBlobs), &line, &error));
  EXPECT_NE(error.find("only object blobs have one"), std::string::npos) << error;
}

}  // namespace
}  // namespace posebench::bench
