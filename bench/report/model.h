// The results model of a report: a run folder (bench/run_folder.h) checked and put in report
// order, scenario by scenario, with each (scenario, estimator) results document, its timing and
// (after RenderWorstFrames) its worst frames. Every part of the page reads this model.
#pragma once

#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "bench/report/worst_frames.h"
#include "bench/run_folder.h"

namespace posebench::bench::report {

using nlohmann::json;

// A malformed input; what() names the file and the key.
struct ReportError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct Thumbnail {
  int frame = 0;
  double error = 0;
  std::string file;  ///< relative to the report folder
  std::vector<unsigned char> png;
  int width_px = 0, height_px = 0;
  std::string mismatch;
};

struct Pair {
  std::string scenario, estimator, paper, file, scenario_file;
  const json* doc = nullptr;
  const json* figures = nullptr;   ///< summary.figures: name -> {value, unit, better}
  const json* frames = nullptr;    ///< frames[]
  const json* counts = nullptr;    ///< summary.counts
  const json* failures = nullptr;  ///< summary.failures: reason -> count
  /// summary.track_failures (reason -> count), or nullptr: results written before it, and
  /// estimators that follow no tracks, have none.
  const json* track_failures = nullptr;
  const json* timing = nullptr;    ///< timing.json runs[] entry, or nullptr
  std::vector<std::string> outputs;
  std::optional<FrameError> main_error;
  std::vector<WorstFrame> worst;
  std::vector<Thumbnail> thumbnails;
  std::string thumbnails_note;     ///< why there are no thumbnails
};

struct ScenarioGroup {
  std::string name, file, description;
  const json* sequence_timing = nullptr;  ///< timing.json sequences[] entry
  std::vector<Pair> pairs;
  std::vector<std::pair<std::string, std::string>> skipped;  ///< estimator, reason
};

struct Model {
  std::string suite, suite_file, producer, machine, threads, index_file, timing_file;
  std::optional<double> reference_ms;
  json avatar_settings = json::object();
  std::vector<ScenarioGroup> scenarios;
  std::vector<std::string> estimators;  ///< every estimator name, in run order
};

/// object[key], or nullptr when object is not an object or has no such key.
const json* Find(const json& object, const char* key);
/// object[key] of the given type; throws ReportError naming file, where and key otherwise.
const json& Require(const json& object, const char* key, json::value_t type, const std::string& file,
                    const std::string& where);
/// A finite number, or nullopt (absent, null, not a number, not finite).
std::optional<double> NumberOf(const json* v);
std::string StringOr(const json& object, const char* key, const std::string& fallback);

/// The run in report order: scenarios and estimators as run.json lists them, then any others
/// by name. Throws ReportError on a malformed document.
Model BuildModel(const RunFolder& run);

/// A summary figure of a pair ("timing.frames_per_second" from timing.json); nullopt when
/// it is absent or null.
std::optional<double> FigureValue(const Pair& p, const std::string& name);
bool HasFigure(const Pair& p, const std::string& name);

}  // namespace posebench::bench::report
