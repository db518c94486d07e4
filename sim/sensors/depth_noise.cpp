#include "sim/sensors/depth_noise.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstring>
#include <limits>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "sim/sensors/fast_normal.h"

namespace posebench::sim {
namespace {

constexpr double kHalfPi = 1.5707963267948966;

void EnsureMat(cv::Mat* m, int rows, int cols, int type) {
  if (m->rows != rows || m->cols != cols || m->type() != type) m->create(rows, cols, type);
}

}  // namespace

bool DepthNoiseOptions::IsValid(std::string* error) const {
  auto fail = [&](const std::string& m) {
    if (error) *error = "depth noise: " + m;
    return false;
  };
  if (!(baseline_m > 0.0)) return fail("baseline_m must be > 0");
  if (quantisation && !(disparity_step_px > 0.0)) return fail("disparity_step_px must be > 0");
  if (!(min_range_m >= 0.0)) return fail("min_range_m must be >= 0");
  if (!(max_range_m > min_range_m)) return fail("max_range_m must be > min_range_m");
  if (!(axial_noise_scale >= 0.0)) return fail("axial_noise_scale must be >= 0");
  if (!(lateral_max_angle_rad > 0.0 && lateral_max_angle_rad < kHalfPi))
    return fail("lateral_max_angle_rad must be in (0, pi/2)");
  if (!(edge_jump_m > 0.0)) return fail("edge_jump_m must be > 0");
  if (!(edge_jump_relative >= 0.0)) return fail("edge_jump_relative must be >= 0");
  if (edge_dropout_width_px < 0 || edge_dropout_width_px > 32)
    return fail("edge_dropout_width_px must be in [0, 32]");
  return true;
}

double KinectAxialSigmaM(double z_m) { return 0.0012 + 0.0019 * (z_m - 0.4) * (z_m - 0.4); }

double DisparityStepDepthM(const DepthNoiseOptions& o, double fx_px, double z_m) {
  return z_m * z_m / (fx_px * o.baseline_m) * o.disparity_step_px;
}

double PredictedDepthSigmaM(const DepthNoiseOptions& o, double fx_px, double z_m) {
  const double axial = o.axial_noise ? o.axial_noise_scale * KinectAxialSigmaM(z_m) : 0.0;
  const double step = o.quantisation ? DisparityStepDepthM(o, fx_px, z_m) : 0.0;
  return std::sqrt(axial * axial + step * step / 12.0);
}

double KinectLateralSigmaPx(const DepthNoiseOptions& o, double theta_rad) {
  const double t = std::clamp(theta_rad, 0.0, o.lateral_max_angle_rad);
  return 0.8 + 0.035 * t / (kHalfPi - t);
}

DepthNoiseModel::DepthNoiseModel(const DepthNoiseOptions& options) : options_(options) {
  for (int i = 0; i <= kLateralLutSize; ++i) {
    const double cos_theta = std::sqrt(static_cast<double>(i) / kLateralLutSize);
    lateral_lut_[i] = static_cast<float>(KinectLateralSigmaPx(options_, std::acos(cos_theta)));
  }
}

void DepthNoiseModel::ComputeEdgeMask(const common::PinholeCamera& camera, const cv::Mat& depth) {
  const int rows = depth.rows, cols = depth.cols;
  EnsureMat(&mask_, rows, cols, CV_8UC1);
  mask_.setTo(0);
  const auto jump = static_cast<float>(options_.edge_jump_m);
  const auto rel = static_cast<float>(options_.edge_jump_relative);
  const int w = options_.edge_dropout_width_px;
  auto is_jump = [&](float a, float b) {
    return a > 0.0f && b > 0.0f && std::fabs(a - b) > std::max(jump, rel * std::min(a, b));
  };
  if (w > 0) {
    for (int v = 0; v < rows; ++v) {
      const float* z = depth.ptr<float>(v);
      const float* z_next = v + 1 < rows ? depth.ptr<float>(v + 1) : nullptr;
      std::uint8_t* m = mask_.ptr<std::uint8_t>(v);
      for (int u = 0; u < cols; ++u) {
        if (u + 1 < cols && is_jump(z[u], z[u + 1])) {
          for (int k = std::max(0, u - w + 1); k <= std::min(cols - 1, u + w); ++k) m[k] = 1;
        }
        if (z_next && is_jump(z[u], z_next[u])) {
          for (int k = std::max(0, v - w + 1); k <= std::min(rows - 1, v + w); ++k)
            mask_.ptr<std::uint8_t>(k)[u] = 1;
        }
      }
    }
  }
  if (options_.projector_shadow) {
    const auto fb = static_cast<float>(camera.fx_px * options_.baseline_m);
    // Equal projector coordinates within this are the same ray (not a shadow on a plane that
    // faces the projector exactly side-on).
    constexpr float kTol = 1e-3f;
    for (int v = 0; v < rows; ++v) {
      const float* z = depth.ptr<float>(v);
      std::uint8_t* m = mask_.ptr<std::uint8_t>(v);
      if (options_.projector_on_positive_x) {
        float run_min = std::numeric_limits<float>::infinity();
        for (int u = cols - 1; u >= 0; --u) {
          if (z[u] <= 0.0f) continue;
          const float up = static_cast<float>(u) - fb / z[u];
          if (up >= run_min - kTol) m[u] = 1; else run_min = up;
        }
      } else {
        float run_max = -std::numeric_limits<float>::infinity();
        for (int u = 0; u < cols; ++u) {
          if (z[u] <= 0.0f) continue;
          const float up = static_cast<float>(u) + fb / z[u];
          if (up <= run_max + kTol) m[u] = 1; else run_max = up;
        }
      }
    }
  }
}

void DepthNoiseModel::ComputeLateralSigma(const cv::Mat& depth) {
  // theta is a property of the surface, smooth at the pixel scale: computed once per 2x2 block
  // (at the block's top-left pixel, moved inside the border) and shared, a quarter of the cost.
  const int rows = depth.rows, cols = depth.cols;
  const auto jump = static_cast<float>(options_.edge_jump_m);
  const auto rel = static_cast<float>(options_.edge_jump_relative);
  const float* cx = column_x_.ptr<float>();
  const float* ry = row_y_.ptr<float>();
  for (int v0 = 0; v0 < rows; v0 += 2) {
    const int v = std::clamp(v0, 1, rows - 2);
    const float* z_row = depth.ptr<float>(v);
    const float* z_up = depth.ptr<float>(v - 1);
    const float* z_dn = depth.ptr<float>(v + 1);
    const float y = ry[v], y_up = ry[v - 1], y_dn = ry[v + 1];
    float* sigma = sigma_.ptr<float>(v0);
    for (int u0 = 0; u0 < cols; u0 += 2) {
      const int u = std::clamp(u0, 1, cols - 2);
      const float z0 = z_row[u], zl = z_row[u - 1], zr = z_row[u + 1], zu = z_up[u], zd = z_dn[u];
      const float lim = std::max(jump, rel * z0);
      float c2 = 1.0f;  // invalid or discontinuous neighbourhoods: theta 0
      if (z0 > 0.0f && zl > 0.0f && zr > 0.0f && zu > 0.0f && zd > 0.0f && std::fabs(zl - z0) < lim &&
          std::fabs(zr - z0) < lim && std::fabs(zu - z0) < lim && std::fabs(zd - z0) < lim) {
        // Tangents by central differences of the back-projected points; theta between their
        // cross product (the normal) and the ray (x, y, 1).
        const float x = cx[u];
        const float ax = cx[u + 1] * zr - cx[u - 1] * zl, ay = y * (zr - zl), az = zr - zl;
        const float bx = x * (zd - zu), by = y_dn * zd - y_up * zu, bz = zd - zu;
        const float nx = ay * bz - az * by, ny = az * bx - ax * bz, nz = ax * by - ay * bx;
        const float nr = nx * x + ny * y + nz;
        const float denom = (nx * nx + ny * ny + nz * nz) * (x * x + y * y + 1.0f);
        if (denom > 0.0f) c2 = std::min(1.0f, nr * nr / denom);
      }
      const float s = lateral_lut_[static_cast<int>(c2 * kLateralLutSize)];
      sigma[u0] = s;
      if (u0 + 1 < cols) sigma[u0 + 1] = s;
    }
    if (v0 + 1 < rows) std::memcpy(sigma_.ptr<float>(v0 + 1), sigma, sizeof(float) * cols);
  }
}

DepthNoiseSummary DepthNoiseModel::Apply(const common::PinholeCamera& camera, common::Random* rng,
                                         cv::Mat* depth_m) {
  DepthNoiseSummary summary;
  if (!options_.enabled) return summary;
  assert(depth_m && depth_m->type() == CV_32FC1);
  assert(depth_m->cols == camera.width_px && depth_m->rows == camera.height_px);
  assert(rng);
  const int rows = depth_m->rows, cols = depth_m->cols;
  const cv::Mat& in = *depth_m;
  const bool edges = options_.edge_dropout;
  const bool lateral = options_.lateral_noise;
  if (edges) ComputeEdgeMask(camera, in);
  if (lateral) {
    EnsureMat(&noisy_, rows, cols, CV_32FC1);
    EnsureMat(&shift_, rows, cols, CV_32SC1);
    EnsureMat(&column_x_, 1, cols, CV_32FC1);
    EnsureMat(&row_y_, 1, rows, CV_32FC1);
    EnsureMat(&sigma_, rows, cols, CV_32FC1);
    for (int u = 0; u < cols; ++u)
      column_x_.ptr<float>()[u] = static_cast<float>((u - camera.cx_px) / camera.fx_px);
    for (int v = 0; v < rows; ++v)
      row_y_.ptr<float>()[v] = static_cast<float>((v - camera.cy_px) / camera.fy_px);
  }

  const FastNormalTable& normal = FastNormalTable::Get();
  FrameBits bits_source(rng);
  const bool axial = options_.axial_noise;
  const bool quant = options_.quantisation;
  const auto axial_scale = static_cast<float>(options_.axial_noise_scale);
  const auto q = static_cast<float>(camera.fx_px * options_.baseline_m / options_.disparity_step_px);
  const auto z_min = static_cast<float>(options_.min_range_m);
  const auto z_max = static_cast<float>(options_.max_range_m);
  if (lateral) ComputeLateralSigma(in);

  for (int v = 0; v < rows; ++v) {
    const float* z_row = in.ptr<float>(v);
    const std::uint8_t* m = edges ? mask_.ptr<std::uint8_t>(v) : nullptr;
    float* out = lateral ? noisy_.ptr<float>(v) : depth_m->ptr<float>(v);
    std::int32_t* offset = lateral ? shift_.ptr<std::int32_t>(v) : nullptr;
    const float* sigma_row = lateral ? sigma_.ptr<float>(v) : nullptr;
    for (int u = 0; u < cols; ++u) {
      // Bits are drawn for every pixel, valid or not, so a change in one part of the image
      // does not reshuffle the noise everywhere else. 12 bits per normal draw.
      const std::uint64_t bits = bits_source.Next();
      const float z0 = z_row[u];
      float z = 0.0f;
      if (z0 > 0.0f) {
        z = z0;
        if (axial) {
          const float d0 = z0 - 0.4f;
          z += axial_scale * (0.0012f + 0.0019f * d0 * d0) * normal(static_cast<std::uint32_t>(bits));
        }
        if (quant && z > 0.0f) {
          // Disparity in steps, rounded (z > 0 and q / z < 2^31 for any z above 0.1 mm).
          const int k = static_cast<int>(q / z + 0.5f);
          z = k > 0 ? q / static_cast<float>(k) : 0.0f;
        }
        if (z < z_min || z > z_max) {
          ++summary.dropped_range;
          z = 0.0f;
        } else if (m && m[u]) {
          ++summary.dropped_edges;
          z = 0.0f;
        }
      }
      out[u] = z;
      if (!lateral) continue;
      const float sigma = sigma_row[u];
      // Offsets clamped so the sample stays inside the image; stored as one linear offset.
      const int dx = std::clamp(RoundToInt(sigma * normal(static_cast<std::uint32_t>(bits >> 16))), -u, cols - 1 - u);
      const int dy = std::clamp(RoundToInt(sigma * normal(static_cast<std::uint32_t>(bits >> 32))), -v, rows - 1 - v);
      offset[u] = dy * cols + dx;
    }
  }

  if (lateral) {
    // noisy_ and shift_ are continuous (created by this class), depth_m may not be.
    const float* noisy = noisy_.ptr<float>();
    for (int v = 0; v < rows; ++v) {
      float* out = depth_m->ptr<float>(v);
      const std::int32_t* offset = shift_.ptr<std::int32_t>(v);
      const std::ptrdiff_t base = static_cast<std::ptrdiff_t>(v) * cols;
      for (int u = 0; u < cols; ++u) out[u] = noisy[base + u + offset[u]];
    }
  }
  return summary;
}

DepthNoiseSummary ApplyDepthNoise(const DepthNoiseOptions& options,
                                  const common::PinholeCamera& camera, common::Random* rng,
                                  cv::Mat* depth_m) {
  if (!options.enabled) return {};
  DepthNoiseModel model(options);
  return model.Apply(camera, rng, depth_m);
}

}  // namespace posebench::sim
