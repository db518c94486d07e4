// The torso_rgbd estimator (paper 000) as the harness sees it: its declaration, its options by
// name (every field reachable, every bad value named), and the frames it must refuse or find
// nobody in, without crashing or throwing.
#include "algorithms/torso_rgbd/torso_rgbd.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <opencv2/imgproc.hpp>
#include <set>
#include <string>

#include "algorithms/common/option_fields.h"
#include "algorithms/common/rotation.h"
#include "tests/algorithms/torso_rgbd/synthetic_person.h"

namespace posebench::torso_rgbd {
namespace {

TEST(TorsoRgbdTest, DeclaresRgbDepthAndTheEmptySceneInTorsoYawAndJointsOut) {
  const TorsoRgbdEstimator estimator{Options{}};
  EXPECT_EQ(estimator.Name(), "torso_rgbd");
  EXPECT_EQ(estimator.Needs(), common::Input::kRgb | common::Input::kDepth | common::Input::kEmptyScene);
  EXPECT_EQ(estimator.Gives(), common::Output::kTorsoYaw | common::Output::kJoints);
}

// ---------------------------------------------------------------------------------------------
// Options.

TEST(TorsoRgbdOptionsTest, DefaultsAreValid) {
  std::string error;
  EXPECT_TRUE(Options{}.IsValid(&error)) << error;
}

TEST(TorsoRgbdOptionsTest, AnInvalidOptionGivesAMessageNamingItWithItsStructsPrefix) {
  struct Case {
    const char* field;
    const char* value;
    const char* prefix;  // the message starts with this
    const char* names;   // and names this
  };
  const Case cases[] = {
      {"face_height_fraction", "2", "face_height_fraction", "face_height_fraction"},
      {"height_frames", "0", "height_frames", "height_frames"},
      {"max_height_m", "1.0", "", "max_height_m"},  // below min_height_m
      {"shoulders.pixel_stride", "0", "shoulders.", "pixel_stride"},
      {"shoulders.min_area_points", "3", "shoulders.", "min_area_points"},
      {"silhouette.min_area_px", "0", "silhouette.", "min_area_px"},
      {"silhouette.depth_band_m", "-1", "silhouette.", "depth_band_m"},
      {"pairs.min_score", "2", "pairs.", "min_score"},
      {"filter.gate_chi2", "0", "filter.", "gate_chi2"},
      {"torso_fit.step_factor", "0.5", "torso_fit.", "step_factor"},
      {"arm_fit.max_iterations", "0", "arm_fit.", "max_iterations"},
      {"skin.confident_face_belief", "2", "skin.", "confident_face_belief"},
  };
  for (const Case& c : cases) {
    Options options;
    std::string error;
    ASSERT_TRUE(common::SetOptionField(options.Fields(), c.field, c.value, &error)) << c.field << ": " << error;
    EXPECT_FALSE(options.IsValid(&error)) << c.field << " = " << c.value;
    EXPECT_EQ(error.rfind(c.prefix, 0), 0u) << c.field << ": '" << error << "'";
    EXPECT_NE(error.find(c.names), std::string::npos) << c.field << ": '" << error << "'";
    // IsValid without an error string only answers.
    EXPECT_FALSE(options.IsValid(nullptr));
  }
}

// The part of a field's name before its last dot, with the dot ("shoulders." for
// "shoulders.pixel_stride", "skin.background." for "skin.background.x", "" for a top-level one).
std::string Prefix(const std::string& name) {
  const std::size_t dot = name.rfind('.');
  return dot == std::string::npos ? std::string() : name.substr(0, dot + 1);
}

// Sets a field to a value no option of its kind should accept (-1 for counts and sizes), or
// says it has none (a switch).
bool SetWild(const common::OptionField& f) {
  if (auto* d = std::get_if<double*>(&f.value)) {
    **d = -1.0;
    return true;
  }
  if (auto* i = std::get_if<int*>(&f.value)) {
    **i = -1;
    return true;
  }
  return false;
}

TEST(TorsoRgbdOptionsTest, EveryRejectedFieldsMessageStartsWithItsStructsPrefix) {
  // One field at a time set to -1: where IsValid refuses it, its message carries the path of
  // nested structs the field is in, so that `--set` users see which struct's option it is.
  int rejected = 0;
  for (std::size_t k = 0; k < Options{}.Fields().size(); ++k) {
    Options options;
    const std::vector<common::OptionField> fields = options.Fields();
    if (!SetWild(fields[k])) continue;
    std::string error;
    if (options.IsValid(&error)) continue;
    ++rejected;
    const std::string prefix = Prefix(fields[k].name);
    EXPECT_EQ(error.rfind(prefix, 0), 0u) << fields[k].name << ": '" << error << "'";
    if (prefix.empty()) {
      // A top-level field's message names no nested struct.
      for (const char* nested : {"skin.", "silhouette.", "shoulders.", "pairs.", "filter.", "torso_fit.", "arm_fit."}) {
        EXPECT_NE(error.rfind(nested, 0), 0u) << fields[k].name << ": '" << error << "'";
      }
    }
  }
  EXPECT_GT(rejected, 50);  // most fields have a bound; the test saw them
}

TEST(TorsoRgbdOptionsTest, EveryRejectedFieldIsNamedInItsMessage) {
  // torso_rgbd's own fields (the skin tracker's are its own estimator's): set to -1 one at a
  // time, the message names the field that was refused.
  for (std::size_t k = 0; k < Options{}.Fields().size(); ++k) {
    Options options;
    const std::vector<common::OptionField> fields = options.Fields();
    if (fields[k].name.rfind("skin.", 0) == 0 || !SetWild(fields[k])) continue;
    std::string error;
    if (options.IsValid(&error)) continue;
    const std::string leaf = fields[k].name.substr(Prefix(fields[k].name).size());
    EXPECT_NE(error.find(leaf), std::string::npos) << fields[k].name << ": '" << error << "'";
  }
}

TEST(TorsoRgbdOptionsTest, EveryFieldHasAUniqueNameAndIsSettableByItIntoTheOptions) {
  Options options;
  const std::vector<common::OptionField> fields = options.Fields();
  ASSERT_GT(fields.size(), 80u);  // the skin tracker's, the nested structs' and its own
  std::set<std::string> names;
  std::set<const void*> targets;
  const auto* begin = reinterpret_cast<const char*>(&options);
  const auto* end = begin + sizeof(Options);
  for (const common::OptionField& f : fields) {
    EXPECT_TRUE(names.insert(f.name).second) << "duplicate option name " << f.name;
    EXPECT_FALSE(f.doc.empty()) << f.name;
    const void* target = std::visit([](auto* p) { return static_cast<const void*>(p); }, f.value);
    // Each names a field of this Options object, and no two name the same one.
    EXPECT_TRUE(targets.insert(target).second) << f.name << " points at another field's value";
    const auto* at = static_cast<const char*>(target);
    EXPECT_TRUE(at >= begin && at < end) << f.name << " does not point into the Options";
  }
  // Each is settable by its name, and the value lands in the field it points at.
  for (const common::OptionField& f : fields) {
    std::string error;
    if (auto* d = std::get_if<double*>(&f.value)) {
      ASSERT_TRUE(common::SetOptionField(fields, f.name, "0.123", &error)) << f.name << ": " << error;
      EXPECT_EQ(**d, 0.123) << f.name;
    } else if (auto* i = std::get_if<int*>(&f.value)) {
      ASSERT_TRUE(common::SetOptionField(fields, f.name, "7", &error)) << f.name << ": " << error;
      EXPECT_EQ(**i, 7) << f.name;
    } else if (auto* b = std::get_if<bool*>(&f.value)) {
      const bool flipped = !**b;
      ASSERT_TRUE(common::SetOptionField(fields, f.name, flipped ? "true" : "false", &error))
          << f.name << ": " << error;
      EXPECT_EQ(**b, flipped) << f.name;
    } else if (auto* s = std::get_if<std::string*>(&f.value)) {
      ASSERT_TRUE(common::SetOptionField(fields, f.name, "x", &error)) << f.name << ": " << error;
      EXPECT_EQ(**s, "x") << f.name;
    }
  }
  // Spot checks that the names lead to the struct members they say.
  Options fresh;
  const std::vector<common::OptionField> f2 = fresh.Fields();
  std::string error;
  ASSERT_TRUE(common::SetOptionField(f2, "shoulders.pixel_stride", "5", &error)) << error;
  ASSERT_TRUE(common::SetOptionField(f2, "pairs.torso_width_h", "0.3", &error)) << error;
  ASSERT_TRUE(common::SetOptionField(f2, "arm_fit.max_iterations", "3", &error)) << error;
  ASSERT_TRUE(common::SetOptionField(f2, "torso_fit.max_iterations", "9", &error)) << error;
  ASSERT_TRUE(common::SetOptionField(f2, "filter.gate_chi2", "9.5", &error)) << error;
  ASSERT_TRUE(common::SetOptionField(f2, "face_height_fraction", "0.9", &error)) << error;
  EXPECT_EQ(fresh.shoulders.pixel_stride, 5);
  EXPECT_EQ(fresh.pairs.torso_width_h, 0.3);
  EXPECT_EQ(fresh.arm_fit.max_iterations, 3);
  EXPECT_EQ(fresh.torso_fit.max_iterations, 9);
  EXPECT_EQ(fresh.filter.gate_chi2, 9.5);
  EXPECT_EQ(fresh.face_height_fraction, 0.9);
  // A nested name needs its prefix.
  EXPECT_FALSE(common::SetOptionField(f2, "pixel_stride", "5", &error));
  // And the estimator reports the values it runs with, by the same names.
  const TorsoRgbdEstimator estimator(fresh);
  int seen = 0;
  for (const auto& [name, value] : estimator.OptionValues()) {
    if (name == "shoulders.pixel_stride") seen += value == "5";
    if (name == "filter.gate_chi2") seen += value == "9.5";
  }
  EXPECT_EQ(seen, 2);
}

// ---------------------------------------------------------------------------------------------
// Frames it refuses, or finds nobody in.

common::CameraObservation Camera(const cv::Mat& bgr, const cv::Mat& depth) {
  common::CameraObservation c;
  c.name = "kinect";
  c.model = common::PinholeCamera::KinectV1();
  // At 1.15 m, looking along world -Z (camera y down is world -Y).
  c.T_world_camera.linear() = Eigen::Vector3d(1.0, -1.0, -1.0).asDiagonal();
  c.T_world_camera.translation() = Eigen::Vector3d(0.0, 1.15, 0.0);
  c.bgr = bgr;
  c.depth_m = depth;
  return c;
}

common::Observation Observe(std::vector<common::CameraObservation> cameras, int frame) {
  common::Observation o;
  o.frame_index = frame;
  o.time_s = frame / 30.0;
  o.cameras = std::move(cameras);
  return o;
}

cv::Mat Grey() { return cv::Mat(480, 640, CV_8UC3, cv::Scalar(128, 128, 128)); }
cv::Mat Wall() { return cv::Mat(480, 640, CV_32F, cv::Scalar(3.0f)); }

common::Estimate ProcessNoThrow(TorsoRgbdEstimator* estimator, const common::Observation& o) {
  common::Estimate e;
  EXPECT_NO_THROW(e = estimator->Process(o));
  return e;
}

TEST(TorsoRgbdTest, AGreyImageOfAWallHasNoFace) {
  TorsoRgbdEstimator estimator{Options{}};
  estimator.Reset(common::Background{});
  for (int frame = 0; frame < 5; ++frame) {
    const common::Estimate e = ProcessNoThrow(&estimator, Observe({Camera(Grey(), Wall())}, frame));
    EXPECT_FALSE(e.valid) << frame;
    EXPECT_EQ(e.failure, common::Failure::kNoPersonFound) << frame << ": " << common::FailureText(e);
    EXPECT_TRUE(e.people.empty());
  }
  // The same with the empty scene given: still nobody.
  common::Background background;
  background.cameras.push_back({Camera(Grey(), Wall()), Camera(Grey(), Wall())});
  estimator.Reset(background);
  const common::Estimate e = ProcessNoThrow(&estimator, Observe({Camera(Grey(), Wall())}, 0));
  EXPECT_FALSE(e.valid);
  EXPECT_EQ(e.failure, common::Failure::kNoPersonFound) << common::FailureText(e);
}

TEST(TorsoRgbdTest, NoCameraWithColourAndDepthIsMissingInput) {
  TorsoRgbdEstimator estimator{Options{}};
  estimator.Reset(common::Background{});
  // Colour without depth, depth without colour, no camera at all, and a fish-eye with both.
  common::CameraObservation fisheye = Camera(Grey(), Wall());
  fisheye.model = common::FisheyeCamera::Equidistant(640, 480, 3.0);
  for (const common::Observation& o : {Observe({Camera(Grey(), cv::Mat())}, 0), Observe({Camera(cv::Mat(), Wall())}, 1),
                                       Observe({}, 2), Observe({fisheye}, 3)}) {
    const common::Estimate e = ProcessNoThrow(&estimator, o);
    EXPECT_FALSE(e.valid);
    EXPECT_EQ(e.failure, common::Failure::kMissingInput) << common::FailureText(e);
  }
}

TEST(TorsoRgbdTest, ImagesOfTheWrongTypeOrSizeAreBadInput) {
  TorsoRgbdEstimator estimator{Options{}};
  estimator.Reset(common::Background{});
  const cv::Mat grey_1 = cv::Mat(480, 640, CV_8UC1, cv::Scalar(128));
  const cv::Mat float_colour = cv::Mat(480, 640, CV_32FC3, cv::Scalar(0.5, 0.5, 0.5));
  const cv::Mat depth_mm = cv::Mat(480, 640, CV_16U, cv::Scalar(3000));
  const cv::Mat small_depth = cv::Mat(240, 320, CV_32F, cv::Scalar(3.0f));
  for (const common::Observation& o :
       {Observe({Camera(grey_1, Wall())}, 0), Observe({Camera(float_colour, Wall())}, 1),
        Observe({Camera(Grey(), depth_mm)}, 2), Observe({Camera(Grey(), small_depth)}, 3)}) {
    const common::Estimate e = ProcessNoThrow(&estimator, o);
    EXPECT_FALSE(e.valid);
    EXPECT_EQ(e.failure, common::Failure::kBadInput) << common::FailureText(e);
    EXPECT_NE(e.failure_detail.find("'kinect'"), std::string::npos) << e.failure_detail;
  }
  // And a good frame after them is processed as usual.
  const common::Estimate good = ProcessNoThrow(&estimator, Observe({Camera(Grey(), Wall())}, 4));
  EXPECT_EQ(good.failure, common::Failure::kNoPersonFound) << common::FailureText(good);
}

TEST(TorsoRgbdTest, TheNumberOfCamerasMayChangeBetweenFrames) {
  TorsoRgbdEstimator estimator{Options{}};
  estimator.Reset(common::Background{});
  const common::Estimate one = ProcessNoThrow(&estimator, Observe({Camera(Grey(), Wall())}, 0));
  EXPECT_EQ(one.failure, common::Failure::kNoPersonFound);
  const common::Estimate two =
      ProcessNoThrow(&estimator, Observe({Camera(Grey(), Wall()), Camera(Grey(), cv::Mat())}, 1));
  EXPECT_EQ(two.failure, common::Failure::kNoPersonFound);
  const common::Estimate none = ProcessNoThrow(&estimator, Observe({}, 2));
  EXPECT_EQ(none.failure, common::Failure::kMissingInput);
}

// ---------------------------------------------------------------------------------------------
// A user it finds: synthetic_person.h's upper body in depth, and in colour a grey shirt over
// it, dark hair on the head and a skin-coloured face (the skin tracker's test colours), in front
// of a pale wall; the empty scene is the wall alone. The camera (Camera above) is 1.15 m up,
// so the face centroid, 0.38 m above the optical axis on the head's front, is 1.53 m up: a
// stature of 1.53 / 0.91 = 1.68 m.

const cv::Scalar kWallColour(170, 185, 190), kShirt(90, 90, 90), kHair(40, 45, 50), kSkin(82, 103, 129);

cv::Mat Room() { return cv::Mat(480, 640, CV_8UC3, kWallColour); }

cv::Mat Colour(const synthetic::PersonScene& scene, const cv::Mat& depth) {
  cv::Mat bgr = Room();
  bgr.setTo(kShirt, scene.BodyMask(depth));
  const Eigen::Vector2d f = scene.FacePx();
  const cv::Point centre(static_cast<int>(std::lround(f.x())), static_cast<int>(std::lround(f.y())));
  cv::circle(bgr, centre, static_cast<int>(scene.head.radius_m * scene.Fx() / scene.head.centre_m.z()), kHair,
             cv::FILLED);
  const FaceArea face = scene.Face();
  const cv::Size axes(static_cast<int>(2.0 * std::sqrt(face.cov_px2(0, 0))),
                      static_cast<int>(2.0 * std::sqrt(face.cov_px2(1, 1))));
  cv::ellipse(bgr, centre + cv::Point(0, 3), axes, 0, 0, 360, kSkin, cv::FILLED);
  return bgr;
}

common::Background EmptyWall(int frames) {
  common::Background b;
  b.cameras.emplace_back();
  for (int k = 0; k < frames; ++k) b.cameras[0].push_back(Camera(Room(), cv::Mat(480, 640, CV_32F, cv::Scalar(4.0f))));
  return b;
}

// The scene's own proportions for the pair's face criterion: its face centre is 0.25 m above
// the shoulder line, for the 1.67 m stature the estimator reads off the face's height; the
// default (0.08 H, from the sweep over the avatars) fits a human neck, not this scene's.
Options SceneOptions() {
  Options options;
  options.pairs.face_to_shoulders_h = 0.15;
  return options;
}

TEST(TorsoRgbdTest, AUserFacingTheCameraHasTheirShouldersWhereTheyAreAndNoYaw) {
  const synthetic::PersonScene scene;
  const cv::Mat depth = scene.Depth();
  const cv::Mat bgr = Colour(scene, depth);
  const common::CameraObservation camera = Camera(bgr, depth);
  // The shoulder spheres' centres in the world; the user's left is on the image's right.
  const Eigen::Vector3d left_truth = camera.T_world_camera * scene.shoulder[1].centre_m;
  const Eigen::Vector3d right_truth = camera.T_world_camera * scene.shoulder[0].centre_m;
  TorsoRgbdEstimator estimator{SceneOptions()};
  estimator.Reset(EmptyWall(5));
  int valid = 0;
  for (int frame = 0; frame < 15; ++frame) {
    const common::Estimate e = ProcessNoThrow(&estimator, Observe({camera}, frame));
    // The skin tracker reports a track once it has seen it for min_frames_reported frames
    // (measured: from the second frame on).
    if (frame < 3) continue;
    ASSERT_TRUE(e.valid) << frame << ": " << common::FailureText(e);
    ++valid;
    ASSERT_EQ(e.people.size(), 1u);
    EXPECT_TRUE(e.track_failures.empty()) << frame;
    const common::PersonEstimate& p = e.people[0];
    EXPECT_EQ(p.camera_index, 0);
    ASSERT_TRUE(p.head_px.has_value());
    // The face blob's centre: the skin ellipse, drawn 3 px below the head's centre.
    EXPECT_LT((*p.head_px - (scene.FacePx() + Eigen::Vector2d(0.0, 3.0))).norm(), 2.0);
    ASSERT_TRUE(p.torso_yaw_rad.has_value());
    // Facing the camera: a flat front gives no turn (measured: 0.1 degrees).
    EXPECT_LT(std::abs(common::RadToDeg(*p.torso_yaw_rad)), 3.0);
    ASSERT_TRUE(p.joints_world_m.has_value());
    const auto& joints = *p.joints_world_m;
    // The shoulders are the spheres' centres, to the detector's 1 cm (shoulders_test) and the
    // filter's noise-free track (measured: 1.0 cm, mostly in depth).
    EXPECT_LT((joints[common::Index(common::Joint::kLShoulder)] - left_truth).norm(), 0.025)
        << joints[common::Index(common::Joint::kLShoulder)].transpose();
    EXPECT_LT((joints[common::Index(common::Joint::kRShoulder)] - right_truth).norm(), 0.025)
        << joints[common::Index(common::Joint::kRShoulder)].transpose();
    // Joints it does not give are NaN: the legs, the spine, the head.
    for (const common::Joint j : {common::Joint::kLHip, common::Joint::kRKnee, common::Joint::kSkullbase}) {
      EXPECT_TRUE(joints[common::Index(j)].array().isNaN().all()) << common::Index(j);
    }
    // Its stature from the face's height (see above; measured: 1.670 m, the face blob's
    // median depth a little behind the head's front).
    const auto stature =
        std::find_if(p.extra.begin(), p.extra.end(), [](const auto& kv) { return kv.first == "stature_m"; });
    ASSERT_NE(stature, p.extra.end());
    EXPECT_NEAR(stature->second, 1.68, 0.03);
  }
  EXPECT_EQ(valid, 12);
}

// One rigid pair: a tracked user's pair must be about the user's width and turned no further
// than the turn allows from the reference (the prediction, or the last measured pair).
TEST(PairFitsTrackTest, RefusesAPairOfAnotherWidthOrTurnedTooFarAboutTheVertical) {
  const Eigen::Vector3d up(0.0, -1.0, 0.0);  // the camera's OpenCV frame, level
  const Eigen::Vector3d reference(0.40, 0.0, 0.0);
  EXPECT_TRUE(PairFitsTrack(reference, reference, up, 0.40, 0.2, 30.0));
  // Width: 20 % either way passes, more does not; an unknown width (0) is not checked.
  EXPECT_TRUE(PairFitsTrack(Eigen::Vector3d(0.47, 0.0, 0.0), reference, up, 0.40, 0.2, 30.0));
  EXPECT_FALSE(PairFitsTrack(Eigen::Vector3d(0.49, 0.0, 0.0), reference, up, 0.40, 0.2, 30.0));
  EXPECT_FALSE(PairFitsTrack(Eigen::Vector3d(0.31, 0.0, 0.0), reference, up, 0.40, 0.2, 30.0));
  EXPECT_TRUE(PairFitsTrack(Eigen::Vector3d(0.60, 0.0, 0.0), reference, up, 0.0, 0.2, 30.0));
  // Turn about the vertical: 25 degrees passes, 35 does not; a shoulder dropped (the pair
  // rolled about the line of sight) is no turn.
  auto turned = [](double deg) {
    const double a = common::DegToRad(deg);
    return Eigen::Vector3d(0.40 * std::cos(a), 0.0, 0.40 * std::sin(a));
  };
  EXPECT_TRUE(PairFitsTrack(turned(25.0), reference, up, 0.40, 0.2, 30.0));
  EXPECT_FALSE(PairFitsTrack(turned(35.0), reference, up, 0.40, 0.2, 30.0));
  EXPECT_FALSE(PairFitsTrack(turned(-35.0), reference, up, 0.40, 0.2, 30.0));
  EXPECT_FALSE(PairFitsTrack(-reference, reference, up, 0.40, 0.2, 30.0));  // left and right swapped
  EXPECT_TRUE(PairFitsTrack(Eigen::Vector3d(0.38, 0.12, 0.0), reference, up, 0.40, 0.2, 30.0));
}

// The scene, and the same user stepped 6 cm to the side: colour and depth of both.
struct SteppedScene {
  static constexpr double kStepM = 0.06;
  synthetic::PersonScene scene, moved = Stepped(scene);
  cv::Mat depth = scene.Depth(), moved_depth = moved.Depth();
  cv::Mat bgr = Colour(scene, depth), moved_bgr = Colour(moved, moved_depth);
  Eigen::Isometry3d T_world_camera = Camera(bgr, depth).T_world_camera;

  // The scene's options with the loss the step makes: the filters' gate narrowed to chi^2 1
  // (the scene has no noise) refuses it, and max_missed_frames 0 loses the user at once.
  static Options LosingOptions() {
    Options options = SceneOptions();
    options.max_missed_frames = 0;
    options.filter.gate_chi2 = 1.0;
    return options;
  }

  // A tracker with these options over `frames` frames at 30 frames/s: the scene for the first
  // kStepFrame, the stepped one after. Each frame's one user, or a default (not ok) result when
  // the frame has another number of users.
  static constexpr int kStepFrame = 15;
  std::vector<UserResult> Run(const Options& options, int frames) const {
    TorsoTracker tracker{options};
    tracker.Reset(std::vector<cv::Mat>(5, Room()));
    std::vector<UserResult> out;
    for (int frame = 0; frame < frames; ++frame) {
      const bool before = frame < kStepFrame;
      const std::vector<UserResult>& users = tracker.Process(frame / 30.0, before ? bgr : moved_bgr,
                                                             before ? depth : moved_depth, scene.camera, T_world_camera);
      out.push_back(users.size() == 1 ? users[0] : UserResult{});
    }
    return out;
  }

  static synthetic::PersonScene Stepped(synthetic::PersonScene s) {
    s.head.centre_m.x() += kStepM;
    for (synthetic::Sphere& sphere : s.shoulder) sphere.centre_m.x() += kStepM;
    for (synthetic::PlaneRect& r : s.rects) {
      r.x0 += kStepM;
      r.x1 += kStepM;
    }
    return s;
  }
};

// Shoulders lost (here: the user steps 6 cm in a frame, which the filters' gate, narrowed to
// chi^2 1 for a scene without noise, refuses, and max_missed_frames is 0): a user seen with
// shoulders a moment ago coasts on the torso alone, its yaw from the torso fitted from the last
// one, without shoulders; with coasting off the frame has no estimate.
TEST(TorsoTrackerTest, AUserWhoseShouldersAreLostCoastsOnTheTorsoAlone) {
  const SteppedScene stepped;
  auto run = [&](double coast_s) {
    Options options = SteppedScene::LosingOptions();
    options.coast_s = coast_s;
    options.coast_min_yaw_deg = 0.0;  // the scene faces the camera
    const std::vector<UserResult> users = stepped.Run(options, SteppedScene::kStepFrame + 1);
    for (int frame = 3; frame < SteppedScene::kStepFrame; ++frame) {
      EXPECT_TRUE(users[frame].ok && users[frame].pair_measured) << frame;
    }
    return users.back();
  };
  const UserResult coasted = run(2.0);
  ASSERT_TRUE(coasted.ok) << coasted.detail;
  EXPECT_FALSE(coasted.pair_measured);
  // Facing the camera still. (Where across the flat front the torso's centre sits, the
  // points of a plane do not say: it is not checked.)
  EXPECT_LT(std::abs(common::RadToDeg(coasted.torso_yaw_rad)), 5.0);
  EXPECT_TRUE(coasted.torso_fit.Usable());
  EXPECT_GE(coasted.torso_points, Options{}.min_torso_points);
  for (int side = 0; side < 2; ++side) EXPECT_TRUE(coasted.shoulder_world_m[side].array().isNaN().all());
  const UserResult lost = run(0.0);
  EXPECT_FALSE(lost.ok);
  EXPECT_EQ(lost.failure, common::Failure::kNoPersonFound);
  EXPECT_NE(lost.detail.find("no shoulder pair"), std::string::npos) << lost.detail;
}

// Found again after a loss, a user whose yaw is off the last one reported is confirmed first:
// confirm_frames frames of the new track are refused ("confirming") before one is reported.
// confirm_turn_deg 0 makes any change of yaw one to confirm; the loss is the coasting test's
// 6 cm step with coasting off.
TEST(TorsoTrackerTest, AUserFoundAgainOffTheLastYawIsConfirmedOverTheNextFrames) {
  const SteppedScene stepped;
  auto run = [&](int confirm_frames) {
    Options options = SteppedScene::LosingOptions();
    options.coast_s = 0.0;
    options.confirm_frames = confirm_frames;
    options.confirm_turn_deg = 0.0;
    return stepped.Run(options, 22);
  };
  const std::vector<UserResult> confirmed = run(3);
  EXPECT_TRUE(confirmed[14].ok);
  EXPECT_FALSE(confirmed[15].ok);  // the step: the filters refuse it, and with no coasting the user is lost
  for (int frame = 16; frame < 19; ++frame) {
    EXPECT_FALSE(confirmed[frame].ok) << frame;
    EXPECT_TRUE(confirmed[frame].pair_measured) << frame;
    EXPECT_EQ(confirmed[frame].failure, common::Failure::kImplausible) << frame;
    EXPECT_NE(confirmed[frame].detail.find("confirming"), std::string::npos) << confirmed[frame].detail;
  }
  for (int frame = 19; frame < 22; ++frame) EXPECT_TRUE(confirmed[frame].ok) << frame << ": " << confirmed[frame].detail;
  // Without confirming, the user is reported from the frame the pair is found again.
  const std::vector<UserResult> unconfirmed = run(0);
  for (int frame = 16; frame < 22; ++frame) EXPECT_TRUE(unconfirmed[frame].ok) << frame << ": " << unconfirmed[frame].detail;
}

// Found again within confirm_turn_deg of turned round from the last yaw, the pair is read the
// other way round (confirm_swap): its filters swapped, the user facing the other way. The test
// makes every re-found pair one to swap, confirm_turn_deg 180 (so "within 180 of turned round"
// holds for the re-found pair's own yaw of about 0): read swapped, the user has turned about
// 180 deg since the last yaw, which the turn-rate check refuses and names; without
// confirm_swap the pair is read as found, facing the camera.
TEST(TorsoTrackerTest, AUserFoundAgainTurnedRoundIsReadWithThePairSwapped) {
  const SteppedScene stepped;
  auto run = [&](bool swap) {
    Options options = SteppedScene::LosingOptions();
    options.coast_s = 0.0;
    options.confirm_turn_deg = 180.0;
    options.confirm_swap = swap;
    return stepped.Run(options, SteppedScene::kStepFrame + 2).back();  // the first frame found again
  };
  const UserResult kept = run(false);
  ASSERT_TRUE(kept.ok) << kept.detail;
  EXPECT_TRUE(kept.pair_measured);
  EXPECT_LT(std::abs(common::RadToDeg(kept.torso_yaw_rad)), 5.0);
  const UserResult swapped = run(true);
  EXPECT_FALSE(swapped.ok);
  EXPECT_TRUE(swapped.pair_measured);
  EXPECT_EQ(swapped.failure, common::Failure::kImplausible);
  EXPECT_NE(swapped.detail.find("torso turned 17"), std::string::npos) << swapped.detail;  // 175-179 deg
}

// A user's first yaw further than start_max_yaw_deg from the camera is refused, and the filters
// start again from the next frame's pair, until a yaw within it. The scene faces the camera
// (its yaw measured 0.1 deg), so a bound of 0 refuses every frame and 5 none.
TEST(TorsoTrackerTest, AUsersFirstYawFarFromTheCameraIsRefusedAndTheFiltersStartAgain) {
  const SteppedScene stepped;
  auto run = [&](double start_max_yaw_deg) {
    Options options = SceneOptions();
    options.start_max_yaw_deg = start_max_yaw_deg;
    std::vector<UserResult> users = stepped.Run(options, 12);  // all before the step
    users.erase(users.begin(), users.begin() + 3);  // the skin tracker reports from frame 3
    return users;
  };
  for (const UserResult& u : run(0.0)) {
    EXPECT_FALSE(u.ok);
    EXPECT_TRUE(u.pair_measured);  // a new pair each frame: the filters started again
    EXPECT_EQ(u.failure, common::Failure::kImplausible);
    EXPECT_NE(u.detail.find("side on"), std::string::npos) << u.detail;
  }
  for (const UserResult& u : run(5.0)) EXPECT_TRUE(u.ok) << u.detail;
}

TEST(TorsoRgbdTest, DepthDropoutsNaNsAndInfinitiesDoNotBreakIt) {
  // A Kinect's depth has holes; a converted one may hold NaN or infinity. Every 7th pixel is
  // one of them (0, NaN, +inf in turn): the user is still found, the shoulders still in place
  // (within the clean frame's 2.5 cm and the holes' effect on the areas; measured: 1.1 cm).
  const synthetic::PersonScene scene;
  cv::Mat depth = scene.Depth();
  const cv::Mat bgr = Colour(scene, depth);
  const float bad[3] = {0.0f, std::numeric_limits<float>::quiet_NaN(), std::numeric_limits<float>::infinity()};
  for (int i = 0; i < depth.rows * depth.cols; i += 7)
    depth.at<float>(i / depth.cols, i % depth.cols) = bad[(i / 7) % 3];
  const common::CameraObservation camera = Camera(bgr, depth);
  TorsoRgbdEstimator estimator{SceneOptions()};
  estimator.Reset(EmptyWall(5));
  common::Estimate e;
  for (int frame = 0; frame < 6; ++frame) e = ProcessNoThrow(&estimator, Observe({camera}, frame));
  ASSERT_TRUE(e.valid) << common::FailureText(e);
  ASSERT_EQ(e.people.size(), 1u);
  ASSERT_TRUE(e.people[0].joints_world_m.has_value());
  const auto& joints = *e.people[0].joints_world_m;
  EXPECT_LT(
      (joints[common::Index(common::Joint::kLShoulder)] - camera.T_world_camera * scene.shoulder[1].centre_m).norm(),
      0.03)
      << joints[common::Index(common::Joint::kLShoulder)].transpose();
  EXPECT_LT(
      (joints[common::Index(common::Joint::kRShoulder)] - camera.T_world_camera * scene.shoulder[0].centre_m).norm(),
      0.03)
      << joints[common::Index(common::Joint::kRShoulder)].transpose();
  ASSERT_TRUE(e.people[0].torso_yaw_rad.has_value());
  EXPECT_TRUE(std::isfinite(*e.people[0].torso_yaw_rad));
  for (const auto& [name, value] : e.people[0].extra) EXPECT_TRUE(std::isfinite(value)) << name;
}

TEST(TorsoRgbdTest, TooFewTorsoPointsIsNoEstimateWithTheReason) {
  const synthetic::PersonScene scene;
  const cv::Mat depth = scene.Depth();
  Options options = SceneOptions();
  options.min_torso_points = 100000;
  TorsoRgbdEstimator estimator{options};
  estimator.Reset(EmptyWall(5));
  common::Estimate e;
  for (int frame = 0; frame < 5; ++frame)
    e = ProcessNoThrow(&estimator, Observe({Camera(Colour(scene, depth), depth)}, frame));
  EXPECT_FALSE(e.valid);
  EXPECT_EQ(e.failure, common::Failure::kTooFewPoints) << common::FailureText(e);
  EXPECT_NE(e.failure_detail.find("min_torso_points"), std::string::npos) << e.failure_detail;
  // The user's track is listed with the same failure (the frame's detail names its face).
  ASSERT_EQ(e.track_failures.size(), 1u);
  const common::TrackFailure& t = e.track_failures[0];
  EXPECT_EQ(t.camera_index, 0);
  EXPECT_EQ(t.failure, common::Failure::kTooFewPoints);
  EXPECT_EQ(e.failure_detail, "face " + std::to_string(t.track_id) + ": " + t.detail);
}

TEST(TorsoRgbdTest, AFaceWithoutDepthOrAtNoStandingHeightIsNoEstimateWithTheReason) {
  const synthetic::PersonScene scene;
  const cv::Mat depth = scene.Depth();
  const cv::Mat bgr = Colour(scene, depth);
  {
    // The colour shows the user, the depth has nothing (a sensor dropout).
    TorsoRgbdEstimator estimator{Options{}};
    estimator.Reset(EmptyWall(5));
    common::Estimate e;
    for (int frame = 0; frame < 5; ++frame) {
      e = ProcessNoThrow(&estimator, Observe({Camera(bgr, cv::Mat::zeros(480, 640, CV_32F))}, frame));
    }
    EXPECT_FALSE(e.valid);
    EXPECT_EQ(e.failure, common::Failure::kTooFewPoints) << common::FailureText(e);
    EXPECT_NE(e.failure_detail.find("no depth at the face"), std::string::npos) << e.failure_detail;
  }
  {
    // The camera 0.6 m up: the face centroid 0.98 m up is a 1.08 m stature, below min_height_m.
    TorsoRgbdEstimator estimator{Options{}};
    estimator.Reset(EmptyWall(5));
    common::CameraObservation low = Camera(bgr, depth);
    low.T_world_camera.translation().y() = 0.6;
    common::Estimate e;
    for (int frame = 0; frame < 5; ++frame) e = ProcessNoThrow(&estimator, Observe({low}, frame));
    EXPECT_FALSE(e.valid);
    EXPECT_EQ(e.failure, common::Failure::kNoPersonFound) << common::FailureText(e);
    EXPECT_NE(e.failure_detail.find("stature"), std::string::npos) << e.failure_detail;
  }
  {
    // Depth of a flat wall only (3 m: a stature of 1.92 m): the silhouette seeded at the face is
    // the wall in the whole window, reaching far above the face: no user's face is that far
    // below the top of its silhouette (and the wall has no neck and no shoulders either).
    TorsoRgbdEstimator estimator{Options{}};
    estimator.Reset(EmptyWall(5));
    common::Estimate e;
    for (int frame = 0; frame < 5; ++frame) e = ProcessNoThrow(&estimator, Observe({Camera(bgr, Wall())}, frame));
    EXPECT_FALSE(e.valid);
    EXPECT_EQ(e.failure, common::Failure::kNoPersonFound) << common::FailureText(e);
    EXPECT_NE(e.failure_detail.find("below the top of its silhouette: not a face"), std::string::npos) << e.failure_detail;
    EXPECT_TRUE(e.people.empty());
  }
}

// ---------------------------------------------------------------------------------------------
// Arms: the skin tracker's hand blobs give the wrists.

// The scene's colour with skin-coloured rectangles painted on (colour only: the depth is the
// scene's), each a rectangle facing the camera at its z, metres.
cv::Mat WithSkin(const synthetic::PersonScene& scene, cv::Mat bgr, const std::vector<synthetic::PlaneRect>& patches) {
  for (const synthetic::PlaneRect& r : patches) {
    const Eigen::Vector2d a = scene.Pixel({r.x0, r.y0, r.z_m}), b = scene.Pixel({r.x1, r.y1, r.z_m});
    cv::rectangle(bgr, cv::Point(static_cast<int>(std::lround(a.x())), static_cast<int>(std::lround(a.y()))),
                  cv::Point(static_cast<int>(std::lround(b.x())), static_cast<int>(std::lround(b.y()))), kSkin, cv::FILLED);
  }
  return bgr;
}

// The last of 15 frames of one still image: its one user, and the skin tracker's blobs.
struct StillRun {
  UserResult user;
  std::vector<skin_tracker::ClassifiedBlob> blobs;
};
StillRun RunStill(const synthetic::PersonScene& scene, const cv::Mat& bgr, const cv::Mat& depth,
                  const Eigen::Isometry3d& T_world_camera) {
  TorsoTracker tracker{SceneOptions()};
  tracker.Reset(std::vector<cv::Mat>(5, Room()));
  StillRun run;
  for (int frame = 0; frame < 15; ++frame) {
    const std::vector<UserResult>& users = tracker.Process(frame / 30.0, bgr, depth, scene.camera, T_world_camera);
    run.user = users.size() == 1 ? users[0] : UserResult{};
  }
  run.blobs = tracker.last_blobs();
  return run;
}

// A skin patch centred at patch_m (camera frame) that the skin tracker called one of the user's
// hands: no wrist may be read off it. Taken for the user's hand, the wrist would lie within
// hand_to_wrist_h of H (7.6 cm) of it; 10 cm says it was not.
void ExpectNoWristAt(const synthetic::PersonScene& scene, const StillRun& run, const Eigen::Vector3d& patch_m,
                     const Eigen::Isometry3d& T_world_camera) {
  ASSERT_TRUE(run.user.ok) << run.user.detail;
  int side = -1;
  for (const skin_tracker::ClassifiedBlob& b : run.blobs) {
    if ((b.centre_px - scene.Pixel(patch_m)).norm() > 3.0 || b.face_track_id != run.user.track_id) continue;
    if (b.blob_class == common::BlobClass::kLeftHand) side = 0;
    if (b.blob_class == common::BlobClass::kRightHand) side = 1;
  }
  ASSERT_GE(side, 0) << "the patch is not one of the user's hands: the test would prove nothing";
  const Eigen::Vector3d wrist = T_world_camera.inverse() * run.user.wrist_world_m[side];
  if (wrist.allFinite()) {
    EXPECT_GT((wrist - patch_m).norm(), 0.1) << wrist.transpose();
  }
}

TEST(TorsoTrackerTest, TheWristsLieBehindTheHandBlobsAndSkinOnTheShirtIsNoHand) {
  const synthetic::PersonScene scene;
  const cv::Mat depth = scene.Depth();
  const Eigen::Isometry3d T_world_camera = Camera(Room(), depth).T_world_camera;
  // Hands at the foot of each arm's strip (x 0.19 to 0.24), 8 cm long: compact, so the skin
  // tracker's centre is the blob's (a longer one would be a bare forearm's far end).
  const double hand_y0 = 0.40, hand_y1 = 0.48;
  const StillRun hands = RunStill(
      scene, WithSkin(scene, Colour(scene, depth), {{-0.24, -0.19, hand_y0, hand_y1, 2.0}, {0.19, 0.24, hand_y0, hand_y1, 2.0}}),
      depth, T_world_camera);
  ASSERT_TRUE(hands.user.ok) << hands.user.detail;
  int hand_blobs = 0;
  for (const skin_tracker::ClassifiedBlob& b : hands.blobs) {
    if (b.blob_class == common::BlobClass::kLeftHand || b.blob_class == common::BlobClass::kRightHand) ++hand_blobs;
  }
  ASSERT_EQ(hand_blobs, 2);
  const Options defaults;
  const double H = 1.68;  // the stature read off the face (TorsoRgbdTest above)
  for (int side = 0; side < 2; ++side) {
    // The user's left (0) is the image's right (x > 0). The wrist is hand_to_wrist_h of H up
    // from the hand's centre (the elbow is above it, up the strip) and hand_depth_h of H behind
    // the skin. 3 cm: the stature's 3 cm error, the elbow's lean and the pixel grid.
    const double x = side == 0 ? 0.215 : -0.215;
    const Eigen::Vector3d expected(x, 0.5 * (hand_y0 + hand_y1) - defaults.hand_to_wrist_h * H,
                                   2.0 + defaults.hand_depth_h * H);
    const Eigen::Vector3d wrist = T_world_camera.inverse() * hands.user.wrist_world_m[side];
    EXPECT_LT((wrist - expected).norm(), 0.03) << side << ": " << wrist.transpose();
    EXPECT_TRUE(hands.user.elbow_world_m[side].allFinite()) << side;
  }

  // A skin-coloured patch on the shirt, below the chest: the skin tracker calls it a hand of
  // the user's, but it lies on the torso's surface, so no wrist is read off it.
  const Eigen::Vector3d patch(-0.04, 0.06, 2.0);
  const StillRun shirt = RunStill(
      scene, WithSkin(scene, Colour(scene, depth), {{patch.x() - 0.04, patch.x() + 0.04, patch.y() - 0.04, patch.y() + 0.04, 2.0}}),
      depth, T_world_camera);
  ExpectNoWristAt(scene, shirt, patch, T_world_camera);
}

TEST(TorsoTrackerTest, AHandBlobOffTheUsersSilhouetteIsNotTheirs) {
  // A skin-coloured thing beside the user (another's hand), within the arm's reach of the
  // user's left shoulder and clear of the torso, but 10 cm behind the body and 6 cm clear of
  // the arm in the image: not on the user's silhouette.
  synthetic::PersonScene scene;
  const synthetic::PlaneRect other{0.30, 0.36, 0.36, 0.44, 2.1};
  scene.rects.push_back(other);
  const cv::Mat depth = scene.Depth();
  const Eigen::Isometry3d T_world_camera = Camera(Room(), depth).T_world_camera;
  const StillRun run = RunStill(scene, WithSkin(scene, Colour(scene, depth), {other}), depth, T_world_camera);
  const Eigen::Vector3d other_m(0.5 * (other.x0 + other.x1), 0.5 * (other.y0 + other.y1), other.z_m);
  ExpectNoWristAt(scene, run, other_m, T_world_camera);
}

}  // namespace
}  // namespace posebench::torso_rgbd
