#include "bench/report/report.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "bench/report/charts.h"
#include "bench/report/model.h"
#include "bench/report/published_comparison.h"
#include "bench/report/run_charts.h"
#include "bench/report/tables.h"
#include "bench/report/thumbnails.h"
#include "bench/report/worst_frames.h"
#include "sim/sequence/staged_folder.h"

namespace posebench::bench::report {

namespace {

namespace fs = std::filesystem;

struct Headline {
  const char* figure;
  const char* label;
};

// The key figures of the summary table, in the order of the columns.
const std::vector<Headline>& Headlines() {
  static const std::vector<Headline> headlines = {
      {"torso_yaw.mean_error_deg", "torso yaw mean error (deg)"},
      {"torso_yaw.std_error_deg", "torso yaw std (deg)"},
      {"head_yaw.mean_error_deg", "head yaw mean error (deg)"},
      {"head_yaw.success_percent", "head yaw success (%)"},
      {"joints.ade_m", "ADE (m)"},
      {"joints.map", "mAP@0.1 m"},
      {"joint_angles.mean_error_deg", "DOF mean error (deg)"},
      {"floor_position.mean_error_m", "floor error (m)"},
      {"posture.accuracy_percent", "posture accuracy (%)"},
      {"image_joints.pck_percent", "image PCK (%)"},
      {"blobs.face_detection_rate_percent", "face blobs found (%)"},
      {"blobs.classification_accuracy_percent", "blob classes right (%)"},
      {"objects.detection_rate_percent", "bottles found (%)"},
      {"objects.worst_detection_rate_percent", "least-found bottle (%)"},
      {"tracking.mota_percent", "MOTA (%)"},
      {"tracking.identity_switches", "ID switches"},
  };
  return headlines;
}

void WriteHeader(const Model& m, const RunFolder& run, Output* out) {
  const std::string title = "posebench report: " + (m.suite.empty() ? fs::path(run.path).filename().string() : m.suite);
  out->html += "<h1>" + HtmlEscape(title) + "</h1>\n";
  out->markdown += "# " + title + "\n\n";
  std::vector<std::pair<std::string, std::string>> facts = {
      {"suite file", m.suite_file},
      {"producer", m.producer},
      {"machine", m.machine.empty() ? "(no timing.json)" : m.machine},
      {"scenarios", std::to_string(m.scenarios.size())},
      {"estimators", [&m] {
         std::string s;
         for (const auto& e : m.estimators) s += (s.empty() ? "" : ", ") + e;
         return s;
       }()},
  };
  if (!m.avatar_settings.empty()) {
    std::string s;
    for (const auto& [k, v] : m.avatar_settings.items()) s += (s.empty() ? "" : ", ") + k + "=" + v.get<std::string>();
    facts.push_back({"avatar settings", s});
  }
  out->html += "<p>";
  for (const auto& [k, v] : facts) {
    out->html += "<b>" + HtmlEscape(k) + ":</b> " + HtmlEscape(v) + "<br>\n";
    out->markdown += "- **" + k + ":** " + v + "\n";
  }
  out->html += "</p>\n";
  out->markdown += "\n";
  out->html +=
      "<p class=\"muted\">Error figures are over the frames where the estimator gave an estimate, as "
      "the papers count them; DP is the percentage of frames with the person in view that have an "
      "estimate. The reference estimators are not the papers' methods: they give a floor to compare "
      "with.</p>\n";
}

void WriteSummaryTable(const Model& m, Output* out) {
  std::vector<const Headline*> columns;
  for (const Headline& h : Headlines()) {
    for (const auto& g : m.scenarios) {
      if (std::any_of(g.pairs.begin(), g.pairs.end(), [&h](const Pair& p) { return HasFigure(p, h.figure); })) {
        columns.push_back(&h);
        break;
      }
    }
  }
  Table t;
  t.header = {"scenario", "estimator", "paper", "frames (person in view / estimate)", "DP (%)"};
  for (const Headline* h : columns) t.header.push_back(h->label);
  t.header.push_back("failures");
  t.header.push_back("frames/s (estimator)");
  for (const auto& g : m.scenarios) {
    for (const Pair& p : g.pairs) {
      std::vector<Cell> row;
      row.push_back({g.name});
      row.push_back({p.estimator});
      row.push_back({p.paper.empty() ? kNone : p.paper, false, EstimatorNote(p.paper)});
      const auto frames = NumberOf(Find(*p.counts, "frames"));
      const auto present = NumberOf(Find(*p.counts, "frames_person_present"));
      const auto valid = NumberOf(Find(*p.counts, "frames_valid"));
      row.push_back({ValueText(frames, "frames") + " (" + ValueText(present, "frames") + " / " + ValueText(valid, "frames") + ")", true});
      row.push_back({ValueText(FigureValue(p, "detection.dp_percent"), "%"), true});
      for (const Headline* h : columns) {
        row.push_back({HasFigure(p, h->figure) ? ValueText(FigureValue(p, h->figure), UnitOfFigure(h->figure)) : "", true});
      }
      row.push_back({FailuresText(p, 3)});
      row.push_back({ValueText(FigureValue(p, "timing.frames_per_second"), "fps"), true});
      AddRow(&t, std::move(row));
    }
  }
  out->html += "<h2 id=\"summary\">Summary</h2>\n" + HtmlTable(t);
  out->markdown += "## Summary\n\n" + MarkdownTable(t);

  Table skipped;
  skipped.header = {"scenario", "estimator", "why"};
  for (const auto& g : m.scenarios) {
    for (const auto& [estimator, reason] : g.skipped) AddRow(&skipped, {{g.name}, {estimator}, {reason}});
  }
  if (!skipped.rows.empty()) {
    out->html += "<h3>Not run</h3>\n" + HtmlTable(skipped);
    out->markdown += "### Not run\n\n" + MarkdownTable(skipped);
  }
}

void WriteTiming(const Model& m, Output* out) {
  out->html += "<h2 id=\"timing\">Speed</h2>\n";
  out->markdown += "## Speed\n\n";
  if (m.machine.empty()) {
    out->html += "<p class=\"note\">The run has no timing.json.</p>\n";
    out->markdown += "The run has no timing.json.\n\n";
    return;
  }
  const std::string facts = "machine: " + m.machine + (m.threads.empty() ? "" : "; " + m.threads) +
                            "; reference workload: " + ValueText(m.reference_ms, "ms") +
                            " ms (relative cost = estimator ms / reference ms, both measured in this run). "
                            "An estimator's frames/s is 1000 / its median ms per frame.";
  out->html += "<p>" + HtmlEscape(facts) + "</p>\n";
  out->markdown += facts + "\n\n";
  Table t;
  t.header = {"scenario", "estimator", "frames", "median ms", "mean ms", "p90 ms", "frames/s", "relative cost"};
  for (const auto& g : m.scenarios) {
    for (const Pair& p : g.pairs) {
      if (!p.timing) continue;
      auto n = [&p](const char* key, int decimals) {
        const auto v = NumberOf(Find(*p.timing, key));
        return Cell{v ? Fixed(*v, decimals) : kNone, true};
      };
      AddRow(&t, {{g.name}, {p.estimator}, n("frames", 0), n("median_ms", 3), n("mean_ms", 3), n("p90_ms", 3),
                  n("frames_per_second", 1), n("relative_cost", 3)});
    }
  }
  out->html += HtmlTable(t);
  out->markdown += MarkdownTable(t);
  // Frames/s against the number of people in view (papers 000 and 002 track several users),
  // where a scenario has frames with more than one.
  std::set<int> counts;
  bool several = false;
  for (const auto& g : m.scenarios) {
    for (const Pair& p : g.pairs) {
      if (!p.timing) continue;
      const nlohmann::json* by = Find(*p.timing, "by_people_in_view");
      if (!by || !by->is_object()) continue;
      for (const auto& [key, value] : by->items()) {
        counts.insert(std::stoi(key));
        several = several || std::stoi(key) > 1;
      }
    }
  }
  if (several) {
    Table by_people;
    by_people.header = {"scenario", "estimator"};
    for (int c : counts) by_people.header.push_back("frames/s, " + std::to_string(c) + (c == 1 ? " person" : " people"));
    for (const auto& g : m.scenarios) {
      for (const Pair& p : g.pairs) {
        if (!p.timing) continue;
        const nlohmann::json* by = Find(*p.timing, "by_people_in_view");
        std::vector<Cell> row = {{g.name}, {p.estimator}};
        for (int c : counts) {
          const nlohmann::json* at = by ? Find(*by, std::to_string(c).c_str()) : nullptr;
          const auto v = at ? NumberOf(Find(*at, "frames_per_second")) : std::nullopt;
          row.push_back({v ? Fixed(*v, 1) : kNone, true});
        }
        AddRow(&by_people, row);
      }
    }
    const std::string what = "Frames/s by the number of people in view (the median over the frames with that many).";
    out->html += "<p>" + HtmlEscape(what) + "</p>\n" + HtmlTable(by_people);
    out->markdown += what + "\n\n" + MarkdownTable(by_people);
  }
  Table s;
  s.header = {"scenario", "frames", "render median ms", "wall s", "overlapped frames/s (render + every estimator)"};
  for (const auto& g : m.scenarios) {
    if (!g.sequence_timing) continue;
    auto n = [&g](const char* key, int decimals) {
      const auto v = NumberOf(Find(*g.sequence_timing, key));
      return Cell{v ? Fixed(*v, decimals) : kNone, true};
    };
    AddRow(&s, {{g.name}, n("frames", 0), n("render_median_ms", 3), n("wall_s", 3), n("overlapped_frames_per_second", 2)});
  }
  out->html += HtmlTable(s);
  out->markdown += MarkdownTable(s);
}

void WriteFiguresTable(const Pair& p, Output* out) {
  Table t;
  t.header = {"figure", "value", "unit", "better"};
  for (const auto& [name, f] : p.figures->items()) {
    const std::string unit = StringOr(f, "unit", "");
    AddRow(&t, {{name}, {ValueText(NumberOf(Find(f, "value")), unit), true}, {unit}, {StringOr(f, "better", "")}});
  }
  std::string options;
  if (const json* o = Find(*p.doc, "options"); o && o->is_object()) {
    for (const auto& [k, v] : o->items()) options += (options.empty() ? "" : ", ") + k + "=" + (v.is_string() ? v.get<std::string>() : v.dump());
  }
  out->html += "<details><summary>All figures and options</summary>\n" + HtmlTable(t) +
               "<p><b>options:</b> " + HtmlEscape(options.empty() ? "none" : options) + "</p></details>\n";
}

void WriteScenarioSections(const Model& m, Output* out) {
  out->html += "<h2 id=\"details\">Per scenario</h2>\n";
  out->markdown += "## Worst frames\n\n";
  for (std::size_t s = 0; s < m.scenarios.size(); ++s) {
    const ScenarioGroup& g = m.scenarios[s];
    const std::string sid = "s" + std::to_string(s);
    out->html += "<h2 id=\"" + sid + "\">" + HtmlEscape(g.name) + "</h2>\n<p>" +
                 HtmlEscape(g.description.empty() ? "" : g.description + " ") + "<span class=\"muted\">" +
                 HtmlEscape(g.file) + "</span></p>\n";
    WritePartCharts(m, g, sid, out);
    for (std::size_t k = 0; k < g.pairs.size(); ++k) {
      const Pair& p = g.pairs[k];
      const std::string pid = sid + "-e" + std::to_string(k);
      std::string outputs;
      for (const auto& o : p.outputs) outputs += (outputs.empty() ? "" : ", ") + o;
      out->html += "<h3 id=\"" + pid + "\">" + HtmlEscape(g.name + " / " + p.estimator) + "</h3>\n<p>" +
                   HtmlEscape(EstimatorNote(p.paper) + "; outputs: " + outputs + "; DP " +
                              ValueText(FigureValue(p, "detection.dp_percent"), "%") + " %; failures: " + FailuresText(p, 0) +
                              (p.track_failures && !p.track_failures->empty()
                                   ? "; failed tracks (a user not estimated in a frame): " + ReasonCountsText(*p.track_failures, 0)
                                   : std::string())) +
                   "</p>\n";
      WriteTimeCharts(g, p, pid, out);
      WriteFiguresTable(p, out);
      WriteThumbnails(p, out);
    }
  }
}

void WriteNotes(const std::vector<std::string>& notes, Output* out) {
  if (notes.empty()) return;
  out->html += "<h2 id=\"notes\">Notes</h2>\n<ul>\n";
  out->markdown += "## Notes\n\n";
  for (const auto& n : notes) {
    out->html += "<li>" + HtmlEscape(n) + "</li>\n";
    out->markdown += "- " + n + "\n";
  }
  out->html += "</ul>\n";
  out->markdown += "\n";
}

bool WriteBytes(const fs::path& path, const std::string& bytes, std::string* error) {
  std::error_code ec;
  fs::create_directories(path.parent_path(), ec);
  std::ofstream out(path, std::ios::binary);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  out.close();
  if (!out) {
    *error = path.string() + ": cannot write";
    return false;
  }
  return true;
}

}  // namespace

bool ReportOptions::IsValid(std::string* error) const {
  if (out_dir.empty()) {
    *error = "out_dir: expected the folder the report goes to";
    return false;
  }
  if (worst_frames < 0 || worst_frames > 100) {
    *error = "worst_frames: expected a count in [0, 100]";
    return false;
  }
  OverlayOptions overlay;
  overlay.width_px = thumbnail_width_px;
  overlay.arrow_length_m = arrow_length_m;
  if (!overlay.IsValid(error)) return false;
  return world.IsValid(error);
}

bool WriteReport(const RunFolder& run, const ReportOptions& options, ReportSummary* summary, std::string* error) {
  if (!options.IsValid(error)) return false;
  std::string chartjs;
  if (!ReadChartJs(options.chartjs_path.empty() ? FindChartJs() : options.chartjs_path, &chartjs, error)) return false;
  PublishedFigures published;
  if (!options.published_figures_path.empty() && !LoadPublishedFigures(options.published_figures_path, &published, error)) {
    return false;
  }
  Model model;
  try {
    model = BuildModel(run);
  } catch (const ReportError& e) {
    *error = e.what();
    return false;
  }
  ReportSummary result;
  RenderWorstFrames(options, &model, &result.notes);

  Output out;
  WriteHeader(model, run, &out);
  WriteSummaryTable(model, &out);
  WriteOverviewCharts(model, &out);
  WritePublishedComparison(model, options.published_figures_path.empty() ? nullptr : &published, &out);
  WriteTiming(model, &out);
  WriteScenarioSections(model, &out);
  WriteNotes(result.notes, &out);

  auto folder = sim::StagedFolder::Open(options.out_dir, options.overwrite, error);
  if (!folder) return false;
  const fs::path root(folder->staging_path());
  const std::string title = "posebench report: " + (model.suite.empty() ? fs::path(run.path).filename().string() : model.suite);
  if (!WriteBytes(root / "index.html", HtmlPage(title, out.html, chartjs), error) ||
      !WriteBytes(root / "summary.md", out.markdown, error)) {
    return false;
  }
  for (const ScenarioGroup& g : model.scenarios) {
    for (const Pair& p : g.pairs) {
      for (const Thumbnail& t : p.thumbnails) {
        if (!WriteBytes(root / t.file, std::string(t.png.begin(), t.png.end()), error)) return false;
        ++result.thumbnails;
      }
      ++result.results;
    }
  }
  if (!folder->Commit(error)) return false;
  result.html_path = (fs::path(options.out_dir) / "index.html").string();
  result.markdown_path = (fs::path(options.out_dir) / "summary.md").string();
  result.scenarios = static_cast<int>(model.scenarios.size());
  result.charts = out.charts;
  *summary = std::move(result);
  return true;
}

}  // namespace posebench::bench::report
