// posebench_object_colours: trains paper 002's object colour classes (section II-B, eq. 1-2;
// algorithms/skin_tracker/colour_classes.h) from rendered bottles and people, and writes them as
// the C++ table the skin tracker compiles in (algorithms/skin_tracker/object_colour_table.inc).
// Offline only: the tracker never runs this, and never sees ground truth.
//
// How: `samples` bar scenes, each drawn from a seeded stream: a bar counter (height and wood
// colour random) with three bottles, each of a random family of the bar's stock (BarStock(): the
// tracker's declared knowledge) with its colour jittered around the family's nominal one (each
// channel x U(0.85, 1.15), the whole x U(0.8, 1.2)), random size, yaw and label; a bottle stands
// on the counter, or (30 % each) is held in front of a customer's chest or stands on a shelf
// behind one, partly hidden by the body. One or two customers of random presets, clothes and
// hair behind the bar doing a random clip; a Kinect v1 at 0.6 - 3 m from the bar, random height
// and bearing; random light (ambient and directional levels, direction, colour from cool to warm
// white as a camera without white balance sees 3000 - 6500 K, the sensor's exposure). Each scene
// is rendered twice with identical everything except the bottles' colours (the second time pure
// red, green and blue markers, one per bottle): a pixel whose exact colour differs and which is
// pure marker i in the second render is bottle i's glass (blended edges, labels and caps are
// left out). Person pixels count towards "other", the room's at kBackgroundWeight (what a
// background model lets through when the light changes). Colours are those of the noisy sensor
// image, so its noise is in the table.
// Then per class a histogram over colour cells, smoothed (Gaussian of kSmoothingCells in each
// brightness level's chromaticity plane, hue wrapping round; (1 2 1) across levels), the "other"
// histogram plus kPseudoCount pixels in every cell (a colour never seen in training is more
// probably some unknown foreground than a bottle), normalised to P(x | c_j); P(c_j) is class j's
// share of the training foreground pixels. The table keeps the cells where some object class's
// posterior reaches kMinPosterior (elsewhere every object's likelihood is 0).
//
// Held-out check: `heldout` further scenes from another stream (new bottles of each family, new
// people and light) classified by the table as written (most probable of the N + 1 classes, as
// ColourClassModel assigns without skin): per family the fraction of its glass pixels given to
// it, and the fraction of person pixels any bottle class takes, and of the people's skin (a
// third render with the skin a green marker). Both colour spaces are trained and checked;
// --space chooses the one written. 400 + 100 scenes take about 4 minutes of one core (3.4 min
// user time measured; 6.5 min wall on a busy 2-core machine).
//
// Clothes are random colours here; the built-in presets' own shirts (blue, red, green) are
// bottle colours, which no colour model tells apart (colour_classes.h).
//
//   posebench_object_colours --out algorithms/skin_tracker/object_colour_table.inc [--samples N]
//       [--heldout N] [--seed S] [--space rg|hsv]
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "algorithms/common/random.h"
#include "algorithms/skin_tracker/colour_classes.h"
#include "sim/avatar/avatar_preset.h"
#include "sim/scenario/scenario.h"
#include "sim/text_file.h"
#include "sim/world.h"

namespace {

using posebench::common::Random;
namespace sim = posebench::sim;
namespace st = posebench::skin_tracker;

constexpr int kMinSum = 45;                 // R + G + B below this has no chromaticity (as the skin model)
constexpr double kBackgroundWeight = 0.05;  // room pixels' weight in "other"
constexpr double kPseudoCount = 2.0;        // "other" pixels added to every cell
constexpr double kSmoothingCells = 1.0;     // Gaussian sigma, chromaticity (or hue / saturation) cells
constexpr int kFramesPerSample = 3;
constexpr int kBottlesPerScene = 3;         // one marker colour each: pure red, green, blue
// Cells where no object class's posterior reaches this are left out (every object 0 there):
// far below any blob threshold, they only widen the table.
constexpr double kMinPosterior = 0.02;
// A pixel is glass when changing the bottle's colour moves a channel of its exact colour by more.
constexpr int kGlassDifference = 6;
// Light level (ambient + directional, times exposure) below which a scene counts as dim.
constexpr double kDimLight = 0.6;

constexpr std::array<st::ObjectColourSpace, 2> kSpaces = {st::ObjectColourSpace::kChromaBrightness,
                                                          st::ObjectColourSpace::kHueSaturationValue};
const char* SpaceName(st::ObjectColourSpace s) {
  return s == st::ObjectColourSpace::kChromaBrightness ? "rg" : "hsv";
}

std::string Rgb(const Eigen::Vector3d& c) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "[%.4f, %.4f, %.4f]", c.x(), c.y(), c.z());
  return buf;
}

Eigen::Vector3d RandomColour(Random* r) { return {r->Uniform(0.03, 0.97), r->Uniform(0.03, 0.97), r->Uniform(0.03, 0.97)}; }

struct Bottle {
  int family = 0;
  Eigen::Vector3d colour;
  std::string placement;  // the YAML line without the colour
};

struct Scene {
  std::vector<Bottle> bottles;
  double light_level = 1.0;  // (ambient + directional) * exposure
  std::string before_bottles, after_bottles;
  std::vector<Eigen::Vector3d> skins;  // per person; kSkinSlot in before_bottles marks where
};
// Where a person's skin colour goes in the scene's text (the held-out check's third render
// paints it a marker).
constexpr const char* kSkinSlot = "@SKIN@";

// One scene, drawn from r. The bottles' colours are written by Text so that the marker render
// differs from the true one in nothing else.
Scene MakeScene(Random r) {
  const std::vector<sim::AvatarPreset>& presets = sim::AvatarPresets();
  const std::vector<st::ObjectColourFamily>& stock = st::BarStock();
  Scene scene;
  const double ambient = r.Uniform(0.1, 0.6), directional = r.Uniform(0.1, 1.0), exposure = r.Uniform(0.8, 1.25);
  scene.light_level = (ambient + directional) * exposure;
  // The light's colour: from cool to warm white (the skin prior's recipe), a little jitter.
  const double warmth = r.Uniform(-1.0, 1.0);
  Eigen::Vector3d tint(1.0 + 0.15 * warmth, 1.0, 1.0 - 0.15 * warmth);
  for (int c = 0; c < 3; ++c) tint[c] *= r.Uniform(0.97, 1.03);
  const Eigen::Vector3d to_light(r.Uniform(-1, 1), r.Uniform(0.2, 1.0), r.Uniform(-1, 1));
  const double bar_h = r.Uniform(0.9, 1.1);
  const Eigen::Vector3d wood(r.Uniform(0.15, 0.5), r.Uniform(0.1, 0.35), r.Uniform(0.05, 0.25));
  const char* clips[] = {"stand", "wave", "raise_hand", "hand_to_face", "point_sideways", "turn_torso", "stretch"};
  const char* patterns[] = {"plain", "stripes", "checks", "noise"};
  const char* hairs[] = {"none", "short", "long"};
  std::ostringstream s;
  s << "fps: 15\nframes: 45\nseed: " << (r.NextU32() >> 1) << "\n"
    << "light:\n  ambient_rgb: " << Rgb(ambient * tint) << "\n  directional_rgb: " << Rgb(directional * tint)
    << "\n  direction_to_light: " << Rgb(to_light) << "\n"
    << "people:\n";
  const int people = 1 + static_cast<int>(r.UniformInt(2));
  std::vector<Eigen::Vector2d> where;  // x, z of each customer
  for (int p = 0; p < people; ++p) {
    const sim::AvatarPreset& preset = presets[r.UniformInt(static_cast<std::uint32_t>(presets.size()))];
    const double x = people == 1 ? r.Uniform(-0.4, 0.4) : (p == 0 ? r.Uniform(-0.8, -0.3) : r.Uniform(0.3, 0.8));
    const double z = r.Uniform(-0.9, -0.4);
    where.emplace_back(x, z);
    Eigen::Vector3d hair = RandomColour(&r);
    if (r.Uniform() < 0.5) hair = presets[r.UniformInt(static_cast<std::uint32_t>(presets.size()))].look.hair_rgb.cast<double>();
    scene.skins.push_back(preset.look.skin_rgb.cast<double>());
    s << "  - preset: " << preset.name << "\n    start: {x_m: " << x << ", z_m: " << z
      << ", yaw_deg: " << r.Uniform(-40, 40) << "}\n"
      << "    look:\n      skin_rgb: " << kSkinSlot << "\n      shirt_rgb: " << Rgb(RandomColour(&r)) << "\n      shirt_rgb2: " << Rgb(RandomColour(&r))
      << "\n      shirt_pattern: " << patterns[r.UniformInt(4)] << "\n      sleeves: " << (r.Uniform() < 0.5 ? "short" : "long")
      << "\n      trousers_rgb: " << Rgb(RandomColour(&r)) << "\n      hair_rgb: " << Rgb(hair)
      << "\n      hair: " << hairs[r.UniformInt(3)] << "\n"
      << "    motion:\n      - {clip: " << clips[r.UniformInt(7)] << ", duration_s: 3}\n";
  }
  s << "props:\n  - {kind: table, position_m: [0, 0, 0], params: {height_m: " << bar_h
    << ", size_x_m: 3.0, size_z_m: 0.5, top_thickness_m: 0.05, leg_width_m: 0.08}, color_rgb: " << Rgb(wood) << "}\n";
  scene.before_bottles = s.str();
  for (int b = 0; b < kBottlesPerScene; ++b) {
    Bottle bottle;
    bottle.family = static_cast<int>(r.UniformInt(static_cast<std::uint32_t>(stock.size())));
    const auto& n = stock[static_cast<std::size_t>(bottle.family)].nominal_rgb;
    const double whole = r.Uniform(0.8, 1.2);
    for (int c = 0; c < 3; ++c) bottle.colour[c] = std::clamp(n[static_cast<std::size_t>(c)] * whole * r.Uniform(0.85, 1.15), 0.0, 1.0);
    const double h = r.Uniform(0.2, 0.34), radius = r.Uniform(0.028, 0.045);
    const int label = r.Uniform() < 0.6 ? 1 : 0;
    const Eigen::Vector2d& person = where[r.UniformInt(static_cast<std::uint32_t>(where.size()))];
    const double u = r.Uniform();
    Eigen::Vector3d at(r.Uniform(-0.8, 0.8), bar_h, r.Uniform(-0.15, 0.15));  // on the counter
    if (b > 0 && u < 0.3) {
      at = {person.x() + r.Uniform(-0.2, 0.2), r.Uniform(0.9, 1.25), person.y() + r.Uniform(0.2, 0.3)};  // held
    } else if (b > 0 && u < 0.6) {
      at = {person.x() + r.Uniform(-0.3, 0.3), r.Uniform(0.9, 1.4), person.y() - r.Uniform(0.35, 0.6)};  // behind
    }
    std::ostringstream line;
    line << "  - {kind: bottle, position_m: " << Rgb(at) << ", yaw_deg: " << r.Uniform(0, 360) << ", params: {height_m: " << h
         << ", radius_m: " << radius << ", label: " << label << "}, color_rgb: ";
    bottle.placement = line.str();
    scene.bottles.push_back(bottle);
  }
  // The camera: the robot bartender's side of the counter (+Z), looking at the customers.
  const double d = r.Uniform(0.6, 3.0), bearing = r.Uniform(-0.5, 0.5);
  std::ostringstream c;
  c << "cameras:\n  - name: kinect\n    model: kinect_v1\n    position_m: "
    << Rgb({d * std::sin(bearing), r.Uniform(1.2, 1.8), d * std::cos(bearing)}) << "\n    look_at_m: ["
    << r.Uniform(-0.3, 0.3) << ", " << r.Uniform(1.0, 1.4) << ", -0.3]\n"
    << "    sensor: {depth: false, exposure_gain: " << exposure << "}\n";
  scene.after_bottles = c.str();
  return scene;
}

std::string Text(const Scene& scene, bool markers, bool skin_marker = false) {
  std::string t;
  // The people's skin: their presets' own, or a green marker no preset's skin is.
  std::size_t at = 0;
  for (const Eigen::Vector3d& skin : scene.skins) {
    const std::size_t slot = scene.before_bottles.find(kSkinSlot, at);
    t += scene.before_bottles.substr(at, slot - at) + Rgb(skin_marker ? Eigen::Vector3d(0.0, 1.0, 0.0) : skin);
    at = slot + std::string(kSkinSlot).size();
  }
  t += scene.before_bottles.substr(at);
  for (std::size_t b = 0; b < scene.bottles.size(); ++b) {
    Eigen::Vector3d colour = scene.bottles[b].colour;
    if (markers) colour = Eigen::Vector3d::Unit(static_cast<Eigen::Index>(b));  // bottle 0 red, 1 green, 2 blue
    t += scene.bottles[b].placement + Rgb(colour) + "}\n";
  }
  return t + scene.after_bottles;
}

bool Render(const std::string& text, const std::vector<int>& frames, std::vector<sim::WorldFrame>* out, std::string* error) {
  sim::Scenario scenario;
  if (!sim::ParseScenario(text, "object_colours.yaml", &scenario, error)) return false;
  auto world = sim::World::Create(scenario, sim::WorldOptions{}, error);
  if (!world) return false;
  out->resize(frames.size());
  for (std::size_t k = 0; k < frames.size(); ++k) world->RenderFrame(frames[k], &(*out)[k]);
  return true;
}

// Per pixel of a scene's frames: what it truly is (family index, then person, room, or skip),
// its noisy colour and, with find_skin, whether it is a person's skin (a third render with the
// skin a green marker; the same rule as the glass).
constexpr int kSkip = -1;
template <typename Visit>
bool VisitScene(const Scene& scene, bool find_skin, Visit&& visit, std::string* error) {
  std::vector<int> frames;
  for (int k = 0; k < kFramesPerSample; ++k) frames.push_back(5 + k * 17);
  std::vector<sim::WorldFrame> a, b, skin;
  if (!Render(Text(scene, false), frames, &a, error) || !Render(Text(scene, true), frames, &b, error)) return false;
  if (find_skin && !Render(Text(scene, false, true), frames, &skin, error)) return false;
  const int families = static_cast<int>(st::BarStock().size());
  for (std::size_t k = 0; k < frames.size(); ++k) {
    const sim::CameraFrame& ca = a[k].cameras[0];
    const sim::CameraFrame& cb = b[k].cameras[0];
    for (int y = 0; y < ca.bgr.rows; ++y) {
      const auto* noisy = ca.bgr.ptr<cv::Vec3b>(y);
      const auto* ea = ca.exact.bgr.ptr<cv::Vec3b>(y);
      const auto* eb = cb.exact.bgr.ptr<cv::Vec3b>(y);
      const auto* person = ca.exact.person_id.ptr<std::uint8_t>(y);
      const auto* es = find_skin ? skin[k].cameras[0].exact.bgr.ptr<cv::Vec3b>(y) : nullptr;
      for (int x = 0; x < ca.bgr.cols; ++x) {
        int diff = 0;
        for (int c = 0; c < 3; ++c) diff = std::max(diff, std::abs(ea[x][c] - eb[x][c]));
        int truth;
        if (diff > kGlassDifference) {
          // Marker i (RGB order) is BGR channel 2 - i: pure when the other two are under a fifth of it.
          truth = kSkip;
          for (int i = 0; i < kBottlesPerScene; ++i) {
            const int ch = 2 - i, o1 = (ch + 1) % 3, o2 = (ch + 2) % 3;
            if (eb[x][ch] > 0 && 5 * std::max(eb[x][o1], eb[x][o2]) <= eb[x][ch]) truth = scene.bottles[static_cast<std::size_t>(i)].family;
          }
        } else {
          truth = person[x] != 0 ? families : families + 1;
        }
        if (truth == kSkip) continue;
        bool is_skin = false;
        if (es && truth == families) {
          int d = 0;
          for (int c = 0; c < 3; ++c) d = std::max(d, std::abs(ea[x][c] - es[x][c]));
          is_skin = d > kGlassDifference && 5 * std::max(es[x][0], es[x][2]) <= es[x][1];
        }
        visit(truth, is_skin, noisy[x]);
      }
    }
  }
  return true;
}

// A histogram over a space's cells as a (level, a, b) grid: brightness level, then the two
// chromaticity axes (r, g) or (hue, saturation).
struct Grid {
  int levels, na, nb;
  bool wrap_a;  // hue wraps round
};
Grid GridOf(st::ObjectColourSpace s) {
  if (s == st::ObjectColourSpace::kChromaBrightness) return {st::kBrightnessBins, st::kChromaBins, st::kChromaBins, false};
  return {st::kValueBins, st::kHueBins, st::kSaturationBins, true};
}

// Gaussian (sigma kSmoothingCells, radius 3) along a and b in each level, then (1 2 1) across
// levels normalised by the weights present.
std::vector<double> Smooth(const std::vector<double>& h, const Grid& g) {
  std::array<double, 7> w{};
  double ws = 0.0;
  for (int i = -3; i <= 3; ++i) ws += (w[static_cast<std::size_t>(i + 3)] = std::exp(-0.5 * i * i / (kSmoothingCells * kSmoothingCells)));
  for (double& v : w) v /= ws;
  const auto at = [&](int l, int a, int b) { return static_cast<std::size_t>((l * g.na + a) * g.nb + b); };
  std::vector<double> t1(h.size(), 0.0), t2(h.size(), 0.0), out(h.size(), 0.0);
  for (int l = 0; l < g.levels; ++l) {
    for (int a = 0; a < g.na; ++a) {
      for (int b = 0; b < g.nb; ++b) {
        double sum = 0.0;
        for (int i = -3; i <= 3; ++i) {
          int aa = a + i;
          if (g.wrap_a) aa = (aa + g.na) % g.na;
          if (aa < 0 || aa >= g.na) continue;
          sum += w[static_cast<std::size_t>(i + 3)] * h[at(l, aa, b)];
        }
        t1[at(l, a, b)] = sum;
      }
    }
    for (int a = 0; a < g.na; ++a) {
      for (int b = 0; b < g.nb; ++b) {
        double sum = 0.0;
        for (int i = -3; i <= 3; ++i) {
          const int bb = b + i;
          if (bb < 0 || bb >= g.nb) continue;
          sum += w[static_cast<std::size_t>(i + 3)] * t1[at(l, a, bb)];
        }
        t2[at(l, a, b)] = sum;
      }
    }
  }
  for (int l = 0; l < g.levels; ++l) {
    for (int a = 0; a < g.na; ++a) {
      for (int b = 0; b < g.nb; ++b) {
        double sum = 2.0 * t2[at(l, a, b)], weight = 2.0;
        if (l > 0) { sum += t2[at(l - 1, a, b)]; weight += 1.0; }
        if (l + 1 < g.levels) { sum += t2[at(l + 1, a, b)]; weight += 1.0; }
        out[at(l, a, b)] = sum / weight;
      }
    }
  }
  return out;
}

// The value as the table prints it (likelihood in parts per million), read back, so that the
// held-out check sees exactly the committed table.
std::string PpmText(double likelihood) {
  const double ppm = likelihood * 1e6;
  if (ppm < 0.005) return "0";
  char buf[32];
  std::snprintf(buf, sizeof buf, ppm >= 100.0 ? "%.0f" : (ppm >= 1.0 ? "%.2f" : "%.3f"), ppm);
  return buf;
}

struct Trained {
  st::ColourClassTable table;
  std::vector<int> cells;             // kept, ascending
  std::vector<std::string> ppm_text;  // per kept cell, per class: as printed
};

// counts[class][cell]: N families, then "other".
Trained Train(st::ObjectColourSpace space, const std::vector<std::vector<double>>& counts) {
  const Grid g = GridOf(space);
  const std::vector<st::ObjectColourFamily>& stock = st::BarStock();
  const std::size_t classes = counts.size(), cells = static_cast<std::size_t>(st::NumColourCells(space));
  Trained t;
  t.table.space = space;
  t.table.min_sum = kMinSum;
  double total = 0.0;
  std::vector<double> mass(classes, 0.0);
  for (std::size_t j = 0; j < classes; ++j) {
    for (double v : counts[j]) mass[j] += v;
    total += mass[j];
  }
  std::vector<std::vector<double>> likelihood(classes);
  for (std::size_t j = 0; j < classes; ++j) {
    t.table.names.push_back(j + 1 < classes ? stock[j].name : "other");
    t.table.priors.push_back(mass[j] / total);
    likelihood[j] = Smooth(counts[j], g);
    if (j + 1 == classes) {
      for (double& v : likelihood[j]) v += kPseudoCount;
    }
    double sum = 0.0;
    for (double v : likelihood[j]) sum += v;
    for (double& v : likelihood[j]) v = sum > 0.0 ? v / sum : 0.0;
  }
  // Round the priors to what the table prints, renormalised by the last.
  double prior_sum = 0.0;
  for (std::size_t j = 0; j + 1 < classes; ++j) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.6f", t.table.priors[j]);
    t.table.priors[j] = std::strtod(buf, nullptr);
    prior_sum += t.table.priors[j];
  }
  t.table.priors.back() = 1.0 - prior_sum;
  t.table.likelihood.assign(classes, std::vector<float>(cells, 0.0f));
  for (std::size_t c = 0; c < cells; ++c) {
    double evidence = 0.0, best = 0.0;
    for (std::size_t j = 0; j < classes; ++j) evidence += likelihood[j][c] * t.table.priors[j];
    for (std::size_t j = 0; j + 1 < classes; ++j) best = std::max(best, likelihood[j][c] * t.table.priors[j] / evidence);
    if (!(evidence > 0.0) || best < kMinPosterior) continue;
    t.cells.push_back(static_cast<int>(c));
    for (std::size_t j = 0; j < classes; ++j) {
      t.ppm_text.push_back(PpmText(likelihood[j][c]));
      // As the library reads the table: a float in ppm times 1e-6f.
      t.table.likelihood[j][c] = std::strtof(t.ppm_text.back().c_str(), nullptr) * 1e-6f;
    }
  }
  return t;
}

int Usage(const char* why) {
  std::cerr << (why ? std::string("posebench_object_colours: ") + why + "\n" : "")
            << "usage: posebench_object_colours --out FILE [--samples N (400)] [--heldout N (100)] [--seed S (1)]\n"
               "                                [--space rg|hsv (rg)]\n"
               "Trains paper 002's object colour classes (the bar's bottle families and 'other') from\n"
               "rendered bottles and people, prints their held-out confusion in both colour spaces and\n"
               "writes the chosen one as a C++ table (algorithms/skin_tracker/object_colour_table.inc).\n";
  return why ? 2 : 0;
}

}  // namespace

int main(int argc, char** argv) {
  std::string out_path;
  int samples = 400, heldout = 100;
  std::uint64_t seed = 1;
  st::ObjectColourSpace write_space = st::ObjectColourSpace::kChromaBrightness;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--help" || a == "-h") return Usage(nullptr);
    if (i + 1 >= argc) return Usage((a + " needs a value").c_str());
    const std::string v = argv[++i];
    try {
      if (a == "--out") {
        out_path = v;
      } else if (a == "--samples") {
        samples = std::stoi(v);
      } else if (a == "--heldout") {
        heldout = std::stoi(v);
      } else if (a == "--seed") {
        seed = std::stoull(v);
      } else if (a == "--space") {
        if (v == "rg") {
          write_space = st::ObjectColourSpace::kChromaBrightness;
        } else if (v == "hsv") {
          write_space = st::ObjectColourSpace::kHueSaturationValue;
        } else {
          return Usage(("--space: expected rg or hsv, got '" + v + "'").c_str());
        }
      } else {
        return Usage(("unknown option " + a).c_str());
      }
    } catch (const std::exception&) {
      return Usage((a + ": expected a number, got '" + v + "'").c_str());
    }
  }
  if (out_path.empty()) return Usage("--out is required");
  if (samples < 1) return Usage("--samples must be >= 1");
  if (heldout < 1) return Usage("--heldout must be >= 1");

  const int families = static_cast<int>(st::BarStock().size());
  const std::size_t classes = static_cast<std::size_t>(families) + 1;
  // Training counts [space][class][cell]; held-out counts [space][dim][truth][cell + 1] with
  // truth a family, person, room or (a part of person) skin, and the last cell for pixels too
  // dark for a colour.
  std::array<std::vector<std::vector<double>>, 2> counts;
  std::array<std::array<std::vector<std::vector<double>>, 2>, 2> held;
  for (std::size_t s = 0; s < kSpaces.size(); ++s) {
    const auto cells = static_cast<std::size_t>(st::NumColourCells(kSpaces[s]));
    counts[s].assign(classes, std::vector<double>(cells, 0.0));
    for (auto& d : held[s]) d.assign(classes + 2, std::vector<double>(cells + 1, 0.0));
  }
  std::vector<long long> train_pixels(classes + 1, 0);
  std::string error;
  Random train = Random::Stream(seed, "object_colours");
  for (int n = 0; n < samples; ++n) {
    const Scene scene = MakeScene(Random(train.NextU32(), static_cast<std::uint64_t>(n)));
    const bool ok = VisitScene(scene, false, [&](int truth, bool, const cv::Vec3b& c) {
      ++train_pixels[static_cast<std::size_t>(truth)];
      const double w = truth == families + 1 ? kBackgroundWeight : 1.0;
      const std::size_t j = static_cast<std::size_t>(std::min(truth, families));
      for (std::size_t s = 0; s < kSpaces.size(); ++s) {
        const int cell = st::ColourCell(kSpaces[s], c[0], c[1], c[2], kMinSum);
        if (cell >= 0) counts[s][j][static_cast<std::size_t>(cell)] += w;
      }
    }, &error);
    if (!ok) {
      std::cerr << "posebench_object_colours: training scene " << n << ": " << error << "\n";
      return 1;
    }
    std::cerr << "\rposebench_object_colours: " << (n + 1) << "/" << samples << " training scenes" << std::flush;
  }
  std::cerr << "\n";
  Random hold = Random::Stream(seed, "object_colours_heldout");
  for (int n = 0; n < heldout; ++n) {
    const Scene scene = MakeScene(Random(hold.NextU32(), static_cast<std::uint64_t>(n)));
    const int dim = scene.light_level < kDimLight ? 1 : 0;
    const bool ok = VisitScene(scene, true, [&](int truth, bool is_skin, const cv::Vec3b& c) {
      for (std::size_t s = 0; s < kSpaces.size(); ++s) {
        const int cell = st::ColourCell(kSpaces[s], c[0], c[1], c[2], kMinSum);
        const std::size_t at = cell < 0 ? static_cast<std::size_t>(st::NumColourCells(kSpaces[s])) : static_cast<std::size_t>(cell);
        auto& h = held[s][static_cast<std::size_t>(dim)];
        h[static_cast<std::size_t>(truth)][at] += 1.0;
        if (is_skin) h[classes + 1][at] += 1.0;
      }
    }, &error);
    if (!ok) {
      std::cerr << "posebench_object_colours: held-out scene " << n << ": " << error << "\n";
      return 1;
    }
    std::cerr << "\rposebench_object_colours: " << (n + 1) << "/" << heldout << " held-out scenes" << std::flush;
  }
  std::cerr << "\n";

  std::array<Trained, 2> trained;
  std::ostringstream confusion;
  for (std::size_t s = 0; s < kSpaces.size(); ++s) {
    trained[s] = Train(kSpaces[s], counts[s]);
    const st::ColourClassModel model({}, trained[s].table);
    const std::size_t dark = static_cast<std::size_t>(st::NumColourCells(kSpaces[s]));
    confusion << "space " << SpaceName(kSpaces[s]) << ": " << trained[s].cells.size() << " cells kept; held-out ("
              << heldout << " scenes), most probable class of " << classes << ":\n";
    char buf[256];
    for (int truth = 0; truth <= families + 2; ++truth) {
      // [dim + 1]: all, bright, dim; per scene light.
      std::array<double, 3> n{}, right{}, bottle{}, too_dark{}, sure{}, sure_right{};
      for (int d = 0; d < 2; ++d) {
        const std::vector<double>& h = held[s][static_cast<std::size_t>(d)][static_cast<std::size_t>(truth)];
        for (std::size_t c = 0; c < h.size(); ++c) {
          if (h[c] == 0.0) continue;
          const int k = c == dark ? -1 : model.AssignedObject(static_cast<int>(c));
          for (std::size_t slot : {std::size_t{0}, static_cast<std::size_t>(d + 1)}) {
            n[slot] += h[c];
            if (c == dark) too_dark[slot] += h[c];
            if (k >= 0) bottle[slot] += h[c];
            if (k >= 0 && model.BestObjectPosterior(static_cast<int>(c)) >= 0.5f) sure[slot] += h[c];
            if (k == truth) right[slot] += h[c];
            if (k == truth && model.BestObjectPosterior(static_cast<int>(c)) >= 0.5f) sure_right[slot] += h[c];
          }
        }
      }
      const auto pct = [](double a, double b) { return b > 0.0 ? 100.0 * a / b : std::nan(""); };
      if (truth < families) {
        std::snprintf(buf, sizeof buf,
                      "  %-12s %8.0f px: right %5.1f %% (bright %5.1f, dim %5.1f), other %5.1f %%, too dark %4.1f %%, "
                      "right with P >= 0.5 %5.1f %%\n",
                      st::BarStock()[static_cast<std::size_t>(truth)].name, n[0], pct(right[0], n[0]), pct(right[1], n[1]),
                      pct(right[2], n[2]), pct(n[0] - bottle[0], n[0]), pct(too_dark[0], n[0]), pct(sure_right[0], n[0]));
      } else {
        const char* what = truth == families ? "person" : (truth == families + 1 ? "room" : "  of it skin");
        std::snprintf(buf, sizeof buf,
                      "  %-12s %8.0f px: taken by a bottle class %5.2f %% (bright %5.2f, dim %5.2f), with P >= 0.5 %5.2f %%\n",
                      what, n[0], pct(bottle[0], n[0]), pct(bottle[1], n[1]), pct(bottle[2], n[2]), pct(sure[0], n[0]));
      }
      confusion << buf;
    }
  }
  std::cout << confusion.str();

  const std::size_t w = write_space == kSpaces[0] ? 0 : 1;
  const Trained& t = trained[w];
  std::ostringstream text;
  text << "// Generated by posebench_object_colours (bench/tools/object_colours.cpp): do not edit, rerun\n"
       << "//   posebench_object_colours --out algorithms/skin_tracker/object_colour_table.inc --samples " << samples
       << " --heldout " << heldout << " --seed " << seed << " --space " << SpaceName(write_space) << "\n"
       << "// " << samples << " rendered bar scenes, " << samples * kFramesPerSample << " frames: ";
  for (int j = 0; j < families; ++j) text << train_pixels[static_cast<std::size_t>(j)] << " " << st::BarStock()[static_cast<std::size_t>(j)].name << ", ";
  text << train_pixels[static_cast<std::size_t>(families)] << " person pixels.\n"
       << "// Held-out confusion, as the tool printed it:\n";
  std::istringstream lines(confusion.str());
  for (std::string line; std::getline(lines, line);) text << "//   " << line << "\n";
  text << "// Object classes (BarStock()) then 'other'; P(c_j); the cells where some object class may win\n"
       << "// (ascending; every object's likelihood is 0 elsewhere) with P(x | c_j) per class in parts per million.\n"
       << "constexpr int kObjectColourSpace = " << static_cast<int>(write_space) << ";  // ObjectColourSpace\n"
       << "constexpr int kObjectColourMinSum = " << kMinSum << ";\n"
       << "constexpr const char* kObjectColourNames[] = {";
  for (std::size_t j = 0; j < classes; ++j) text << (j ? ", " : "") << "\"" << t.table.names[j] << "\"";
  text << "};\nconstexpr double kObjectColourPriors[] = {";
  for (std::size_t j = 0; j < classes; ++j) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.6f", t.table.priors[j]);
    text << (j ? ", " : "") << buf;
  }
  text << "};\nconstexpr int kObjectColourCells[] = {\n";
  for (std::size_t i = 0; i < t.cells.size(); ++i) text << t.cells[i] << (i % 16 == 15 ? ",\n" : ", ");
  if (t.cells.size() % 16 != 0) text << "\n";
  text << "};\nconstexpr float kObjectColourLikelihoodPpm[] = {\n";
  for (std::size_t i = 0; i < t.ppm_text.size(); ++i) {
    const std::string& v = t.ppm_text[i];
    // Whole numbers stay integers (116f is no literal); the rest are float literals.
    text << (v.find('.') == std::string::npos ? v : v + "f") << ((i + 1) % classes != 0 ? ", " : ",\n");
  }
  text << "};\n";
  if (!sim::WriteTextFile(out_path, text.str(), &error)) {
    std::cerr << "posebench_object_colours: " << error << "\n";
    return 1;
  }
  std::cerr << "posebench_object_colours: wrote " << out_path << " (" << t.cells.size() << " cells, space "
            << SpaceName(write_space) << ")\n";
  return 0;
}
