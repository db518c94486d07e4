#include "sim/sensors/rgb_noise.h"

#include <cmath>
#include <cstring>

#include <gtest/gtest.h>

namespace posebench::sim {
namespace {

bool Identical(const cv::Mat& a, const cv::Mat& b) {
  return a.size() == b.size() && a.type() == b.type() &&
         std::memcmp(a.data, b.data, a.total() * a.elemSize()) == 0;
}

TEST(RgbNoise, MeanPreservedAndSigmaAsModelled) {
  RgbNoiseOptions o;
  for (int level : {40, 128, 200}) {
    cv::Mat img(480, 640, CV_8UC3, cv::Scalar(level, level, level));
    common::Random rng = common::Random::Stream(3, "rgb_noise");
    ApplyRgbNoise(o, &rng, &img);
    cv::Scalar mean, stddev;
    cv::meanStdDev(img.reshape(1), mean, stddev);
    EXPECT_NEAR(mean[0], level, 0.1) << level;
    const double expected = std::sqrt(RgbNoiseSigma(o, level) * RgbNoiseSigma(o, level) + 1.0 / 12.0);
    EXPECT_NEAR(stddev[0], expected, 0.1 * expected) << level;
  }
}

TEST(RgbNoise, ExposureGainBrightensInLinearLight) {
  RgbNoiseOptions o;
  o.read_noise_sigma = 0;
  o.shot_noise_scale = 0;
  o.exposure_gain = 2.0;
  cv::Mat img(4, 4, CV_8UC3, cv::Scalar(100, 100, 100));
  common::Random rng(1);
  ApplyRgbNoise(o, &rng, &img);
  // sRGB 100 is linear 0.1274; doubled, 0.2549 is sRGB 138.2.
  EXPECT_EQ(img.at<cv::Vec3b>(0, 0)[0], 138);
  cv::Mat bright(4, 4, CV_8UC3, cv::Scalar(250, 250, 250));
  ApplyRgbNoise(o, &rng, &bright);
  EXPECT_EQ(bright.at<cv::Vec3b>(2, 2)[1], 255);  // clipped, as a saturated sensor
}

TEST(RgbNoise, DeterministicAndDisabledIsIdentity) {
  cv::Mat input(480, 640, CV_8UC3);
  cv::randu(input, 0, 256);  // cv's own generator with its fixed default seed: test data only
  RgbNoiseOptions o;
  cv::Mat a = input.clone(), b = input.clone(), c = input.clone();
  common::Random ra(11), rb(11), rc(12);
  ApplyRgbNoise(o, &ra, &a);
  ApplyRgbNoise(o, &rb, &b);
  ApplyRgbNoise(o, &rc, &c);
  EXPECT_TRUE(Identical(a, b));
  EXPECT_FALSE(Identical(a, c));
  EXPECT_FALSE(Identical(a, input));
  o.enabled = false;
  cv::Mat d = input.clone();
  ApplyRgbNoise(o, &ra, &d);
  EXPECT_TRUE(Identical(d, input));
  o = {};
  o.exposure_gain = 0;
  std::string err;
  EXPECT_FALSE(o.IsValid(&err));
  EXPECT_NE(err.find("exposure_gain"), std::string::npos) << err;
}

}  // namespace
}  // namespace posebench::sim
