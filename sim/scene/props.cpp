#include "sim/scene/props.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <functional>
#include <variant>

#include <opencv2/imgproc.hpp>

#include "algorithms/common/random.h"
#include "sim/scene/primitives.h"

namespace posebench::sim {
namespace {

constexpr double kPi = 3.14159265358979323846;

using Eigen::Isometry3f;
using Eigen::Vector2f;
using Eigen::Vector3f;

Isometry3f At(float x, float y, float z) {
  Isometry3f T = Isometry3f::Identity();
  T.translation() = Vector3f(x, y, z);
  return T;
}

Surface Plain(const Vector3f& color) { return WhiteSurface(color); }

Vector3f Scaled(const Vector3f& c, float s) { return (c * s).cwiseMin(1.0f).cwiseMax(0.0f); }

cv::Vec3b ToBgr8(const Vector3f& rgb) {
  auto q = [](float c) { return static_cast<std::uint8_t>(std::clamp(c, 0.0f, 1.0f) * 255.0f + 0.5f); };
  return {q(rgb.z()), q(rgb.y()), q(rgb.x())};
}

bool CheckColor(const Vector3f& c, const std::string& field, std::string* error) {
  if ((c.array() >= 0.0f).all() && (c.array() <= 1.0f).all()) return true;
  if (error) *error = field + " must be sRGB in [0, 1]";
  return false;
}

// Fails with "<what>: <field> ..." for the options' IsValid.
struct Checker {
  std::string what;
  std::string* error;
  bool Fail(const std::string& m) const {
    if (error) *error = what + ": " + m;
    return false;
  }
  bool Positive(double v, const char* name) const {
    return v > 0.0 ? true : Fail(std::string(name) + " must be > 0");
  }
  bool InRange(double v, double lo, double hi, const char* name) const {
    return (v >= lo && v <= hi) ? true
                                : Fail(std::string(name) + " must be in [" + std::to_string(lo) +
                                       ", " + std::to_string(hi) + "]");
  }
  bool Color(const Vector3f& c, const char* name) const {
    std::string m;
    return CheckColor(c, name, &m) ? true : Fail(m);
  }
};

// ---------------------------------------------------------------------------------------------
// Textures

cv::Mat FloorTexture(const FloorOptions& o) {
  const int n = std::max(16, static_cast<int>(std::lround(o.tile_period_m * o.texels_per_m)));
  cv::Mat tex(n, n, CV_8UC3);
  common::Random rng(o.seed, common::HashName("floor"));
  const float px_per_m = static_cast<float>(n / o.tile_period_m);
  if (o.pattern == FloorOptions::Pattern::kPlanks) {
    // A whole number of plank rows per period so the texture tiles seamlessly.
    const int rows = std::max(1, static_cast<int>(std::lround(o.tile_period_m / o.plank_width_m)));
    const float row_px = static_cast<float>(n) / rows;
    for (int r = 0; r < rows; ++r) {
      // Boards of 0.6 to 1.4 periods' fraction along x, wrapping, each its own shade and grain.
      std::vector<std::pair<int, float>> seams;  // (start x px, shade)
      int x = static_cast<int>(rng.UniformInt(static_cast<std::uint32_t>(n)));
      const int start = x;
      while (true) {
        seams.push_back({x, static_cast<float>(rng.Uniform(0.85, 1.12))});
        x += static_cast<int>(rng.Uniform(0.45, 0.75) * n);
        if (x - start >= n) break;
      }
      const float phase = static_cast<float>(rng.Uniform(0.0, 2.0 * kPi));
      const float grain_f = static_cast<float>(rng.Uniform(1.5, 3.0));
      const int y0 = static_cast<int>(std::lround(r * row_px));
      const int y1 = static_cast<int>(std::lround((r + 1) * row_px));
      for (int y = y0; y < y1; ++y) {
        cv::Vec3b* row = tex.ptr<cv::Vec3b>(y);
        const bool gap_row = (y == y0);
        for (int xx = 0; xx < n; ++xx) {
          // Which board: the last seam at or before xx, modulo the period.
          float shade = seams.back().second;
          bool seam = false;
          for (const auto& [sx, sh] : seams) {
            const int rel = ((xx - sx) % n + n) % n;
            const int rel_start = ((xx - start) % n + n) % n;
            const int seam_rel = ((sx - start) % n + n) % n;
            if (rel_start >= seam_rel) shade = sh;
            if (rel == 0) seam = true;
          }
          const float grain = 0.06f * std::sin(grain_f * 2.0f * static_cast<float>(kPi) *
                                                    (y - y0) / row_px * 3.0f +
                                                phase + 0.004f * xx);
          float s = shade * (1.0f + grain);
          if (gap_row || seam) s *= 0.45f;
          row[xx] = ToBgr8(Scaled(o.color, s));
        }
      }
    }
  } else {
    const int tiles = std::max(1, static_cast<int>(std::lround(o.tile_period_m / o.tile_size_m)));
    const float tile_px = static_cast<float>(n) / tiles;
    const int grout = std::max(1, static_cast<int>(0.006f * px_per_m));
    std::vector<float> shade(tiles * tiles);
    for (auto& s : shade) s = static_cast<float>(rng.Uniform(0.92, 1.06));
    for (int y = 0; y < n; ++y) {
      cv::Vec3b* row = tex.ptr<cv::Vec3b>(y);
      const int ty = std::min(tiles - 1, static_cast<int>(y / tile_px));
      const bool gy = (y - static_cast<int>(std::lround(ty * tile_px))) < grout;
      for (int x = 0; x < n; ++x) {
        const int tx = std::min(tiles - 1, static_cast<int>(x / tile_px));
        const bool gx = (x - static_cast<int>(std::lround(tx * tile_px))) < grout;
        row[x] = (gx || gy) ? ToBgr8(Vector3f(0.72f, 0.72f, 0.70f))
                            : ToBgr8(Scaled(o.color, shade[ty * tiles + tx]));
      }
    }
  }
  return tex;
}

// Procedural "art" for a poster or panel: a gradient with shapes, drawn into tex(rect).
void DrawPicture(common::Random* rng, cv::Mat tex, bool pattern_only) {
  const int w = tex.cols, h = tex.rows;
  auto rand_color = [&]() {
    return cv::Scalar(rng->Uniform(20, 235), rng->Uniform(20, 235), rng->Uniform(20, 235));
  };
  const cv::Scalar a = rand_color(), b = rand_color();
  for (int y = 0; y < h; ++y) {
    const double t = static_cast<double>(y) / std::max(1, h - 1);
    tex.row(y).setTo(a * (1.0 - t) + b * t);
  }
  if (pattern_only) {
    // Fabric-like stripes for panels.
    const int period = 8 + static_cast<int>(rng->UniformInt(24));
    const cv::Scalar c = rand_color();
    for (int x = 0; x < w; x += period) cv::rectangle(tex, {x, 0}, {x + period / 3, h - 1}, c, cv::FILLED);
    return;
  }
  const int shapes = 4 + static_cast<int>(rng->UniformInt(6));
  for (int i = 0; i < shapes; ++i) {
    const cv::Point p(static_cast<int>(rng->UniformInt(w)), static_cast<int>(rng->UniformInt(h)));
    const int size = 8 + static_cast<int>(rng->UniformInt(std::max(1, w / 3)));
    switch (rng->UniformInt(3)) {
      case 0: cv::circle(tex, p, size / 2, rand_color(), cv::FILLED, cv::LINE_8); break;
      case 1: cv::rectangle(tex, p, p + cv::Point(size, size * 2 / 3), rand_color(), cv::FILLED); break;
      default:
        cv::line(tex, p, {static_cast<int>(rng->UniformInt(w)), static_cast<int>(rng->UniformInt(h))},
                 rand_color(), 2 + static_cast<int>(rng->UniformInt(6)), cv::LINE_8);
    }
  }
}

// ---------------------------------------------------------------------------------------------

void AddMarker(const Isometry3f& T_mesh_marker, float size, Mesh* mesh) {
  // A 2x2 checker (top-left and bottom-right black) on a white plate, facing the marker's +Z;
  // the X-corner at the origin. The squares are thin boxes, so the mesh stays closed.
  const float margin = 0.25f * size;
  const float plate_t = 0.003f, sq_t = 0.0006f;
  AddBox(T_mesh_marker * At(0, 0, -plate_t / 2), Vector3f(size + 2 * margin, size + 2 * margin, plate_t),
         Plain(Vector3f(0.97f, 0.97f, 0.97f)), mesh);
  const float q = size / 4;
  for (int i = 0; i < 4; ++i) {
    const float sx = (i % 2 == 0) ? -q : q, sy = (i < 2) ? q : -q;
    const bool black = (i == 0 || i == 3);
    AddBox(T_mesh_marker * At(sx, sy, sq_t / 2), Vector3f(size / 2, size / 2, sq_t),
           Plain(black ? Vector3f(0.02f, 0.02f, 0.02f) : Vector3f(0.98f, 0.98f, 0.98f)), mesh);
  }
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// Validation

bool FloorOptions::IsValid(std::string* error) const {
  const Checker c{"floor", error};
  return c.Positive(size_x_m, "size_x_m") && c.Positive(size_z_m, "size_z_m") &&
         c.InRange(tile_period_m, 0.1, 20.0, "tile_period_m") &&
         c.InRange(texels_per_m, 16, 1024, "texels_per_m") &&
         c.InRange(tile_period_m * texels_per_m, 16, 4096, "tile_period_m * texels_per_m") &&
         c.InRange(plank_width_m, 0.02, tile_period_m, "plank_width_m") &&
         c.InRange(tile_size_m, 0.02, tile_period_m, "tile_size_m") && c.Color(color, "color");
}

bool WallsOptions::IsValid(std::string* error) const {
  const Checker c{"walls", error};
  if (!(c.InRange(size_x_m, 0.5, 100.0, "size_x_m") && c.InRange(size_z_m, 0.5, 100.0, "size_z_m") &&
        c.InRange(height_m, 1.0, 20.0, "height_m") && c.Color(color, "color")))
    return false;
  if (window && (size_z_m < 1.6 || height_m < 2.2)) return c.Fail("window needs size_z_m >= 1.6 and height_m >= 2.2");
  if (door && (size_x_m < 2.0 || height_m < 2.2)) return c.Fail("door needs size_x_m >= 2 and height_m >= 2.2");
  return true;
}

bool BackgroundClutterOptions::IsValid(std::string* error) const {
  const Checker c{"background_clutter", error};
  return c.InRange(width_m, 1.0, 50.0, "width_m") && c.InRange(height_m, 2.2, 10.0, "height_m") &&
         c.InRange(posters, 0, 12, "posters") && c.InRange(shelves, 0, 6, "shelves") &&
         c.InRange(panels, 0, 4, "panels");
}

bool TableOptions::IsValid(std::string* error) const {
  const Checker c{"table", error};
  return c.InRange(height_m, 0.2, 2.0, "height_m") && c.InRange(size_x_m, 0.2, 5.0, "size_x_m") &&
         c.InRange(size_z_m, 0.2, 5.0, "size_z_m") &&
         c.InRange(top_thickness_m, 0.005, 0.5 * height_m, "top_thickness_m") &&
         c.InRange(leg_width_m, 0.01, 0.25 * std::min(size_x_m, size_z_m), "leg_width_m") &&
         c.Color(color, "color");
}

bool ChairOptions::IsValid(std::string* error) const {
  const Checker c{"chair", error};
  return c.InRange(seat_height_m, 0.2, 1.2, "seat_height_m") &&
         c.InRange(seat_size_m, 0.2, 1.0, "seat_size_m") &&
         c.InRange(seat_thickness_m, 0.01, 0.5 * seat_height_m, "seat_thickness_m") &&
         c.InRange(back_height_m, 0.1, 1.2, "back_height_m") &&
         c.InRange(leg_width_m, 0.01, 0.25 * seat_size_m, "leg_width_m") && c.Color(color, "color");
}

bool CupboardOptions::IsValid(std::string* error) const {
  const Checker c{"cupboard", error};
  return c.InRange(size_x_m, 0.2, 3.0, "size_x_m") && c.InRange(size_y_m, 0.3, 3.0, "size_y_m") &&
         c.InRange(size_z_m, 0.15, 1.5, "size_z_m") &&
         c.InRange(panel_thickness_m, 0.005, 0.1 * std::min(size_x_m, size_z_m), "panel_thickness_m") &&
         c.InRange(shelves, 0, 10, "shelves") &&
         c.InRange(max_door_angle_rad, 0.0, kPi, "max_door_angle_rad") &&
         c.InRange(door_angle_rad, 0.0, max_door_angle_rad, "door_angle_rad") && c.Color(color, "color");
}

bool SmallObjectOptions::IsValid(std::string* error) const {
  return Checker{"small_object", error}.Color(color, "color");
}

bool BottleOptions::IsValid(std::string* error) const {
  const Checker c{"bottle", error};
  return c.InRange(height_m, 0.08, 1.0, "height_m") && c.InRange(radius_m, 0.01, 0.4 * height_m, "radius_m") &&
         c.Color(color, "color") && c.Color(cap_color, "cap_color");
}

bool ChessboardOptions::IsValid(std::string* error) const {
  const Checker c{"chessboard", error};
  return c.InRange(inner_cols, 2, 64, "inner_cols") && c.InRange(inner_rows, 2, 64, "inner_rows") &&
         c.InRange(square_m, 0.002, 1.0, "square_m") && c.InRange(border_m, 0.0, 1.0, "border_m") &&
         c.InRange(thickness_m, 0.0005, 0.1, "thickness_m") && c.InRange(bottom_m, 0.0, 3.0, "bottom_m");
}

bool RobotBodyOptions::IsValid(std::string* error) const {
  const Checker c{"robot_body", error};
  if (!(c.InRange(height_m, 0.6, 2.5, "height_m") && c.InRange(base_radius_m, 0.1, 1.0, "base_radius_m") &&
        c.InRange(base_height_m, 0.05, 0.5 * height_m, "base_height_m") &&
        c.InRange(column_radius_m, 0.01, 0.5 * base_radius_m, "column_radius_m") &&
        c.InRange(head_width_m, 0.1, 1.0, "head_width_m") &&
        c.InRange(head_height_m, 0.05, 0.5 * height_m, "head_height_m") &&
        c.InRange(marker_size_m, 0.01, 0.5 * base_radius_m, "marker_size_m") && c.Color(color, "color")))
    return false;
  if (base_height_m + head_height_m + 0.2 > height_m) return c.Fail("height_m leaves no room for the column");
  return true;
}

// ---------------------------------------------------------------------------------------------
// Room

Mesh MakeFloor(const FloorOptions& o) {
  assert(o.IsValid(nullptr));
  Mesh mesh;
  mesh.name = "floor";
  mesh.texture = FloorTexture(o);
  const float p = static_cast<float>(o.tile_period_m);
  const float x_lo = static_cast<float>(-0.5 * o.size_x_m), x_hi = static_cast<float>(0.5 * o.size_x_m);
  const float z_lo = static_cast<float>(-0.5 * o.size_z_m), z_hi = static_cast<float>(0.5 * o.size_z_m);
  for (float z0 = z_lo; z0 < z_hi - 1e-6f; z0 += p) {
    const float z1 = std::min(z_hi, z0 + p);
    for (float x0 = x_lo; x0 < x_hi - 1e-6f; x0 += p) {
      const float x1 = std::min(x_hi, x0 + p);
      Surface s;
      s.color = Vector3f(1, 1, 1);
      s.uv_min = Vector2f(0.0f, 0.0f);
      s.uv_max = Vector2f((x1 - x0) / p, (z1 - z0) / p);
      // Seen from above with -Z up the image: bottom-left is (x0, z1).
      AddQuad({x0, 0, z1}, {x1, 0, z1}, {x1, 0, z0}, {x0, 0, z0}, s, &mesh);
    }
  }
  FinishMesh(&mesh);
  return mesh;
}

Mesh MakeWalls(const WallsOptions& o) {
  assert(o.IsValid(nullptr));
  Mesh mesh;
  mesh.name = "walls";
  const float sx = static_cast<float>(o.size_x_m), sz = static_cast<float>(o.size_z_m);
  const float h = static_cast<float>(o.height_m);
  // Slightly different shades per wall, as lighting and paint give in a real room.
  Surface faces[6] = {Plain(Scaled(o.color, 0.97f)), Plain(Scaled(o.color, 1.0f)),
                      Plain(Vector3f(0.93f, 0.93f, 0.92f)), Plain(Vector3f(0.55f, 0.52f, 0.48f)),
                      Plain(Scaled(o.color, 0.95f)), Plain(Scaled(o.color, 1.02f))};
  unsigned skip = 0;
  if (!o.ceiling) skip |= 1u << kBoxPosY;
  if (!o.floor) skip |= 1u << kBoxNegY;
  AddBoxFaces(At(0, h / 2, 0), Vector3f(sx, h, sz), faces, &mesh, /*inward=*/true, skip);

  const Surface trim = Plain(Vector3f(0.95f, 0.95f, 0.93f));
  if (o.baseboards) {
    const float bh = 0.08f, bt = 0.015f;
    AddBox(At(0, bh / 2, -sz / 2 + bt / 2), {sx, bh, bt}, trim, &mesh);
    AddBox(At(0, bh / 2, sz / 2 - bt / 2), {sx, bh, bt}, trim, &mesh);
    AddBox(At(-sx / 2 + bt / 2, bh / 2, 0), {bt, bh, sz - 2 * bt}, trim, &mesh);
    AddBox(At(sx / 2 - bt / 2, bh / 2, 0), {bt, bh, sz - 2 * bt}, trim, &mesh);
  }
  if (o.window) {
    // On the -X wall, centred; the pane is a bright quad just proud of the wall.
    const float w = std::min(1.4f, sz - 0.4f), wh = 1.2f, y0 = 0.9f, x = -sx / 2;
    const float f = 0.06f, d = 0.04f;
    AddQuad({x + 0.002f, y0, w / 2}, {x + 0.002f, y0, -w / 2}, {x + 0.002f, y0 + wh, -w / 2},
            {x + 0.002f, y0 + wh, w / 2}, Plain(Vector3f(0.78f, 0.87f, 0.97f)), &mesh);
    AddBox(At(x + d / 2, y0 + wh + f / 2, 0), {d, f, w + 2 * f}, trim, &mesh);
    AddBox(At(x + d / 2, y0 - f / 2, 0), {d, f, w + 2 * f}, trim, &mesh);
    AddBox(At(x + d / 2, y0 + wh / 2, w / 2 + f / 2), {d, wh, f}, trim, &mesh);
    AddBox(At(x + d / 2, y0 + wh / 2, -w / 2 - f / 2), {d, wh, f}, trim, &mesh);
    AddBox(At(x + d / 2, y0 + wh / 2, 0), {d * 0.8f, wh, 0.03f}, trim, &mesh);   // mullion
    AddBox(At(x + 0.08f, y0 - f - 0.015f, 0), {0.16f, 0.03f, w + 4 * f}, trim, &mesh);  // sill
  }
  if (o.door) {
    // On the -Z wall, right of centre seen from inside the room looking at it.
    const float dw = 0.9f, dh = 2.05f, cx = std::min(sx / 4, sx / 2 - dw), z = -sz / 2;
    const float f = 0.05f, d = 0.03f;
    AddBox(At(cx, dh / 2, z + 0.01f), {dw - 0.02f, dh - 0.01f, 0.02f}, Plain(Vector3f(0.58f, 0.42f, 0.28f)), &mesh);
    AddBox(At(cx - dw / 2 - f / 2, (dh + f) / 2, z + d / 2), {f, dh + f, d}, trim, &mesh);
    AddBox(At(cx + dw / 2 + f / 2, (dh + f) / 2, z + d / 2), {f, dh + f, d}, trim, &mesh);
    AddBox(At(cx, dh + f / 2, z + d / 2), {dw, f, d}, trim, &mesh);
    AddBox(At(cx + dw / 2 - 0.08f, 1.0f, z + 0.035f), {0.12f, 0.02f, 0.03f},
           Plain(Vector3f(0.75f, 0.75f, 0.72f)), &mesh);
  }
  FinishMesh(&mesh);
  return mesh;
}

Mesh MakeBackgroundClutter(const BackgroundClutterOptions& o) {
  assert(o.IsValid(nullptr));
  common::Random rng(o.seed, common::HashName("background_clutter"));
  Mesh mesh;
  mesh.name = "background_clutter";
  // A 4x4 atlas of 256-px cells; cell 0 stays white for the untextured parts.
  constexpr int kCell = 256, kGrid = 4;
  mesh.texture = cv::Mat(kCell * kGrid, kCell * kGrid, CV_8UC3, cv::Scalar(255, 255, 255));
  int next_cell = 1;
  const Vector2f white_uv(0.5f / kGrid, 0.5f / kGrid);
  auto plain = [&](const Vector3f& c) { return WhiteSurface(c, white_uv); };
  auto picture = [&](bool pattern_only) {
    const int cell = next_cell;
    next_cell = next_cell % (kGrid * kGrid - 1) + 1;  // reuse cells beyond 15 pictures
    const int cx = cell % kGrid, cy = cell / kGrid;
    DrawPicture(&rng, mesh.texture(cv::Rect(cx * kCell, cy * kCell, kCell, kCell)), pattern_only);
    Surface s;
    // Half a texel in from the cell's edge so filtering never reaches the neighbour.
    const float e = 0.5f / (kCell * kGrid);
    s.uv_min = Vector2f(static_cast<float>(cx) / kGrid + e, static_cast<float>(cy) / kGrid + e);
    s.uv_max = Vector2f(static_cast<float>(cx + 1) / kGrid - e, static_cast<float>(cy + 1) / kGrid - e);
    return s;
  };
  const float w = static_cast<float>(o.width_m), top = static_cast<float>(o.height_m);

  // Panels at the two ends, then the middle split into slots for bookcases and posters.
  float lo = -w / 2, hi = w / 2;
  for (int i = 0; i < o.panels; ++i) {
    const float pw = static_cast<float>(rng.Uniform(0.45, 0.7));
    const float ph = std::min(top, static_cast<float>(rng.Uniform(1.7, 2.1)));
    const bool left = (i % 2 == 0);
    const float x = left ? lo + pw / 2 : hi - pw / 2;
    if (hi - lo < pw + 0.2f) break;
    const float t = 0.02f, z = 0.06f + t / 2;  // leaning-free, a little off the wall
    const Surface front = picture(true);
    Surface faces[6] = {plain({0.3f, 0.3f, 0.3f}), plain({0.3f, 0.3f, 0.3f}), plain({0.3f, 0.3f, 0.3f}),
                        plain({0.3f, 0.3f, 0.3f}), front, plain({0.3f, 0.3f, 0.3f})};
    AddBoxFaces(At(x, ph / 2, z), {pw, ph, t}, faces, &mesh);
    AddBox(At(x, 0.02f, z + 0.04f), {pw, 0.04f, 0.12f}, plain({0.2f, 0.2f, 0.2f}), &mesh);  // foot
    if (left) lo += pw + 0.1f; else hi -= pw + 0.1f;
  }
  const float span = hi - lo;
  for (int i = 0; i < o.shelves && span > 0.6f; ++i) {
    // Low bookcases standing on the floor, evenly spread, with books and boxes on each level.
    const float bw = std::min(0.9f, span / o.shelves - 0.1f), bh = 0.9f, bd = 0.3f, pt = 0.02f;
    if (bw < 0.4f) break;
    const float x = lo + span * (i + 0.5f) / o.shelves;
    const Vector3f wood = Scaled(Vector3f(0.60f, 0.45f, 0.30f), static_cast<float>(rng.Uniform(0.8, 1.15)));
    AddBox(At(x - bw / 2 + pt / 2, bh / 2, bd / 2), {pt, bh, bd}, plain(wood), &mesh);
    AddBox(At(x + bw / 2 - pt / 2, bh / 2, bd / 2), {pt, bh, bd}, plain(wood), &mesh);
    AddBox(At(x, bh / 2, pt / 2), {bw, bh, pt}, plain(Scaled(wood, 0.8f)), &mesh);  // back
    const int levels = 3;
    for (int l = 0; l <= levels; ++l) {
      const float y = l * (bh - pt) / levels + pt / 2;
      AddBox(At(x, y, bd / 2), {bw - 2 * pt, pt, bd}, plain(wood), &mesh);
      if (l == levels) break;
      float bx = x - bw / 2 + pt + 0.01f;
      const float shelf_top = y + pt / 2, gap = (bh - pt) / levels - pt;
      while (true) {
        const float bt = static_cast<float>(rng.Uniform(0.02, 0.05));
        if (bx + bt > x + bw / 2 - pt - 0.01f) break;
        const float book_h = static_cast<float>(rng.Uniform(0.55, 0.9)) * gap;
        const float book_d = static_cast<float>(rng.Uniform(0.15, 0.24));
        if (rng.Uniform() < 0.12) {  // a gap or a box instead of a book
          bx += 0.05f;
          continue;
        }
        const Vector3f c(static_cast<float>(rng.Uniform(0.1, 0.9)), static_cast<float>(rng.Uniform(0.1, 0.9)),
                         static_cast<float>(rng.Uniform(0.1, 0.9)));
        AddBox(At(bx + bt / 2, shelf_top + book_h / 2, pt + book_d / 2 + 0.01f), {bt, book_h, book_d},
               plain(c), &mesh);
        bx += bt + 0.002f;
      }
    }
  }
  for (int i = 0; i < o.posters && span > 0.5f; ++i) {
    const float slot = span / o.posters;
    const float pw = std::min(slot - 0.1f, static_cast<float>(rng.Uniform(0.4, 0.8)));
    if (pw < 0.15f) break;
    const float ph = std::min(top - 1.3f, pw * static_cast<float>(rng.Uniform(0.7, 1.4)));
    const float x = lo + slot * (i + 0.5f) + static_cast<float>(rng.Uniform(-0.5, 0.5)) * (slot - pw - 0.1f) * 0.5f;
    const float y = static_cast<float>(rng.Uniform(1.25, std::max(1.25, top - 0.05 - ph)));
    const float f = 0.025f, d = 0.02f;
    // The picture, then a dark frame around it.
    AddQuad({x - pw / 2, y, d}, {x + pw / 2, y, d}, {x + pw / 2, y + ph, d}, {x - pw / 2, y + ph, d},
            picture(false), &mesh);
    const Surface frame = plain(rng.Uniform() < 0.5 ? Vector3f(0.08f, 0.08f, 0.08f) : Vector3f(0.75f, 0.6f, 0.35f));
    AddBox(At(x, y - f / 2, d / 2 + 0.002f), {pw + 2 * f, f, d + 0.004f}, frame, &mesh);
    AddBox(At(x, y + ph + f / 2, d / 2 + 0.002f), {pw + 2 * f, f, d + 0.004f}, frame, &mesh);
    AddBox(At(x - pw / 2 - f / 2, y + ph / 2, d / 2 + 0.002f), {f, ph, d + 0.004f}, frame, &mesh);
    AddBox(At(x + pw / 2 + f / 2, y + ph / 2, d / 2 + 0.002f), {f, ph, d + 0.004f}, frame, &mesh);
    // The backing board behind the picture.
    AddBox(At(x, y + ph / 2, d / 2 - 0.001f), {pw, ph, d - 0.002f}, plain({0.9f, 0.9f, 0.9f}), &mesh);
  }
  FinishMesh(&mesh);
  return mesh;
}

// ---------------------------------------------------------------------------------------------
// Furniture

Mesh MakeTable(const TableOptions& o) {
  assert(o.IsValid(nullptr));
  Mesh mesh;
  mesh.name = "table";
  const float h = static_cast<float>(o.height_m), t = static_cast<float>(o.top_thickness_m);
  const float sx = static_cast<float>(o.size_x_m), sz = static_cast<float>(o.size_z_m);
  const float lw = static_cast<float>(o.leg_width_m), inset = 0.03f;
  AddBox(At(0, h - t / 2, 0), {sx, t, sz}, Plain(o.color), &mesh);
  // Legs end inside the top (at its mid-plane), so no faces are coplanar.
  const float leg_h = h - t / 2;
  const Surface leg = Plain(Scaled(o.color, 0.85f));
  for (int i = 0; i < 4; ++i) {
    const float x = (i % 2 ? 1.0f : -1.0f) * (sx / 2 - inset - lw / 2);
    const float z = (i < 2 ? 1.0f : -1.0f) * (sz / 2 - inset - lw / 2);
    AddBox(At(x, leg_h / 2, z), {lw, leg_h, lw}, leg, &mesh);
  }
  FinishMesh(&mesh);
  return mesh;
}

Eigen::Vector3f ChairSeatTop(const ChairOptions& o) {
  return Vector3f(0.0f, static_cast<float>(o.seat_height_m), 0.0f);
}

Mesh MakeChair(const ChairOptions& o) {
  assert(o.IsValid(nullptr));
  Mesh mesh;
  mesh.name = "chair";
  const float sh = static_cast<float>(o.seat_height_m), st = static_cast<float>(o.seat_thickness_m);
  const float s = static_cast<float>(o.seat_size_m), lw = static_cast<float>(o.leg_width_m);
  const float bh = static_cast<float>(o.back_height_m);
  AddBox(At(0, sh - st / 2, 0), {s, st, s}, Plain(o.color), &mesh);
  const Surface leg = Plain(Scaled(o.color, 0.85f));
  for (int i = 0; i < 4; ++i) {
    const float x = (i % 2 ? 1.0f : -1.0f) * (s / 2 - lw / 2);
    const bool back = i >= 2;
    const float z = (back ? -1.0f : 1.0f) * (s / 2 - lw / 2);
    // Back legs rise to the top of the back rest; front legs end inside the seat.
    const float top = back ? sh + bh : sh - st / 2;
    AddBox(At(x, top / 2, z), {lw, top, lw}, leg, &mesh);
  }
  const float rest_h = std::min(0.2f, 0.6f * bh);
  AddBox(At(0, sh + bh - rest_h / 2 - 0.02f, -s / 2 + lw / 2), {s - lw, rest_h, 0.6f * lw}, Plain(o.color), &mesh);
  AddBox(At(0, sh + 0.5f * (bh - rest_h), -s / 2 + lw / 2), {s - lw, 0.04f, 0.5f * lw}, leg, &mesh);
  FinishMesh(&mesh);
  return mesh;
}

Eigen::Isometry3f ArticulatedProp::T_body_door(float angle_rad) const {
  return T_body_hinge * Eigen::AngleAxisf(angle_rad, hinge_axis);
}

ArticulatedProp MakeCupboard(const CupboardOptions& o) {
  assert(o.IsValid(nullptr));
  ArticulatedProp prop;
  prop.body.name = "cupboard_body";
  prop.door.name = "cupboard_door";
  const float sx = static_cast<float>(o.size_x_m), sy = static_cast<float>(o.size_y_m);
  const float sz = static_cast<float>(o.size_z_m), t = static_cast<float>(o.panel_thickness_m);
  const float plinth = 0.06f;
  const Surface panel = Plain(o.color), inner = Plain(Scaled(o.color, 0.9f));
  Mesh& b = prop.body;
  AddBox(At(-sx / 2 + t / 2, sy / 2, 0), {t, sy, sz}, panel, &b);
  AddBox(At(sx / 2 - t / 2, sy / 2, 0), {t, sy, sz}, panel, &b);
  AddBox(At(0, sy - t / 2, 0), {sx - 2 * t, t, sz}, panel, &b);
  AddBox(At(0, plinth + t / 2, 0), {sx - 2 * t, t, sz}, inner, &b);
  AddBox(At(0, plinth / 2, -0.02f), {sx - 2 * t, plinth, sz - 0.06f}, Plain(Scaled(o.color, 0.6f)), &b);
  AddBox(At(0, (plinth + sy) / 2, -sz / 2 + t / 4), {sx - 2 * t, sy - plinth - t, t / 2}, inner, &b);
  for (int i = 1; i <= o.shelves; ++i) {
    const float y = plinth + t + (sy - plinth - 2 * t) * i / (o.shelves + 1);
    AddBox(At(0, y, t / 4), {sx - 2 * t, t, sz - t / 2}, inner, &b);
  }
  // The door overlays the whole front; the hinge runs up its outer back edge so it swings
  // clear of the body.
  const float side = o.hinge_on_left ? 1.0f : -1.0f;
  prop.T_body_hinge = At(-side * sx / 2, 0.0f, sz / 2);
  prop.hinge_axis = Vector3f(0.0f, o.hinge_on_left ? -1.0f : 1.0f, 0.0f);
  prop.max_angle_rad = static_cast<float>(o.max_door_angle_rad);
  Mesh& d = prop.door;
  AddBox(At(side * sx / 2, sy / 2, t / 2), {sx, sy, t}, panel, &d);
  const Surface metal = Plain(Vector3f(0.7f, 0.7f, 0.68f));
  const float hx = side * (sx - 0.06f);
  AddBox(At(hx, std::min(1.05f, 0.55f * sy), t + 0.012f), {0.015f, 0.14f, 0.024f}, metal, &d);
  FinishMesh(&prop.body);
  FinishMesh(&prop.door);
  return prop;
}

// ---------------------------------------------------------------------------------------------
// Small objects

Mesh MakeSmallObject(const SmallObjectOptions& o) {
  assert(o.IsValid(nullptr));
  Mesh mesh;
  if (o.kind == SmallObjectOptions::Kind::kCup) {
    mesh.name = "cup";
    const float h = 0.10f, rb = 0.034f, rt = 0.04f, wall = 0.004f;
    // Outside up, over the rim, inside down; repeated points make the creases.
    const std::vector<Vector2f> profile = {
        {0.0f, 0.0f}, {rb, 0.0f}, {rb, 0.0f}, {rt, h}, {rt, h}, {rt - wall, h},
        {rt - wall, h}, {rb - wall, wall}, {rb - wall, wall}, {0.0f, wall}};
    AddRevolved(Isometry3f::Identity(), profile, 32, Plain(o.color), &mesh);
    // A handle on +X: two stubs and a grip, each a closed box reaching into the wall.
    const Surface handle = Plain(o.color);
    AddBox(At(rt + 0.008f, 0.075f, 0), {0.022f, 0.008f, 0.012f}, handle, &mesh);
    AddBox(At(rt + 0.006f, 0.028f, 0), {0.022f, 0.008f, 0.012f}, handle, &mesh);
    AddBox(At(rt + 0.017f, 0.0515f, 0), {0.008f, 0.055f, 0.012f}, handle, &mesh);
  } else {
    mesh.name = "remote";
    const float w = 0.045f, hh = 0.022f, l = 0.15f;
    AddBox(At(0, hh / 2, 0), {w, hh, l}, Plain(o.color), &mesh);
    // Buttons: slightly raised boxes in a grid, one red power button near the +Z end.
    AddBox(At(0, hh, l / 2 - 0.015f), {0.012f, 0.003f, 0.008f}, Plain({0.8f, 0.1f, 0.1f}), &mesh);
    for (int r = 0; r < 4; ++r)
      for (int c = 0; c < 3; ++c)
        AddBox(At((c - 1) * 0.012f, hh, l / 2 - 0.04f - r * 0.014f), {0.008f, 0.003f, 0.008f},
               Plain({0.75f, 0.75f, 0.75f}), &mesh);
  }
  FinishMesh(&mesh);
  return mesh;
}

Mesh MakeBottle(const BottleOptions& o) {
  assert(o.IsValid(nullptr));
  Mesh mesh;
  mesh.name = "bottle";
  const float H = static_cast<float>(o.height_m), R = static_cast<float>(o.radius_m);
  const float cap_h = 0.08f * H, neck_r = 0.4f * R, cap_r = 0.46f * R;
  const float body_top = 0.6f * H, neck_bottom = 0.8f * H, neck_top = H - cap_h;
  std::vector<Vector2f> profile = {{0.0f, 0.0f}, {0.9f * R, 0.0f}, {R, 0.04f * R}, {R, body_top}};
  // The shoulder: a quarter cosine from the body to the neck.
  constexpr int kShoulder = 8;
  for (int i = 1; i <= kShoulder; ++i) {
    const float t = static_cast<float>(i) / kShoulder;
    const float r = neck_r + (R - neck_r) * 0.5f * (1.0f + std::cos(static_cast<float>(kPi) * t));
    profile.push_back({r, body_top + (neck_bottom - body_top) * t});
  }
  profile.push_back({neck_r, neck_top + 0.004f});  // into the cap, hidden
  profile.push_back({neck_r, neck_top + 0.004f});
  profile.push_back({0.0f, neck_top + 0.004f});
  AddRevolved(Isometry3f::Identity(), profile, 32, Plain(o.color), &mesh);
  AddCylinder(At(0, neck_top, 0), cap_r, cap_h, 24, Plain(o.cap_color), &mesh);
  if (o.label) {
    // A closed ring a hair outside the body, so it shows over it without z-fighting.
    const float y0 = 0.2f * H, y1 = 0.48f * H, r1 = R * 1.004f + 0.0002f;
    const std::vector<Vector2f> ring = {{R, y0}, {r1, y0}, {r1, y0}, {r1, y1}, {r1, y1}, {R, y1}, {R, y1}, {R, y0}};
    AddRevolved(Isometry3f::Identity(), ring, 32, Plain(Vector3f(0.95f, 0.95f, 0.92f)), &mesh);
  }
  FinishMesh(&mesh);
  return mesh;
}

Mesh MakeBottle(const Eigen::Vector3f& color) {
  BottleOptions o;
  o.color = color;
  return MakeBottle(o);
}

// ---------------------------------------------------------------------------------------------
// Chessboard

namespace {
struct BoardLayout {
  float squares_w, squares_h, board_w, board_h, y_top, x_left, z_front;
};
BoardLayout Layout(const ChessboardOptions& o) {
  BoardLayout l;
  const auto s = static_cast<float>(o.square_m), b = static_cast<float>(o.border_m);
  l.squares_w = (o.inner_cols + 1) * s;
  l.squares_h = (o.inner_rows + 1) * s;
  l.board_w = l.squares_w + 2 * b;
  l.board_h = l.squares_h + 2 * b;
  l.x_left = -l.squares_w / 2;
  l.y_top = static_cast<float>(o.bottom_m) + b + l.squares_h;
  l.z_front = static_cast<float>(o.thickness_m) / 2;
  return l;
}
}  // namespace

Mesh MakeChessboard(const ChessboardOptions& o) {
  assert(o.IsValid(nullptr));
  Mesh mesh;
  mesh.name = "chessboard";
  const BoardLayout l = Layout(o);
  const auto s = static_cast<float>(o.square_m), t = static_cast<float>(o.thickness_m);
  const float y_bottom = static_cast<float>(o.bottom_m);
  const Vector3f white(0.98f, 0.98f, 0.98f), black(0.02f, 0.02f, 0.02f);
  AddBox(At(0, y_bottom + l.board_h / 2, 0), {l.board_w, l.board_h, t}, Plain(Vector3f(0.85f, 0.85f, 0.85f)),
         &mesh, false, 1u << kBoxPosZ);
  const float z = l.z_front, xl = -l.board_w / 2, xr = l.board_w / 2, yb = y_bottom, yt = y_bottom + l.board_h;
  const float x0 = l.x_left, x1 = l.x_left + l.squares_w, y1 = l.y_top, y0 = l.y_top - l.squares_h;
  if (o.border_m > 0) {
    const Surface w = Plain(white);
    AddQuad({xl, yb, z}, {x0, yb, z}, {x0, yt, z}, {xl, yt, z}, w, &mesh);   // left strip
    AddQuad({x1, yb, z}, {xr, yb, z}, {xr, yt, z}, {x1, yt, z}, w, &mesh);   // right strip
    AddQuad({x0, yb, z}, {x1, yb, z}, {x1, y0, z}, {x0, y0, z}, w, &mesh);   // bottom
    AddQuad({x0, y1, z}, {x1, y1, z}, {x1, yt, z}, {x0, yt, z}, w, &mesh);   // top
  }
  for (int j = 0; j <= o.inner_rows; ++j) {      // rows of squares from the top
    for (int i = 0; i <= o.inner_cols; ++i) {    // columns from the left
      const float qx0 = x0 + i * s, qx1 = qx0 + s, qy1 = y1 - j * s, qy0 = qy1 - s;
      AddQuad({qx0, qy0, z}, {qx1, qy0, z}, {qx1, qy1, z}, {qx0, qy1, z},
              Plain((i + j) % 2 == 0 ? black : white), &mesh);
    }
  }
  FinishMesh(&mesh);
  return mesh;
}

std::vector<Eigen::Vector3f> ChessboardCorners(const ChessboardOptions& o) {
  const BoardLayout l = Layout(o);
  const auto s = static_cast<float>(o.square_m);
  std::vector<Vector3f> corners;
  corners.reserve(static_cast<std::size_t>(o.inner_cols) * o.inner_rows);
  for (int r = 0; r < o.inner_rows; ++r)
    for (int c = 0; c < o.inner_cols; ++c)
      corners.emplace_back(l.x_left + (c + 1) * s, l.y_top - (r + 1) * s, l.z_front);
  return corners;
}

// ---------------------------------------------------------------------------------------------
// Robot

RobotBody MakeRobotBody(const RobotBodyOptions& o) {
  assert(o.IsValid(nullptr));
  RobotBody robot;
  Mesh& m = robot.mesh;
  m.name = "robot_body";
  const float H = static_cast<float>(o.height_m), rb = static_cast<float>(o.base_radius_m);
  const float hb = static_cast<float>(o.base_height_m), rc = static_cast<float>(o.column_radius_m);
  const float hw = static_cast<float>(o.head_width_m), hh = static_cast<float>(o.head_height_m);
  const float ms = static_cast<float>(o.marker_size_m);
  const float cam_h = 0.03f, head_d = 0.05f;
  const float head_top = H - cam_h, head_bottom = head_top - hh;
  const Surface shell = Plain(o.color), dark = Plain(Vector3f(0.08f, 0.08f, 0.09f));

  AddCylinder(Isometry3f::Identity(), rb, hb, 48, shell, &m);
  AddCylinder(At(0, 0, 0), rb * 1.01f, 0.05f, 48, dark, &m);  // bumper ring at the floor
  AddCylinder(At(0, hb - 0.01f, 0), rc, head_bottom - hb + 0.02f, 24, Plain(Vector3f(0.6f, 0.6f, 0.62f)), &m);
  // Screen head: a dark frame box with a lighter screen face in front.
  AddBox(At(0, head_bottom + hh / 2, 0), {hw, hh, head_d}, dark, &m);
  AddBox(At(0, head_bottom + hh / 2, head_d / 2 + 0.001f), {hw - 0.04f, hh - 0.04f, 0.002f},
         Plain(Vector3f(0.25f, 0.35f, 0.45f)), &m);
  AddBox(At(0, head_top + cam_h / 2 - 0.001f, 0.0f), {0.07f, cam_h + 0.002f, 0.03f}, dark, &m);  // webcam

  auto marker = [&](const Isometry3f& T_prop_marker) {
    AddMarker(T_prop_marker, ms, &m);
    robot.marker_centers_m.push_back(T_prop_marker * Vector3f(0, 0, 0.0006f));
    robot.marker_normals.push_back(T_prop_marker.linear() * Vector3f::UnitZ());
  };
  // Deck markers (facing up) in an arc at the front, like the Giraff's action buttons.
  const float deck_r = std::max(rc + ms, 0.62f * rb);
  for (int i = -2; i <= 2; ++i) {
    const float phi = 0.45f * static_cast<float>(i);
    Isometry3f T = At(deck_r * std::sin(phi), hb + 0.003f, deck_r * std::cos(phi));
    T.linear() = (Eigen::AngleAxisf(phi, Vector3f::UnitY()) * Eigen::AngleAxisf(-0.5f * static_cast<float>(kPi), Vector3f::UnitX()))
                     .toRotationMatrix();
    marker(T);
  }
  // A plate on the column's front with two markers (facing +Z).
  const float plate_h = 2.8f * ms, plate_w = 1.8f * ms, plate_y = hb + 0.45f * (head_bottom - hb);
  AddBox(At(0, plate_y, rc + 0.005f), {plate_w, plate_h, 0.01f}, shell, &m);
  marker(At(0, plate_y + 0.7f * ms, rc + 0.01f + 0.003f));
  marker(At(0, plate_y - 0.7f * ms, rc + 0.01f + 0.003f));
  // Two on the head frame's back (facing -Z), seen by a camera looking back over the head.
  for (float sx : {-1.0f, 1.0f}) {
    Isometry3f T = At(sx * (hw / 2 - 0.75f * ms), head_bottom + hh / 2, -head_d / 2 - 0.003f);
    T.linear() = Eigen::AngleAxisf(static_cast<float>(kPi), Vector3f::UnitY()).toRotationMatrix();
    marker(T);
  }
  FinishMesh(&m);
  return robot;
}

// ---------------------------------------------------------------------------------------------
// Registry

namespace {

struct Param {
  std::string name;
  std::variant<double*, int*, bool*, std::uint64_t*> target;
  double scale = 1.0;  // scenario value * scale = options value (degrees to radians)
};

struct Binding {
  std::vector<Param> params;
  Eigen::Vector3f* color = nullptr;  // null: the kind takes no colour
};

// Every kind: options it binds, and the builder that turns them into meshes.
struct Kind {
  std::function<void(Binding*)> bind;   // binds into the kind's own options object
  std::function<bool(PropMeshes*, std::string*)> build;
};

template <typename Options>
bool ValidOr(const Options& o, std::string* error) {
  return o.IsValid(error);
}

PropPart Part(Mesh mesh) {
  PropPart p;
  p.mesh = std::move(mesh);
  return p;
}

// The table of kinds, bound to option objects it owns (one Registry per MakeProp call, so
// calls never share state).
struct Registry {
  FloorOptions floor;
  WallsOptions walls;
  BackgroundClutterOptions clutter;
  TableOptions table;
  ChairOptions chair;
  CupboardOptions cupboard;
  SmallObjectOptions cup, remote;
  BottleOptions bottle;
  ChessboardOptions chessboard;
  RobotBodyOptions robot;
  bool floor_tiles = false;

  std::map<std::string, Kind> kinds;

  Registry() {
    remote.kind = SmallObjectOptions::Kind::kRemote;
    remote.color = Eigen::Vector3f(0.12f, 0.12f, 0.13f);
    kinds["floor"] = {[this](Binding* b) {
                        b->params = {{"size_x_m", &floor.size_x_m}, {"size_z_m", &floor.size_z_m},
                                     {"tile_period_m", &floor.tile_period_m}, {"texels_per_m", &floor.texels_per_m},
                                     {"plank_width_m", &floor.plank_width_m}, {"tile_size_m", &floor.tile_size_m},
                                     {"tiles", &floor_tiles}, {"seed", &floor.seed}};
                        b->color = &floor.color;
                      },
                      [this](PropMeshes* out, std::string* e) {
                        floor.pattern = floor_tiles ? FloorOptions::Pattern::kTiles : FloorOptions::Pattern::kPlanks;
                        if (!ValidOr(floor, e)) return false;
                        out->parts.push_back(Part(MakeFloor(floor)));
                        return true;
                      }};
    kinds["walls"] = {[this](Binding* b) {
                        b->params = {{"size_x_m", &walls.size_x_m}, {"size_z_m", &walls.size_z_m},
                                     {"height_m", &walls.height_m}, {"ceiling", &walls.ceiling},
                                     {"floor", &walls.floor}, {"baseboards", &walls.baseboards},
                                     {"window", &walls.window}, {"door", &walls.door}};
                        b->color = &walls.color;
                      },
                      [this](PropMeshes* out, std::string* e) {
                        if (!ValidOr(walls, e)) return false;
                        out->parts.push_back(Part(MakeWalls(walls)));
                        return true;
                      }};
    kinds["background_clutter"] = {
        [this](Binding* b) {
          b->params = {{"width_m", &clutter.width_m}, {"height_m", &clutter.height_m},
                       {"posters", &clutter.posters}, {"shelves", &clutter.shelves},
                       {"panels", &clutter.panels}, {"seed", &clutter.seed}};
        },
        [this](PropMeshes* out, std::string* e) {
          if (!ValidOr(clutter, e)) return false;
          out->parts.push_back(Part(MakeBackgroundClutter(clutter)));
          return true;
        }};
    kinds["table"] = {[this](Binding* b) {
                        b->params = {{"height_m", &table.height_m}, {"size_x_m", &table.size_x_m},
                                     {"size_z_m", &table.size_z_m}, {"top_thickness_m", &table.top_thickness_m},
                                     {"leg_width_m", &table.leg_width_m}};
                        b->color = &table.color;
                      },
                      [this](PropMeshes* out, std::string* e) {
                        if (!ValidOr(table, e)) return false;
                        out->parts.push_back(Part(MakeTable(table)));
                        return true;
                      }};
    kinds["chair"] = {[this](Binding* b) {
                        b->params = {{"seat_height_m", &chair.seat_height_m}, {"seat_size_m", &chair.seat_size_m},
                                     {"seat_thickness_m", &chair.seat_thickness_m},
                                     {"back_height_m", &chair.back_height_m}, {"leg_width_m", &chair.leg_width_m}};
                        b->color = &chair.color;
                      },
                      [this](PropMeshes* out, std::string* e) {
                        if (!ValidOr(chair, e)) return false;
                        out->parts.push_back(Part(MakeChair(chair)));
                        return true;
                      }};
    kinds["cupboard"] = {[this](Binding* b) {
                           b->params = {{"size_x_m", &cupboard.size_x_m}, {"size_y_m", &cupboard.size_y_m},
                                        {"size_z_m", &cupboard.size_z_m},
                                        {"panel_thickness_m", &cupboard.panel_thickness_m},
                                        {"shelves", &cupboard.shelves}, {"hinge_on_left", &cupboard.hinge_on_left},
                                        {"door_angle_deg", &cupboard.door_angle_rad, kPi / 180.0},
                                        {"max_door_angle_deg", &cupboard.max_door_angle_rad, kPi / 180.0}};
                           b->color = &cupboard.color;
                         },
                         [this](PropMeshes* out, std::string* e) {
                           if (!ValidOr(cupboard, e)) return false;
                           ArticulatedProp prop = MakeCupboard(cupboard);
                           out->parts.push_back(Part(std::move(prop.body)));
                           PropPart door = Part(std::move(prop.door));
                           door.T_prop_part = prop.T_body_door(static_cast<float>(cupboard.door_angle_rad));
                           out->parts.push_back(std::move(door));
                           out->door_part = 1;
                           prop.body = Mesh();
                           prop.door = Mesh();
                           out->hinge = std::move(prop);
                           return true;
                         }};
    auto small = [this](SmallObjectOptions* opt) {
      return Kind{[opt](Binding* b) { b->color = &opt->color; },
                  [opt](PropMeshes* out, std::string* e) {
                    if (!ValidOr(*opt, e)) return false;
                    out->parts.push_back(Part(MakeSmallObject(*opt)));
                    return true;
                  }};
    };
    kinds["cup"] = small(&cup);
    kinds["small_object"] = small(&cup);
    kinds["remote"] = small(&remote);
    kinds["bottle"] = {[this](Binding* b) {
                         b->params = {{"height_m", &bottle.height_m}, {"radius_m", &bottle.radius_m},
                                      {"label", &bottle.label}};
                         b->color = &bottle.color;
                       },
                       [this](PropMeshes* out, std::string* e) {
                         if (!ValidOr(bottle, e)) return false;
                         out->parts.push_back(Part(MakeBottle(bottle)));
                         return true;
                       }};
    kinds["chessboard"] = {[this](Binding* b) {
                             b->params = {{"inner_cols", &chessboard.inner_cols}, {"inner_rows", &chessboard.inner_rows},
                                          {"square_m", &chessboard.square_m}, {"border_m", &chessboard.border_m},
                                          {"thickness_m", &chessboard.thickness_m}, {"bottom_m", &chessboard.bottom_m}};
                           },
                           [this](PropMeshes* out, std::string* e) {
                             if (!ValidOr(chessboard, e)) return false;
                             out->parts.push_back(Part(MakeChessboard(chessboard)));
                             out->points_m = ChessboardCorners(chessboard);
                             return true;
                           }};
    kinds["robot_body"] = {[this](Binding* b) {
                             b->params = {{"height_m", &robot.height_m}, {"base_radius_m", &robot.base_radius_m},
                                          {"base_height_m", &robot.base_height_m},
                                          {"column_radius_m", &robot.column_radius_m},
                                          {"head_width_m", &robot.head_width_m},
                                          {"head_height_m", &robot.head_height_m},
                                          {"marker_size_m", &robot.marker_size_m}};
                             b->color = &robot.color;
                           },
                           [this](PropMeshes* out, std::string* e) {
                             if (!ValidOr(robot, e)) return false;
                             RobotBody body = MakeRobotBody(robot);
                             out->parts.push_back(Part(std::move(body.mesh)));
                             out->points_m = std::move(body.marker_centers_m);
                             return true;
                           }};
  }
};

std::string Join(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v) s += (s.empty() ? "" : ", ") + x;
  return s.empty() ? "(none)" : s;
}

bool Assign(const Param& p, double value, std::string* error) {
  auto fail = [&](const std::string& m) {
    if (error) *error = "parameter '" + p.name + "' " + m;
    return false;
  };
  if (!std::isfinite(value)) return fail("must be a finite number");
  if (auto* d = std::get_if<double*>(&p.target)) {
    **d = value * p.scale;
  } else if (auto* i = std::get_if<int*>(&p.target)) {
    if (value != std::floor(value) || std::fabs(value) > 1e6) return fail("must be a whole number");
    **i = static_cast<int>(value);
  } else if (auto* b = std::get_if<bool*>(&p.target)) {
    if (value != 0.0 && value != 1.0) return fail("must be 0 or 1");
    **b = value != 0.0;
  } else if (auto* u = std::get_if<std::uint64_t*>(&p.target)) {
    if (value != std::floor(value) || value < 0 || value > 9007199254740992.0)
      return fail("must be a whole number >= 0");
    **u = static_cast<std::uint64_t>(value);
  }
  return true;
}

}  // namespace

std::vector<std::string> PropKinds() {
  Registry r;
  std::vector<std::string> names;
  for (const auto& [name, kind] : r.kinds) names.push_back(name);
  return names;  // std::map iterates sorted
}

std::vector<std::string> PropParams(const std::string& kind) {
  Registry r;
  auto it = r.kinds.find(kind);
  if (it == r.kinds.end()) return {};
  Binding b;
  it->second.bind(&b);
  std::vector<std::string> names;
  for (const auto& p : b.params) names.push_back(p.name);
  std::sort(names.begin(), names.end());
  return names;
}

bool MakeProp(const std::string& kind, const std::map<std::string, double>& params,
              const std::optional<Eigen::Vector3d>& color, PropMeshes* out, std::string* error) {
  assert(out);
  Registry r;
  auto it = r.kinds.find(kind);
  if (it == r.kinds.end()) {
    if (error) *error = "unknown prop kind '" + kind + "'; valid kinds: " + Join(PropKinds());
    return false;
  }
  Binding b;
  it->second.bind(&b);
  for (const auto& [name, value] : params) {
    auto p = std::find_if(b.params.begin(), b.params.end(), [&](const Param& x) { return x.name == name; });
    if (p == b.params.end()) {
      if (error) *error = "prop kind '" + kind + "' has no parameter '" + name + "'; valid: " + Join(PropParams(kind));
      return false;
    }
    std::string why;
    if (!Assign(*p, value, &why)) {
      if (error) *error = "prop kind '" + kind + "': " + why;
      return false;
    }
  }
  if (color) {
    if (!b.color) {
      if (error) *error = "prop kind '" + kind + "' takes no color";
      return false;
    }
    const Eigen::Vector3f c = color->cast<float>();
    std::string why;
    if (!CheckColor(c, "color", &why)) {
      if (error) *error = "prop kind '" + kind + "': " + why;
      return false;
    }
    *b.color = c;
  }
  PropMeshes result;
  std::string why;
  if (!it->second.build(&result, &why)) {
    if (error) *error = "prop kind '" + kind + "': " + why;
    return false;
  }
  *out = std::move(result);
  return true;
}

}  // namespace posebench::sim
