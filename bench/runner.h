// The runner: frames in (rendered live or read back from a sequence folder), every estimator
// on every frame, scored against the truth and timed. Rendering and estimation overlap on two
// threads (one producer, one consumer); frames are processed in order, so the figures do not
// depend on the timing.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "bench/registry.h"
#include "bench/scoring.h"
#include "sim/sequence/sequence_reader.h"
#include "sim/world.h"

namespace posebench::bench {

/// A detector channel of a sequence (a camera's `detectors:`): outside help an estimator that
/// starts from it was given, named in its results with the detector's error model.
struct DetectorSource {
  std::string camera;    ///< the camera's name
  std::string detector;  ///< common::kKinectSkeletonName or kOpenPoseBody25Name
  std::string model;     ///< where its output comes from and its error model
  /// The model's options as they ran (empty when read from a folder, which does not say).
  std::vector<std::pair<std::string, std::string>> options;
};

/// Where frames come from. Read() fills cameras (observation and, where known, the exact
/// render) and people (the truth) of frame `index`, reusing the frame's buffers.
class FrameSource {
 public:
  virtual ~FrameSource() = default;
  virtual const std::string& ScenarioName() const = 0;
  virtual std::string ScenarioFile() const = 0;
  virtual int NumFrames() const = 0;
  virtual double Fps() const = 0;
  /// "rendered" or "sequence DIR": recorded in results.
  virtual std::string Origin() const = 0;
  virtual std::string RendererDescription() const = 0;
  /// Frame index into frame, on the producing thread.
  virtual bool Read(int index, sim::WorldFrame* frame, std::string* error) = 0;
  /// The rest of a frame Read returned, on the estimating thread before the estimators see it
  /// (while the producing thread reads the next frame): the live source applies its sensor
  /// noise here, which moves ~4 ms of a Kinect frame off the rendering thread.
  virtual void Complete(sim::WorldFrame*) {}
  /// The sequence's detector channels, for the results of the estimators that read them.
  virtual std::vector<DetectorSource> DetectorSources() const { return {}; }
  /// The cameras' empty-scene frames recorded before the sequence (scenario
  /// background_frames), which every estimator receives at Reset; an empty Background when no
  /// camera has any. Called once, before the first Read.
  virtual bool Background(common::Background* out, std::string* error) {
    (void)error;
    out->cameras.clear();
    return true;
  }
};

/// A live World (renders each frame). Takes ownership.
std::unique_ptr<FrameSource> MakeWorldSource(std::unique_ptr<sim::World> world);
/// A sequence folder read back (posebench render output: it must have ground truth).
std::unique_ptr<FrameSource> MakeSequenceSource(std::unique_ptr<sim::SequenceReader> reader);

struct EstimatorSpec {
  const EstimatorInfo* info = nullptr;
  OptionSettings settings;
};

struct RunSequenceOptions {
  ScoringOptions scoring;
  /// Called on the estimating thread after each frame with the number of frames done.
  std::function<void(int)> progress;
  /// Time the reference workload (bench/machine.h) on the estimating thread after every n-th
  /// frame, under the same load as the estimators; 0 = never. The estimating thread waits for
  /// the renderer most of the time, so this does not slow the run.
  int reference_every_n_frames = 1;
};

struct EstimatorRunResult {
  std::string name;
  std::string paper;
  std::vector<std::pair<std::string, std::string>> options;  ///< as the estimator ran
  common::Inputs needs = 0;
  common::Outputs gives = 0;
  /// Not run: the sequence lacks an input the estimator needs (e.g. depth on a fish-eye
  /// scenario); skip_reason says which.
  bool skipped = false;
  std::string skip_reason;
  std::unique_ptr<SequenceScorer> scorer;
  std::vector<double> frame_ms;  ///< Process() time per frame, milliseconds
};

struct SequenceRunResult {
  std::string scenario, scenario_file, origin, renderer;
  int frames = 0;
  double fps = 0;
  std::string observation_hash;   ///< SHA-256 of what the estimators saw
  std::vector<double> source_ms;  ///< render (or read) time per frame, milliseconds
  std::vector<DetectorSource> detector_sources;
  /// True people present (seen by any camera) per frame: what speed is reported against.
  std::vector<int> people_in_view;
  /// The reference workload's times on the estimating thread during the run, milliseconds.
  std::vector<double> reference_ms;
  double wall_s = 0;              ///< the whole sequence, overlapped
  std::vector<EstimatorRunResult> estimators;
};

/// Runs the estimators over every frame of the source. Fails (false, message) only when the
/// source fails or an estimator cannot be built; per-frame estimator failures are counted.
bool RunSequence(FrameSource& source, const std::vector<EstimatorSpec>& estimators,
                 const RunSequenceOptions& options, SequenceRunResult* out, std::string* error);

/// The results document of one estimator on one sequence (deterministic: no timing).
nlohmann::json ResultsJson(const std::string& suite, const SequenceRunResult& sequence,
                           const EstimatorRunResult& estimator, bool with_frames = true);
/// DumpJson(ResultsJson(...)), byte for byte, written frame by frame: what run writes.
std::string ResultsText(const std::string& suite, const SequenceRunResult& sequence,
                        const EstimatorRunResult& estimator);

/// Timing of one estimator on one sequence: median / mean / p90 ms, frames/s and the cost
/// relative to the reference workload (reference_ms: its median during the same run), and
/// the median ms and frames/s of the frames with each number of people in view
/// ("by_people_in_view": {"2": {...}}).
nlohmann::json TimingJson(const SequenceRunResult& sequence, const EstimatorRunResult& estimator,
                          double reference_ms);

/// Names of inputs / outputs as a JSON list.
nlohmann::json InputsJson(common::Inputs inputs);
nlohmann::json OutputsJson(common::Outputs outputs);

}  // namespace posebench::bench
