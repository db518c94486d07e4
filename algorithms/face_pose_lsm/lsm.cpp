#include "algorithms/face_pose_lsm/lsm.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <opencv2/imgproc.hpp>

namespace posebench::face_pose_lsm {

using Vector6d = Eigen::Matrix<double, 6, 1>;
using Matrix6d = Eigen::Matrix<double, 6, 6>;

Affine Affine::Translation(const Eigen::Vector2d& centre_px) {
  Affine a;
  a.a0 = centre_px.x();
  a.b0 = centre_px.y();
  return a;
}

Eigen::Matrix2d Affine::Linear() const {
  Eigen::Matrix2d m;
  m << a1, a2, b1, b2;
  return m;
}

double Affine::CornerDistancePx(const Affine& other, double h) const {
  double d = 0.0;
  for (const double sx : {-h, h}) {
    for (const double sy : {-h, h}) d = std::max(d, (Apply(sx, sy) - other.Apply(sx, sy)).norm());
  }
  return d;
}

bool LsmOptions::IsValid(std::string* error) const {
  auto fail = [error](const char* what) {
    if (error) *error = what;
    return false;
  };
  if (pyramid_levels < 1 || pyramid_levels > 6) return fail("pyramid_levels must be in [1, 6]");
  if (min_points_per_half_side < 1) return fail("min_points_per_half_side must be >= 1");
  if (affine_from_level < 1) return fail("affine_from_level must be >= 1");
  if (max_iterations < 1) return fail("max_iterations must be >= 1");
  if (!(convergence_px > 0.0)) return fail("convergence_px must be > 0");
  if (!(max_shift_px > 0.0)) return fail("max_shift_px must be > 0");
  if (!(max_area_change > 1.0)) return fail("max_area_change must be > 1");
  if (!(min_correlation >= -1.0 && min_correlation < 1.0)) return fail("min_correlation must be in [-1, 1)");
  if (!(min_contrast >= 0.0)) return fail("min_contrast must be >= 0");
  return true;
}

std::vector<common::OptionField> LsmOptions::Fields() {
  return {
      {"pyramid_levels", "levels", "image pyramid levels, coarse to fine (1 = full resolution only)", &pyramid_levels},
      {"min_points_per_half_side", "points", "a pyramid level keeps at least this many template points centre to edge", &min_points_per_half_side},
      {"affine_from_level", "level", "levels this coarse and coarser solve the shift only (the shape on finer ones)", &affine_from_level},
      {"max_iterations", "iterations", "Gauss-Newton iterations per level at most (the finest must converge)", &max_iterations},
      {"convergence_px", "px", "converged when an update moves no patch corner by more than this", &convergence_px},
      {"max_shift_px", "px", "diverged when the patch moves farther than this in one match", &max_shift_px},
      {"max_area_change", "factor", "diverged when the patch area changes by more than this in one match", &max_area_change},
      {"min_correlation", "ZNCC", "a match correlating less than this with its template has diverged", &min_correlation},
      {"min_contrast", "grey levels", "a template of smaller grey-level standard deviation has no texture", &min_contrast},
  };
}

const char* LsmStatusName(LsmStatus status) {
  switch (status) {
    case LsmStatus::kConverged: return "converged";
    case LsmStatus::kNotConverged: return "not converged";
    case LsmStatus::kDiverged: return "diverged";
    case LsmStatus::kLeftImage: return "left the image";
    case LsmStatus::kNoTexture: return "no texture";
  }
  return "?";
}

void Pyramid::Build(const cv::Mat& image, const cv::Rect& roi, int levels) {
  CV_Assert(image.type() == CV_8UC3 || image.type() == CV_8UC1);
  CV_Assert(levels >= 1);
  image_size_ = image.size();
  // The origin on a multiple of 2^(levels - 1): pixel i of level l is then full-image pixel
  // origin + 2^l i at every level.
  const int align = 1 << (levels - 1);
  cv::Rect r = roi & cv::Rect(0, 0, image.cols, image.rows);
  const int x0 = r.x / align * align, y0 = r.y / align * align;
  r = cv::Rect(x0, y0, r.x + r.width - x0, r.y + r.height - y0);
  roi_ = r;
  images_.resize(static_cast<std::size_t>(levels));
  gx_.resize(images_.size());
  gy_.resize(images_.size());
  if (r.empty()) {
    for (int l = 0; l < levels; ++l) images_[l].release(), gx_[l].release(), gy_[l].release();
    return;
  }
  // Luma from the colour in floating point: no second rounding to 8 bits.
  if (image.type() == CV_8UC3) {
    image(r).convertTo(grey_, CV_32FC3);
    cv::cvtColor(grey_, images_[0], cv::COLOR_BGR2GRAY);
  } else {
    image(r).convertTo(images_[0], CV_32F);
  }
  for (int l = 0; l < levels; ++l) {
    if (l > 0) cv::pyrDown(images_[l - 1], images_[l]);
    // Central differences: the kernel [-1 0 1] / 2, no smoothing (the pyramid smooths).
    cv::Sobel(images_[l], gx_[l], CV_32F, 1, 0, 1, 0.5, 0.0, cv::BORDER_REPLICATE);
    cv::Sobel(images_[l], gy_[l], CV_32F, 0, 1, 1, 0.5, 0.0, cv::BORDER_REPLICATE);
  }
}

namespace {

// Bilinear weights of a level's sampling position; false outside [0, w - 1] x [0, h - 1].
struct Tap {
  int offset = 0;  // of the top-left neighbour, in floats
  float w00 = 0, w01 = 0, w10 = 0, w11 = 0;
  int dx = 1, dy = 0;  // to the right and lower neighbours, in floats (0 on the last column / row)
};

inline bool MakeTap(const cv::Mat& m, double x, double y, Tap* t) {
  if (!(x >= 0.0 && y >= 0.0 && x <= m.cols - 1 && y <= m.rows - 1)) return false;
  const int ix = static_cast<int>(x), iy = static_cast<int>(y);
  const float fx = static_cast<float>(x - ix), fy = static_cast<float>(y - iy);
  const int stride = static_cast<int>(m.step1());
  t->offset = iy * stride + ix;
  t->dx = ix + 1 < m.cols ? 1 : 0;
  t->dy = iy + 1 < m.rows ? stride : 0;
  t->w00 = (1 - fx) * (1 - fy);
  t->w01 = fx * (1 - fy);
  t->w10 = (1 - fx) * fy;
  t->w11 = fx * fy;
  return true;
}

inline float Sample(const float* base, const Tap& t) {
  const float* p = base + t.offset;
  return t.w00 * p[0] + t.w01 * p[t.dx] + t.w10 * p[t.dy] + t.w11 * p[t.dy + t.dx];
}

// Whether full-image point p lies in the image (bilinear support).
inline bool InImage(const Eigen::Vector2d& p, const cv::Size& size) {
  return p.x() >= 0.0 && p.y() >= 0.0 && p.x() <= size.width - 1 && p.y() <= size.height - 1;
}

// The level's sampling position of a full-image point.
inline Eigen::Vector2d AtLevel(const Pyramid& g, const Eigen::Vector2d& p, double inv_scale) {
  return Eigen::Vector2d((p.x() - g.roi().x) * inv_scale, (p.y() - g.roi().y) * inv_scale);
}

// The sums one Gauss-Newton iteration needs, over a level's template points at a warp.
struct Sums {
  int n = 0;
  double g = 0, gg = 0, gf = 0;
  Vector6d j = Vector6d::Zero(), jg = Vector6d::Zero(), jf = Vector6d::Zero();
  Matrix6d jj = Matrix6d::Zero();
};

// kConverged when every point could be sampled.
LsmStatus Accumulate(const Template::Level& t, const Pyramid& g, int level, const Affine& w, Sums* s) {
  const double inv = 1.0 / (1 << level);
  const cv::Mat& img = g.image(level);
  const float* pi = img.ptr<float>();
  const float* px = g.gx(level).ptr<float>();
  const float* py = g.gy(level).ptr<float>();
  *s = Sums{};
  Tap tap;
  for (std::size_t k = 0; k < t.f.size(); ++k) {
    const double x0 = t.x0[k], y0 = t.y0[k];
    const Eigen::Vector2d p = w.Apply(x0, y0);
    const Eigen::Vector2d q = AtLevel(g, p, inv);
    if (!MakeTap(img, q.x(), q.y(), &tap)) return InImage(p, g.image_size()) ? LsmStatus::kDiverged : LsmStatus::kLeftImage;
    const double gv = Sample(pi, tap), gxv = Sample(px, tap) * inv, gyv = Sample(py, tap) * inv;
    Vector6d j;
    j << gxv, gxv * x0, gxv * y0, gyv, gyv * x0, gyv * y0;
    const double f = t.f[k];
    s->g += gv;
    s->gg += gv * gv;
    s->gf += gv * f;
    s->j += j;
    s->jg += j * gv;
    s->jf += j * f;
    s->jj.selfadjointView<Eigen::Lower>().rankUpdate(j);
  }
  s->n = static_cast<int>(t.f.size());
  s->jj = s->jj.selfadjointView<Eigen::Lower>();
  return LsmStatus::kConverged;
}

// The normalised problem of sums s: the normal matrix and right-hand side of the update, the
// ZNCC and the sum of squared normalised residuals. False when the image patch is flat.
struct Normal {
  Matrix6d n;
  Vector6d b;
  double zncc = 0, ssr = 0;
};

bool Normalise(const Sums& s, Normal* out) {
  const double n = s.n;
  const double mean = s.g / n;
  const double var = s.gg / n - mean * mean;
  if (!(var > 1e-12)) return false;
  const double sigma = std::sqrt(var);
  // J^T g_hat with g_hat = (g - mean) / sigma; the projector P removes span{1, g_hat}.
  const Vector6d jgh = (s.jg - mean * s.j) / sigma;
  const double ghf = s.gf / sigma;  // the template has zero mean: sum f = 0
  const Matrix6d jpj = s.jj - s.j * s.j.transpose() / n - jgh * jgh.transpose() / n;
  const Vector6d jpr = s.jf - jgh * (ghf / n);
  // Normal equations of the normalised patch: (J^T P J / sigma^2) d = J^T P r / sigma.
  out->n = jpj / var;
  out->b = jpr / sigma;
  out->zncc = ghf / n;
  // |f - g_hat|^2 = |f|^2 + |g_hat|^2 - 2 f.g_hat = 2 n - 2 n zncc.
  out->ssr = std::max(0.0, 2.0 * n * (1.0 - out->zncc));
  return true;
}

}  // namespace

LsmStatus Template::Sample(const Pyramid& pyramid, const Affine& warp, int half_size_px, const LsmOptions& options) {
  half_size_px_ = half_size_px;
  warp_ = warp;
  levels_.clear();
  for (int l = 0; l < pyramid.levels(); ++l) {
    const int step = 1 << l;
    const int n = half_size_px / step;
    if (n < (l == 0 ? 1 : options.min_points_per_half_side)) break;
    Level& t = levels_.emplace_back();
    t.step = step;
    t.n = n;
    const std::size_t count = static_cast<std::size_t>((2 * n + 1) * (2 * n + 1));
    t.x0.reserve(count);
    t.y0.reserve(count);
    t.f.reserve(count);
    const double inv = 1.0 / step;
    const cv::Mat& img = pyramid.image(l);
    Tap tap;
    double sum = 0, sum2 = 0;
    for (int j = -n; j <= n; ++j) {
      for (int i = -n; i <= n; ++i) {
        const double x0 = i * step, y0 = j * step;
        const Eigen::Vector2d p = warp.Apply(x0, y0);
        const Eigen::Vector2d q = AtLevel(pyramid, p, inv);
        if (!MakeTap(img, q.x(), q.y(), &tap)) {
          levels_.clear();
          return InImage(p, pyramid.image_size()) ? LsmStatus::kDiverged : LsmStatus::kLeftImage;
        }
        const float v = face_pose_lsm::Sample(img.ptr<float>(), tap);
        t.x0.push_back(static_cast<float>(x0));
        t.y0.push_back(static_cast<float>(y0));
        t.f.push_back(v);
        sum += v;
        sum2 += static_cast<double>(v) * v;
      }
    }
    const double mean = sum / count;
    const double sd = std::sqrt(std::max(0.0, sum2 / count - mean * mean));
    if (sd < (l == 0 ? std::max(options.min_contrast, 1e-6) : 1e-6)) {
      levels_.clear();
      return LsmStatus::kNoTexture;
    }
    for (float& v : t.f) v = static_cast<float>((v - mean) / sd);
  }
  return levels_.empty() ? LsmStatus::kNoTexture : LsmStatus::kConverged;
}

LsmResult Match(const Template& f, const Pyramid& g, const Affine& initial, const LsmOptions& options) {
  LsmResult result;
  result.warp = initial;
  const int levels = std::min(f.levels(), g.levels());
  if (levels == 0) {
    result.status = LsmStatus::kNoTexture;
    return result;
  }
  const double initial_det = initial.Linear().determinant();
  Sums sums;
  Normal normal;
  for (int l = levels - 1; l >= 0; --l) {
    const Template::Level& t = f.level(l);
    const double h = t.n * t.step;
    const double tolerance = options.convergence_px * (1 << l);
    bool converged = false;
    int it = 0;
    for (; it < options.max_iterations && !converged; ++it) {
      const LsmStatus sampled = Accumulate(t, g, l, result.warp, &sums);
      if (sampled != LsmStatus::kConverged) {
        result.status = sampled;
        return result;
      }
      if (!Normalise(sums, &normal)) {
        result.status = LsmStatus::kNoTexture;
        return result;
      }
      // A whisker of ridge keeps a direction without texture (an edge's own direction) from
      // making the solve singular; it does not move a well-conditioned solution.
      Matrix6d n = normal.n;
      n.diagonal().array() += 1e-9 * n.trace() + 1e-12;
      Vector6d d = Vector6d::Zero();
      if (l >= options.affine_from_level) {
        // Coarse levels: the shift alone, whose basin is wide; the shape waits for finer ones.
        Eigen::Matrix2d n2;
        n2 << n(0, 0), n(0, 3), n(3, 0), n(3, 3);
        const Eigen::Vector2d d2 = n2.ldlt().solve(Eigen::Vector2d(normal.b(0), normal.b(3)));
        d(0) = d2(0), d(3) = d2(1);
      } else {
        d = n.ldlt().solve(normal.b);
      }
      if (!d.allFinite()) {
        result.status = LsmStatus::kDiverged;
        return result;
      }
      const Affine before = result.warp;
      Affine& w = result.warp;
      w.a0 += d(0), w.a1 += d(1), w.a2 += d(2), w.b0 += d(3), w.b1 += d(4), w.b2 += d(5);
      result.last_step_px = w.CornerDistancePx(before, h);
      ++result.iterations;
      const double area = w.Linear().determinant() / initial_det;
      if ((w.Centre() - initial.Centre()).norm() > options.max_shift_px || !(area > 1.0 / options.max_area_change) ||
          !(area < options.max_area_change)) {
        result.status = LsmStatus::kDiverged;
        return result;
      }
      converged = result.last_step_px < tolerance;
    }
    if (l == 0) {
      result.finest_iterations = it;
      if (!converged) {
        result.status = LsmStatus::kNotConverged;
        return result;
      }
    }
  }
  // The figures of the solution itself: correlation, and the precision of the centre.
  const LsmStatus sampled = Accumulate(f.level(0), g, 0, result.warp, &sums);
  if (sampled != LsmStatus::kConverged) {
    result.status = sampled;
    return result;
  }
  if (!Normalise(sums, &normal)) {
    result.status = LsmStatus::kNoTexture;
    return result;
  }
  result.correlation = normal.zncc;
  const double redundancy = std::max(1, sums.n - 6);
  const double sigma0_sq = normal.ssr / redundancy;
  Matrix6d n = normal.n;
  n.diagonal().array() += 1e-9 * n.trace() + 1e-12;
  const Matrix6d cov = sigma0_sq * n.ldlt().solve(Matrix6d::Identity());
  result.centre_sigma_px = Eigen::Vector2d(std::sqrt(std::max(0.0, cov(0, 0))), std::sqrt(std::max(0.0, cov(3, 3))));
  result.status = normal.zncc >= options.min_correlation ? LsmStatus::kConverged : LsmStatus::kDiverged;
  return result;
}

}  // namespace posebench::face_pose_lsm
