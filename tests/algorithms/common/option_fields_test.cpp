#include "algorithms/common/option_fields.h"

#include <gtest/gtest.h>

#include <cstdlib>

#include "algorithms/common/estimator.h"

namespace posebench::common {
namespace {

struct Fixture {
  double width_m = 0.25;
  int iterations = 10;
  bool refine = true;
  std::string mode = "fast";
  std::vector<OptionField> Fields() {
    return {{"width_m", "m", "torso width", &width_m},
            {"iterations", "", "solver iterations", &iterations},
            {"refine", "", "refine the fit", &refine},
            {"mode", "", "fast or exact", &mode}};
  }
};

TEST(OptionFieldsTest, SetsEachKindByName) {
  Fixture f;
  std::string error;
  ASSERT_TRUE(SetOptionField(f.Fields(), "width_m", "0.3", &error)) << error;
  ASSERT_TRUE(SetOptionField(f.Fields(), "iterations", "25", &error)) << error;
  ASSERT_TRUE(SetOptionField(f.Fields(), "refine", "false", &error)) << error;
  ASSERT_TRUE(SetOptionField(f.Fields(), "mode", "exact", &error)) << error;
  EXPECT_EQ(f.width_m, 0.3);
  EXPECT_EQ(f.iterations, 25);
  EXPECT_FALSE(f.refine);
  EXPECT_EQ(f.mode, "exact");
  const auto values = OptionValuesOf(f);
  ASSERT_EQ(values.size(), 4u);
  EXPECT_EQ(values[0], std::make_pair(std::string("width_m"), std::string("0.3")));
  EXPECT_EQ(values[2].second, "false");
}

TEST(OptionFieldsTest, BadValuesAndNamesAreNamed) {
  Fixture f;
  std::string error;
  EXPECT_FALSE(SetOptionField(f.Fields(), "width_m", "0.3m", &error));
  EXPECT_NE(error.find("width_m"), std::string::npos);
  EXPECT_NE(error.find("expected a number"), std::string::npos);
  EXPECT_FALSE(SetOptionField(f.Fields(), "width_m", "", &error));
  EXPECT_FALSE(SetOptionField(f.Fields(), "width_m", "nan", &error));
  EXPECT_FALSE(SetOptionField(f.Fields(), "iterations", "2.5", &error));
  EXPECT_FALSE(SetOptionField(f.Fields(), "refine", "yes", &error));
  EXPECT_FALSE(SetOptionField(f.Fields(), "depth", "1", &error));
  EXPECT_NE(error.find("unknown option 'depth'"), std::string::npos);
  EXPECT_NE(error.find("width_m, iterations, refine, mode"), std::string::npos) << error;
  EXPECT_EQ(f.width_m, 0.25);  // unchanged by failed sets
}

TEST(OptionFieldsTest, FormatDoubleIsShortestExact) {
  for (double v : {0.1, 0.25, 1.0 / 3.0, 1e-7, 123456.789, -2.5}) {
    const std::string s = FormatDouble(v);
    EXPECT_EQ(std::strtod(s.c_str(), nullptr), v) << s;
  }
  EXPECT_EQ(FormatDouble(0.1), "0.1");
  EXPECT_EQ(FormatDouble(2.0), "2");
}

TEST(EstimatorInterfaceTest, MissingInputsSaysWhat) {
  Observation o;
  o.cameras.resize(1);
  o.cameras[0].bgr = cv::Mat(4, 4, CV_8UC3);
  EXPECT_EQ(MissingInputs(static_cast<Inputs>(Input::kRgb), o), "");
  EXPECT_EQ(MissingInputs(Input::kRgb | Input::kDepth, o), "needs a depth image");
  o.cameras[0].depth_m = cv::Mat(4, 4, CV_32F);
  EXPECT_EQ(MissingInputs(Input::kRgb | Input::kDepth, o), "");
  EXPECT_EQ(MissingInputs(static_cast<Inputs>(Input::kMultiView), o), "needs two or more cameras");
  EXPECT_EQ(MissingInputs(static_cast<Inputs>(Input::kFisheye), o), "needs a fish-eye camera");
  for (Output out : kAllOutputs) EXPECT_EQ(OutputFromName(OutputName(out)), out);
  EXPECT_EQ(OutputFromName("nothing"), std::nullopt);
}

}  // namespace
}  // namespace posebench::common
