#include "bench/runner.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <thread>

#include "bench/handoff.h"
#include "bench/machine.h"
#include "bench/run_folder.h"
#include "sim/sequence/ground_truth_json.h"
#include "sim/sequence/sequence_writer.h"
#include "sim/sequence/sha256.h"

namespace posebench::bench {

using nlohmann::json;

namespace {

using Clock = std::chrono::steady_clock;

double MsSince(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

class WorldSource final : public FrameSource {
 public:
  explicit WorldSource(std::unique_ptr<sim::World> world) : world_(std::move(world)) {}
  std::vector<DetectorSource> DetectorSources() const override {
    std::vector<DetectorSource> out;
    for (const sim::CameraSpec& c : world_->scenario().cameras) {
      if (c.detectors.kinect_skeleton) {
        out.push_back({c.name, common::kKinectSkeletonName,
                       "simulated NiTE skeleton tracker, error model of sim/sensors/kinect_skeleton.h",
                       common::OptionValuesOf(*c.detectors.kinect_skeleton)});
      }
      if (c.detectors.openpose_body25) {
        out.push_back({c.name, common::kOpenPoseBody25Name,
                       "simulated OpenPose BODY_25, error model of sim/sensors/openpose_body25.h",
                       common::OptionValuesOf(*c.detectors.openpose_body25)});
      }
    }
    return out;
  }
  const std::string& ScenarioName() const override { return world_->scenario().name; }
  std::string ScenarioFile() const override { return world_->scenario().source_path; }
  int NumFrames() const override { return world_->NumFrames(); }
  double Fps() const override { return world_->scenario().fps; }
  std::string Origin() const override { return "rendered"; }
  std::string RendererDescription() const override { return world_->RendererDescription(); }
  // The truth is scored as a sequence folder holds it (ground_truth.jsonl, rounded to 1e-6;
  // camera poses and time at full precision, from cameras.jsonl), so that a run on the folder
  // `posebench render` wrote scores byte for byte like this live one: unrounded, a figure
  // printed to 6 decimals can differ in its last digit between the two.
  bool Read(int index, sim::WorldFrame* frame, std::string* error) override {
    world_->RenderExact(index, frame);
    camera_names_.clear();
    poses_.clear();
    for (const sim::CameraFrame& c : frame->cameras) {
      camera_names_.push_back(c.name);
      poses_.push_back({c.T_world_camera, c.tilt_rad});
    }
    const double time_s = frame->time_s;
    if (!sim::FrameTruthFromJson(sim::FrameTruthToJson(*frame), camera_names_, frame, error)) {
      return false;
    }
    frame->time_s = time_s;
    for (std::size_t i = 0; i < poses_.size(); ++i) {
      frame->cameras[i].T_world_camera = poses_[i].first;
      frame->cameras[i].tilt_rad = poses_[i].second;
    }
    return true;
  }
  void Complete(sim::WorldFrame* frame) override { world_->ApplySensors(frame); }
  bool Background(common::Background* out, std::string*) override {
    sim::BackgroundOf(world_.get(), out);
    return true;
  }

 private:
  std::unique_ptr<sim::World> world_;
  std::vector<std::string> camera_names_;
  std::vector<std::pair<Eigen::Isometry3d, double>> poses_;
};

class SequenceSource final : public FrameSource {
 public:
  explicit SequenceSource(std::unique_ptr<sim::SequenceReader> reader) : reader_(std::move(reader)) {}
  std::vector<DetectorSource> DetectorSources() const override {
    std::vector<DetectorSource> out;
    for (const sim::SequenceCamera& c : reader_->cameras()) {
      for (const std::string& d : c.detectors) {
        out.push_back({c.name, d, "read from the sequence folder (" + c.name + "/" +
                                      (d == common::kKinectSkeletonName ? "kinect_skeleton.jsonl" : "openpose_body25/") +
                                      "): simulated when posebench rendered it, or a real detector's output put there",
                       {}});
      }
    }
    return out;
  }
  const std::string& ScenarioName() const override { return reader_->scenario_name(); }
  std::string ScenarioFile() const override { return reader_->dir(); }
  int NumFrames() const override { return reader_->NumFrames(); }
  double Fps() const override { return reader_->fps(); }
  std::string Origin() const override { return "sequence " + reader_->dir(); }
  std::string RendererDescription() const override { return reader_->renderer_description(); }
  bool Read(int index, sim::WorldFrame* frame, std::string* error) override {
    return reader_->Read(index, frame, error);
  }
  bool Background(common::Background* out, std::string* error) override {
    return reader_->ReadBackground(out, error);
  }

 private:
  std::unique_ptr<sim::SequenceReader> reader_;
};

struct Slot {
  sim::WorldFrame frame;
  double source_ms = 0;
};

}  // namespace

std::unique_ptr<FrameSource> MakeWorldSource(std::unique_ptr<sim::World> world) {
  return std::make_unique<WorldSource>(std::move(world));
}

std::unique_ptr<FrameSource> MakeSequenceSource(std::unique_ptr<sim::SequenceReader> reader) {
  return std::make_unique<SequenceSource>(std::move(reader));
}

namespace {

// The detector channels an estimator reads, with their error models and options.
json SourcesJson(const SequenceRunResult& sequence, const EstimatorRunResult& estimator) {
  json out = json::array();
  for (const DetectorSource& s : sequence.detector_sources) {
    const bool reads = (s.detector == common::kKinectSkeletonName && common::Has(estimator.needs, common::Input::kKinectSkeleton)) ||
                       (s.detector == common::kOpenPoseBody25Name && common::Has(estimator.needs, common::Input::kOpenPoseBody25));
    if (!reads) continue;
    json options = json::object();
    for (const auto& [k, v] : s.options) options[k] = v;
    out.push_back(json{{"camera", s.camera}, {"detector", s.detector}, {"model", s.model}, {"options", options}});
  }
  return out;
}

}  // namespace

json InputsJson(common::Inputs inputs) {
  json out = json::array();
  for (common::Input i : common::kAllInputs) {
    if (common::Has(inputs, i)) out.push_back(common::InputName(i));
  }
  return out;
}

json OutputsJson(common::Outputs outputs) {
  json out = json::array();
  for (common::Output o : common::kAllOutputs) {
    if (common::Has(outputs, o)) out.push_back(common::OutputName(o));
  }
  return out;
}

bool RunSequence(FrameSource& source, const std::vector<EstimatorSpec>& specs,
                 const RunSequenceOptions& options, SequenceRunResult* out, std::string* error) {
  SequenceRunResult result;
  result.scenario = source.ScenarioName();
  result.scenario_file = source.ScenarioFile();
  result.origin = source.Origin();
  result.renderer = source.RendererDescription();
  result.frames = source.NumFrames();
  result.fps = source.Fps();
  result.detector_sources = source.DetectorSources();

  // The empty scene before the sequence: every estimator gets it at Reset, and it leads the
  // observation hash (as in a sequence folder's manifest).
  common::Background background;
  if (!source.Background(&background, error)) return false;
  std::vector<std::unique_ptr<common::Estimator>> estimators;
  for (const EstimatorSpec& spec : specs) {
    auto e = spec.info->create(spec.settings, error);
    if (!e) return false;
    EstimatorRunResult r;
    r.name = spec.info->name;
    r.paper = spec.info->paper;
    r.options = e->OptionValues();
    r.needs = e->Needs();
    r.gives = e->Gives();
    ScoringOptions scoring = options.scoring;
    scoring.fps = result.fps;
    r.scorer = std::make_unique<SequenceScorer>(r.gives, scoring);
    r.frame_ms.reserve(static_cast<std::size_t>(result.frames));
    result.estimators.push_back(std::move(r));
    e->Reset(background);
    estimators.push_back(std::move(e));
  }

  const auto start = Clock::now();
  Handoff<Slot> handoff(2);
  std::string consumer_error;
  sim::Sha256 sha;
  sim::HashBackground(background, &sha);
  // Estimate on a second thread while this one renders the next frame.
  std::thread consumer([&] {
    common::Observation observation;
    ReferenceWorkload reference;
    int done = 0;
    while (Slot* slot = handoff.AcquireReady()) {
      const auto complete_start = Clock::now();
      source.Complete(&slot->frame);
      const sim::WorldFrame& frame = slot->frame;
      // Frame production in all: Read on the other thread, Complete here.
      result.source_ms.push_back(slot->source_ms + MsSince(complete_start));
      sim::ObservationOf(frame, &observation);
      int in_view = 0;
      for (const sim::PersonTruth& p : frame.people) {
        bool seen = false;
        for (const sim::PersonView& v : p.views) seen = seen || v.mask_pixels > 0;
        in_view += seen;
      }
      result.people_in_view.push_back(in_view);
      sim::HashFrameObservation(observation, &sha);  // images, then detections
      for (std::size_t k = 0; k < estimators.size(); ++k) {
        EstimatorRunResult& r = result.estimators[k];
        if (done == 0) {
          const std::string missing = common::MissingInputs(r.needs, observation, &background);
          if (!missing.empty()) {
            r.skipped = true;
            r.skip_reason = r.name + " " + missing + "; " + result.scenario + " has none";
          }
        }
        if (r.skipped) continue;
        const auto t0 = Clock::now();
        common::Estimate estimate = estimators[k]->Process(observation);
        r.frame_ms.push_back(MsSince(t0));
        const int num_cameras = static_cast<int>(observation.cameras.size());
        std::string score_error;
        if (!r.scorer->Add(frame.index, estimate, frame.people, frame.objects, num_cameras, &score_error)) {
          // The estimator broke its contract: the run fails rather than score it (Abort stops
          // the producer; the next AcquireReady ends this loop).
          consumer_error = r.name + " on " + result.scenario + ", " + score_error;
          handoff.Abort();
          break;
        }
      }
      handoff.Release(slot);
      ++done;
      if (options.reference_every_n_frames > 0 && done % options.reference_every_n_frames == 0) {
        result.reference_ms.push_back(reference.RunOnceMs());
      }
      if (options.progress) options.progress(done);
    }
  });
  std::string source_error;
  for (int i = 0; i < result.frames; ++i) {
    Slot* slot = handoff.AcquireFree();
    if (!slot) break;
    const auto t0 = Clock::now();
    if (!source.Read(i, &slot->frame, &source_error)) {
      handoff.Release(slot);
      break;
    }
    slot->source_ms = MsSince(t0);
    handoff.Publish(slot);
  }
  handoff.Close();
  consumer.join();
  if (!source_error.empty()) {
    *error = source_error;
    return false;
  }
  if (!consumer_error.empty()) {
    *error = consumer_error;
    return false;
  }
  result.wall_s = std::chrono::duration<double>(Clock::now() - start).count();
  result.observation_hash = sha.HexDigest();
  *out = std::move(result);
  return true;
}

json ResultsJson(const std::string& suite, const SequenceRunResult& sequence,
                 const EstimatorRunResult& estimator, bool with_frames) {
  json options = json::object();
  for (const auto& [k, v] : estimator.options) options[k] = v;
  json doc{
      {"schema", "posebench.results/1"},
      {"suite", suite},
      {"scenario", sequence.scenario},
      {"scenario_file", sequence.scenario_file},
      {"estimator", estimator.name},
      {"paper", estimator.paper},
      {"options", options},
      {"inputs", InputsJson(estimator.needs)},
      {"outputs", OutputsJson(estimator.gives)},
      // Outside help an estimator was given (a simulated detector, an initial skeleton), each
      // with its noise model; the reference estimators need none.
      {"sources", SourcesJson(sequence, estimator)},
      {"sequence",
       {{"origin", sequence.origin},
        {"frames", sequence.frames},
        {"fps", sequence.fps},
        {"observation_hash_sha256", sequence.observation_hash},
        {"renderer", sequence.renderer}}},
  };
  if (estimator.skipped) {
    doc["skipped"] = estimator.skip_reason;
    return doc;
  }
  const SequenceScorer& s = *estimator.scorer;
  // A map of reason -> count is a JSON object (an empty map an empty object).
  doc["summary"] = {{"counts", s.CountsJson()},
                    {"failures", json(s.Failures())},
                    {"track_failures", json(s.TrackFailures())},
                    {"figures", FiguresToJson(s.Summary())}};
  if (with_frames) doc["frames"] = s.FramesJson();
  return doc;
}

std::string ResultsText(const std::string& suite, const SequenceRunResult& sequence,
                        const EstimatorRunResult& estimator) {
  json doc = ResultsJson(suite, sequence, estimator, /*with_frames=*/false);
  if (estimator.skipped) return DumpJson(doc);
  const SequenceScorer& s = *estimator.scorer;
  return DumpJsonWithArray(std::move(doc), "frames", static_cast<std::size_t>(s.frames()),
                           [&s](std::size_t i) { return s.FrameJson(static_cast<int>(i)); });
}

json TimingJson(const SequenceRunResult& sequence, const EstimatorRunResult& estimator,
                double reference_ms) {
  auto round3 = [](double v) { return std::isfinite(v) ? json(std::round(v * 1000.0) / 1000.0) : json(nullptr); };
  std::vector<double> ms = estimator.frame_ms;
  const double median = MedianMs(ms);
  double mean = 0;
  for (double v : ms) mean += v;
  mean = ms.empty() ? std::nan("") : mean / static_cast<double>(ms.size());
  std::sort(ms.begin(), ms.end());
  const double p90 = ms.empty() ? std::nan("") : ms[std::min(ms.size() - 1, static_cast<std::size_t>(std::ceil(0.9 * ms.size())) - 1)];
  json per_frame = json::array();
  for (double v : estimator.frame_ms) per_frame.push_back(round3(v));
  // Frames by how many people were in view (a multi-person method's cost grows with them).
  std::map<int, std::vector<double>> by_people;
  for (std::size_t i = 0; i < estimator.frame_ms.size() && i < sequence.people_in_view.size(); ++i) {
    by_people[sequence.people_in_view[i]].push_back(estimator.frame_ms[i]);
  }
  json by_people_json = json::object();
  for (auto& [people, frame_ms] : by_people) {
    const double m = MedianMs(frame_ms);
    by_people_json[std::to_string(people)] = json{{"frames", frame_ms.size()},
                                                  {"median_ms", round3(m)},
                                                  {"frames_per_second", round3(m > 0 ? 1000.0 / m : std::nan(""))}};
  }
  return json{{"scenario", sequence.scenario},
              {"estimator", estimator.name},
              {"frames", estimator.frame_ms.size()},
              {"median_ms", round3(median)},
              {"mean_ms", round3(mean)},
              {"p90_ms", round3(p90)},
              {"frames_per_second", round3(median > 0 ? 1000.0 / median : std::nan(""))},
              {"relative_cost", round3(median / reference_ms)},
              {"by_people_in_view", by_people_json},
              {"per_frame_ms", per_frame}};
}

}  // namespace posebench::bench
