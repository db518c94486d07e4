// Least-squares matching against an independent implementation of the warp: the search image
// is cv::warpAffine (bicubic) of a textured image, so the true affine is known exactly.
#include "algorithms/face_pose_lsm/lsm.h"

#include <gtest/gtest.h>

#include <cmath>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

namespace posebench::face_pose_lsm {
namespace {

constexpr int kSize = 200;

// A smooth random texture over the full grey range (a face's features are a few pixels wide):
// uniform noise blurred, stretched to 10..245, as a BGR image.
cv::Mat Texture(std::uint64_t seed, double blur_px = 2.0) {
  cv::RNG rng(seed);
  cv::Mat noise(kSize, kSize, CV_32F);
  rng.fill(noise, cv::RNG::UNIFORM, 0.0, 1.0);
  cv::GaussianBlur(noise, noise, cv::Size(), blur_px);
  cv::normalize(noise, noise, 10.0, 245.0, cv::NORM_MINMAX);
  cv::Mat grey, bgr;
  noise.convertTo(grey, CV_8U);
  cv::cvtColor(grey, bgr, cv::COLOR_GRAY2BGR);
  return bgr;
}

// The search image: src under M (2 x 3, src pixel to search pixel, OpenCV's convention), and
// the warp of eq. 5 that a template taken at `centre` in src has in it.
cv::Mat Warped(const cv::Mat& src, const cv::Matx23d& M, const Eigen::Vector2d& centre, Affine* truth) {
  cv::Mat dst;
  cv::warpAffine(src, dst, cv::Mat(M), src.size(), cv::INTER_CUBIC, cv::BORDER_REFLECT);
  // x0 -> M (centre + x0) = M_lin x0 + M (centre).
  truth->a1 = M(0, 0), truth->a2 = M(0, 1), truth->b1 = M(1, 0), truth->b2 = M(1, 1);
  truth->a0 = M(0, 0) * centre.x() + M(0, 1) * centre.y() + M(0, 2);
  truth->b0 = M(1, 0) * centre.x() + M(1, 1) * centre.y() + M(1, 2);
  return dst;
}

// M = T(shift) * [centre-fixed rotation, scale, shear].
cv::Matx23d Motion(const Eigen::Vector2d& centre, double shift_x, double shift_y, double rotation_deg, double scale,
                   double shear) {
  const double a = rotation_deg * CV_PI / 180.0;
  cv::Matx22d L(std::cos(a), -std::sin(a), std::sin(a), std::cos(a));
  L = scale * L * cv::Matx22d(1.0, shear, 0.0, 1.0);
  const cv::Vec2d c(centre.x(), centre.y());
  const cv::Vec2d t = c - L * c + cv::Vec2d(shift_x, shift_y);
  return cv::Matx23d(L(0, 0), L(0, 1), t[0], L(1, 0), L(1, 1), t[1]);
}

struct MatchCase {
  const char* name;
  double shift_x, shift_y, rotation_deg, scale, shear;
};

class LsmRecoversAffineTest : public ::testing::TestWithParam<MatchCase> {};

TEST_P(LsmRecoversAffineTest, ToATenthOfAPixelInEveryCorner) {
  const MatchCase& c = GetParam();
  const cv::Mat f = Texture(7);
  const Eigen::Vector2d centre(100.0, 100.0);
  Affine truth;
  const cv::Mat g = Warped(f, Motion(centre, c.shift_x, c.shift_y, c.rotation_deg, c.scale, c.shear), centre, &truth);
  LsmOptions o;
  constexpr int kHalf = 14;
  Pyramid pf, pg;
  pf.Build(f, cv::Rect(0, 0, kSize, kSize), o.pyramid_levels);
  pg.Build(g, cv::Rect(0, 0, kSize, kSize), o.pyramid_levels);
  Template t;
  ASSERT_EQ(t.Sample(pf, Affine::Translation(centre), kHalf, o), LsmStatus::kConverged);
  const LsmResult r = Match(t, pg, t.warp(), o);
  ASSERT_EQ(r.status, LsmStatus::kConverged) << LsmStatusName(r.status);
  EXPECT_LT(r.warp.CornerDistancePx(truth, kHalf), 0.1)
      << c.name << ": a0 " << r.warp.a0 << " vs " << truth.a0 << ", b0 " << r.warp.b0 << " vs " << truth.b0
      << ", a1 " << r.warp.a1 << " vs " << truth.a1 << ", a2 " << r.warp.a2 << " vs " << truth.a2;
  EXPECT_GT(r.correlation, 0.99);
  EXPECT_LE(r.finest_iterations, o.max_iterations);
  // Gruen's precision of the centre is a small fraction of a pixel on a sharp texture.
  EXPECT_LT(r.centre_sigma_px.maxCoeff(), 0.05);
}

INSTANTIATE_TEST_SUITE_P(Warps, LsmRecoversAffineTest,
                         ::testing::Values(MatchCase{"shift", 2.3, -1.6, 0.0, 1.0, 0.0},
                                           MatchCase{"rotation", 0.0, 0.0, 4.0, 1.0, 0.0},
                                           MatchCase{"scale", 0.0, 0.0, 0.0, 1.06, 0.0},
                                           MatchCase{"shear", 0.0, 0.0, 0.0, 1.0, 0.06},
                                           MatchCase{"all", 1.7, 2.2, -3.0, 0.95, -0.04}),
                         [](const auto& info) { return std::string(info.param.name); });

// Radiometric equalisation: a gain and an offset between the frames (a light change) do not
// move the match.
TEST(LsmTest, GainAndOffsetBetweenFramesDoNotMoveTheMatch) {
  const cv::Mat f = Texture(11);
  const Eigen::Vector2d centre(90.0, 110.0);
  Affine truth;
  cv::Mat g = Warped(f, Motion(centre, 1.4, 0.8, 2.0, 1.0, 0.0), centre, &truth);
  g.convertTo(g, -1, 0.45, 60.0);  // darker and flatter, as a dimmed room
  LsmOptions o;
  Pyramid pf, pg;
  pf.Build(f, cv::Rect(0, 0, kSize, kSize), o.pyramid_levels);
  pg.Build(g, cv::Rect(0, 0, kSize, kSize), o.pyramid_levels);
  Template t;
  ASSERT_EQ(t.Sample(pf, Affine::Translation(centre), 14, o), LsmStatus::kConverged);
  const LsmResult r = Match(t, pg, t.warp(), o);
  ASSERT_EQ(r.status, LsmStatus::kConverged) << LsmStatusName(r.status);
  EXPECT_LT(r.warp.CornerDistancePx(truth, 14), 0.1);
}

// Coarse to fine: a 15 px motion between two frames (a fast head turn) converges on the
// pyramid and not at full resolution alone.
TEST(LsmTest, ThePyramidMatchesAFifteenPixelShift) {
  const cv::Mat f = Texture(3, 2.0);
  const Eigen::Vector2d centre(100.0, 100.0);
  constexpr int kHalf = 16;
  for (const Eigen::Vector2d shift : {Eigen::Vector2d(15.0, 0.0), Eigen::Vector2d(0.0, -15.0)}) {
    Affine truth;
    const cv::Mat g = Warped(f, Motion(centre, shift.x(), shift.y(), 0.0, 1.0, 0.0), centre, &truth);
    for (const int levels : {1, 3}) {
      LsmOptions o;
      o.pyramid_levels = levels;
      Pyramid pf, pg;
      pf.Build(f, cv::Rect(0, 0, kSize, kSize), levels);
      pg.Build(g, cv::Rect(0, 0, kSize, kSize), levels);
      Template t;
      ASSERT_EQ(t.Sample(pf, Affine::Translation(centre), kHalf, o), LsmStatus::kConverged);
      EXPECT_EQ(t.levels(), levels);
      const LsmResult r = Match(t, pg, t.warp(), o);
      const bool matched = r.status == LsmStatus::kConverged && r.warp.CornerDistancePx(truth, kHalf) < 0.1;
      EXPECT_EQ(matched, levels == 3) << levels << " levels, shift (" << shift.x() << ", " << shift.y()
                                      << "): " << LsmStatusName(r.status) << ", centre (" << r.warp.a0 << ", "
                                      << r.warp.b0 << ") vs (" << truth.a0 << ", " << truth.b0 << ")";
      // What fails, fails as a status with its warp left where it stopped.
      if (!matched) EXPECT_NE(r.status, LsmStatus::kConverged);
    }
  }
}

// A pyramid built over a region samples the image's own pixels: the same match as over the
// whole image.
TEST(LsmTest, ARegionsPyramidMatchesAsTheWholeImages) {
  const cv::Mat f = Texture(5);
  const Eigen::Vector2d centre(101.0, 97.0);
  Affine truth;
  const cv::Mat g = Warped(f, Motion(centre, 3.0, 1.0, 1.0, 1.0, 0.0), centre, &truth);
  LsmOptions o;
  Pyramid pf, pg, whole;
  pf.Build(f, cv::Rect(61, 53, 80, 90), o.pyramid_levels);  // origin rounded down to even x4
  EXPECT_EQ(pf.roi().x % 4, 0);
  EXPECT_EQ(pf.roi().y % 4, 0);
  pg.Build(g, cv::Rect(55, 50, 90, 95), o.pyramid_levels);
  whole.Build(g, cv::Rect(0, 0, kSize, kSize), o.pyramid_levels);
  Template t;
  ASSERT_EQ(t.Sample(pf, Affine::Translation(centre), 12, o), LsmStatus::kConverged);
  const LsmResult in_region = Match(t, pg, t.warp(), o);
  const LsmResult in_whole = Match(t, whole, t.warp(), o);
  ASSERT_EQ(in_region.status, LsmStatus::kConverged);
  ASSERT_EQ(in_whole.status, LsmStatus::kConverged);
  EXPECT_LT(in_region.warp.CornerDistancePx(in_whole.warp, 12), 1e-3);
  EXPECT_LT(in_region.warp.CornerDistancePx(truth, 12), 0.1);
}

// Failures are statuses, never crashes: an iteration cap too small, a patch that matches
// nothing, one that leaves the image, one without texture.
TEST(LsmTest, TooFewIterationsIsNotConverged) {
  const cv::Mat f = Texture(7);
  const Eigen::Vector2d centre(100.0, 100.0);
  Affine truth;
  const cv::Mat g = Warped(f, Motion(centre, 2.5, 1.5, 3.0, 1.0, 0.0), centre, &truth);
  LsmOptions o;
  o.max_iterations = 2;
  o.convergence_px = 1e-6;
  Pyramid pf, pg;
  pf.Build(f, cv::Rect(0, 0, kSize, kSize), o.pyramid_levels);
  pg.Build(g, cv::Rect(0, 0, kSize, kSize), o.pyramid_levels);
  Template t;
  ASSERT_EQ(t.Sample(pf, Affine::Translation(centre), 14, o), LsmStatus::kConverged);
  const LsmResult r = Match(t, pg, t.warp(), o);
  EXPECT_EQ(r.status, LsmStatus::kNotConverged);
  EXPECT_EQ(r.finest_iterations, 2);
  EXPECT_GT(r.last_step_px, o.convergence_px);
}

TEST(LsmTest, AnUnmatchedPatchFailsAndSaysHow) {
  const cv::Mat f = Texture(7);
  const cv::Mat other = Texture(8);  // another texture altogether
  LsmOptions o;
  Pyramid pf, pg;
  pf.Build(f, cv::Rect(0, 0, kSize, kSize), o.pyramid_levels);
  pg.Build(other, cv::Rect(0, 0, kSize, kSize), o.pyramid_levels);
  Template t;
  ASSERT_EQ(t.Sample(pf, Affine::Translation(Eigen::Vector2d(100, 100)), 14, o), LsmStatus::kConverged);
  const LsmResult r = Match(t, pg, t.warp(), o);
  EXPECT_NE(r.status, LsmStatus::kConverged) << "correlation " << r.correlation;
  EXPECT_TRUE(r.status == LsmStatus::kDiverged || r.status == LsmStatus::kNotConverged) << LsmStatusName(r.status);
  EXPECT_TRUE(std::isfinite(r.warp.a0) || r.status == LsmStatus::kDiverged);
}

TEST(LsmTest, APatchLeavingTheImageOrWithoutTextureFails) {
  const cv::Mat f = Texture(7);
  LsmOptions o;
  Pyramid pf;
  pf.Build(f, cv::Rect(0, 0, kSize, kSize), o.pyramid_levels);
  Template t;
  EXPECT_EQ(t.Sample(pf, Affine::Translation(Eigen::Vector2d(5, 100)), 14, o), LsmStatus::kLeftImage);
  // A patch near the border, matched from where the face moved to: over the image's edge.
  ASSERT_EQ(t.Sample(pf, Affine::Translation(Eigen::Vector2d(18, 100)), 14, o), LsmStatus::kConverged);
  EXPECT_EQ(Match(t, pf, Affine::Translation(Eigen::Vector2d(8, 100)), o).status, LsmStatus::kLeftImage);
  // Within the image but outside the region a pyramid was built over: moved too far.
  Pyramid region;
  region.Build(f, cv::Rect(60, 60, 80, 80), o.pyramid_levels);
  EXPECT_EQ(Match(t, region, t.warp(), o).status, LsmStatus::kDiverged);

  const cv::Mat flat(kSize, kSize, CV_8UC3, cv::Scalar(128, 128, 128));
  Pyramid pflat;
  pflat.Build(flat, cv::Rect(0, 0, kSize, kSize), o.pyramid_levels);
  EXPECT_EQ(t.Sample(pflat, Affine::Translation(Eigen::Vector2d(100, 100)), 14, o), LsmStatus::kNoTexture);
  // A textured template into a flat image: nothing to match.
  ASSERT_EQ(t.Sample(pf, Affine::Translation(Eigen::Vector2d(100, 100)), 14, o), LsmStatus::kConverged);
  EXPECT_EQ(Match(t, pflat, t.warp(), o).status, LsmStatus::kNoTexture);
}

TEST(LsmTest, OptionsAreChecked) {
  LsmOptions o;
  std::string error;
  EXPECT_TRUE(o.IsValid(&error)) << error;
  o.max_iterations = 0;
  EXPECT_FALSE(o.IsValid(&error));
  EXPECT_NE(error.find("max_iterations"), std::string::npos);
  LsmOptions p;
  for (const common::OptionField& f : p.Fields()) EXPECT_FALSE(f.doc.empty() || f.unit.empty()) << f.name;
}

}  // namespace
}  // namespace posebench::face_pose_lsm
