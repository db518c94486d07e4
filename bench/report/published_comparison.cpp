#include "bench/report/published_comparison.h"

#include <algorithm>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "bench/registry.h"
#include "bench/report/charts.h"
#include "bench/report/head_pose_table.h"
#include "bench/report/torso_table.h"

namespace posebench::bench::report {

namespace {

// One source of figures in a comparison: a published condition, or one of our pairs.
struct Source {
  std::string label, condition, tooltip;
  bool published = false;
  std::map<std::string, const PublishedFigure*> published_values;  ///< figure -> entry
  const Pair* pair = nullptr;
};

std::string PublishedLabel(const PublishedFigure& f) {
  return "paper " + f.paper + ", " + f.source + ": " + f.method;
}

}  // namespace

void WritePublishedComparison(const Model& m, const PublishedFigures* published, Output* out) {
  out->html += "<h2 id=\"published\">Published figures beside ours</h2>\n";
  out->markdown += "## Published figures beside ours\n\n";
  if (!published) {
    out->html += "<p class=\"note\">No published figures file was given.</p>\n";
    out->markdown += "No published figures file was given.\n\n";
    return;
  }
  const std::string intro =
      "Rows and columns labelled \"paper NNN\" are the papers' own numbers, measured on their "
      "data and copied from the papers (reports/published.yaml says where each comes from); "
      "those labelled \"this run\" are this run's, on posebench's synthetic scenarios, and say "
      "which estimator gave them. Only a paper's own method is comparable with its numbers, and "
      "only roughly: the scenes differ. \"<\", \">\" and \"~\" mark a bound or an approximate "
      "value, as the paper gives it.";
  out->html += "<p>" + HtmlEscape(intro) + "</p>\n<ul>\n";
  out->markdown += intro + "\n\n";
  for (const auto& [id, paper] : published->papers) {
    // The estimator a paper's issue will add may not exist yet: say so rather than name a ghost.
    const std::string estimator =
        paper.estimator.empty() ? ""
        : FindEstimator(paper.estimator)
            ? " (posebench estimator: " + paper.estimator + ")"
            : " (its posebench estimator, " + paper.estimator + ", is not implemented yet)";
    const std::string line = "paper " + id + ": " + paper.title + estimator;
    out->html += "<li>" + HtmlEscape(line) + "</li>\n";
    out->markdown += "- " + line + "\n";
  }
  out->html += "</ul>\n";
  out->markdown += "\n";

  const std::vector<std::pair<std::string, std::string>> families = {
      {"torso_yaw", "Torso orientation"},    {"head_yaw", "Head yaw"},        {"joints", "3D joints"},
      {"joint_angles", "Joint angles (DOF)"}, {"floor_position", "Floor position"}, {"posture", "Posture"},
      {"detection", "Detection"},            {"timing", "Frames per second"}};
  bool head_yaw_written = false;
  for (const auto& [family, title] : families) {
    std::vector<std::string> metrics;
    std::vector<Source> sources;
    std::vector<const PublishedFigure*> quotes;
    for (const PublishedFigure& f : published->figures) {
      if (FigureFamily(f.figure) != family) continue;
      if (std::find(metrics.begin(), metrics.end(), f.figure) == metrics.end()) metrics.push_back(f.figure);
      const std::string label = PublishedLabel(f);
      auto it = std::find_if(sources.begin(), sources.end(), [&](const Source& s) { return s.label == label && s.condition == f.condition; });
      if (it == sources.end()) {
        sources.push_back(Source{label, f.condition, "", true, {}, nullptr});
        it = sources.end() - 1;
      }
      it->published_values[f.figure] = &f;
      if (std::none_of(quotes.begin(), quotes.end(), [&](const PublishedFigure* q) {
            return q->paper == f.paper && q->source == f.source && q->condition == f.condition && q->quote == f.quote && q->note == f.note;
          })) {
        quotes.push_back(&f);
      }
    }
    if (metrics.empty()) continue;
    for (const auto& g : m.scenarios) {
      for (const Pair& p : g.pairs) {
        if (std::none_of(metrics.begin(), metrics.end(), [&p](const std::string& f) { return HasFigure(p, f); })) continue;
        sources.push_back(Source{"this run: " + p.estimator + " (" + EstimatorNote(p.paper) + ")", "scenario " + g.name, "", false, {}, &p});
      }
    }
    auto value_cell = [](const Source& s, const std::string& metric) -> Cell {
      const std::string unit = UnitOfFigure(metric);
      if (s.published) {
        const auto it = s.published_values.find(metric);
        if (it == s.published_values.end()) return {kNone, true};
        return {PublishedValueText(*it->second, unit), true, it->second->quote};
      }
      if (!HasFigure(*s.pair, metric)) return {"", true};
      return {ValueText(FigureValue(*s.pair, metric), unit), true};
    };
    Table t;
    // Few figures and many sources: a row per source; many figures (the 16 DOF): a row per figure.
    if (metrics.size() <= sources.size()) {
      t.header = {"source", "condition"};
      for (const auto& metric : metrics) t.header.push_back(metric + " (" + UnitOfFigure(metric) + ")");
      for (const Source& s : sources) {
        std::vector<Cell> row{{s.label}, {s.condition}};
        for (const auto& metric : metrics) row.push_back(value_cell(s, metric));
        AddRow(&t, std::move(row), s.published);
      }
    } else {
      t.header = {"figure"};
      for (const Source& s : sources) t.header.push_back(s.label + ", " + s.condition);
      for (const auto& metric : metrics) {
        std::vector<Cell> row{{metric + " (" + UnitOfFigure(metric) + ")"}};
        for (const Source& s : sources) row.push_back(value_cell(s, metric));
        AddRow(&t, std::move(row));
      }
    }
    out->html += "<h3>" + HtmlEscape(title) + " (" + family + ")</h3>\n" + HtmlTable(t);
    out->markdown += "### " + title + " (" + family + ")\n\n" + MarkdownTable(t);
    out->html += "<details><summary>Where the published numbers come from</summary><ul>\n";
    out->markdown += "Where the published numbers come from:\n\n";
    for (const PublishedFigure* q : quotes) {
      const std::string line = "paper " + q->paper + ", " + q->source + ", " + q->condition + ": \"" + q->quote + "\"" +
                               (q->note.empty() ? "" : " (" + q->note + ")");
      out->html += "<li>" + HtmlEscape(line) + "</li>\n";
      out->markdown += "- " + line + "\n";
    }
    out->html += "</ul></details>\n";
    out->markdown += "\n";
    if (family == "head_yaw") {
      WriteHeadYawSuccessByAngle(m, out);
      head_yaw_written = true;
    }
    if (family == "torso_yaw") WritePaper000Table1(m, *published, out);
  }
  // Paper 002's per-angle words need no published figure to stand beside this run's bins.
  if (!head_yaw_written) WriteHeadYawSuccessByAngle(m, out);
}

}  // namespace posebench::bench::report
