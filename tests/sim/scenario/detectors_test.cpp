// The camera key detectors (sim/scenario/scenario.h: CameraSpec::detectors).
#include <gtest/gtest.h>

#include <fstream>
#include <iomanip>
#include <sstream>
#include <string>

#include "algorithms/common/option_fields.h"
#include "sim/scenario/scenario.h"

namespace posebench::sim {
namespace {

// Line 4 holds `detectors:` (line 1 is empty, as in the scenario files' own layout).
std::string Camera(const std::string& detectors, const std::string& before = "") {
  return "\ncameras:\n  - name: cam\n" + before + "    detectors: " + detectors + "\n";
}

std::string ParseErrorOf(const std::string& yaml) {
  Scenario s;
  std::string error;
  EXPECT_FALSE(ParseScenario(yaml, "test.yaml", &s, &error)) << yaml;
  return error;
}

void ExpectHas(const std::string& text, const std::string& part) {
  EXPECT_NE(text.find(part), std::string::npos) << "'" << part << "' not in: " << text;
}

TEST(DetectorsTest, NoneByDefault) {
  Scenario s;
  std::string error;
  ASSERT_TRUE(ParseScenario("frames: 2\n", "test.yaml", &s, &error)) << error;
  EXPECT_FALSE(s.cameras[0].detectors.Any());
  EXPECT_TRUE(s.cameras[0].detectors.Names().empty());
  ASSERT_TRUE(ParseScenario(Camera("[]"), "test.yaml", &s, &error)) << error;
  EXPECT_FALSE(s.cameras[0].detectors.Any());
}

TEST(DetectorsTest, NamesAndOptionsByName) {
  Scenario s;
  std::string error;
  ASSERT_TRUE(ParseScenario(Camera("[kinect_skeleton, openpose_body25]"), "test.yaml", &s, &error)) << error;
  const DetectorsSpec& d = s.cameras[0].detectors;
  ASSERT_TRUE(d.kinect_skeleton && d.openpose_body25);
  // Defaults are the Options' own.
  EXPECT_EQ(d.kinect_skeleton->acquisition_s, KinectSkeletonOptions{}.acquisition_s);
  EXPECT_EQ(d.openpose_body25->min_person_size_px, OpenPoseBody25Options{}.min_person_size_px);
  EXPECT_EQ(d.Names(), (std::vector<std::string>{"kinect_skeleton", "openpose_body25"}));

  ASSERT_TRUE(ParseScenario(Camera("[{name: openpose_body25, min_person_size_px: 30, min_keypoints: 5}, "
                                   "{name: kinect_skeleton, acquisition_s: 0.5, lag_frames: 0}]"),
                            "test.yaml", &s, &error))
      << error;
  const DetectorsSpec& o = s.cameras[0].detectors;
  ASSERT_TRUE(o.kinect_skeleton && o.openpose_body25);
  EXPECT_EQ(o.kinect_skeleton->acquisition_s, 0.5);
  EXPECT_EQ(o.kinect_skeleton->lag_frames, 0);
  EXPECT_EQ(o.kinect_skeleton->max_range_m, KinectSkeletonOptions{}.max_range_m);
  EXPECT_EQ(o.openpose_body25->min_person_size_px, 30.0);
  EXPECT_EQ(o.openpose_body25->min_keypoints, 5);
  // Names() keeps its fixed order, whatever the file's.
  EXPECT_EQ(o.Names(), DetectorNames());

  // A fish-eye (colour only) may have OpenPose.
  ASSERT_TRUE(ParseScenario(Camera("[openpose_body25]", "    model: fisheye\n    width_px: 320\n    height_px: 320\n"),
                            "test.yaml", &s, &error))
      << error;
  EXPECT_TRUE(s.cameras[0].detectors.openpose_body25);
}

TEST(DetectorsTest, ErrorsNameFileLineKeyAndChoices) {
  {
    const std::string e = ParseErrorOf(Camera("[kinect_skeletn]"));
    ExpectHas(e, "test.yaml:4");
    ExpectHas(e, "cameras[0].detectors[0]");
    ExpectHas(e, "unknown detector 'kinect_skeletn'");
    ExpectHas(e, "nearest: kinect_skeleton");
    ExpectHas(e, "expected one of: kinect_skeleton, openpose_body25");
  }
  {
    const std::string e = ParseErrorOf(Camera("[{name: kinect_skeleton, aquisition_s: 0.5}]"));
    ExpectHas(e, "test.yaml:4");
    ExpectHas(e, "cameras[0].detectors[0]");
    ExpectHas(e, "unknown option 'aquisition_s'");
    ExpectHas(e, "nearest: acquisition_s");
    ExpectHas(e, "lost_after_s");  // the whole list
  }
  {
    const std::string e = ParseErrorOf(Camera("[{name: openpose_body25, min_keypoints: many}]"));
    ExpectHas(e, "test.yaml:4");
    ExpectHas(e, "cameras[0].detectors[0].min_keypoints: expected an integer, got 'many'");
  }
  {
    const std::string e = ParseErrorOf(Camera("[{name: kinect_skeleton, acquisition_s: [1]}]"));
    ExpectHas(e, "cameras[0].detectors[0].acquisition_s: expected a single value");
  }
  {
    // IsValid's message, at the detector's line.
    const std::string e = ParseErrorOf(Camera("\n      - {name: kinect_skeleton, min_range_m: 5}"));
    ExpectHas(e, "test.yaml:5");
    ExpectHas(e, "cameras[0].detectors[0]: invalid options: need 0 <= min_range_m < max_range_m");
  }
  {
    const std::string e = ParseErrorOf(Camera("[openpose_body25, openpose_body25]"));
    ExpectHas(e, "cameras[0].detectors[1]: openpose_body25 is listed twice");
  }
  {
    const std::string e = ParseErrorOf(Camera("[{min_keypoints: 3}]"));
    ExpectHas(e, "cameras[0].detectors[0]: missing key 'name'");
  }
  {
    const std::string e = ParseErrorOf(Camera("kinect_skeleton"));
    ExpectHas(e, "test.yaml:4");
    ExpectHas(e, "cameras[0].detectors: expected a list of detectors");
  }
  {
    // NiTE needs depth.
    const std::string e = ParseErrorOf(Camera("[kinect_skeleton]", "    sensor: {depth: false}\n"));
    ExpectHas(e, "test.yaml:5");
    ExpectHas(e, "kinect_skeleton needs a depth camera");
  }
  // It belongs to a camera: at the top level it is an unknown key.
  ExpectHas(ParseErrorOf("detectors: [kinect_skeleton]\n"), "unknown key 'detectors'");
}

// scenarios/README.md's option tables are the Options' Fields(): every option, its default,
// unit and meaning, one row each.
template <typename Options>
std::string OptionRows() {
  Options options;
  std::string rows;
  for (const common::OptionField& f : options.Fields()) {
    // Numbers as a person writes them (80, not OptionFieldValue's exact 8e+01), and exact.
    std::string value = common::OptionFieldValue(f);
    if (const auto* d = std::get_if<double*>(&f.value)) {
      std::ostringstream text;
      text << std::setprecision(15) << **d;
      EXPECT_EQ(std::stod(text.str()), **d) << f.name;
      value = text.str();
    }
    std::string doc;  // a table cell: '|' escaped
    for (char c : f.doc) doc += c == '|' ? std::string("\\|") : std::string(1, c);
    rows += "| `" + f.name + "` | " + value + " | " + f.unit + " | " + doc + " |\n";
  }
  return rows;
}

TEST(DetectorsTest, ScenarioReadmeListsEveryOptionWithItsDefault) {
  std::ifstream in(std::string(POSEBENCH_SOURCE_DIR) + "/scenarios/README.md");
  ASSERT_TRUE(in);
  std::stringstream text;
  text << in.rdbuf();
  for (const std::string& rows : {OptionRows<KinectSkeletonOptions>(), OptionRows<OpenPoseBody25Options>()}) {
    EXPECT_NE(text.str().find(rows), std::string::npos) << "scenarios/README.md should hold these rows:\n" << rows;
  }
}

}  // namespace
}  // namespace posebench::sim
