#include "sim/scenario/scenario.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "sim/scenario/rig.h"
#include "tests/testing/temp_dir.h"

namespace posebench::sim {
namespace {

std::string ParseError(const std::string& yaml) {
  Scenario s;
  std::string error;
  EXPECT_FALSE(ParseScenario(yaml, "test.yaml", &s, &error)) << yaml;
  return error;
}

TEST(ScenarioTest, ParsesAFullScenario) {
  const std::string yaml = R"(
name: wave
fps: 15
frames: 30
seed: 7
light:
  shadows: true
  changes: [{time_s: 1.0, ramp_s: 0.5, ambient_scale: 0.5}]
people:
  - preset: default
    body: {height_m: 1.80, width_factor: 1.1, segments_m: {forearm: 0.27}}
    start: {x_m: 0.5, z_m: -0.2, yaw_deg: 30}
    motion:
      - {clip: wave, side: right, duration_s: 2}
      - {clip: walk_line, speed_mps: 1.2, path_xz_m: [[0, 0], [2, 0]]}
props:
  - {kind: chair, position_m: [1, 0, 0], yaw_deg: 90, door_deg: [[0, 0], [1, 45]]}
cameras:
  - {name: kinect, model: kinect_v1, position_m: [0, 1.2, 3], look_at_m: [0, 1, 0]}
  - {name: fish, model: fisheye, width_px: 640, height_px: 480, fov_deg: 185, rig: tilting_head,
     robot_xz_m: [0, 2.5], robot_yaw_deg: 180, height_m: 1.3, tilt_deg: [0, 15, 30], tilt_hold_s: 0.5}
)";
  Scenario s;
  std::string error;
  ASSERT_TRUE(ParseScenario(yaml, "dir/wave.yaml", &s, &error)) << error;
  EXPECT_EQ(s.name, "wave");
  EXPECT_EQ(s.frames, 30);
  EXPECT_EQ(s.seed, 7u);
  ASSERT_EQ(s.people.size(), 1u);
  EXPECT_DOUBLE_EQ(s.people[0].body.height_m, 1.80);
  EXPECT_DOUBLE_EQ(s.people[0].body.overrides_m.at("forearm"), 0.27);
  ASSERT_EQ(s.people[0].motion.size(), 2u);
  EXPECT_EQ(s.people[0].motion[1].path_xz_m.size(), 2u);
  ASSERT_EQ(s.cameras.size(), 2u);
  EXPECT_TRUE(std::holds_alternative<common::FisheyeCamera>(s.cameras[1].model));
  EXPECT_FALSE(s.cameras[1].sensor.depth);  // fish-eye cameras give colour only
  EXPECT_FALSE(s.cameras[1].sensor.depth_noise);
  EXPECT_TRUE(s.cameras[0].sensor.depth_noise);
  EXPECT_NEAR(TiltAt(s.cameras[1], 0.6), 15.0 * 3.14159265358979 / 180.0, 1e-12);
  EXPECT_NEAR(TiltAt(s.cameras[1], 1.6), 0.0, 1e-12);  // cycles
}

TEST(ScenarioTest, UnknownKeyNamesFileLineKeyAndTheValidOnes) {
  const std::string e = ParseError("fps: 15\nframez: 10\n");
  EXPECT_NE(e.find("test.yaml:2"), std::string::npos) << e;
  EXPECT_NE(e.find("'framez'"), std::string::npos) << e;
  EXPECT_NE(e.find("frames"), std::string::npos) << e;
}

TEST(ScenarioTest, OutOfRangeAndWrongTypesAreNamed) {
  EXPECT_NE(ParseError("fps: 0\n").find("scenario.fps"), std::string::npos);
  EXPECT_NE(ParseError("frames: ten\n").find("expected an integer"), std::string::npos);
  const std::string cam = ParseError("cameras:\n  - {model: webcam}\n");
  EXPECT_NE(cam.find("kinect_v1, pinhole, fisheye"), std::string::npos) << cam;
  const std::string motion = ParseError("people:\n  - motion:\n      - {duration_s: 2}\n");
  EXPECT_NE(motion.find("exactly one of 'clip' or 'bvh'"), std::string::npos) << motion;
  EXPECT_NE(motion.find("test.yaml:3"), std::string::npos) << motion;
  EXPECT_NE(ParseError("people:\n  - body: {segments_m: {shin: 0.4}}\n").find("'shin'"),
            std::string::npos);
  EXPECT_NE(ParseError("cameras: [{name: a}, {name: a}]\n").find("used twice"), std::string::npos);
  const std::string fish = ParseError(
      "cameras:\n  - {name: f, model: fisheye, width_px: 640, height_px: 480, fov_deg: 185,\n"
      "     position_m: [0, 1, 2], look_at_m: [0, 1, 0], sensor: {depth: true}}\n");
  EXPECT_NE(fish.find("test.yaml:3"), std::string::npos) << fish;
  EXPECT_NE(fish.find("sensor.depth: a fish-eye camera gives colour only"), std::string::npos)
      << fish;
}

TEST(ScenarioTest, ALookReplacesOnlyTheGivenFieldsOfThePresetsAppearance) {
  const std::string yaml = R"(
people:
  - preset: male_p50
    look:
      skin_rgb: [0.66, 0.48, 0.34]
      shirt_rgb: [0.8, 0.1, 0.1]
      shirt_rgb2: [0.9, 0.9, 0.9]
      shirt_pattern: checks
      sleeves: long
      trousers_rgb: [0.1, 0.1, 0.1]
      hair_rgb: [0.5, 0.4, 0.3]
      hair: none
      shoe_rgb: [1, 1, 1]
  - preset: female_p50
    look: {sleeves: long}
  - preset: female_p05
)";
  Scenario s;
  std::string error;
  ASSERT_TRUE(ParseScenario(yaml, "test.yaml", &s, &error)) << error;
  ASSERT_EQ(s.people.size(), 3u);
  const LookSpec& full = s.people[0].look;
  ASSERT_TRUE(full.skin_rgb && full.shoe_rgb && full.hair && full.shirt_pattern);
  EXPECT_EQ(*full.skin_rgb, Eigen::Vector3f(0.66f, 0.48f, 0.34f));
  EXPECT_EQ(*full.shirt_pattern, AvatarAppearance::Pattern::kChecks);
  EXPECT_EQ(*full.hair, AvatarAppearance::Hair::kNone);
  AvatarAppearance a;
  full.ApplyTo(&a);
  EXPECT_EQ(a.sleeves, AvatarAppearance::Sleeves::kLong);
  EXPECT_EQ(a.trousers_rgb, Eigen::Vector3f(0.1f, 0.1f, 0.1f));
  EXPECT_EQ(a.hair_rgb, Eigen::Vector3f(0.5f, 0.4f, 0.3f));
  // One key: the rest stays the preset's.
  const LookSpec& sleeves = s.people[1].look;
  EXPECT_TRUE(sleeves.Any());
  EXPECT_FALSE(sleeves.skin_rgb || sleeves.hair || sleeves.shirt_pattern);
  const AvatarAppearance preset;
  AvatarAppearance b = preset;
  sleeves.ApplyTo(&b);
  EXPECT_EQ(b.sleeves, AvatarAppearance::Sleeves::kLong);
  EXPECT_EQ(b.skin_rgb, preset.skin_rgb);
  EXPECT_EQ(b.shirt_pattern, preset.shirt_pattern);
  EXPECT_FALSE(s.people[2].look.Any());
  std::string why;
  EXPECT_TRUE(full.IsValid(&why)) << why;
}

TEST(ScenarioTest, BadLookValuesNameFileLineAndKey) {
  const std::string head = "people:\n  - preset: default\n    look:\n";
  const std::string pattern = ParseError(head + "      shirt_pattern: zigzag\n");
  EXPECT_NE(pattern.find("test.yaml:4: people[0].look.shirt_pattern: expected one of plain, stripes, "
                         "checks, noise, got 'zigzag'"),
            std::string::npos)
      << pattern;
  const std::string hair = ParseError(head + "      hair: bald\n");
  EXPECT_NE(hair.find("test.yaml:4: people[0].look.hair: expected one of none, short, long"),
            std::string::npos)
      << hair;
  const std::string range = ParseError(head + "      skin_rgb: [0.5, 1.2, 0.3]\n");
  EXPECT_NE(range.find("test.yaml:4: people[0].look.skin_rgb[1]: expected a value in [0, 1], got 1.2"),
            std::string::npos)
      << range;
  const std::string two = ParseError(head + "      shirt_rgb: [0.5, 0.3]\n");
  EXPECT_NE(two.find("test.yaml:4: people[0].look.shirt_rgb: expected a list of 3 numbers"),
            std::string::npos)
      << two;
  const std::string word = ParseError(head + "      shoe_rgb: black\n");
  EXPECT_NE(word.find("people[0].look.shoe_rgb: expected a list of 3 numbers"), std::string::npos)
      << word;
  const std::string type = ParseError(head + "      sleeves: [long]\n");
  EXPECT_NE(type.find("test.yaml:4: people[0].look.sleeves: expected a string"), std::string::npos)
      << type;
  const std::string unknown = ParseError(head + "      skin_rgb: [0.5, 0.4, 0.3]\n      eye_rgb: [0, 0, 1]\n");
  EXPECT_NE(unknown.find("test.yaml:5: people[0].look: unknown key 'eye_rgb'"), std::string::npos)
      << unknown;
  EXPECT_NE(unknown.find("skin_rgb"), std::string::npos) << unknown;
  const std::string mapping = ParseError(head + "      - skin_rgb\n");
  EXPECT_NE(mapping.find("people[0].look must be a mapping"), std::string::npos) << mapping;
}

TEST(ScenarioTest, ALookOnAMeshFilePersonIsAnError) {
  // The mesh brings its own look; the conflict is named even before the file is looked up.
  const std::string e = ParseError(
      "people:\n  - preset: default\n    mesh_file: avatar.glb\n    look: {hair: none}\n");
  EXPECT_NE(e.find("test.yaml:4: people[0].look: a person with mesh_file has the mesh's own look"),
            std::string::npos)
      << e;
}

TEST(ScenarioTest, MissingBvhFileNamesTheFileAndWhereItLooked) {
  const std::string e = ParseError("people:\n  - motion: [{bvh: no_such_file.bvh}]\n");
  EXPECT_NE(e.find("no_such_file.bvh"), std::string::npos) << e;
  EXPECT_NE(e.find("searched"), std::string::npos) << e;
}

TEST(ScenarioTest, YamlSyntaxErrorHasALine) {
  const std::string e = ParseError("fps: 15\npeople: [\n");
  EXPECT_NE(e.find("YAML syntax error"), std::string::npos) << e;
  EXPECT_NE(e.find("test.yaml:"), std::string::npos) << e;
}

TEST(ScenarioTest, MissingFileIsNamed) {
  Scenario s;
  std::string error;
  EXPECT_FALSE(LoadScenario("/nonexistent/x.yaml", &s, &error));
  EXPECT_NE(error.find("/nonexistent/x.yaml"), std::string::npos);
}

TEST(RigTest, LookAtUsesOpenCvAxes) {
  const Eigen::Isometry3d T = LookAt({0, 1, 3}, {0, 1, 0});
  // Looking along world -Z: camera x is world +X, camera y (down) is world -Y.
  EXPECT_LT((T.linear().col(2) - Eigen::Vector3d(0, 0, -1)).norm(), 1e-12);
  EXPECT_LT((T.linear().col(0) - Eigen::Vector3d(1, 0, 0)).norm(), 1e-12);
  EXPECT_LT((T.linear().col(1) - Eigen::Vector3d(0, -1, 0)).norm(), 1e-12);
}

TEST(RigTest, TiltingHeadPitchesDownAboutAnOffsetAxis) {
  CameraSpec c;
  c.rig = RigKind::kTiltingHead;
  c.robot_xz_m = {0, 0};
  c.robot_yaw_deg = 0;
  c.height_m = 1.0;
  c.axis_to_camera_m = {0, 0, 0.1};
  c.tilt_deg = {30};
  const Eigen::Isometry3d T = CameraPoseAt(c, 0.0);
  // The optical axis points forward (+Z) and 30 degrees down.
  const Eigen::Vector3d z = T.linear().col(2);
  EXPECT_NEAR(z.y(), -0.5, 1e-12);
  EXPECT_GT(z.z(), 0.8);
  // The camera centre moved on a circle of radius 0.1 about the axis.
  EXPECT_NEAR((T.translation() - Eigen::Vector3d(0, 1.0, 0)).norm(), 0.1, 1e-12);
  EXPECT_NEAR(T.translation().y(), 1.0 - 0.05, 1e-12);
}

TEST(SuiteTest, LoadsAndChecksScenarioFiles) {
  const testing::TempDir dir;
  std::ofstream(dir / "a.yaml") << "frames: 2\n";
  std::ofstream(dir / "suite.yaml") << "suite: s\nscenarios: [a.yaml]\n";
  std::ofstream(dir / "bad.yaml") << "suite: s\nscenarios: [a.yaml, missing.yaml]\n";
  Suite s;
  std::string error;
  EXPECT_TRUE(IsSuiteFile((dir / "suite.yaml").string()));
  EXPECT_FALSE(IsSuiteFile((dir / "a.yaml").string()));
  ASSERT_TRUE(LoadSuite((dir / "suite.yaml").string(), &s, &error)) << error;
  EXPECT_EQ(s.scenario_paths.size(), 1u);
  EXPECT_FALSE(LoadSuite((dir / "bad.yaml").string(), &s, &error));
  EXPECT_NE(error.find("missing.yaml"), std::string::npos);
  EXPECT_NE(error.find("bad.yaml:2"), std::string::npos) << error;
}

// Reproduced with fuzz/scenario_fuzz.cpp: std::filesystem threw out of the parser on a name the system
// cannot look up, and `posebench render` ended with an internal error (exit 3), not exit 2.
TEST(ScenarioTest, AFileNameTooLongToLookUpIsTheFilesError) {
  const std::string name = std::string(300, 'a') + ".bvh";
  const std::string e = ParseError("people:\n  - motion: [{bvh: " + name + "}]\n");
  EXPECT_NE(e.find("test.yaml:2: people[0].motion[0].bvh: file '"), std::string::npos) << e;
  EXPECT_NE(e.find(name), std::string::npos) << e;

  const testing::TempDir dir;
  std::ofstream(dir / "suite.yaml") << "suite: s\nscenarios: [" << std::string(300, 's') << ".yaml]\n";
  Suite suite;
  std::string error;
  EXPECT_FALSE(LoadSuite((dir / "suite.yaml").string(), &suite, &error));
  EXPECT_NE(error.find("suite.yaml:2: suite.scenarios[0]: file '"), std::string::npos) << error;
}

// Reproduced with fuzz/scenario_fuzz.cpp: an alias inside its own anchor made the duplicate-key check
// walk forever (`posebench render` hung); aliases of aliases ("billion laughs") take as long.
TEST(ScenarioTest, AliasesThatNeverEndOrExplodeAreAnError) {
  std::string laughs = "l0: &l0 [x, x, x, x, x, x, x, x, x, x]\n";
  for (int i = 1; i <= 6; ++i) {
    const std::string prev = "*l" + std::to_string(i - 1);
    laughs += "l" + std::to_string(i) + ": &l" + std::to_string(i) + " [" + prev;
    for (int k = 1; k < 10; ++k) laughs += ", " + prev;
    laughs += "]\n";
  }
  for (const std::string& yaml : {std::string("fps: &a [*a]\n"), std::string("room: &r {size_m: *r}\n"), laughs}) {
    const std::string e = ParseError(yaml);
    EXPECT_NE(e.find("test.yaml: more than 100000 nodes once aliases are expanded"), std::string::npos)
        << yaml << " -> " << e;
  }
  // Aliases as such are fine.
  Scenario s;
  std::string error;
  EXPECT_TRUE(ParseScenario("light: {ambient_rgb: &grey [0.3, 0.3, 0.3], directional_rgb: *grey}\n",
                            "test.yaml", &s, &error))
      << error;
}

// Found by fuzz/scenario_fuzz.cpp: on a stray ',' yaml-cpp 0.7's LoadAll reads empty documents
// forever (yaml-cpp issue #1040), and `posebench render` grew until it was killed.
TEST(ScenarioTest, AStrayCommaIsASyntaxErrorNotEndlessDocuments) {
  for (const std::string yaml : {",\n", ",fps: 15\n", "fps: 15\n---\n,\n"}) {
    const std::string e = ParseError(yaml);
    EXPECT_NE(e.find("test.yaml:"), std::string::npos) << yaml << " -> " << e;
    EXPECT_NE(e.find(": YAML syntax error: the parser cannot go on here"), std::string::npos) << yaml << " -> " << e;
  }
  const std::string e = ParseError("fps: 15\n---\nframes: 3\n");
  EXPECT_NE(e.find("test.yaml:3: a second YAML document"), std::string::npos) << e;
}

}  // namespace
}  // namespace posebench::sim

namespace posebench::sim {
namespace {

TEST(ScenarioTest, InEmptySceneAndLiftBottlePropsAreParsedAndChecked) {
  const std::string props =
      "props:\n"
      "  - {kind: table, position_m: [0, 0, 1]}\n"
      "  - {kind: bottle, position_m: [0, 0.75, 0.8], in_empty_scene: false}\n";
  Scenario s;
  std::string error;
  ASSERT_TRUE(ParseScenario("people:\n  - motion:\n      - {clip: lift_bottle, side: left, prop: 1, hold_s: 1}\n" + props,
                            "test.yaml", &s, &error))
      << error;
  EXPECT_TRUE(s.props[0].in_empty_scene);  // the default: nothing else changes
  EXPECT_FALSE(s.props[1].in_empty_scene);
  EXPECT_EQ(s.people[0].motion[0].prop, 1);
  EXPECT_EQ(s.people[0].motion[0].clip, "lift_bottle");

  const std::string bad_flag = ParseError("props:\n  - {kind: bottle, in_empty_scene: maybe}\n");
  EXPECT_NE(bad_flag.find("test.yaml:2"), std::string::npos) << bad_flag;
  EXPECT_NE(bad_flag.find("in_empty_scene"), std::string::npos) << bad_flag;
  const std::string missing = ParseError("people:\n  - motion:\n      - {clip: lift_bottle}\n" + props);
  EXPECT_NE(missing.find("test.yaml:3: people[0].motion[0]: clip lift_bottle needs 'prop: N'"), std::string::npos)
      << missing;
  const std::string range = ParseError("people:\n  - motion:\n      - {clip: lift_bottle, prop: 2}\n" + props);
  EXPECT_NE(range.find("people[0].motion[0].prop: 2 is not an index of props (the scenario has 2 props, 0 to 1)"),
            std::string::npos)
      << range;
  const std::string table = ParseError("people:\n  - motion:\n      - {clip: lift_bottle, prop: 0}\n" + props);
  EXPECT_NE(table.find("people[0].motion[0].prop: props[0] is a 'table'; lift_bottle lifts a bottle"),
            std::string::npos)
      << table;
  const std::string other = ParseError("people:\n  - motion:\n      - {clip: wave, prop: 1}\n" + props);
  EXPECT_NE(other.find("people[0].motion[0].prop: only clip lift_bottle takes a prop (this is 'wave')"),
            std::string::npos)
      << other;
  const std::string negative = ParseError("people:\n  - motion:\n      - {clip: lift_bottle, prop: -1}\n" + props);
  EXPECT_NE(negative.find("prop"), std::string::npos) << negative;
}

}  // namespace
}  // namespace posebench::sim
