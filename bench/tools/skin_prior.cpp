// posebench_skin_prior: trains the offline skin prior P_train(s | c) of paper 002's skin model
// (algorithms/skin_tracker/skin_colour.h) from rendered people, and writes it as the C++ table
// the skin tracker compiles in (algorithms/skin_tracker/skin_prior_table.inc). Offline only:
// the tracker never runs this, and never sees ground truth.
//
// How: `samples` bodies, each drawn from a seeded stream: a skin tone between two adjacent
// tones of the built-in presets (Fitzpatrick I..VI) with a small per-channel jitter, random
// clothes, sleeves and hair, a random preset's body doing a random clip, a Kinect v1 at a
// random distance, height and bearing, and random light (ambient and directional levels, the
// light's direction, its colour from cool to warm white, the sensor's exposure). Each is rendered twice with identical
// everything except the skin colour (the second time a pure green marker); the pixels whose
// exact colour differs, and which are pure marker in the second render, are skin (pixels that
// changed but blend skin with something else are left out). Every
// pixel of a person counts towards P(c) (foreground colours), the skin pixels towards
// P(c | s) P(s); the room's pixels count at kBackgroundWeight, for what a background model
// lets through when the light changes. The colours are those of the noisy sensor image, so
// the sensor's noise is in the table. Then P(s | c) = skin(c) / (foreground(c) + kPseudoCount)
// on histograms smoothed by a Gaussian of kSmoothingBins chromaticity cells in each brightness
// level and by (1 2 1) across levels (skin_colour.h says what a colour cell is). The table keeps the window of cells where
// the prior is not 0.
//
//   posebench_skin_prior --out algorithms/skin_tracker/skin_prior_table.inc [--samples N] [--seed S]
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include <opencv2/imgproc.hpp>

#include "algorithms/common/random.h"
#include "algorithms/skin_tracker/skin_colour.h"
#include "sim/avatar/avatar_preset.h"
#include "sim/scenario/scenario.h"
#include "sim/text_file.h"
#include "sim/world.h"

namespace {

using posebench::common::Random;
namespace sim = posebench::sim;
namespace st = posebench::skin_tracker;

constexpr int kMinSum = 45;                 // R + G + B below this has no chromaticity
constexpr double kBackgroundWeight = 0.05;  // room pixels' weight in P(c)
constexpr double kPseudoCount = 2.0;        // foreground pixels added to every cell
constexpr double kSmoothingBins = 1.0;      // histogram smoothing, chromaticity cells
constexpr int kFramesPerSample = 3;
// Cells below this prior are 0: far below the detection's thresholds (0.15 and 0.5), they only
// widen the table (a few blended edge pixels give any colour a trace of skin).
constexpr double kMinPrior = 0.05;
// A pixel is skin when changing the skin colour moves any channel of its exact colour by more.
constexpr int kSkinDifference = 6;

std::string Rgb(const Eigen::Vector3d& c) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "[%.4f, %.4f, %.4f]", c.x(), c.y(), c.z());
  return buf;
}

Eigen::Vector3d RandomColour(Random* r) { return {r->Uniform(0.03, 0.97), r->Uniform(0.03, 0.97), r->Uniform(0.03, 0.97)}; }

// One body's scenario, with `skin` as its skin colour.
std::string ScenarioText(Random r, const Eigen::Vector3d& skin) {
  const std::vector<sim::AvatarPreset>& presets = sim::AvatarPresets();
  const sim::AvatarPreset& preset = presets[r.UniformInt(static_cast<std::uint32_t>(presets.size()))];
  const char* clips[] = {"stand", "wave", "raise_hand", "raise_both_hands", "point_sideways", "turn_torso", "stretch"};
  const char* clip = clips[r.UniformInt(7)];
  const char* patterns[] = {"plain", "stripes", "checks", "noise"};
  const char* hairs[] = {"none", "short", "long"};
  // Hair: half the time a preset's natural colour (blond is the skin-like one), else any.
  Eigen::Vector3d hair = RandomColour(&r);
  if (r.Uniform() < 0.5) hair = presets[r.UniformInt(static_cast<std::uint32_t>(presets.size()))].look.hair_rgb.cast<double>();
  const double distance = r.Uniform(1.0, 4.0), height = r.Uniform(0.9, 1.9);
  const double bearing = r.Uniform(-0.5, 0.5);
  const double ambient = r.Uniform(0.1, 0.6), directional = r.Uniform(0.1, 1.0);
  // The light's colour: from cool to warm white (a colour temperature's red-blue balance,
  // about 3000 to 6500 K as a camera without white balance sees it), with a little jitter.
  const double warmth = r.Uniform(-1.0, 1.0);
  Eigen::Vector3d tint(1.0 + 0.15 * warmth, 1.0, 1.0 - 0.15 * warmth);
  for (int c = 0; c < 3; ++c) tint[c] *= r.Uniform(0.97, 1.03);
  const Eigen::Vector3d to_light(r.Uniform(-1, 1), r.Uniform(0.2, 1.0), r.Uniform(-1, 1));
  std::ostringstream s;
  s << "fps: 15\nframes: 45\nseed: " << (r.NextU32() >> 1) << "\n"
    << "light:\n  ambient_rgb: " << Rgb(ambient * tint) << "\n  directional_rgb: " << Rgb(directional * tint)
    << "\n  direction_to_light: " << Rgb(to_light) << "\n"
    << "people:\n  - preset: " << preset.name << "\n    start: {x_m: 0, z_m: 0, yaw_deg: " << r.Uniform(-70, 70) << "}\n"
    << "    look:\n      skin_rgb: " << Rgb(skin) << "\n      shirt_rgb: " << Rgb(RandomColour(&r))
    << "\n      shirt_rgb2: " << Rgb(RandomColour(&r)) << "\n      shirt_pattern: " << patterns[r.UniformInt(4)]
    << "\n      sleeves: " << (r.Uniform() < 0.5 ? "short" : "long") << "\n      trousers_rgb: " << Rgb(RandomColour(&r))
    << "\n      hair_rgb: " << Rgb(hair) << "\n      hair: " << hairs[r.UniformInt(3)] << "\n"
    << "    motion:\n      - {clip: " << clip << ", duration_s: 3}\n"
    << "cameras:\n  - name: kinect\n    model: kinect_v1\n    position_m: "
    << Rgb({distance * std::sin(bearing), height, distance * std::cos(bearing)})
    << "\n    look_at_m: [0, " << r.Uniform(1.0, 1.5) << ", 0]\n"
    << "    sensor: {depth: false, exposure_gain: " << r.Uniform(0.8, 1.25) << "}\n";
  return s.str();
}

Eigen::Vector3d RandomSkin(Random* r) {
  std::vector<Eigen::Vector3d> tones;
  for (const sim::AvatarPreset& p : sim::AvatarPresets()) tones.push_back(p.look.skin_rgb.cast<double>());
  std::sort(tones.begin(), tones.end(), [](const auto& a, const auto& b) { return a.sum() < b.sum(); });
  const double t = r->Uniform(0.0, static_cast<double>(tones.size() - 1));
  const auto i = std::min(static_cast<std::size_t>(t), tones.size() - 2);
  Eigen::Vector3d skin = tones[i] + (t - static_cast<double>(i)) * (tones[i + 1] - tones[i]);
  for (int c = 0; c < 3; ++c) skin[c] = std::clamp(skin[c] * r->Uniform(0.96, 1.04), 0.0, 1.0);
  return skin;
}

bool Render(const std::string& text, const std::vector<int>& frames, std::vector<sim::WorldFrame>* out, std::string* error) {
  sim::Scenario scenario;
  if (!sim::ParseScenario(text, "skin_prior.yaml", &scenario, error)) return false;
  auto world = sim::World::Create(scenario, sim::WorldOptions{}, error);
  if (!world) return false;
  out->resize(frames.size());
  for (std::size_t k = 0; k < frames.size(); ++k) world->RenderFrame(frames[k], &(*out)[k]);
  return true;
}

int Usage(const char* why) {
  std::cerr << (why ? std::string("posebench_skin_prior: ") + why + "\n" : "")
            << "usage: posebench_skin_prior --out FILE [--samples N (600)] [--seed S (1)]\n"
               "Trains paper 002's offline skin prior from rendered skin of every tone and writes\n"
               "it as a C++ table (algorithms/skin_tracker/skin_prior_table.inc).\n";
  return why ? 2 : 0;
}

}  // namespace

int main(int argc, char** argv) {
  std::string out_path;
  int samples = 600;
  std::uint64_t seed = 1;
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
      } else if (a == "--seed") {
        seed = std::stoull(v);
      } else {
        return Usage(("unknown option " + a).c_str());
      }
    } catch (const std::exception&) {
      return Usage((a + ": expected a number, got '" + v + "'").c_str());
    }
  }
  if (out_path.empty()) return Usage("--out is required");
  if (samples < 1) return Usage("--samples must be >= 1");

  // One chromaticity plane per brightness level.
  std::vector<cv::Mat> skin, foreground;
  for (int y = 0; y < st::kBrightnessBins; ++y) {
    skin.push_back(cv::Mat::zeros(st::kChromaBins, st::kChromaBins, CV_64F));
    foreground.push_back(cv::Mat::zeros(st::kChromaBins, st::kChromaBins, CV_64F));
  }
  auto cell = [](std::vector<cv::Mat>& planes, int bin) -> double& {
    const int plane = bin / (st::kChromaBins * st::kChromaBins), rg = bin % (st::kChromaBins * st::kChromaBins);
    return planes[static_cast<std::size_t>(plane)].at<double>(rg / st::kChromaBins, rg % st::kChromaBins);
  };
  long long skin_pixels = 0, person_pixels = 0;
  Random stream = Random::Stream(seed, "skin_prior");
  for (int s = 0; s < samples; ++s) {
    const Eigen::Vector3d tone = RandomSkin(&stream);
    const Random body(stream.NextU32(), static_cast<std::uint64_t>(s));
    // The same body with a skin no tone has: the pixels that change are skin.
    const Eigen::Vector3d marker(0.0, 1.0, 0.0);
    std::vector<int> frames;
    for (int k = 0; k < kFramesPerSample; ++k) frames.push_back(5 + k * 17);
    std::vector<sim::WorldFrame> a, b;
    std::string error;
    if (!Render(ScenarioText(body, tone), frames, &a, &error) || !Render(ScenarioText(body, marker), frames, &b, &error)) {
      std::cerr << "posebench_skin_prior: sample " << s << ": " << error << "\n";
      return 1;
    }
    for (std::size_t k = 0; k < frames.size(); ++k) {
      const sim::CameraFrame& ca = a[k].cameras[0];
      const sim::CameraFrame& cb = b[k].cameras[0];
      for (int y = 0; y < ca.bgr.rows; ++y) {
        const auto* noisy = ca.bgr.ptr<cv::Vec3b>(y);
        const auto* ea = ca.exact.bgr.ptr<cv::Vec3b>(y);
        const auto* eb = cb.exact.bgr.ptr<cv::Vec3b>(y);
        const auto* person = ca.exact.person_id.ptr<std::uint8_t>(y);
        for (int x = 0; x < ca.bgr.cols; ++x) {
          const int bin = st::ColourBin(noisy[x][0], noisy[x][1], noisy[x][2], kMinSum);
          if (bin < 0) continue;
          double* f = &cell(foreground, bin);
          if (person[x] == 0) {
            *f += kBackgroundWeight;
            continue;
          }
          int diff = 0;
          for (int c = 0; c < 3; ++c) diff = std::max(diff, std::abs(ea[x][c] - eb[x][c]));
          const bool changed = diff > kSkinDifference;
          // Skin through and through: the marker render is pure green there. A pixel that
          // changed but is not (texture filtering blends skin into a sleeve's edge) is
          // neither skin nor not, and is left out.
          const bool pure_marker = 5 * std::max(eb[x][0], eb[x][2]) <= eb[x][1];
          if (changed && !pure_marker) continue;
          *f += 1.0;
          ++person_pixels;
          if (changed) {
            cell(skin, bin) += 1.0;
            ++skin_pixels;
          }
        }
      }
    }
    std::cerr << "\rposebench_skin_prior: " << (s + 1) << "/" << samples << " bodies" << std::flush;
  }
  std::cerr << "\n";
  // Smoothed within each brightness plane (chromaticity is where the noise spreads colours),
  // then across neighbouring brightness levels (1 2 1), so that a colour near a level's edge
  // does not jump between two estimates.
  for (std::vector<cv::Mat>* planes : {&skin, &foreground}) {
    for (cv::Mat& plane : *planes) {
      cv::GaussianBlur(plane, plane, cv::Size(7, 7), kSmoothingBins, kSmoothingBins, cv::BORDER_CONSTANT);
    }
    std::vector<cv::Mat> across(planes->size());
    for (int y = 0; y < st::kBrightnessBins; ++y) {
      across[y] = 2.0 * (*planes)[y];
      double weight = 2.0;
      if (y > 0) { across[y] += (*planes)[y - 1]; weight += 1.0; }
      if (y + 1 < st::kBrightnessBins) { across[y] += (*planes)[y + 1]; weight += 1.0; }
      across[y] /= weight;
    }
    *planes = across;
  }
  std::vector<float> prior(st::kNumColourBins, 0.0f);
  int r0 = st::kChromaBins, r1 = -1, g0 = st::kChromaBins, g1 = -1;
  for (int bin = 0; bin < st::kNumColourBins; ++bin) {
    const double p = std::clamp(cell(skin, bin) / (cell(foreground, bin) + kPseudoCount), 0.0, 1.0);
    if (p < kMinPrior) continue;
    prior[static_cast<std::size_t>(bin)] = static_cast<float>(p);
    const int rg = bin % (st::kChromaBins * st::kChromaBins);
    r0 = std::min(r0, rg / st::kChromaBins);
    r1 = std::max(r1, rg / st::kChromaBins);
    g0 = std::min(g0, rg % st::kChromaBins);
    g1 = std::max(g1, rg % st::kChromaBins);
  }
  if (r1 < 0) {
    std::cerr << "posebench_skin_prior: no skin pixels were found\n";
    return 1;
  }

  std::ostringstream text;
  text << "// Generated by posebench_skin_prior (bench/tools/skin_prior.cpp): do not edit, rerun\n"
       << "//   posebench_skin_prior --out algorithms/skin_tracker/skin_prior_table.inc --samples " << samples
       << " --seed " << seed << "\n"
       << "// " << samples << " rendered bodies, " << samples * kFramesPerSample << " frames: " << skin_pixels
       << " skin pixels of " << person_pixels << " person pixels.\n"
       << "// P_train(s | c) in the window of (r, g) chromaticity cells where it is not 0, for each of the\n"
       << "// " << st::kBrightnessBins << " brightness levels: [brightness][r cell - R0][g cell - G0]; 0 elsewhere.\n"
       << "constexpr int kSkinPriorMinSum = " << kMinSum << ";\n"
       << "constexpr int kSkinPriorR0 = " << r0 << ", kSkinPriorRCells = " << r1 - r0 + 1 << ";\n"
       << "constexpr int kSkinPriorG0 = " << g0 << ", kSkinPriorGCells = " << g1 - g0 + 1 << ";\n"
       << "constexpr float kSkinPrior[] = {\n";
  int k = 0;
  for (int y = 0; y < st::kBrightnessBins; ++y) {
    for (int r = r0; r <= r1; ++r) {
      for (int g = g0; g <= g1; ++g, ++k) {
        const float p = prior[static_cast<std::size_t>((y * st::kChromaBins + r) * st::kChromaBins + g)];
        char buf[32];
        std::snprintf(buf, sizeof buf, p == 0.0f ? "0" : "%.3ff", static_cast<double>(p));
        text << buf << (k % 16 == 15 ? ",\n" : ", ");
      }
    }
  }
  if (k % 16 != 0) text << "\n";
  text << "};\n";
  std::string error;
  if (!sim::WriteTextFile(out_path, text.str(), &error)) {
    std::cerr << "posebench_skin_prior: " << error << "\n";
    return 1;
  }
  std::cerr << "posebench_skin_prior: wrote " << out_path << " (" << skin_pixels << " skin pixels)\n";
  return 0;
}
