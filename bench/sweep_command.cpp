#include "bench/sweep_command.h"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <set>
#include <sstream>
#include <thread>

#include "algorithms/common/option_fields.h"
#include "bench/args.h"
#include "bench/cli.h"
#include "bench/process.h"
#include "bench/progress.h"
#include "bench/report/charts.h"
#include "bench/run_folder.h"
#include "bench/suite_config.h"
#include "sim/sequence/staged_folder.h"

extern char** environ;

namespace posebench::bench {

namespace fs = std::filesystem;
using nlohmann::json;

const char* const kSweepHelp = R"(usage: posebench sweep SUITE|SCENARIO --param NAME=FROM:TO:STEP --out DIR [options]
       posebench sweep SUITE|SCENARIO --param NAME=V1,V2,... --out DIR [options]

Runs the suite once per value of one parameter and writes DIR/sweep.csv, DIR/sweep.md,
DIR/index.html (a plot) and DIR/sweep.json with the best value. NAME is an estimator option
(torso_pca.band_low) or an avatar parameter of every person (avatar.height_m,
avatar.global_scale, avatar.width_factor, avatar.segments_m.thigh). Each point is an
independent posebench run (in DIR/points/NNN, with its log) and --jobs of them run at once.

options:
  --param NAME=...   the parameter and its values (required)
  --out DIR          where the sweep goes (required)
  --metric FIGURE    the figure to optimise (default: the first mean error the estimators
                     give, e.g. torso_yaw.mean_error_deg); averaged over the suite's scenarios
  --estimators a,b   run these (default: the suite's; for an estimator option, that estimator)
  --set NAME.KEY=V   fixed settings for every point; repeatable
  --frames N         at most N frames of each scenario
  --jobs N           points run at once (default: the number of cores)
  --overwrite        replace DIR if it exists
  --quiet            no progress bar
)";

bool ParseSweepParam(const std::string& text, std::string* name, std::vector<std::string>* values,
                     std::string* error) {
  const auto eq = text.find('=');
  if (eq == std::string::npos || eq == 0 || eq + 1 == text.size() || text.find('.') > eq) {
    *error = "--param " + text + ": expected NAME.KEY=FROM:TO:STEP or NAME.KEY=V1,V2,...";
    return false;
  }
  *name = text.substr(0, eq);
  const std::string spec = text.substr(eq + 1);
  values->clear();
  if (spec.find(':') != std::string::npos) {
    double lo = 0, hi = 0, step = 0;
    char tail = 0;
    if (std::sscanf(spec.c_str(), "%lf:%lf:%lf%c", &lo, &hi, &step, &tail) != 3 || !(step > 0) ||
        !(hi >= lo) || !std::isfinite(lo) || !std::isfinite(hi)) {
      *error = "--param " + text + ": expected FROM:TO:STEP with FROM <= TO and STEP > 0";
      return false;
    }
    const double count = std::floor((hi - lo) / step + 1e-9) + 1;
    if (count > 1000) {
      *error = "--param " + text + ": more than 1000 values";
      return false;
    }
    for (int i = 0; i < static_cast<int>(count); ++i) {
      // 12 significant digits, so that 0.1 steps print as 0.3, not 0.30000000000000004.
      char buf[32];
      std::snprintf(buf, sizeof(buf), "%.12g", lo + i * step);
      values->push_back(buf);
    }
  } else {
    std::stringstream ss(spec);
    for (std::string item; std::getline(ss, item, ',');) {
      if (!item.empty()) values->push_back(item);
    }
  }
  if (values->empty()) {
    *error = "--param " + text + ": no values";
    return false;
  }
  return true;
}

namespace {

struct Point {
  std::string value;
  std::string dir, log;
  pid_t pid = -1;
  int status = -1;
};

// The posebench binary that runs each point: this one, unless $POSEBENCH_EXE names another
// (the tests run sweeps from the test binary).
std::string SelfExe() {
  if (const char* exe = std::getenv("POSEBENCH_EXE")) return exe;
  std::error_code ec;
  const fs::path p = fs::read_symlink("/proc/self/exe", ec);
  return ec ? std::string() : p.string();
}

std::string Tail(const std::string& path) {
  std::ifstream in(path);
  std::string line, last;
  while (std::getline(in, line)) {
    if (!line.empty()) last = line;
  }
  return last;
}

}  // namespace

int RunSweep(const std::vector<std::string>& argv) {
  Args args(argv, {"help", "overwrite", "quiet"},
            {"param", "out", "metric", "estimators", "set", "frames", "jobs"});
  if (!args.ok()) {
    std::fprintf(stderr, "posebench: %s\n\n%s", args.error().c_str(), kSweepHelp);
    return 2;
  }
  if (args.Flag("help")) {
    std::fputs(kSweepHelp, stdout);
    return 0;
  }
  auto usage = [](const std::string& m) { return Usage("sweep", m, kSweepHelp); };
  if (args.positional().size() != 1) return usage("sweep takes one SUITE or SCENARIO file");
  const auto param = args.Option("param");
  const auto out = args.Option("out");
  if (!param) return usage("sweep needs --param NAME=FROM:TO:STEP or NAME=V1,V2,...");
  if (!out) return usage("sweep needs --out DIR");
  const std::string suite_path = args.positional().front();
  std::string error, name;
  std::vector<std::string> values;
  if (!ParseSweepParam(*param, &name, &values, &error)) return Fail("sweep", error, 2);
  HarnessSuite suite;
  if (!LoadHarnessSuite(suite_path, &suite, &error)) return Fail("sweep", error, 2);
  // Check every value before running any point: a bad value fails now, not after an hour.
  std::vector<std::string> fixed = args.Options("set");
  for (const auto& v : values) {
    std::vector<std::string> items = fixed;
    items.push_back(name + "=" + v);
    Settings settings;
    if (!ParseSettings(items, &settings, &error)) return Fail("sweep", error, 2);
    for (const auto& path : suite.scenario_paths) {
      sim::Scenario s;
      if (!sim::LoadScenario(path, &s, &error) || !ApplyAvatarSettings(settings.avatar, &s, &error)) {
        return Fail("sweep", name + "=" + v + ": " + error, 2);
      }
    }
  }
  std::string estimators = args.Option("estimators").value_or("");
  const std::string prefix = name.substr(0, name.find('.'));
  if (estimators.empty() && prefix != "avatar") estimators = prefix;
  int jobs = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  if (const auto j = IntegerOption(args, "jobs", 1, 64, &error)) {
    jobs = static_cast<int>(*j);
  } else if (!error.empty()) {
    return usage(error);
  }
  if (const auto f = args.Option("frames")) {
    long long frames = 0;
    if (!ParseInteger(*f, 1, 100000000, &frames)) return usage("--frames expects a positive integer, got '" + *f + "'");
  }
  auto folder = sim::StagedFolder::Open(*out, args.Flag("overwrite"), &error, {suite_path});
  if (!folder) return Fail("sweep", error, kExitBadInput);
  const fs::path root(folder->staging_path());
  fs::create_directories(root / "points");
  const std::string exe = SelfExe();
  if (exe.empty()) return Fail("sweep", "cannot find this program's own path (/proc/self/exe)", kExitInternal);

  std::vector<Point> points(values.size());
  for (std::size_t i = 0; i < values.size(); ++i) {
    char id[24];
    std::snprintf(id, sizeof(id), "%03zu", i);
    points[i].value = values[i];
    points[i].dir = (root / "points" / id).string();
    points[i].log = (root / "points" / (std::string(id) + ".log")).string();
  }
  ProgressBar bar("sweep " + name, static_cast<int>(points.size()), !args.Flag("quiet"));
  std::size_t next = 0;
  int running = 0, done = 0;
  std::map<pid_t, std::size_t> by_pid;
  ChildProcesses children;  // stopped with this command, whichever way it ends
  while (done < static_cast<int>(points.size())) {
    while (running < jobs && next < points.size()) {
      Point& p = points[next];
      std::vector<std::string> cmd = {exe, "run", suite_path, "--out", p.dir, "--quiet", "--set", name + "=" + p.value};
      for (const auto& f : fixed) cmd.insert(cmd.end(), {"--set", f});
      if (!estimators.empty()) cmd.insert(cmd.end(), {"--estimators", estimators});
      if (const auto f = args.Option("frames")) cmd.insert(cmd.end(), {"--frames", *f});
      p.pid = children.Spawn(cmd, p.log);
      if (p.pid < 0) return Fail("sweep", "cannot start " + exe, kExitInternal);
      by_pid[p.pid] = next;
      ++next;
      ++running;
    }
    int status = 0;
    const pid_t pid = children.WaitAny(&status);
    if (pid < 0) return Fail("sweep", "waitpid failed", kExitInternal);
    const auto it = by_pid.find(pid);
    if (it == by_pid.end()) continue;
    points[it->second].status = WIFEXITED(status) ? WEXITSTATUS(status) : 128;
    --running;
    bar.Update(++done);
  }
  bar.Finish();
  for (const Point& p : points) {
    if (p.status != 0) {
      return Fail("sweep", name + "=" + p.value + ": the run failed (exit " + std::to_string(p.status) + "): " +
                      Tail(p.log) + " (log: " + fs::path(*out).string() + "/points/" + fs::path(p.log).filename().string() + ")",
                  p.status == kExitBadInput ? kExitBadInput : kExitInternal);
    }
  }

  // Table: per value, per estimator, the metric averaged over the suite's scenarios.
  std::vector<RunFolder> runs(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (!ReadRunFolder(points[i].dir, &runs[i], &error)) return Fail("sweep", error, kExitInternal);
  }
  std::string metric = args.Option("metric").value_or("");
  if (metric.empty()) {
    // In the order of the estimator's outputs (torso yaw before floor position), not the
    // figures' alphabetical order.
    for (const auto& [key, doc] : runs.front().results) {
      const json outputs = doc.value("outputs", json::array());
      for (const json& output : outputs) {
        if (!output.is_string()) continue;
        for (const auto& [fig, v] : doc["summary"]["figures"].items()) {
          if (fig.rfind(output.get<std::string>() + ".mean_error_", 0) == 0 && fig.find('.') == fig.rfind('.')) {
            metric = fig;
            break;
          }
        }
        if (!metric.empty()) break;
      }
      if (!metric.empty()) break;
    }
    if (metric.empty()) return Fail("sweep", "no mean-error figure in the results; pass --metric FIGURE", 2);
  }
  std::set<std::string> estimator_names;
  bool lower_is_better = true, found = false;
  std::string unit;
  for (const auto& [key, doc] : runs.front().results) {
    if (doc["summary"]["figures"].contains(metric)) {
      estimator_names.insert(doc["estimator"].get<std::string>());
      lower_is_better = doc["summary"]["figures"][metric].value("better", "lower") == "lower";
      unit = doc["summary"]["figures"][metric].value("unit", "");
      found = true;
    }
  }
  if (!found) return Fail("sweep", "--metric " + metric + ": no results have this figure", 2);

  // table[estimator][value index] = mean over scenarios (NaN when none has a value).
  std::map<std::string, std::vector<double>> table;
  for (const auto& est : estimator_names) {
    for (const RunFolder& run : runs) {
      double sum = 0;
      int n = 0;
      for (const auto& [key, doc] : run.results) {
        if (doc["estimator"] != est || !doc["summary"]["figures"].contains(metric)) continue;
        const json& v = doc["summary"]["figures"][metric]["value"];
        if (v.is_number()) {
          sum += v.get<double>();
          ++n;
        }
      }
      table[est].push_back(n ? sum / n : std::numeric_limits<double>::quiet_NaN());
    }
  }
  json best = json::object();
  std::ostringstream csv, md;
  csv << name;
  md << "# Sweep of " << name << "\n\nSuite `" << suite_path << "`; figure `" << metric << "` ("
     << (lower_is_better ? "lower" : "higher") << " is better), mean over the suite's scenarios.\n\n| "
     << name << " |";
  for (const auto& est : estimator_names) {
    csv << "," << est;
    md << " " << est << " |";
  }
  csv << "\n";
  md << "\n|---|";
  for (std::size_t k = 0; k < estimator_names.size(); ++k) md << "---|";
  md << "\n";
  for (std::size_t i = 0; i < values.size(); ++i) {
    csv << values[i];
    md << "| " << values[i] << " |";
    for (const auto& est : estimator_names) {
      const double v = table[est][i];
      csv << "," << (std::isnan(v) ? "" : common::FormatDouble(std::round(v * 1e6) / 1e6));
      char buf[32];
      std::snprintf(buf, sizeof(buf), "%.4g", v);
      md << " " << (std::isnan(v) ? "-" : buf) << " |";
    }
    csv << "\n";
    md << "\n";
  }
  md << "\n";
  for (const auto& est : estimator_names) {
    int best_i = -1;
    for (std::size_t i = 0; i < values.size(); ++i) {
      const double v = table[est][i];
      if (std::isnan(v)) continue;
      if (best_i < 0 || (lower_is_better ? v < table[est][best_i] : v > table[est][best_i])) best_i = static_cast<int>(i);
    }
    if (best_i < 0) continue;
    best[est] = json{{"value", values[best_i]}, {"figure", std::round(table[est][best_i] * 1e6) / 1e6}};
    md << "Best for " << est << ": **" << name << " = " << values[best_i] << "** (" << metric << " "
       << table[est][best_i] << " " << unit << ")\n\n";
  }

  report::ChartSpec chart;
  chart.id = "sweep";
  chart.title = metric + " over " + name;
  chart.x_labels = values;
  chart.x_title = name;
  chart.y_title = metric + (unit.empty() ? "" : " [" + unit + "]");
  chart.y_begin_at_zero = false;
  for (const auto& est : estimator_names) {
    report::ChartSeries series;
    series.label = est;
    for (double v : table[est]) series.values.push_back(std::isnan(v) ? std::nullopt : std::optional<double>(v));
    chart.series.push_back(series);
  }
  std::string chartjs;
  if (!report::ReadChartJs(report::FindChartJs(), &chartjs, &error)) return Fail("sweep", error, kExitBadInput);
  std::string body = "<h1>Sweep of " + report::HtmlEscape(name) + "</h1><p>Suite " +
                     report::HtmlEscape(suite_path) + "; " + report::HtmlEscape(metric) + ", mean over scenarios.</p>" +
                     report::LineChart(chart);
  json values_json = json::array();
  for (const auto& v : values) values_json.push_back(v);
  json table_json = json::object();
  for (const auto& [est, col] : table) {
    json c = json::array();
    for (double v : col) c.push_back(std::isnan(v) ? json(nullptr) : json(std::round(v * 1e6) / 1e6));
    table_json[est] = c;
  }
  const json summary{{"schema", "posebench.sweep/1"}, {"suite", suite_path}, {"param", name},
                     {"values", values_json}, {"metric", metric}, {"better", lower_is_better ? "lower" : "higher"},
                     {"table", table_json}, {"best", best}};
  if (!sim::WriteFileAtomically((root / "sweep.csv").string(), csv.str(), &error) ||
      !sim::WriteFileAtomically((root / "sweep.md").string(), md.str(), &error) ||
      !sim::WriteFileAtomically((root / "sweep.json").string(), DumpJson(summary), &error) ||
      !sim::WriteFileAtomically((root / "index.html").string(), report::HtmlPage("sweep " + name, body, chartjs), &error) ||
      !folder->Commit(&error)) {
    return Fail("sweep", error, kExitBadInput);
  }
  std::fputs(md.str().c_str(), stdout);
  std::printf("-> %s (sweep.csv, sweep.md, index.html, points/)\n", folder->final_path().c_str());
  return 0;
}

}  // namespace posebench::bench
