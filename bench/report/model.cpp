#include "bench/report/model.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>

namespace posebench::bench::report {

namespace fs = std::filesystem;

const json* Find(const json& object, const char* key) {
  if (!object.is_object()) return nullptr;
  const auto it = object.find(key);
  return it == object.end() ? nullptr : &*it;
}

const json& Require(const json& object, const char* key, json::value_t type, const std::string& file,
                    const std::string& where) {
  const json* v = Find(object, key);
  const char* expected = type == json::value_t::object  ? "an object"
                         : type == json::value_t::array ? "a list"
                         : type == json::value_t::string ? "a string"
                                                         : "a value";
  if (!v) throw ReportError(file + ": " + where + key + ": missing (expected " + expected + ")");
  if (v->type() != type) throw ReportError(file + ": " + where + key + ": expected " + expected);
  return *v;
}

std::optional<double> NumberOf(const json* v) {
  if (!v || !v->is_number()) return std::nullopt;
  const double d = v->get<double>();
  if (!std::isfinite(d)) return std::nullopt;
  return d;
}

std::string StringOr(const json& object, const char* key, const std::string& fallback) {
  const json* v = Find(object, key);
  return v && v->is_string() ? v->get<std::string>() : fallback;
}

namespace {

void CheckResults(Pair* p) {
  const json& doc = *p->doc;
  const json& summary = Require(doc, "summary", json::value_t::object, p->file, "");
  p->figures = &Require(summary, "figures", json::value_t::object, p->file, "summary.");
  for (const auto& [name, f] : p->figures->items()) {
    const std::string where = "summary.figures." + name + ".";
    if (!f.is_object()) throw ReportError(p->file + ": summary.figures." + name + ": expected {value, unit, better}");
    const json* value = Find(f, "value");
    if (!value || !(value->is_number() || value->is_null())) {
      throw ReportError(p->file + ": " + where + "value: expected a number or null");
    }
    Require(f, "unit", json::value_t::string, p->file, where);
  }
  p->counts = &Require(summary, "counts", json::value_t::object, p->file, "summary.");
  p->failures = &Require(summary, "failures", json::value_t::object, p->file, "summary.");
  for (const auto& [reason, count] : p->failures->items()) {
    if (!count.is_number_integer()) throw ReportError(p->file + ": summary.failures." + reason + ": expected a count");
  }
  if (summary.contains("track_failures")) {
    p->track_failures = &Require(summary, "track_failures", json::value_t::object, p->file, "summary.");
    for (const auto& [reason, count] : p->track_failures->items()) {
      if (!count.is_number_integer()) {
        throw ReportError(p->file + ": summary.track_failures." + reason + ": expected a count");
      }
    }
  }
  p->frames = &Require(doc, "frames", json::value_t::array, p->file, "");
  for (std::size_t i = 0; i < p->frames->size(); ++i) {
    const json* frame = Find((*p->frames)[i], "frame");
    if (!frame || !frame->is_number_integer()) {
      throw ReportError(p->file + ": frames[" + std::to_string(i) + "].frame: expected an integer");
    }
  }
  for (const json& o : Require(doc, "outputs", json::value_t::array, p->file, "")) {
    if (!o.is_string()) throw ReportError(p->file + ": outputs: expected a list of names");
    p->outputs.push_back(o.get<std::string>());
  }
  p->scenario_file = Require(doc, "scenario_file", json::value_t::string, p->file, "").get<std::string>();
  p->paper = StringOr(doc, "paper", "");
}

}  // namespace

Model BuildModel(const RunFolder& run) {
  Model m;
  m.index_file = (fs::path(run.path) / "run.json").string();
  m.timing_file = (fs::path(run.path) / "timing.json").string();
  m.suite = StringOr(run.index, "suite", "");
  m.suite_file = StringOr(run.index, "suite_file", "");
  m.producer = StringOr(run.index, "producer", "");
  if (const json* a = Find(run.index, "avatar_settings")) {
    if (!a->is_object()) throw ReportError(m.index_file + ": avatar_settings: expected an object");
    for (const auto& [k, v] : a->items()) {
      if (!v.is_string()) throw ReportError(m.index_file + ": avatar_settings." + k + ": expected a string");
    }
    m.avatar_settings = *a;
  }

  // Scenario and estimator order: as run.json lists them, then any others by name.
  std::vector<std::string> scenario_order, estimator_order;
  std::map<std::string, std::string> scenario_files;
  if (const json* s = Find(run.index, "scenarios"); s && s->is_array()) {
    for (std::size_t i = 0; i < s->size(); ++i) {
      const json& e = (*s)[i];
      if (!e.is_object() || !Find(e, "name") || !e["name"].is_string()) {
        throw ReportError(m.index_file + ": scenarios[" + std::to_string(i) + "].name: expected a string");
      }
      scenario_order.push_back(e["name"].get<std::string>());
      scenario_files[scenario_order.back()] = StringOr(e, "file", "");
    }
  }
  if (const json* s = Find(run.index, "estimators"); s && s->is_array()) {
    for (std::size_t i = 0; i < s->size(); ++i) {
      const json& e = (*s)[i];
      if (!e.is_object() || !Find(e, "name") || !e["name"].is_string()) {
        throw ReportError(m.index_file + ": estimators[" + std::to_string(i) + "].name: expected a string");
      }
      estimator_order.push_back(e["name"].get<std::string>());
    }
  }
  for (const auto& [key, doc] : run.results) {
    const std::string scenario = StringOr(doc, "scenario", "");
    const std::string estimator = StringOr(doc, "estimator", "");
    if (std::find(scenario_order.begin(), scenario_order.end(), scenario) == scenario_order.end()) scenario_order.push_back(scenario);
    if (std::find(estimator_order.begin(), estimator_order.end(), estimator) == estimator_order.end()) estimator_order.push_back(estimator);
  }
  m.estimators = estimator_order;

  const json* timing_runs = run.timing.is_object() ? Find(run.timing, "runs") : nullptr;
  const json* timing_sequences = run.timing.is_object() ? Find(run.timing, "sequences") : nullptr;
  if (run.timing.is_object()) {
    if (const json* machine = Find(run.timing, "machine"); machine && machine->is_string()) {
      m.machine = machine->get<std::string>();
    } else if (machine && machine->is_object()) {
      for (const auto& [k, v] : machine->items()) {
        m.machine += (m.machine.empty() ? "" : ", ") + k + ": " + (v.is_string() ? v.get<std::string>() : v.dump());
      }
    }
    m.threads = StringOr(run.timing, "threads", "");
    m.reference_ms = NumberOf(Find(run.timing, "reference_workload_ms"));
    if (timing_runs && !timing_runs->is_array()) throw ReportError(m.timing_file + ": runs: expected a list");
    if (timing_sequences && !timing_sequences->is_array()) throw ReportError(m.timing_file + ": sequences: expected a list");
  }
  auto timing_of = [](const json* list, const std::string& scenario, const std::string* estimator) -> const json* {
    if (!list) return nullptr;
    for (const json& e : *list) {
      if (StringOr(e, "scenario", "") != scenario) continue;
      if (estimator && StringOr(e, "estimator", "") != *estimator) continue;
      return &e;
    }
    return nullptr;
  };

  for (const std::string& scenario : scenario_order) {
    ScenarioGroup g;
    g.name = scenario;
    g.file = scenario_files[scenario];
    g.sequence_timing = timing_of(timing_sequences, scenario, nullptr);
    for (const std::string& estimator : estimator_order) {
      const auto it = run.results.find(scenario + "/" + estimator);
      if (it == run.results.end()) continue;
      Pair p;
      p.scenario = scenario;
      p.estimator = estimator;
      p.doc = &it->second;
      p.file = (fs::path(run.path) / "results" / scenario / (estimator + ".json")).string();
      if (const json* s = Find(*p.doc, "skipped"); s && s->is_string()) {
        g.skipped.emplace_back(estimator, s->get<std::string>());
        continue;
      }
      CheckResults(&p);
      p.timing = timing_of(timing_runs, scenario, &estimator);
      if (g.file.empty()) g.file = p.scenario_file;
      g.pairs.push_back(std::move(p));
    }
    if (const json* s = Find(run.index, "skipped"); s && s->is_array()) {
      for (const json& e : *s) {
        if (StringOr(e, "scenario", "") == scenario) g.skipped.emplace_back(StringOr(e, "estimator", ""), StringOr(e, "reason", ""));
      }
    }
    m.scenarios.push_back(std::move(g));
  }
  return m;
}

std::optional<double> FigureValue(const Pair& p, const std::string& name) {
  if (name == "timing.frames_per_second") return p.timing ? NumberOf(Find(*p.timing, "frames_per_second")) : std::nullopt;
  const json* f = Find(*p.figures, name.c_str());
  return f ? NumberOf(Find(*f, "value")) : std::nullopt;
}

bool HasFigure(const Pair& p, const std::string& name) {
  if (name == "timing.frames_per_second") return p.timing != nullptr;
  return Find(*p.figures, name.c_str()) != nullptr;
}

}  // namespace posebench::bench::report
