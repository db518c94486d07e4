#include "bench/report/head_pose_table.h"

#include <vector>

#include "bench/report/charts.h"
#include "bench/scoring.h"

namespace posebench::bench::report {

namespace {

// The paper's angular step: its directions are 10 deg apart, from 0 to 180 either way.
constexpr int kBinDeg = 10;
constexpr int kMaxDeg = 180;
// "The algorithm also maintains significant success rates (more than 50%) for angles up to
// 120 deg" (section III).
constexpr int kPaperBoundUpToDeg = 120;

}  // namespace

std::string PaperHeadYawSuccessText(double lower_deg, double upper_deg) {
  (void)lower_deg;
  return upper_deg <= kPaperBoundUpToDeg + 1e-9 ? "> 50" : "";
}

void WriteHeadYawSuccessByAngle(const Model& m, Output* out) {
  struct Column {
    std::string label;
    const Pair* pair;
  };
  std::vector<Column> columns;
  for (const auto& g : m.scenarios) {
    for (const Pair& p : g.pairs) {
      if (!HasFigure(p, HeadYawBinFigure(0, kBinDeg))) continue;
      columns.push_back({"this run: " + p.estimator + ", scenario " + g.name + " (%)", &p});
    }
  }
  if (columns.empty()) return;
  Table t;
  t.header = {"true yaw, either way (deg)", "paper 002, section III: paper's method (%)"};
  for (const Column& c : columns) t.header.push_back(c.label);
  for (int lower = 0; lower < kMaxDeg; lower += kBinDeg) {
    const int upper = lower + kBinDeg;
    std::vector<Cell> row{{std::to_string(lower) + "-" + std::to_string(upper)},
                          {PaperHeadYawSuccessText(lower, upper), true,
                           "\"more than 50%\" for angles up to 120 deg; the rates themselves are only plotted"}};
    for (const Column& c : columns) {
      row.push_back({ValueText(FigureValue(*c.pair, HeadYawBinFigure(lower, upper)), "%"), true});
    }
    AddRow(&t, std::move(row));
  }
  const std::string what =
      "Head-yaw success by angle: the percentage of frames in each 10 deg bin of |true yaw| whose "
      "estimated yaw is within the success threshold (a frame without an estimate fails). Paper 002 "
      "gives no number per bin: \"the algorithm achieves high success rates for low angles ... which "
      "are decreased for higher angles. The algorithm also maintains significant success rates (more "
      "than 50%) for angles up to 120°\" (section III), so its column says \"> 50\" up to 120 deg and "
      "nothing above.";
  out->html += "<h4>Head yaw: success by angle</h4>\n<p>" + HtmlEscape(what) + "</p>\n" + HtmlTable(t);
  out->markdown += "#### Head yaw: success by angle\n\n" + what + "\n\n" + MarkdownTable(t);
}

}  // namespace posebench::bench::report
