#include "bench/check.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>

#include "algorithms/common/nearest_names.h"

namespace posebench::bench {

using nlohmann::json;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// The documents come from files: a key of another type than expected reads as absent, never
// as a json::type_error (nlohmann's value() throws on a non-object or a value of another type).
const json* Member(const json& object, const char* key) {
  if (!object.is_object()) return nullptr;
  const auto it = object.find(key);
  return it == object.end() ? nullptr : &*it;
}

std::string StringOr(const json& object, const char* key, const std::string& fallback) {
  const json* v = Member(object, key);
  return v && v->is_string() ? v->get<std::string>() : fallback;
}

double Value(const json& figure) {
  const json* v = Member(figure, "value");
  return v && v->is_number() ? v->get<double>() : kNaN;
}

const json* Figures(const json& results) {
  const json* summary = Member(results, "summary");
  const json* figures = summary ? Member(*summary, "figures") : nullptr;
  return figures && figures->is_object() ? figures : nullptr;
}

const json* FindTiming(const json& timing, const std::string& scenario, const std::string& estimator) {
  const json* runs = Member(timing, "runs");
  if (!runs || !runs->is_array()) return nullptr;
  for (const json& r : *runs) {
    if (StringOr(r, "scenario", "") == scenario && StringOr(r, "estimator", "") == estimator) return &r;
  }
  return nullptr;
}

double RelativeCost(const json* timing_run) {
  const json* v = timing_run ? Member(*timing_run, "relative_cost") : nullptr;
  return v && v->is_number() ? v->get<double>() : kNaN;
}

}  // namespace

CheckSummary CheckAgainstBaseline(const RunFolder& run, const RunFolder& baseline,
                                  const CheckConfig& config) {
  CheckSummary s;
  auto fail = [&](CheckRow row, const std::string& note) {
    row.failed = true;
    row.note = note;
    ++s.failures;
    s.rows.push_back(std::move(row));
  };
  // A baseline of another suite compares other scenarios or settings: nothing it says holds.
  const std::string run_suite = StringOr(run.index, "suite", ""), base_suite = StringOr(baseline.index, "suite", "");
  if (run_suite != base_suite) {
    fail(CheckRow{"(suite)", "", "", kNaN, kNaN, 0, 0, false, ""},
         "the baseline is of suite '" + base_suite + "', this run of suite '" + run_suite + "'");
  }
  if (run.timing.is_null() || baseline.timing.is_null()) {
    s.notes.push_back(std::string("speed unchecked: no timing.json in ") +
                      (run.timing.is_null() ? "the run" : "") +
                      (run.timing.is_null() && baseline.timing.is_null() ? " or " : "") +
                      (baseline.timing.is_null() ? "the baseline" : ""));
  }
  // Sequences that changed: figures may move for a reason outside the estimators.
  const json* base_scenarios = Member(baseline.index, "scenarios");
  const json* run_scenarios = Member(run.index, "scenarios");
  if (base_scenarios && run_scenarios && base_scenarios->is_array() && run_scenarios->is_array()) {
    for (const json& b : *base_scenarios) {
      for (const json& r : *run_scenarios) {
        const std::string b_hash = StringOr(b, "observation_hash_sha256", "");
        const std::string r_hash = StringOr(r, "observation_hash_sha256", "");
        if (StringOr(r, "name", "") == StringOr(b, "name", "") && r_hash != b_hash) {
          s.notes.push_back(StringOr(b, "name", "") + ": the observed sequence differs from the baseline's (hash " +
                            r_hash.substr(0, 12) + " vs " + b_hash.substr(0, 12) +
                            "): the scene, renderer or Mesa version changed");
        }
      }
    }
  }
  for (const auto& [key, base_doc] : baseline.results) {
    const std::string scenario = StringOr(base_doc, "scenario", "");
    const std::string estimator = StringOr(base_doc, "estimator", "");
    CheckRow missing{scenario, estimator, "(results)", kNaN, kNaN, 0, 0, false, ""};
    const auto it = run.results.find(key);
    if (it == run.results.end()) {
      fail(missing, "the run has no results for this pair");
      continue;
    }
    const json* base_figures = Figures(base_doc);
    const json* run_figures = Figures(it->second);
    if (!base_figures || !run_figures) {
      if (base_figures && !run_figures) fail(missing, "the run has no figures (skipped?)");
      continue;
    }
    for (const auto& [name, base_fig] : base_figures->items()) {
      const double b = Value(base_fig);
      const double c = run_figures->contains(name) ? Value((*run_figures)[name]) : kNaN;
      ++s.figures_compared;
      CheckRow row{scenario, estimator, name, b, c, 0, 0, false, ""};
      if (std::isnan(b)) {
        if (!std::isnan(c)) {
          row.note = "new";
          s.rows.push_back(row);
        }
        continue;
      }
      if (std::isnan(c)) {
        fail(row, "no value in the run");
        continue;
      }
      const bool lower_better = StringOr(base_fig, "better", "lower") == "lower";
      row.worsening = lower_better ? c - b : b - c;
      const double* tol = FindForFigure(config.tolerances, scenario, estimator, name);
      // Results are deterministic; the floor only absorbs the 1e-6 rounding of the files.
      row.allowed = tol ? *tol : std::max(1e-6, std::abs(b) * config.default_tolerance_percent / 100.0);
      if (row.worsening > row.allowed) {
        fail(row, "worse than the baseline by more than the tolerance");
      } else if (row.worsening != 0.0) {
        s.rows.push_back(row);
      }
    }
    for (const auto& [name, fig] : run_figures->items()) {
      const double c = Value(fig);
      const FigureBound* bound = FindForFigure(config.bounds, scenario, estimator, name);
      if (!bound) continue;
      // A figure with nothing to compute over in the baseline and in the run (the torso yaw of
      // a person lying down) has no value to bound; one that lost its value fails.
      const double b = base_figures->contains(name) ? Value((*base_figures)[name]) : kNaN;
      if (std::isnan(c) && std::isnan(b) && base_figures->contains(name)) continue;
      CheckRow row{scenario, estimator, name, b, c, 0, 0, false, "bound"};
      if (std::isnan(c)) {
        fail(row, "no value to hold against its bound");
      } else if (bound->min && c < *bound->min) {
        row.allowed = *bound->min;
        fail(row, "below its bound min");
      } else if (bound->max && c > *bound->max) {
        row.allowed = *bound->max;
        fail(row, "above its bound max");
      }
    }
    const json* bt = FindTiming(baseline.timing, scenario, estimator);
    const json* rt = FindTiming(run.timing, scenario, estimator);
    if (const double b = RelativeCost(bt), c = RelativeCost(rt); !std::isnan(b) && !std::isnan(c)) {
      // A cost below 1 % of the reference workload (a detector replaying its channel: a few
      // microseconds a frame) is below what per-frame timing resolves; its ratio is noise.
      constexpr double kLeastTimedRelativeCost = 0.01;
      if (b > 0 && std::max(b, c) >= kLeastTimedRelativeCost) {
        CheckRow row{scenario, estimator, "speed.relative_cost", b, c, c / b - 1.0,
                     config.speed_tolerance_ratio - 1.0, false, "speed"};
        if (c / b > config.speed_tolerance_ratio) {
          fail(row, "slower, relative to the reference workload, than the baseline allows");
        } else if (std::abs(c / b - 1.0) > 0.1) {
          s.rows.push_back(row);  // timing noise below 10 % is not worth a line
        }
      }
    }
  }
  return s;
}

std::string UnmatchedCheckPatterns(const CheckConfig& config, const RunFolder& run,
                                   const RunFolder& baseline) {
  std::set<std::string> names;  // every figure, as FIGURE, ESTIMATOR/FIGURE and S/E/FIGURE
  for (const RunFolder* folder : {&run, &baseline}) {
    for (const auto& [key, doc] : folder->results) {
      const json* figures = Figures(doc);
      if (!figures) continue;
      const std::string scenario = StringOr(doc, "scenario", ""), estimator = StringOr(doc, "estimator", "");
      for (const auto& [name, fig] : figures->items()) {
        names.insert(name);
        names.insert(estimator + "/" + name);
        names.insert(scenario + "/" + estimator + "/" + name);
      }
    }
  }
  const std::vector<std::string> candidates(names.begin(), names.end());
  std::string message;
  auto check = [&](const std::string& section, const std::string& pattern) {
    if (names.count(pattern)) return;
    const std::vector<std::string> near = common::NearestNames(pattern, candidates, 3);
    std::string list;
    for (const auto& n : near) list += (list.empty() ? "" : ", ") + n;
    message += (message.empty() ? "" : "; ") + std::string("check.") + section + "." + pattern +
               ": names no figure of the run or the baseline" + (list.empty() ? "" : " (nearest: " + list + ")");
  };
  for (const auto& [pattern, v] : config.tolerances) check("tolerances", pattern);
  for (const auto& [pattern, b] : config.bounds) check("bounds", pattern);
  return message;
}

}  // namespace posebench::bench
