// The camera key background_frames (sim/scenario/scenario.h: CameraSpec::background_frames).
#include <gtest/gtest.h>

#include <string>

#include "sim/scenario/scenario.h"

namespace posebench::sim {
namespace {

std::string Camera(const std::string& extra) {
  return "cameras:\n  - name: cam\n    position_m: [0, 1.2, 3]\n" + extra;
}

std::string ParseErrorOf(const std::string& yaml) {
  Scenario s;
  std::string error;
  EXPECT_FALSE(ParseScenario(yaml, "test.yaml", &s, &error)) << yaml;
  return error;
}

TEST(BackgroundFramesTest, DefaultsToNoneAndReadsACount) {
  Scenario s;
  std::string error;
  ASSERT_TRUE(ParseScenario(Camera(""), "test.yaml", &s, &error)) << error;
  EXPECT_EQ(s.cameras[0].background_frames, 0);
  ASSERT_TRUE(ParseScenario(Camera("    background_frames: 30\n"), "test.yaml", &s, &error)) << error;
  EXPECT_EQ(s.cameras[0].background_frames, 30);
  ASSERT_TRUE(ParseScenario(Camera("    background_frames: 0\n"), "test.yaml", &s, &error)) << error;
  EXPECT_EQ(s.cameras[0].background_frames, 0);
  ASSERT_TRUE(ParseScenario(Camera("    background_frames: 600\n"), "test.yaml", &s, &error)) << error;
  EXPECT_EQ(s.cameras[0].background_frames, kMaxBackgroundFrames);
  // The default camera (no cameras: key) has none either.
  ASSERT_TRUE(ParseScenario("frames: 2\n", "test.yaml", &s, &error)) << error;
  EXPECT_EQ(s.cameras[0].background_frames, 0);
}

TEST(BackgroundFramesTest, BadCountsNameFileLineAndKey) {
  for (const char* bad : {"-1", "601", "2.5", "thirty", "[3]"}) {
    const std::string e = ParseErrorOf(Camera(std::string("    background_frames: ") + bad + "\n"));
    EXPECT_NE(e.find("test.yaml:4"), std::string::npos) << bad << ": " << e;
    EXPECT_NE(e.find("cameras[0].background_frames"), std::string::npos) << bad << ": " << e;
  }
  EXPECT_NE(ParseErrorOf(Camera("    background_frames: 601\n")).find("[0, 600], got 601"), std::string::npos);
  EXPECT_NE(ParseErrorOf(Camera("    background_frames: thirty\n")).find("expected an integer"),
            std::string::npos);
  // It belongs to a camera: at the top level it is an unknown key.
  EXPECT_NE(ParseErrorOf("background_frames: 3\n").find("background_frames"), std::string::npos);
}

}  // namespace
}  // namespace posebench::sim
