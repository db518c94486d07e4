// Least-squares matching (LSM) of an image patch under an affine map: paper 002, section II-F,
// eq. 4 to 6 (after Gruen, "Adaptive least squares correlation", 1985).
//
// The template f(x0, y0) is a square grid of grey levels taken from one frame; the search image
// g(x, y) is the next frame. LSM finds the six parameters of eq. 5,
//   x = a0 + a1 x0 + a2 y0,   y = b0 + b1 x0 + b2 y0,
// that make f(x0, y0) - e(x0, y0) = g(x, y) (eq. 4) hold best in the least-squares sense, by
// Gauss-Newton on the linearised observation equations: each iteration resamples g bilinearly at
// the current (x, y), takes the search image's gradients there, and solves the 6 x 6 normal
// equations for the update (da0, da1, da2, db0, db1, db2) (eq. 6). It iterates until the update
// moves no corner of the patch by more than a tolerance, or stops at an iteration cap, and runs
// coarse to fine on a Gaussian pyramid so that a motion of many pixels converges.
//
// Radiometric equalisation. The paper applies it "prior to LSM in template and image" and keeps
// only geometric parameters in the model. Here both the template and the resampled image patch
// are brought to zero mean and unit variance before they are compared: that cancels any gain
// and offset between the frames (auto exposure, a light change, the shading that moves over a
// turning face) exactly, where a histogram equalisation of a few hundred pixels would be noisy
// and non-linear. The image patch is renormalised at every iteration, and the Jacobian is that
// of the normalised patch (the plain one with its mean and its component along the patch
// projected out), so Gauss-Newton minimises the zero-mean normalised SSD itself.
//
// Coordinates: template coordinates (x0, y0) are pixels of the template's own grid, (0, 0) its
// centre. Image coordinates (x, y) are pixels of the full-resolution image, OpenCV convention
// ((0, 0) the centre of the top-left pixel); pyramid level l samples them at x / 2^l (the
// convention of cv::pyrDown: pixel i of level l + 1 is centred on pixel 2 i of level l).
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include "algorithms/common/option_fields.h"

namespace posebench::face_pose_lsm {

/// Eq. 5: template coordinates (x0, y0) to image coordinates (x, y), both pixels.
struct Affine {
  double a0 = 0.0, a1 = 1.0, a2 = 0.0;
  double b0 = 0.0, b1 = 0.0, b2 = 1.0;

  /// The identity grid centred on `centre_px`.
  static Affine Translation(const Eigen::Vector2d& centre_px);
  Eigen::Vector2d Apply(double x0, double y0) const { return {a0 + a1 * x0 + a2 * y0, b0 + b1 * x0 + b2 * y0}; }
  /// Where the template's centre (0, 0) is in the image.
  Eigen::Vector2d Centre() const { return {a0, b0}; }
  /// The linear part [a1 a2; b1 b2].
  Eigen::Matrix2d Linear() const;
  /// The largest distance (pixels) between the images of the corners (+-h, +-h) under this and
  /// `other`: how far apart two warps of a template of half-size h put its patch.
  double CornerDistancePx(const Affine& other, double half_size_px) const;
};

struct LsmOptions {
  /// Pyramid levels, 1 = full resolution only. Each level halves the image; 3 levels make a
  /// shift of about 15 pixels converge for a face-sized patch (a fast head turn between two
  /// frames at 15 fps), where the full resolution alone stops at a few.
  int pyramid_levels = 3;
  /// The coarsest level keeps at least this many template points from the centre to an edge,
  /// (so at least (2 n + 1)^2 points): levels coarser than that are skipped. Points.
  int min_points_per_half_side = 3;
  /// Levels from this one up (coarser) solve for the shift (a0, b0) only, the full affine on
  /// the finer ones: a shift converges from much farther than six parameters do, and a coarse
  /// level has too few points to pin a shape down. Level 1 is half resolution; a value of
  /// pyramid_levels or more solves the affine everywhere.
  int affine_from_level = 1;
  /// Gauss-Newton iterations per level at most. The finest level must converge within them,
  /// or the match fails as not converged.
  int max_iterations = 30;
  /// Converged when the last update moves no corner of the patch by more than this, pixels of
  /// the full-resolution image (a coarser level stops at this times its scale).
  double convergence_px = 0.01;
  /// Diverged when the patch ends farther than this from where it started, pixels of the full
  /// image (the pyramid reaches about 15 to 20; more is a jump to something else).
  double max_shift_px = 40.0;
  /// Diverged when the patch's area changes by more than this factor in one match (a patch that
  /// shrinks to a line or blows up has matched nothing).
  double max_area_change = 2.0;
  /// A converged match whose zero-normalised cross-correlation between template and matched
  /// patch is below this has matched the wrong thing (an occluder, the background, a patch of
  /// like texture elsewhere): diverged. Frame-to-frame matches of a turning face correlate at
  /// 0.93 to 1.
  double min_correlation = 0.75;
  /// A template whose grey levels vary less than this (standard deviation, grey levels of 255)
  /// has no texture to match: an even wall, a saturated patch.
  double min_contrast = 1.5;
  bool IsValid(std::string* error) const;
  std::vector<common::OptionField> Fields();
};

/// The grey-level pyramid of one region of one frame: level 0 is the luma of the colour image
/// (CV_32F, 0..255), each next level cv::pyrDown of the one before, each with its gradients
/// (central differences, grey levels per pixel of that level). Owns its images; built over a
/// region of interest so that a face's update costs what its patch costs, not the frame.
class Pyramid {
 public:
  /// Builds from a BGR (CV_8UC3) or grey (CV_8UC1) image over `roi` (clipped to the image; its
  /// origin rounded down to a multiple of 2^(levels - 1) so that every level's pixels lie on
  /// the full image's grid). Reuses its buffers.
  void Build(const cv::Mat& image, const cv::Rect& roi, int levels);
  int levels() const { return static_cast<int>(images_.size()); }
  /// The region it covers, pixels of the full image.
  const cv::Rect& roi() const { return roi_; }
  /// The full image's size (a patch outside it has left the image).
  const cv::Size& image_size() const { return image_size_; }
  const cv::Mat& image(int level) const { return images_[static_cast<std::size_t>(level)]; }
  const cv::Mat& gx(int level) const { return gx_[static_cast<std::size_t>(level)]; }
  const cv::Mat& gy(int level) const { return gy_[static_cast<std::size_t>(level)]; }

 private:
  cv::Rect roi_;
  cv::Size image_size_;
  cv::Mat grey_;
  std::vector<cv::Mat> images_, gx_, gy_;
};

/// Why a match ended.
enum class LsmStatus {
  kConverged,    ///< the finest level converged, and the match correlates
  kNotConverged, ///< the finest level reached max_iterations
  kDiverged,     ///< moved too far, changed its area too much, went non-finite or matched badly
  kLeftImage,    ///< part of the patch lies outside the image
  kNoTexture,    ///< the template (or the matched patch) has no contrast to match
};
const char* LsmStatusName(LsmStatus status);

/// Paper 002's f(x0, y0): a square grid of template points, (2 h + 1)^2 at level 0 for half-size
/// h pixels and every 2^l-th one at level l, with their grey levels taken from one frame and
/// normalised to zero mean and unit variance per level.
class Template {
 public:
  /// Samples the template from `pyramid` at `warp` (the patch of that frame). kLeftImage when
  /// a point lies outside the pyramid's region, kNoTexture when the level-0 patch's standard
  /// deviation is below min_contrast; kConverged otherwise.
  LsmStatus Sample(const Pyramid& pyramid, const Affine& warp, int half_size_px, const LsmOptions& options);
  int half_size_px() const { return half_size_px_; }
  /// Levels the template has points on (may be fewer than the pyramid's).
  int levels() const { return static_cast<int>(levels_.size()); }
  /// The warp it was taken at.
  const Affine& warp() const { return warp_; }

  struct Level {
    int step = 1;       ///< template pixels between points (2^level)
    int n = 0;          ///< points from the centre to an edge: (2 n + 1)^2 points
    std::vector<float> x0, y0, f;  ///< coordinates (template pixels) and normalised grey levels
  };
  const Level& level(int l) const { return levels_[static_cast<std::size_t>(l)]; }

 private:
  int half_size_px_ = 0;
  Affine warp_;
  std::vector<Level> levels_;
};

struct LsmResult {
  LsmStatus status = LsmStatus::kNotConverged;
  Affine warp;              ///< the estimate (the last iterate when it failed)
  int iterations = 0;       ///< over all levels
  int finest_iterations = 0;
  double last_step_px = 0;  ///< corner motion of the last update at the finest level reached
  double correlation = 0;   ///< ZNCC of template and matched patch at level 0, in [-1, 1]
  /// Standard deviation of the matched centre (a0, b0), pixels: sigma0 sqrt of the diagonal of
  /// the inverse normal matrix, from the residuals at the solution (Gruen's precision).
  Eigen::Vector2d centre_sigma_px = Eigen::Vector2d::Zero();
};

/// Matches template `f` into the search image's pyramid `g`, starting from `initial` (usually
/// the template's own warp: the patch where it was in the last frame), coarse to fine.
LsmResult Match(const Template& f, const Pyramid& g, const Affine& initial, const LsmOptions& options);

}  // namespace posebench::face_pose_lsm
