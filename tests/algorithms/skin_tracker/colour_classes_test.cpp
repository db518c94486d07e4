#include "algorithms/skin_tracker/colour_classes.h"

#include <cmath>

#include <gtest/gtest.h>

namespace posebench::skin_tracker {
namespace {

// sRGB 0..1 <-> linear, as the renderer shades (lit in linear light, encoded back to sRGB).
double ToLinear(double c) { return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4); }
double ToSrgb(double c) {
  c = std::clamp(c, 0.0, 1.0);
  return c <= 0.0031308 ? 12.92 * c : 1.055 * std::pow(c, 1.0 / 2.4) - 0.055;
}
// A surface of sRGB colour rgb lit by `light` (linear, per channel R G B) as 8-bit B G R.
cv::Vec3b Lit(const std::array<double, 3>& rgb, const std::array<double, 3>& light) {
  cv::Vec3b out;
  for (int c = 0; c < 3; ++c) {
    out[2 - c] = static_cast<std::uint8_t>(std::lround(255.0 * ToSrgb(ToLinear(rgb[static_cast<std::size_t>(c)]) * light[static_cast<std::size_t>(c)])));
  }
  return out;
}

// Three classes (two objects and "other") on three rg cells: hand-made likelihoods and priors.
constexpr int kCellA = 100, kCellB = 200, kCellC = 300;
ColourClassTable HandMade() {
  ColourClassTable t;
  t.space = ObjectColourSpace::kChromaBrightness;
  t.min_sum = 45;
  t.names = {"green", "blue", "other"};
  t.priors = {0.1, 0.2, 0.7};
  t.likelihood.assign(3, std::vector<float>(kNumColourBins, 0.0f));
  // Cell A: mostly green; B: blue and green compete; C: only "other".
  t.likelihood[0][kCellA] = 0.5f;
  t.likelihood[2][kCellA] = 0.01f;
  t.likelihood[0][kCellB] = 0.2f;
  t.likelihood[1][kCellB] = 0.3f;
  t.likelihood[2][kCellB] = 0.05f;
  t.likelihood[2][kCellC] = 0.4f;
  return t;
}

TEST(ColourClassesTest, PosteriorIsBayesRuleOfEquationsOneAndTwo) {
  const ColourClassTable t = HandMade();
  ASSERT_TRUE(t.IsValid(nullptr));
  const ColourClassModel model({}, t);
  ASSERT_EQ(model.NumObjectClasses(), 2);
  EXPECT_EQ(model.ClassName(0), "green");
  EXPECT_EQ(model.ClassName(2), "other");
  for (int cell : {kCellA, kCellB, kCellC}) {
    // By hand: P(x) = sum_j P(x | c_j) P(c_j), P(c_k | x) = P(x | c_k) P(c_k) / P(x).
    double evidence = 0.0;
    for (int j = 0; j < 3; ++j) evidence += t.likelihood[j][cell] * t.priors[j];
    double sum = 0.0;
    for (int j = 0; j < 3; ++j) {
      const double expected = t.likelihood[j][cell] * t.priors[j] / evidence;
      EXPECT_NEAR(model.Posterior(j, cell), expected, 1e-9) << "class " << j << " cell " << cell;
      sum += model.Posterior(j, cell);
    }
    EXPECT_NEAR(sum, 1.0, 1e-9);
  }
  // Cell B by the numbers: 0.02, 0.06, 0.035 of 0.115.
  EXPECT_NEAR(model.Posterior(1, kCellB), 0.06 / 0.115, 1e-6);  // likelihoods are floats
  // No likelihood anywhere, or no colour: no class.
  for (int j = 0; j < 3; ++j) {
    EXPECT_EQ(model.Posterior(j, 5), 0.0);
    EXPECT_EQ(model.Posterior(j, -1), 0.0);
  }
  EXPECT_EQ(model.AssignedObject(kCellA), 0);
  EXPECT_EQ(model.AssignedObject(kCellB), 1);  // the more probable of the two claims
  EXPECT_EQ(model.AssignedObject(kCellC), -1);
  EXPECT_EQ(model.AssignedObject(-1), -1);

  // object_prior_scale scales the object priors, then renormalises: 0.2, 0.4, 0.7 of 1.3.
  ColourClassOptions twice;
  twice.object_prior_scale = 2.0;
  const ColourClassModel scaled(twice, t);
  EXPECT_NEAR(scaled.Prior(1), 0.4 / 1.3, 1e-12);
  EXPECT_NEAR(scaled.Posterior(1, kCellB), 0.3 * 0.4 / (0.2 * 0.2 + 0.3 * 0.4 + 0.05 * 0.7), 1e-6);
}

TEST(ColourClassesTest, OtherCompetesUnlessSwitchedOff) {
  ColourClassTable t = HandMade();
  // Cell C now has a little green too, but "other" is far more probable.
  t.likelihood[0][kCellC] = 0.01f;
  const ColourClassModel competing({}, t);
  EXPECT_GT(competing.Posterior(2, kCellC), competing.Posterior(0, kCellC));
  EXPECT_EQ(competing.AssignedObject(kCellC), -1);
  ColourClassOptions options;
  options.other_competes = false;
  const ColourClassModel any(options, t);
  EXPECT_EQ(any.AssignedObject(kCellC), 0);
}

// A 1-row image of the given cells' colours: a colour in each cell found by search.
cv::Vec3b ColourOfCell(int cell) {
  for (int b = 0; b < 256; ++b) {
    for (int g = 0; g < 256; ++g) {
      for (int r = 0; r < 256; r += 1) {
        if (ColourBin(b, g, r, 45) == cell) return cv::Vec3b(static_cast<std::uint8_t>(b), static_cast<std::uint8_t>(g), static_cast<std::uint8_t>(r));
      }
    }
  }
  ADD_FAILURE() << "no colour in cell " << cell;
  return {};
}

TEST(ColourClassesTest, EachPixelGoesToItsMostProbableClassOnlyInTheForeground) {
  const ColourClassModel model({}, HandMade());
  const cv::Vec3b a = ColourOfCell(kCellA), b = ColourOfCell(kCellB), c = ColourOfCell(kCellC);
  // Pixels: A, B, C, black (no colour), and A again outside the foreground.
  cv::Mat bgr(1, 5, CV_8UC3);
  bgr.at<cv::Vec3b>(0, 0) = a;
  bgr.at<cv::Vec3b>(0, 1) = b;
  bgr.at<cv::Vec3b>(0, 2) = c;
  bgr.at<cv::Vec3b>(0, 3) = cv::Vec3b(0, 0, 0);
  bgr.at<cv::Vec3b>(0, 4) = a;
  cv::Mat fg(1, 5, CV_8U, cv::Scalar(255));
  fg.at<std::uint8_t>(0, 4) = 0;
  ClassPosteriorImages out;
  model.ClassPosteriors(bgr, fg, &out);
  ASSERT_EQ(out.posterior.size(), 2u);
  ASSERT_EQ(out.posterior[0].type(), CV_32F);
  const auto p = [&](int k, int x) { return out.posterior[static_cast<std::size_t>(k)].at<float>(0, x); };
  const auto label = [&](int x) { return out.labels.at<std::uint8_t>(0, x); };
  EXPECT_FLOAT_EQ(p(0, 0), static_cast<float>(model.Posterior(0, kCellA)));
  EXPECT_EQ(p(1, 0), 0.0f);
  EXPECT_EQ(label(0), kLabelFirstObject + 0);
  // Both objects claim B: blue is more probable and takes it; green's image is 0 there.
  EXPECT_FLOAT_EQ(p(1, 1), static_cast<float>(model.Posterior(1, kCellB)));
  EXPECT_EQ(p(0, 1), 0.0f);
  EXPECT_EQ(label(1), kLabelFirstObject + 1);
  for (int x : {2, 3, 4}) {
    EXPECT_EQ(p(0, x), 0.0f);
    EXPECT_EQ(p(1, x), 0.0f);
  }
  EXPECT_EQ(label(2), kLabelOther);
  EXPECT_EQ(label(3), kLabelOther);
  EXPECT_EQ(label(4), kLabelBackground);
  EXPECT_EQ(out.pixels, (std::vector<int>{1, 1}));
}

TEST(ColourClassesTest, SkinCompetesAndLosesOnlyToAMoreProbableObject) {
  const ColourClassModel model({}, HandMade());
  const double pa = model.Posterior(0, kCellA);  // about 0.88
  const cv::Vec3b a = ColourOfCell(kCellA), c = ColourOfCell(kCellC);
  // Pixels of cell A with skin below, equal to and above green's posterior; cell C with skin;
  // cell A with no skin at all.
  cv::Mat bgr(1, 5, CV_8UC3, cv::Scalar(a[0], a[1], a[2]));
  bgr.at<cv::Vec3b>(0, 3) = c;
  const cv::Mat fg(1, 5, CV_8U, cv::Scalar(255));
  cv::Mat skin(1, 5, CV_32F);
  skin.at<float>(0, 0) = static_cast<float>(pa) - 0.1f;
  skin.at<float>(0, 1) = model.BestObjectPosterior(kCellA);
  skin.at<float>(0, 2) = 0.99f;
  skin.at<float>(0, 3) = 0.6f;
  skin.at<float>(0, 4) = 0.0f;
  ClassPosteriorImages out;
  model.ClassPosteriors(bgr, fg, &out, skin);
  const auto label = [&](int x) { return out.labels.at<std::uint8_t>(0, x); };
  EXPECT_EQ(label(0), kLabelFirstObject + 0);
  EXPECT_GT(out.posterior[0].at<float>(0, 0), 0.0f);
  EXPECT_EQ(label(1), kLabelSkin);  // a tie goes to skin
  EXPECT_EQ(label(2), kLabelSkin);
  EXPECT_EQ(label(3), kLabelSkin);
  EXPECT_EQ(label(4), kLabelFirstObject + 0);
  for (int x : {1, 2, 3}) EXPECT_EQ(out.posterior[0].at<float>(0, x), 0.0f);
  EXPECT_EQ(out.pixels[0], 2);

  // The skin image's share: the pixels an object took lose their skin probability.
  cv::Mat cleared = skin.clone();
  ClearObjectPixels(out.labels, &cleared);
  EXPECT_EQ(cleared.at<float>(0, 0), 0.0f);
  EXPECT_EQ(cleared.at<float>(0, 2), 0.99f);
  EXPECT_EQ(cleared.at<float>(0, 3), 0.6f);

  // SkinTracker's 8-bit probability (P * 255) competes the same way.
  cv::Mat skin8;
  skin.convertTo(skin8, CV_8U, 255.0);
  ClassPosteriorImages out8;
  model.ClassPosteriors(bgr, fg, &out8, skin8);
  EXPECT_EQ(out8.labels.at<std::uint8_t>(0, 0), kLabelFirstObject + 0);
  EXPECT_EQ(out8.labels.at<std::uint8_t>(0, 2), kLabelSkin);
  ClearObjectPixels(out8.labels, &skin8);
  EXPECT_EQ(skin8.at<std::uint8_t>(0, 0), 0);
  EXPECT_EQ(skin8.at<std::uint8_t>(0, 2), 252);
}

TEST(ColourClassesTest, TrainedTableNamesTheBarStock) {
  const ColourClassTable& t = TrainedObjectColours();
  std::string error;
  ASSERT_TRUE(t.IsValid(&error)) << error;
  const std::vector<ObjectColourFamily>& stock = BarStock();
  ASSERT_EQ(t.NumObjectClasses(), static_cast<int>(stock.size()));
  for (std::size_t k = 0; k < stock.size(); ++k) EXPECT_EQ(t.names[k], stock[k].name);
  EXPECT_EQ(t.names.back(), "other");
  // Bottles are a small share of the foreground; people and the rest the most of it.
  for (int k = 0; k < t.NumObjectClasses(); ++k) EXPECT_LT(t.priors[static_cast<std::size_t>(k)], 0.2);
}

TEST(ColourClassesTest, EachFamilyIsItsOwnUnderBrighterAndDimmerLightOfAnyWhite) {
  const ColourClassModel model;
  ColourClassOptions objects_only;
  objects_only.other_competes = false;
  const ColourClassModel families(objects_only);
  const std::vector<ObjectColourFamily>& stock = BarStock();
  for (std::size_t k = 0; k < stock.size(); ++k) {
    // From a shadowed side in a dim bar to a lit front under a bright one; cool to warm white.
    for (double level : {0.35, 0.5, 0.7, 1.0, 1.3}) {
      for (double warmth : {-0.1, 0.0, 0.1}) {
        const std::array<double, 3> light = {level * (1.0 + warmth), level, level * (1.0 - warmth)};
        // The nominal colour and a paler and a deeper bottle of the family.
        for (double shade : {0.85, 1.0, 1.15}) {
          std::array<double, 3> rgb = stock[k].nominal_rgb;
          for (double& c : rgb) c = std::min(1.0, c * shade);
          const cv::Vec3b px = Lit(rgb, light);
          const int cell = model.Cell(px[0], px[1], px[2]);
          const std::string what = std::string(stock[k].name) + " level " + std::to_string(level) + " warmth " +
                                   std::to_string(warmth) + " shade " + std::to_string(shade);
          // No family is ever mistaken for another.
          EXPECT_EQ(families.AssignedObject(cell), static_cast<int>(k)) << what;
          // Amber glass lit brightly by a cool white is the colour of brown hair, wood and tanned
          // skin too: "other" wins there narrowly (the tool's held-out check: amber 66 % right in
          // bright scenes); amber stays far from negligible.
          if (k == 1 && level >= 1.0 && warmth < 0.0) {
            EXPECT_GT(model.Posterior(1, cell), 0.3) << what;
            continue;
          }
          EXPECT_EQ(model.AssignedObject(cell), static_cast<int>(k)) << what << " bgr " << px;
        }
      }
    }
  }
}

TEST(ColourClassesTest, SkinAndNeutralColoursAreNoBottle) {
  const ColourClassModel model;
  // The built-in skin tones from pale to dark under dim to bright light (skin_colour_test's
  // lit cheeks and more), and greys from black to white.
  const std::array<std::array<double, 3>, 4> skins = {{{0.87, 0.72, 0.62}, {0.78, 0.60, 0.48}, {0.60, 0.42, 0.30}, {0.36, 0.24, 0.17}}};
  for (const auto& skin : skins) {
    for (double level : {0.4, 0.7, 1.0, 1.3}) {
      for (double warmth : {-0.1, 0.0, 0.1}) {
        const cv::Vec3b px = Lit(skin, {level * (1.0 + warmth), level, level * (1.0 - warmth)});
        EXPECT_EQ(model.AssignedObject(model.Cell(px[0], px[1], px[2])), -1) << "skin " << px;
      }
    }
  }
  for (int v = 0; v <= 255; v += 15) {
    for (int tint : {-6, 0, 6}) {
      const int b = std::clamp(v - tint, 0, 255), r = std::clamp(v + tint, 0, 255);
      EXPECT_EQ(model.AssignedObject(model.Cell(b, v, r)), -1) << "grey " << v << " tint " << tint;
    }
  }
}

TEST(ColourClassesTest, HueSaturationValueCells) {
  EXPECT_EQ(HsvCell(0, 0, 0, 45), -1);
  // Pure red, green, blue at full value: hue 0, 1/3, 2/3 of the circle, full saturation.
  const auto hue = [](int cell) { return (cell / kSaturationBins) % kHueBins; };
  const auto sat = [](int cell) { return cell % kSaturationBins; };
  EXPECT_EQ(hue(HsvCell(0, 0, 255, 45)), 0);
  EXPECT_EQ(hue(HsvCell(0, 255, 0, 45)), kHueBins / 3);
  EXPECT_EQ(hue(HsvCell(255, 0, 0, 45)), 2 * kHueBins / 3);
  EXPECT_EQ(sat(HsvCell(0, 0, 255, 45)), kSaturationBins - 1);
  EXPECT_EQ(sat(HsvCell(128, 128, 128, 45)), 0);
  // A little below red's hue wraps to the circle's end.
  EXPECT_EQ(hue(HsvCell(20, 0, 255, 45)), kHueBins - 1);
  for (int b = 0; b < 256; b += 17) {
    for (int g = 0; g < 256; g += 17) {
      for (int r = 0; r < 256; r += 17) {
        const int cell = HsvCell(b, g, r, 1);
        if (b + g + r == 0) continue;
        EXPECT_GE(cell, 0);
        EXPECT_LT(cell, kNumHsvCells);
      }
    }
  }
}

TEST(ColourClassesTest, InvalidOptionsAndTablesSayWhy) {
  std::string error;
  ColourClassOptions options;
  EXPECT_TRUE(options.IsValid(&error));
  options.object_prior_scale = 0.0;
  EXPECT_FALSE(options.IsValid(&error));
  EXPECT_NE(error.find("object_prior_scale"), std::string::npos);
  options.object_prior_scale = std::nan("");
  EXPECT_FALSE(options.IsValid(&error));

  ColourClassTable t = HandMade();
  t.priors = {0.1, 0.2, 0.6};
  EXPECT_FALSE(t.IsValid(&error));
  EXPECT_NE(error.find("sum to 1"), std::string::npos);
  t = HandMade();
  t.likelihood[1].resize(10);
  EXPECT_FALSE(t.IsValid(&error));
  EXPECT_NE(error.find("NumColourCells"), std::string::npos);
  t = HandMade();
  t.names = {"other"};
  t.priors = {1.0};
  t.likelihood.resize(1);
  EXPECT_FALSE(t.IsValid(&error));
  EXPECT_NE(error.find("object class"), std::string::npos);
}

}  // namespace
}  // namespace posebench::skin_tracker
