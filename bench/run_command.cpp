#include "bench/run_command.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <filesystem>
#include <set>
#include <thread>

#include "bench/args.h"
#include "bench/cli.h"
#include "bench/check.h"
#include "bench/estimate_json.h"
#include "bench/machine.h"
#include "bench/progress.h"
#include "bench/run_folder.h"
#include "bench/runner.h"
#include "bench/suite_config.h"
#include "bench/version.h"
#include "sim/sequence/staged_folder.h"

namespace posebench::bench {

namespace fs = std::filesystem;
using nlohmann::json;

const char* const kRunHelp = R"(usage: posebench run SUITE|SCENARIO --out RUN [options]

Renders every scenario of the suite (or the one scenario), runs the estimators on every frame
(rendering and estimation overlap on two threads), scores them against the ground truth and
times every frame. Writes the run folder RUN (whole or not at all):
  RUN/run.json                          index: suite, scenarios, hashes, estimators, options
  RUN/results/SCENARIO/ESTIMATOR.json   per-frame and summary figures (deterministic)
  RUN/timing.json                       per-frame ms, frames/s, machine, reference workload

options:
  --out RUN             the run folder (required)
  --overwrite           replace RUN if it exists
  --estimators a,b      run these (default: the suite's list, or every estimator)
  --set NAME.KEY=VALUE  set an estimator option (torso_pca.band_low=0.5) or an avatar
                        parameter of every person (avatar.height_m=1.6, avatar.global_scale,
                        avatar.width_factor, avatar.segments_m.thigh); repeatable
  --frames N            at most N frames of each scenario
  --backend NAME        auto (default), egl or osmesa
  --quiet               no progress bar
  --list                list the estimators with their inputs, outputs and options, and exit

Then: posebench check RUN --baseline reports/baseline/NAME, posebench report RUN --out DIR.
)";

const char* const kEvalHelp = R"(usage: posebench eval ESTIMATES --scenario SCENARIO --out RUN [options]

Scores an external method's estimates (JSON lines, bench/PROTOCOL.md) with the same metrics as
the built-in estimators. The truth comes from rendering the scenario again (deterministic);
with --sequence the exported folder's observation hash must equal this render's, proving the
method saw these frames (exit 2 otherwise), and its files are hashed again, so a frame changed
after the export is caught.

  posebench export SCENARIO DIR        write the sequence without ground truth
  (your method reads DIR, writes estimates.jsonl)
  posebench eval estimates.jsonl --scenario SCENARIO --sequence DIR --out RUN

options:
  --out RUN           the run folder (required), as posebench run writes it
  --scenario FILE     the scenario the sequence was exported from (required)
  --sequence DIR      the exported sequence: its frame count and hash are checked
  --name NAME         the estimator's name in the results (default: the file's header)
  --backend NAME      auto (default), egl or osmesa
  --overwrite         replace RUN if it exists
  --quiet             no progress bar
)";

const char* const kCheckHelp = R"(usage: posebench check RUN --baseline BASELINE

Compares a run with a baseline run folder (reports/baseline/NAME, written by posebench
baseline). Exits 1 when a figure is worse than its baseline by more than the suite's tolerance
(check.tolerances, check.default_tolerance_percent), outside an absolute bound (check.bounds), or
when an estimator's cost relative to the reference workload measured in the same run grew by
more than check.speed_tolerance_ratio; a pair (scenario, estimator) of the baseline that the run
lacks fails too. Prints a table of every figure that moved and by how much.
)";

const char* const kBaselineHelp = R"(usage: posebench baseline RUN --out BASELINE [--overwrite]

Makes RUN the baseline that posebench check compares with: copies run.json, results/ and
timing.json into BASELINE (for CI: reports/baseline/ci, committed). Do this on purpose only,
after a change that is meant to move the figures, and say why in the commit.
)";

namespace {

std::vector<std::string> SplitCommas(const std::string& s) {
  std::vector<std::string> out;
  std::size_t start = 0;
  while (start <= s.size()) {
    const std::size_t comma = s.find(',', start);
    const std::string item = s.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    if (!item.empty()) out.push_back(item);
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return out;
}

std::string Join(const json& list) {
  std::string s;
  for (const auto& v : list) s += (s.empty() ? "" : ", ") + v.get<std::string>();
  return s.empty() ? "-" : s;
}

void PrintEstimators() {
  for (const auto& e : Estimators()) {
    std::printf("%s  [%s]\n  %s\n  needs: %s; gives: %s\n", e.name.c_str(), e.paper.c_str(),
                e.description.c_str(), Join(InputsJson(e.needs)).c_str(), Join(OutputsJson(e.gives)).c_str());
    for (const auto& o : e.options) {
      std::printf("    %-34s = %-8s %s%s\n", o.name.c_str(), o.default_value.c_str(), o.doc.c_str(),
                  o.unit.empty() ? "" : (" [" + o.unit + "]").c_str());
    }
  }
}

/// Everything a run needs, decided and checked before the first frame.
struct RunPlan {
  std::string command;  ///< for messages: "run" or "eval"
  std::string suite_name, suite_file;
  /// One per sequence, in order: makes the frame source (a World, or a sequence folder).
  std::vector<std::function<std::unique_ptr<FrameSource>(std::string*)>> sources;
  std::vector<EstimatorSpec> specs;
  CheckConfig check;
  json avatar_settings = json::object();
  int max_frames = 0;  ///< --frames (0 = every frame); it changes the figures, so it is recorded
  std::string out_dir;
  /// Files and folders the run reads; out_dir may be none of them, nor hold or lie inside one.
  std::vector<std::string> inputs;
  bool overwrite = false;
  bool quiet = false;
  /// eval --sequence: the exported sequence's observation hash, which the render must equal
  /// (else the estimates were made on other frames and nothing is written).
  std::string expected_observation_hash;
  std::string expected_hash_source;
};

int ExecuteRun(const RunPlan& plan) {
  const char* cmd = plan.command.c_str();
  if (plan.sources.empty()) return Fail(cmd, "no sequences to run", 2);
  std::string error;
  auto folder = sim::StagedFolder::Open(plan.out_dir, plan.overwrite, &error, plan.inputs);
  if (!folder) return Fail(cmd, error, kExitBadInput);
  const fs::path root(folder->staging_path());

  std::vector<SequenceRunResult> runs;
  for (const auto& make_source : plan.sources) {
    auto source = make_source(&error);
    if (!source) return Fail(cmd, error, kExitBadInput);
    ProgressBar bar(plan.command + " " + source->ScenarioName(), source->NumFrames(), !plan.quiet);
    RunSequenceOptions options;
    options.progress = [&bar](int done) { bar.Update(done); };
    SequenceRunResult result;
    if (!RunSequence(*source, plan.specs, options, &result, &error)) {
      bar.Finish();
      return Fail(cmd, source->ScenarioName() + ": " + error, kExitBadInput);
    }
    bar.Finish();
    runs.push_back(std::move(result));
  }
  if (!plan.expected_observation_hash.empty() && !runs.empty() &&
      runs.front().observation_hash != plan.expected_observation_hash) {
    return Fail(cmd, plan.expected_hash_source + ": the sequence (hash " + plan.expected_observation_hash.substr(0, 12) +
                         ") is not what this binary renders for " + runs.front().scenario + " (hash " +
                         runs.front().observation_hash.substr(0, 12) +
                         "): the estimates were made on other frames (another scenario version, seed, "
                         "renderer or Mesa); nothing written",
                kExitBadInput);
  }
  // Speed is judged against the reference workload timed on the estimating thread during the
  // run, under the same load as the estimators (bench/machine.h).
  std::vector<double> all_reference_ms;
  for (const SequenceRunResult& r : runs) {
    all_reference_ms.insert(all_reference_ms.end(), r.reference_ms.begin(), r.reference_ms.end());
  }
  const double reference_ms = MedianMs(all_reference_ms);
  auto round3 = [](double v) { return std::round(v * 1000.0) / 1000.0; };

  json index_scenarios = json::array(), results_files = json::array(), skipped = json::array();
  json timing_runs = json::array(), timing_sequences = json::array();
  for (const SequenceRunResult& r : runs) {
    index_scenarios.push_back(json{{"name", r.scenario},
                                   {"file", r.scenario_file},
                                   {"origin", r.origin},
                                   {"frames", r.frames},
                                   {"observation_hash_sha256", r.observation_hash},
                                   {"renderer", r.renderer}});
    for (const EstimatorRunResult& e : r.estimators) {
      const std::string rel = "results/" + r.scenario + "/" + e.name + ".json";
      if (e.skipped) {
        skipped.push_back(json{{"scenario", r.scenario}, {"estimator", e.name}, {"reason", e.skip_reason}});
        continue;
      }
      fs::create_directories(root / "results" / r.scenario);
      if (!sim::WriteFileAtomically((root / rel).string(), ResultsText(plan.suite_name, r, e), &error)) {
        return Fail(cmd, error, kExitBadInput);
      }
      results_files.push_back(rel);
      timing_runs.push_back(TimingJson(r, e, MedianMs(r.reference_ms)));
    }
    timing_sequences.push_back(json{{"scenario", r.scenario},
                                    {"frames", r.frames},
                                    {"render_median_ms", round3(MedianMs(r.source_ms))},
                                    {"reference_workload_ms", round3(MedianMs(r.reference_ms))},
                                    {"wall_s", round3(r.wall_s)},
                                    {"overlapped_frames_per_second", round3(r.frames / std::max(r.wall_s, 1e-9))}});
  }
  // The options each estimator ran with, as RunSequence recorded them (same for every sequence).
  json estimators = json::array();
  for (const EstimatorRunResult& e : runs.front().estimators) {
    json options = json::object();
    for (const auto& [k, v] : e.options) options[k] = v;
    estimators.push_back(json{{"name", e.name}, {"paper", e.paper}, {"options", options}});
  }
  const json index{{"schema", kRunSchema},
                   {"producer", VersionString()},
                   {"suite", plan.suite_name},
                   {"suite_file", plan.suite_file},
                   {"avatar_settings", plan.avatar_settings},
                   {"max_frames", plan.max_frames},
                   {"scenarios", index_scenarios},
                   {"estimators", estimators},
                   {"results", results_files},
                   {"skipped", skipped},
                   {"check", CheckConfigToJson(plan.check)}};
  const json timing{{"schema", kTimingSchema},
                    {"machine", MachineDescription()},
                    {"threads", "frames rendered (or read) on one thread, estimators run on another"},
                    {"reference_workload_ms", round3(reference_ms)},
                    {"runs", timing_runs},
                    {"sequences", timing_sequences}};
  if (!sim::WriteFileAtomically((root / "run.json").string(), DumpJson(index), &error) ||
      !sim::WriteFileAtomically((root / "timing.json").string(), DumpJson(timing), &error) ||
      !folder->Commit(&error)) {
    return Fail(cmd, error, kExitBadInput);
  }

  // The summary a person reads at the end of a run.
  std::printf("%-18s %-16s %6s %8s  %s\n", "scenario", "estimator", "DP %", "ms/frame", "main figures");
  for (const SequenceRunResult& r : runs) {
    for (const EstimatorRunResult& e : r.estimators) {
      if (e.skipped) {
        std::printf("%-18s %-16s skipped: %s\n", r.scenario.c_str(), e.name.c_str(), e.skip_reason.c_str());
        continue;
      }
      std::string main;
      double dp = std::nan("");
      for (const Figure& f : e.scorer->Summary()) {
        char buf[128] = "";
        if (f.name == "detection.dp_percent") {
          dp = f.value;
        } else if (f.name.find(".mean_error_") != std::string::npos && f.name.find('.') == f.name.rfind('.')) {
          std::snprintf(buf, sizeof(buf), "%s %.3g %s", f.name.c_str(), f.value, f.unit.c_str());
        } else if (f.name == "posture.accuracy_percent" || f.name == "head_yaw.success_percent" ||
                   f.name == "blobs.face_detection_rate_percent" || f.name == "blobs.classification_accuracy_percent" ||
                   f.name == "objects.detection_rate_percent" || f.name == "objects.worst_detection_rate_percent") {
          std::snprintf(buf, sizeof(buf), "%s %.1f %%", f.name.c_str(), f.value);
        }
        if (buf[0]) main += (main.empty() ? "" : ", ") + std::string(buf);
      }
      std::printf("%-18s %-16s %6.1f %8.2f  %s\n", r.scenario.c_str(), e.name.c_str(), dp, MedianMs(e.frame_ms), main.c_str());
    }
  }
  std::printf("%zu sequence(s), %u cores; reference workload %.2f ms\n  -> %s\n", runs.size(),
              std::thread::hardware_concurrency(), reference_ms, folder->final_path().c_str());
  return 0;
}

bool IsSequenceFolder(const std::string& path) {
  return fs::is_directory(path) && fs::exists(fs::path(path) / "manifest.json");
}

std::function<std::unique_ptr<FrameSource>(std::string*)> WorldSourceFactory(
    sim::Scenario scenario, sim::WorldOptions options) {
  return [scenario = std::move(scenario), options](std::string* error) -> std::unique_ptr<FrameSource> {
    auto world = sim::World::Create(scenario, options, error);
    if (!world) return nullptr;
    return MakeWorldSource(std::move(world));
  };
}

/// Replays an external method's estimates file frame by frame (posebench eval): the file's
/// estimates go through the same scorer as a built-in estimator's.
class ReplayEstimator final : public common::Estimator {
 public:
  explicit ReplayEstimator(std::shared_ptr<const EstimatesFile> file) : file_(std::move(file)) {}
  std::string Name() const override { return file_->estimator; }
  common::Inputs Needs() const override { return 0; }
  common::Outputs Gives() const override { return file_->outputs; }
  std::vector<std::pair<std::string, std::string>> OptionValues() const override { return {}; }
  void Reset(const common::Background&) override {}
  common::Estimate Process(const common::Observation& observation) override {
    const auto i = static_cast<std::size_t>(observation.frame_index);
    if (i < file_->frames.size() && file_->frames[i]) return *file_->frames[i];
    common::Estimate none;
    none.Fail(common::Failure::kNoEstimate, "no line for this frame in the estimates file");
    return none;
  }

 private:
  std::shared_ptr<const EstimatesFile> file_;
};

}  // namespace

int RunRun(const std::vector<std::string>& argv) {
  Args args(argv, {"overwrite", "quiet", "help", "list"}, {"out", "estimators", "set", "frames", "backend"});
  if (!args.ok()) return Usage("run", args.error(), kRunHelp);
  if (args.Flag("help")) {
    std::fputs(kRunHelp, stdout);
    return 0;
  }
  if (args.Flag("list")) {
    PrintEstimators();
    return 0;
  }
  if (args.positional().size() != 1) return Usage("run", "run takes one SUITE or SCENARIO file, or a sequence folder", kRunHelp);
  const auto out_dir = args.Option("out");
  if (!out_dir) return Usage("run", "run needs --out RUN", kRunHelp);
  const std::string& input = args.positional().front();
  if (!fs::exists(input)) return Fail("run", input + ": no such file", kExitBadInput);
  if (fs::is_directory(input) && !IsSequenceFolder(input)) {
    return Fail("run", input + ": is a folder but not a sequence folder (it has no manifest.json); expected a "
                "suite or scenario file, or a folder written by posebench render", kExitBadInput);
  }

  RunPlan plan;
  plan.command = "run";
  plan.out_dir = *out_dir;
  plan.inputs = {input};
  plan.overwrite = args.Flag("overwrite");
  plan.quiet = args.Flag("quiet");
  std::string error;
  sim::WorldOptions world_options;
  if (!ParseWorldOptions(args, &world_options, &error)) return Usage("run", error, kRunHelp);
  plan.max_frames = world_options.max_frames;
  Settings settings;
  if (!ParseSettings(args.Options("set"), &settings, &error)) return Fail("run", error, 2);

  HarnessSuite suite;
  if (IsSequenceFolder(input)) {
    // A rendered sequence read back: the estimators cannot tell it from a live render.
    auto reader = sim::SequenceReader::Open(input, &error);
    if (!reader) return Fail("run", error, 2);
    if (!reader->has_ground_truth()) {
      return Fail("run", input + ": has no ground truth (an export); score a method's estimates on it with posebench eval", 2);
    }
    if (!settings.avatar.empty()) return Fail("run", "--set avatar.*: a sequence on disk is already rendered", 2);
    suite.name = reader->scenario_name();
    suite.source_path = input;
    for (const auto& e : Estimators()) suite.estimators.push_back(e.name);
    auto shared = std::make_shared<std::unique_ptr<sim::SequenceReader>>(std::move(reader));
    plan.sources.push_back([shared](std::string* e) -> std::unique_ptr<FrameSource> {
      if (!*shared) {
        *e = "the sequence was already read";
        return nullptr;
      }
      return MakeSequenceSource(std::move(*shared));
    });
  } else {
    if (!LoadHarnessSuite(input, &suite, &error)) return Fail("run", error, 2);
    // Every scenario is checked before the first is rendered, so a typo fails in a second.
    for (const auto& path : suite.scenario_paths) {
      sim::Scenario s;
      if (!sim::LoadScenario(path, &s, &error)) return Fail("run", error, 2);
      if (!ApplyAvatarSettings(settings.avatar, &s, &error)) return Fail("run", error, 2);
      plan.inputs.push_back(path);
      for (const sim::PersonSpec& person : s.people) {
        for (const sim::MotionSpec& m : person.motion) plan.inputs.push_back(m.bvh_path);
        plan.inputs.push_back(person.mesh_file);
      }
      plan.sources.push_back(WorldSourceFactory(std::move(s), world_options));
    }
  }
  if (const auto e = args.Option("estimators")) {
    suite.estimators = SplitCommas(*e);
    if (suite.estimators.empty()) return Usage("run", "--estimators expects a comma-separated list", kRunHelp);
    for (const auto& name : suite.estimators) {
      if (!FindEstimator(name)) {
        return Fail("run", "--estimators: unknown estimator '" + name + "' (expected one of: " + EstimatorNames() + ")", 2);
      }
    }
  }
  for (const auto& name : suite.estimators) {
    EstimatorSpec spec;
    spec.info = FindEstimator(name);
    if (suite.options.count(name)) spec.settings = suite.options[name];
    for (const auto& kv : settings.estimators[name]) spec.settings.push_back(kv);
    std::string e;
    if (!spec.info->create(spec.settings, &e)) return Fail("run", e, 2);
    plan.specs.push_back(std::move(spec));
  }
  plan.suite_name = suite.name;
  plan.suite_file = suite.source_path;
  plan.check = suite.check;
  for (const auto& [k, v] : settings.avatar) plan.avatar_settings[k] = v;
  return ExecuteRun(plan);
}

int RunEval(const std::vector<std::string>& argv) {
  Args args(argv, {"overwrite", "quiet", "help"}, {"out", "scenario", "sequence", "backend", "name"});
  if (!args.ok()) return Usage("eval", args.error(), kEvalHelp);
  if (args.Flag("help")) {
    std::fputs(kEvalHelp, stdout);
    return 0;
  }
  if (args.positional().size() != 1) return Usage("eval", "eval takes one ESTIMATES file", kEvalHelp);
  const auto out_dir = args.Option("out");
  const auto scenario_path = args.Option("scenario");
  if (!out_dir) return Usage("eval", "eval needs --out RUN", kEvalHelp);
  if (!scenario_path) return Usage("eval", "eval needs --scenario SCENARIO (the scenario the sequence was exported from)", kEvalHelp);
  std::string error;
  sim::Scenario scenario;
  if (!sim::LoadScenario(*scenario_path, &scenario, &error)) return Fail("eval", error, 2);
  sim::WorldOptions world_options;
  if (!ParseWorldOptions(args, &world_options, &error)) return Usage("eval", error, kEvalHelp);
  int frames = scenario.frames;
  std::string exported_hash;
  if (const auto seq = args.Option("sequence")) {
    auto reader = sim::SequenceReader::Open(*seq, &error);
    if (!reader) return Fail("eval", error, 2);
    if (reader->scenario_name() != scenario.name) {
      return Fail("eval", *seq + ": is a sequence of '" + reader->scenario_name() + "', not of '" + scenario.name + "'", 2);
    }
    frames = reader->NumFrames();
    // The files themselves, not the manifest's word for them: an altered frame is caught.
    if (!reader->ComputeObservationHash(&exported_hash, &error)) return Fail("eval", error, kExitBadInput);
    if (!reader->observation_hash().empty() && reader->observation_hash() != exported_hash) {
      return Fail("eval", *seq + ": its frames do not match the observation hash in its manifest.json (" +
                              reader->observation_hash().substr(0, 12) + " there, " + exported_hash.substr(0, 12) +
                              " from the files): a file was changed after the export; nothing written",
                  kExitBadInput);
    }
  }
  world_options.max_frames = frames;
  auto file = std::make_shared<EstimatesFile>();
  if (!ReadEstimatesFile(args.positional().front(), frames, file.get(), &error)) return Fail("eval", error, 2);
  if (const auto name = args.Option("name")) {
    if (const std::string why = sim::PathComponentError(*name); !why.empty()) {
      return Usage("eval", "--name " + why, kEvalHelp);
    }
    file->estimator = *name;
  }
  for (std::size_t i = 0; i < file->frames.size(); ++i) {
    if (!file->frames[i]) continue;
    for (const common::PersonEstimate& e : file->frames[i]->people) {
      if (e.camera_index < 0 || e.camera_index >= static_cast<int>(scenario.cameras.size())) {
        return Fail("eval", args.positional().front() + ": frame " + std::to_string(i) + ": camera " +
                                std::to_string(e.camera_index) + " does not exist (" + scenario.name + " has " +
                                std::to_string(scenario.cameras.size()) + ")",
                    2);
      }
    }
  }
  if (file->estimator.empty()) file->estimator = "external";

  EstimatorInfo info;
  info.name = file->estimator;
  info.description = "external method, estimates read from " + args.positional().front();
  info.paper = "external";
  info.gives = file->outputs;
  info.create = [file](const OptionSettings&, std::string*) -> std::unique_ptr<common::Estimator> {
    return std::make_unique<ReplayEstimator>(file);
  };
  RunPlan plan;
  plan.command = "eval";
  plan.out_dir = *out_dir;
  plan.inputs = {args.positional().front(), *scenario_path, args.Option("sequence").value_or("")};
  plan.overwrite = args.Flag("overwrite");
  plan.quiet = args.Flag("quiet");
  plan.suite_name = scenario.name;
  plan.suite_file = *scenario_path;
  plan.specs.push_back(EstimatorSpec{&info, {}});
  // The truth comes from rendering the scenario again: rendering is deterministic, and the
  // observation hash proves the frames are the ones the method saw.
  plan.sources.push_back(WorldSourceFactory(scenario, world_options));
  plan.expected_observation_hash = exported_hash;
  plan.expected_hash_source = args.Option("sequence").value_or("");
  return ExecuteRun(plan);
}

int RunCheck(const std::vector<std::string>& argv) {
  Args args(argv, {"help"}, {"baseline", "suite"});
  if (!args.ok()) return Usage("check", args.error(), kCheckHelp);
  if (args.Flag("help")) {
    std::fputs(kCheckHelp, stdout);
    return 0;
  }
  if (args.positional().size() != 1) return Usage("check", "check takes one RUN folder", kCheckHelp);
  const auto baseline_dir = args.Option("baseline");
  if (!baseline_dir) return Usage("check", "check needs --baseline BASELINE", kCheckHelp);
  RunFolder run, baseline;
  std::string error;
  if (!ReadRunFolder(args.positional().front(), &run, &error)) return Fail("check", error, 2);
  if (!ReadRunFolder(*baseline_dir, &baseline, &error)) return Fail("check", "baseline: " + error, 2);
  CheckConfig config;
  if (const auto suite_path = args.Option("suite")) {
    HarnessSuite suite;
    if (!LoadHarnessSuite(*suite_path, &suite, &error)) return Fail("check", error, 2);
    config = suite.check;
  } else if (!run.index.contains("check") || !CheckConfigFromJson(run.index["check"], &config, &error)) {
    return Fail("check", run.path + "/run.json: " + (error.empty() ? "no check settings" : error), 2);
  }
  if (const std::string unmatched = UnmatchedCheckPatterns(config, run, baseline); !unmatched.empty()) {
    // run.json is a file: a suite_file of another type names the run folder instead of throwing.
    const auto suite_file = run.index.find("suite_file");
    const std::string where = args.Option("suite")       ? *args.Option("suite")
                              : suite_file != run.index.end() && suite_file->is_string() ? suite_file->get<std::string>()
                                                                                         : run.path;
    return Fail("check", where + ": " +
                             unmatched, kExitBadInput);
  }
  const CheckSummary summary = CheckAgainstBaseline(run, baseline, config);
  for (const std::string& note : summary.notes) std::printf("note: %s\n", note.c_str());
  if (!summary.rows.empty()) {
    std::printf("%-16s %-15s %-34s %12s %12s %12s %10s  %s\n", "scenario", "estimator", "figure",
                "baseline", "now", "worse by", "allowed", "status");
    for (const CheckRow& r : summary.rows) {
      std::printf("%-16s %-15s %-34s %12.6g %12.6g %12.6g %10.4g  %s%s%s\n", r.scenario.c_str(),
                  r.estimator.c_str(), r.figure.c_str(), r.baseline, r.current, r.worsening, r.allowed,
                  r.failed ? "FAIL" : "ok", r.note.empty() ? "" : ": ", r.note.c_str());
    }
  }
  std::printf("check %s: %d figures compared with %s, %d moved, %d failed\n",
              summary.passed() ? "passed" : "FAILED", summary.figures_compared, baseline_dir->c_str(),
              static_cast<int>(summary.rows.size()), summary.failures);
  return summary.passed() ? 0 : 1;
}

int RunBaseline(const std::vector<std::string>& argv) {
  Args args(argv, {"help", "overwrite"}, {"out"});
  if (!args.ok()) return Usage("baseline", args.error(), kBaselineHelp);
  if (args.Flag("help")) {
    std::fputs(kBaselineHelp, stdout);
    return 0;
  }
  if (args.positional().size() != 1) return Usage("baseline", "baseline takes one RUN folder", kBaselineHelp);
  const auto out = args.Option("out");
  if (!out) return Usage("baseline", "baseline needs --out BASELINE", kBaselineHelp);
  RunFolder run;
  std::string error;
  if (!ReadRunFolder(args.positional().front(), &run, &error)) return Fail("baseline", error, 2);
  auto folder = sim::StagedFolder::Open(*out, args.Flag("overwrite"), &error, {run.path});
  if (!folder) return Fail("baseline", error, kExitBadInput);
  const fs::path from(run.path), to(folder->staging_path());
  std::error_code ec;
  fs::copy_file(from / "run.json", to / "run.json", ec);
  if (!ec && fs::exists(from / "timing.json")) fs::copy_file(from / "timing.json", to / "timing.json", ec);
  for (const json& rel : run.index["results"]) {
    if (ec) break;
    const fs::path target = to / rel.get<std::string>();
    fs::create_directories(target.parent_path(), ec);
    if (!ec) fs::copy_file(from / rel.get<std::string>(), target, ec);
  }
  if (ec) return Fail("baseline", std::string("copy failed: ") + ec.message(), kExitBadInput);
  if (!folder->Commit(&error)) return Fail("baseline", error, kExitBadInput);
  std::printf("baseline: %zu results of %s -> %s\n", run.results.size(), run.path.c_str(), folder->final_path().c_str());
  return 0;
}

}  // namespace posebench::bench
