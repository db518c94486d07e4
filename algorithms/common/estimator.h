// The interface every pose estimator implements (DESIGN.md, "Interfaces"): it declares the
// observations it needs and the outputs it gives, keeps its own state across frames, and
// returns an Estimate per frame. It sees only Observations, never ground truth.
//
// Options: each estimator has one Options struct (defaults in-class, each field documented with
// its unit, IsValid) and exposes its fields through OptionFields so that the harness can set
// them by name and record them in results. A factory validates the options before it builds the
// estimator; an estimator is never constructed with invalid options.
//
// A built-in estimator (algorithms/NAME/, algorithms/README.md) derives from
// DescribedEstimator and says what it is once, in its static kDescriptor; the registry, the
// command line, the benchmarks and the README's table all read it.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "algorithms/common/estimate.h"
#include "algorithms/common/observation.h"
#include "algorithms/common/option_fields.h"

namespace posebench::common {

/// What an estimator needs from each frame.
enum class Input : std::uint32_t {
  kRgb = 1u << 0,        ///< a colour image
  kDepth = 1u << 1,      ///< a depth image registered to the colour camera
  kFisheye = 1u << 2,    ///< a fish-eye camera
  kMultiView = 1u << 3,  ///< more than one camera
  /// A camera's kinect_skeleton detector channel (CameraObservation::detections).
  kKinectSkeleton = 1u << 4,
  /// A camera's openpose_body25 detector channel.
  kOpenPoseBody25 = 1u << 5,
  /// Empty-scene frames (a camera's background_frames) from a camera that gives colour, at
  /// Reset: what paper 002 learns its background model from.
  kEmptyScene = 1u << 6,
};
using Inputs = std::uint32_t;
constexpr Inputs operator|(Input a, Input b) {
  return static_cast<Inputs>(a) | static_cast<Inputs>(b);
}
constexpr Inputs operator|(Inputs a, Input b) { return a | static_cast<Inputs>(b); }
constexpr bool Has(Inputs set, Input i) { return (set & static_cast<Inputs>(i)) != 0; }
/// The set holding one input.
constexpr Inputs InputSet(Input i) { return static_cast<Inputs>(i); }
/// "rgb", "depth", "fisheye", "multi_view", "kinect_skeleton", "openpose_body25", "empty_scene".
const char* InputName(Input input);
inline constexpr Input kAllInputs[] = {Input::kRgb,       Input::kDepth,          Input::kFisheye,
                                       Input::kMultiView, Input::kKinectSkeleton, Input::kOpenPoseBody25,
                                       Input::kEmptyScene};
/// Empty when the observation (and the sequence's empty-scene frames, `background`; none when
/// null) has what `inputs` asks for; otherwise says what is missing.
std::string MissingInputs(Inputs inputs, const Observation& observation, const Background* background = nullptr);

class Estimator {
 public:
  virtual ~Estimator() = default;

  /// The registry name, lower_snake_case ("torso_pca").
  virtual std::string Name() const = 0;
  virtual Inputs Needs() const = 0;
  virtual Outputs Gives() const = 0;
  /// The options it runs with, by name, as text (for results and reports).
  virtual std::vector<std::pair<std::string, std::string>> OptionValues() const = 0;
  /// Forgets everything learnt from earlier frames: a new sequence starts, and `background`
  /// holds the empty-scene frames its cameras recorded before it (often none).
  virtual void Reset(const Background& background) = 0;
  /// One frame. Frames of a sequence arrive in order; a failure is an Estimate with
  /// valid = false and its Failure (Estimate::Fail), never an exception.
  virtual Estimate Process(const Observation& observation) = 0;
};

/// OptionValues() for an Options struct with a Fields() member.
template <typename Options>
std::vector<std::pair<std::string, std::string>> OptionValuesOf(Options options) {
  std::vector<std::pair<std::string, std::string>> out;
  for (const OptionField& f : options.Fields()) out.emplace_back(f.name, OptionFieldValue(f));
  return out;
}

/// What a built-in estimator is, said once as `static constexpr EstimatorDescriptor
/// kDescriptor` in its class. Its options are documented by its Options' Fields().
struct EstimatorDescriptor {
  const char* name;         ///< lower_snake_case, its folder's name ("torso_pca")
  const char* description;  ///< one line, for `posebench list estimators` and the README
  const char* paper;        ///< "000".."004" for a paper's method, "reference" otherwise
  Inputs needs;
  Outputs gives;
};

/// The Estimator members every built-in estimator has alike: Name, Needs and Gives from
/// Derived::kDescriptor, OptionValues from the options it was built with. Derived (final)
/// implements Reset and Process, and Options is its one Options struct (defaults in-class,
/// IsValid, Fields).
template <typename Derived, typename OptionsT>
class DescribedEstimator : public Estimator {
 public:
  using Options = OptionsT;

  explicit DescribedEstimator(const Options& options) : options_(options) {}
  std::string Name() const final { return Derived::kDescriptor.name; }
  Inputs Needs() const final { return Derived::kDescriptor.needs; }
  Outputs Gives() const final { return Derived::kDescriptor.gives; }
  std::vector<std::pair<std::string, std::string>> OptionValues() const final {
    return OptionValuesOf(options_);
  }
  const Options& options() const { return options_; }

 protected:
  Options options_;
};

}  // namespace posebench::common
