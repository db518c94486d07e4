#include "algorithms/skin_tracker/skin_colour.h"

#include <gtest/gtest.h>

namespace posebench::skin_tracker {
namespace {

// sRGB 8-bit (B, G, R) of the built-in skin tones (Fitzpatrick II and V) under the default
// light as the renderer shows them on a lit cheek, and of clothes that are not skin-like.
constexpr int kPaleSkin[3] = {137, 163, 206};
constexpr int kDarkSkin[3] = {44, 62, 98};
constexpr int kBlueShirt[3] = {140, 60, 38};
constexpr int kGreenShirt[3] = {60, 150, 50};
constexpr int kGrey[3] = {120, 120, 120};

int Bin(const int bgr[3]) { return ColourBin(bgr[0], bgr[1], bgr[2], TrainedMinSum()); }

TEST(SkinColourTest, ColourBinsSeparateChromaticityAndBrightness) {
  EXPECT_EQ(ColourBin(0, 0, 0, 45), -1);     // black has no chromaticity
  EXPECT_EQ(ColourBin(10, 10, 20, 45), -1);  // below the brightness floor
  // The same chromaticity at a different brightness level is another cell...
  EXPECT_NE(ColourBin(50, 50, 100, 45), ColourBin(100, 100, 200, 45));
  // ...and at the same level the same cell.
  EXPECT_EQ(ColourBin(100, 100, 200, 45), ColourBin(101, 101, 202, 45));
  for (int b : {0, 255}) {
    for (int g : {0, 255}) {
      for (int r : {0, 255}) {
        const int bin = ColourBin(b, g, r, 1);
        if (b + g + r == 0) continue;
        EXPECT_GE(bin, 0);
        EXPECT_LT(bin, kNumColourBins);
      }
    }
  }
}

TEST(SkinColourTest, TrainedPriorFavoursSkinOverClothes) {
  const ColourTable& prior = TrainedSkinPrior();
  // Thresholds of the detection (blob_tracker.h): skin seeds at 0.5, clothes below 0.15.
  EXPECT_GT(prior[static_cast<std::size_t>(Bin(kPaleSkin))], 0.5);
  EXPECT_GT(prior[static_cast<std::size_t>(Bin(kDarkSkin))], 0.3);
  EXPECT_LT(prior[static_cast<std::size_t>(Bin(kBlueShirt))], 0.15);
  EXPECT_LT(prior[static_cast<std::size_t>(Bin(kGreenShirt))], 0.15);
  EXPECT_LT(prior[static_cast<std::size_t>(Bin(kGrey))], 0.15);
  for (float p : prior) {
    EXPECT_GE(p, 0.0f);
    EXPECT_LE(p, 1.0f);
  }
}

// A prior of 0.4 everywhere: eq. 3 with gamma = 0.5 then gives 0.2 + 0.5 P_h.
ColourTable Flat(float p) {
  ColourTable t;
  t.fill(p);
  return t;
}

TEST(SkinColourTest, AdaptationMixesThePriorWithTheFaceShareOfRecentForeground) {
  SkinColourOptions options;
  options.online_decay = 0.5;
  SkinColourModel model(options, Flat(0.4f));
  EXPECT_FLOAT_EQ(model.Probability(7), 0.4f);
  EXPECT_FALSE(model.Adapted());
  ColourTable foreground{}, face{};
  foreground[7] = 1000.0f;  // a face colour: 800 of its 1000 foreground pixels are the face
  face[7] = 800.0f;
  foreground[9] = 1000.0f;  // a shirt colour: foreground, never face
  model.Update(foreground, face);
  ASSERT_TRUE(model.Adapted());
  EXPECT_NEAR(model.Probability(7), 0.5 * 0.4 + 0.5 * 0.8, 1e-6);
  EXPECT_NEAR(model.Probability(9), 0.5 * 0.4, 1e-6);
  // A cell without online evidence keeps the prior.
  EXPECT_FLOAT_EQ(model.Probability(11), 0.4f);
  EXPECT_EQ(model.Probability(-1), 0.0f);

  // The evidence fades: with no more faces, the face share decays with the foreground it is a
  // share of, until too little skin is left and the prior alone remains.
  const ColourTable none{};
  for (int k = 0; k < 20; ++k) model.Update(none, none);
  EXPECT_FALSE(model.Adapted());
  EXPECT_FLOAT_EQ(model.Probability(7), 0.4f);
  model.Reset();
  EXPECT_FLOAT_EQ(model.Probability(9), 0.4f);
}

TEST(SkinColourTest, GammaOneIgnoresTheOnlineEvidence) {
  SkinColourOptions options;
  options.gamma = 1.0;
  SkinColourModel model(options, Flat(0.3f));
  ColourTable foreground{}, face{};
  foreground[5] = face[5] = 1000.0f;
  model.Update(foreground, face);
  EXPECT_FLOAT_EQ(model.Probability(5), 0.3f);
}

TEST(SkinColourTest, OptionsAreChecked) {
  std::string error;
  SkinColourOptions o;
  EXPECT_TRUE(o.IsValid(&error));
  o.gamma = 1.5;
  EXPECT_FALSE(o.IsValid(&error));
  EXPECT_NE(error.find("gamma"), std::string::npos);
  o = {};
  o.online_decay = 1.0;
  EXPECT_FALSE(o.IsValid(&error));
}

}  // namespace
}  // namespace posebench::skin_tracker
