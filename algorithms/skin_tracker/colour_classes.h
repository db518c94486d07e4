// Paper 002's object colour classes (section II-B): objects of a dominant colour (bottles at the
// bar) are tracked like the skin blobs, by colour classes c_1..c_N. After background
// subtraction each foreground pixel x_i of colour c gets, by Bayes' rule, eq. (1)-(2):
//   P(c_k | x_i) = P(x_i | c_k) P(c_k) / P(x_i),   P(x_i) = sum_j P(x_i | c_j) P(c_j),
// every term trained offline; a pixel that more than one class claims goes to the most probable
// one, and hysteresis thresholding and connected components per class (blob_tracker.h's
// DetectBlobs on each class's image) give the blobs.
//
// The classes are the N object families of the bar's stock plus one "other foreground" class
// c_{N+1} (people: clothes, hair, skin; and what the background model lets through when the
// light changes), which the sum of eq. (2) needs: without it every foreground colour would be
// some bottle. P(x | c_j) is a histogram over colour cells, P(c_j) the share of foreground pixels
// of class j in training.
//
// The colour cell is the skin model's (skin_colour.h ColourBin: sRGB (r, g) chromaticity in
// 64 x 64 cells and R + G + B in 8 levels), so a caller can share one cell image between both
// models. Against hue / saturation / value (64 x 16 x 8 cells), trained and checked on the same
// renders (100 held-out bar scenes, bench/tools/object_colours.cpp prints both), pixels given to
// their own family: green 92.8 / 94.1 %, amber 70.8 / 68.0 %, blue 91.4 / 89.8 %, red 97.9 /
// 95.5 % (rg / hsv), person pixels taken by a bottle 3.4 / 4.0 %: rg is as good or better except
// for green, and hsv's one gain is dim amber (88 against 87 %). Both spaces are implemented; the
// table says which it was trained in. Amber is the weak family: lit brightly by a cool white it
// is the colour of brown hair, wood and tanned skin, and "other" wins there narrowly.
//
// Colour alone cannot tell a bottle from a shirt of its colour: the built-in presets wear blue,
// red and green shirts close to the bar's glass, and the classes take those pixels (about 8000
// of the 81000 foreground pixels a frame at the benchmark's bar). Blob size and shape, or the
// tracker's other cues, must tell them apart.
//
// The declared knowledge, not ground truth: BarStock() lists the families the bar stocks, each a
// nominal glass colour (sRGB 0..1, as the scenarios' color_rgb) that the offline training
// jitters, so that unseen bottles of a family are still classified. The committed table
// (object_colour_table.inc) is made by `posebench_object_colours` (bench/tools/object_colours.cpp)
// from rendered bottles and people; nothing here reads ground truth.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "algorithms/common/option_fields.h"
#include "algorithms/skin_tracker/skin_colour.h"

namespace posebench::skin_tracker {

/// How a colour becomes a cell.
enum class ObjectColourSpace : int {
  /// skin_colour.h's ColourBin: (brightness * 64 + r cell) * 64 + g cell, kNumColourBins cells.
  kChromaBrightness = 0,
  /// Hue (kHueBins around the circle), saturation (max - min) / max (kSaturationBins) and value
  /// max (kValueBins): (value * kHueBins + hue) * kSaturationBins + saturation.
  kHueSaturationValue = 1,
};
inline constexpr int kHueBins = 64;
inline constexpr int kSaturationBins = 16;
inline constexpr int kValueBins = 8;
inline constexpr int kNumHsvCells = kValueBins * kHueBins * kSaturationBins;

/// Cells of a colour space.
inline constexpr int NumColourCells(ObjectColourSpace space) {
  return space == ObjectColourSpace::kChromaBrightness ? kNumColourBins : kNumHsvCells;
}

/// The hue / saturation / value cell of an sRGB colour (8-bit), or -1 when R + G + B < min_sum
/// (the same brightness floor as ColourBin, so both spaces leave out the same dark pixels).
inline int HsvCell(int b, int g, int r, int min_sum) {
  const int sum = r + g + b;
  if (sum < min_sum || sum == 0) return -1;
  const int mx = std::max(r, std::max(g, b)), mn = std::min(r, std::min(g, b));
  const int delta = mx - mn;
  const int vb = std::min(kValueBins - 1, (mx * kValueBins) / 256);
  const int sb = std::min(kSaturationBins - 1, (delta * kSaturationBins) / mx);
  int hb = 0;
  if (delta > 0) {
    // Hue in sixths of the circle, each kHueBins / 6 wide: h6 in [0, 6 * delta).
    int h6;
    if (mx == r) {
      h6 = g - b;  // (-delta, delta]: red
      if (h6 < 0) h6 += 6 * delta;
    } else if (mx == g) {
      h6 = 2 * delta + (b - r);
    } else {
      h6 = 4 * delta + (r - g);
    }
    hb = std::min(kHueBins - 1, (h6 * kHueBins) / (6 * delta));
  }
  return (vb * kHueBins + hb) * kSaturationBins + sb;
}

/// The cell of an sRGB colour (8-bit) in `space`, or -1 when too dark (R + G + B < min_sum).
inline int ColourCell(ObjectColourSpace space, int b, int g, int r, int min_sum) {
  return space == ObjectColourSpace::kChromaBrightness ? ColourBin(b, g, r, min_sum) : HsvCell(b, g, r, min_sum);
}

/// One family of the bar's stock: a name and its nominal glass colour (sRGB 0..1, R G B).
struct ObjectColourFamily {
  const char* name;
  std::array<double, 3> nominal_rgb;
};

/// The bar's stock, the tracker's declared knowledge of what it may be asked to track (the
/// colours scenarios/paper002/bartender_*.yaml give their bottles): green glass (0.10, 0.50,
/// 0.20), amber / brown glass (0.45, 0.25, 0.08), blue glass (0.15, 0.30, 0.75) and red
/// (0.70, 0.10, 0.12). Training samples each family with jitter around its nominal colour.
const std::vector<ObjectColourFamily>& BarStock();

/// A trained colour-class model: N object classes and, last, the "other foreground" class.
struct ColourClassTable {
  ObjectColourSpace space = ObjectColourSpace::kChromaBrightness;
  int min_sum = 45;                ///< brightness floor of the cells (R + G + B, 8-bit sRGB)
  std::vector<std::string> names;  ///< N + 1: the object classes, then "other"
  std::vector<double> priors;      ///< N + 1: P(c_j), summing to 1
  /// N + 1 histograms of NumColourCells(space) cells: P(x | c_j), each summing to at most 1
  /// (a trained table keeps only the cells where an object class may win; 0 elsewhere).
  std::vector<std::vector<float>> likelihood;

  int NumObjectClasses() const { return static_cast<int>(names.size()) - 1; }
  /// Sizes agree, at least one object class, priors > 0 summing to 1, likelihoods >= 0.
  bool IsValid(std::string* error) const;
};

/// The committed offline table (object_colour_table.inc): BarStock()'s families and "other".
const ColourClassTable& TrainedObjectColours();

struct ColourClassOptions {
  /// Multiplies every object class's prior P(c_k) before the priors are renormalised: a bar
  /// where bottles fill more (> 1) or less (< 1) of the foreground than in training. 1 = the
  /// trained priors, as eq. (1) has them.
  double object_prior_scale = 1.0;
  /// The "other foreground" class competes in the most-probable-class assignment: a pixel more
  /// probably a person's (or the room's) than any object's goes to no object (0 in every object
  /// image). false: the most probable object class takes the pixel whatever its posterior.
  bool other_competes = true;
  bool IsValid(std::string* error) const;
  std::vector<common::OptionField> Fields();
};

/// Per-pixel labels of ClassPosteriors (CV_8U).
enum ColourLabel : std::uint8_t {
  kLabelBackground = 0,   ///< not foreground
  kLabelOther = 1,        ///< foreground, no object class (too dark, or "other" wins)
  kLabelSkin = 2,         ///< skin was given and is at least as probable as every object class
  kLabelFirstObject = 3,  ///< object class k is kLabelFirstObject + k
};

/// What ClassPosteriors writes; reused across frames (no allocation after the first).
struct ClassPosteriorImages {
  /// One CV_32F image per object class: P(c_k | x) where the pixel was assigned to class k, 0
  /// elsewhere (outside the foreground, and where another class, skin or "other" won).
  std::vector<cv::Mat> posterior;
  cv::Mat labels;           ///< CV_8U ColourLabel
  std::vector<int> pixels;  ///< per object class: pixels assigned to it
};

/// The object colour classes of one camera. Immutable after construction (thread-safe to share).
class ColourClassModel {
 public:
  /// Asserts table.IsValid (a table is the program's, not the user's); options must be valid.
  explicit ColourClassModel(const ColourClassOptions& options = {},
                            const ColourClassTable& table = TrainedObjectColours());

  int NumObjectClasses() const { return num_objects_; }
  /// Object class k's name (0 <= k < NumObjectClasses()); k = NumObjectClasses() is "other".
  const std::string& ClassName(int k) const { return table_.names[static_cast<std::size_t>(k)]; }
  ObjectColourSpace space() const { return table_.space; }
  /// The cell of an sRGB colour (8-bit) in the table's space, or -1 when too dark.
  int Cell(int b, int g, int r) const { return ColourCell(table_.space, b, g, r, table_.min_sum); }
  /// The prior P(c_j) in use (after object_prior_scale), j in [0, N].
  double Prior(int j) const { return priors_[static_cast<std::size_t>(j)]; }
  /// Eq. (1)-(2): P(c_j | x) for a pixel of colour cell `cell`, j in [0, N] (N = "other");
  /// 0 for every j where no class has likelihood (and for cell -1).
  double Posterior(int j, int cell) const;
  /// The object class a pixel of this cell goes to without a skin image (-1: none), and its
  /// posterior: the precomputed per-cell answer ClassPosteriors looks up.
  int AssignedObject(int cell) const { return cell < 0 ? -1 : lut_[static_cast<std::size_t>(cell)].assigned; }
  float BestObjectPosterior(int cell) const { return cell < 0 ? 0.0f : lut_[static_cast<std::size_t>(cell)].best; }

  /// Per foreground pixel (foreground_mask CV_8U, non-zero) of bgr (CV_8UC3), the object
  /// posteriors after the most-probable-class assignment, and the labels. With a skin image
  /// (same size; CV_32F P(skin | c) in [0, 1], or CV_8U P * 255 as SkinTracker keeps it) skin
  /// competes too: a pixel goes to its most probable object class only if that class's
  /// posterior beats the skin probability (and "other", with other_competes); otherwise it is
  /// skin where P(skin) > 0 and no object's posterior exceeds it, else "other". Ties never go
  /// to an object. A caller then zeroes the skin probability of the pixels objects took
  /// (ClearObjectPixels). Work: one table look-up per foreground pixel.
  void ClassPosteriors(const cv::Mat& bgr, const cv::Mat& foreground_mask, ClassPosteriorImages* out,
                       const cv::Mat& skin_probability = cv::Mat()) const;

 private:
  struct CellAnswer {
    float best = 0.0f;        ///< the most probable object class's posterior
    float other = 0.0f;       ///< P(other | x)
    std::int8_t best_k = -1;  ///< the most probable object class, -1 none
    std::int8_t assigned = -1;  ///< best_k if it beats "other" (other_competes), else -1
  };
  ColourClassOptions options_;
  ColourClassTable table_;
  int num_objects_ = 0;
  std::vector<double> priors_;
  std::vector<CellAnswer> lut_;
};

/// Zeroes `probability` (CV_8U or CV_32F, the labels' size) where `labels` (ClassPosteriors')
/// gives the pixel to an object class: the skin image's share of the competition.
void ClearObjectPixels(const cv::Mat& labels, cv::Mat* probability);

}  // namespace posebench::skin_tracker
