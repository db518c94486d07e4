#include "bench/report/torso_table.h"

#include <array>
#include <optional>
#include <vector>

#include "bench/report/charts.h"

namespace posebench::bench::report {

namespace {

constexpr int kTestCases = 6;
constexpr const char* kFigures[] = {"torso_yaw.dp_percent", "torso_yaw.mean_error_deg", "torso_yaw.std_error_deg"};
constexpr const char* kFigureTitles[] = {"DP (%)", "mu E (deg)", "sigma E (deg)"};
// This run's stand-ins for the paper's two columns.
constexpr const char* kOursEstimator = "torso_rgbd";
constexpr const char* kOpenNiEstimator = "kinect_skeleton";

const Pair* FindPair(const Model& m, const std::string& scenario, const std::string& estimator) {
  for (const auto& g : m.scenarios) {
    if (g.name != scenario) continue;
    for (const Pair& p : g.pairs) {
      if (p.estimator == estimator) return &p;
    }
  }
  return nullptr;
}

// The published value of paper 000's Table 1 for a method ("paper's method" or OpenNI's),
// condition and figure.
const PublishedFigure* FindPublished(const PublishedFigures& published, bool openni, const std::string& condition,
                                     const std::string& figure) {
  for (const PublishedFigure& f : published.figures) {
    if (f.paper != "000" || f.source != "Table 1" || f.condition != condition || f.figure != figure) continue;
    const bool is_openni = f.method.find("OpenNI") != std::string::npos;
    if (is_openni == openni) return &f;
  }
  return nullptr;
}

// This run's value; a DP of 0 has no error (the paper's "---").
std::optional<double> RunValue(const Pair* p, int figure) {
  if (!p) return std::nullopt;
  return FigureValue(*p, kFigures[figure]);
}

}  // namespace

std::string Paper000TestCaseScenario(int n) { return "paper000_test_case_" + std::to_string(n); }

void WritePaper000Table1(const Model& m, const PublishedFigures& published, Output* out) {
  std::array<const Pair*, kTestCases> ours{}, openni{};
  bool any = false;
  for (int n = 1; n <= kTestCases; ++n) {
    ours[n - 1] = FindPair(m, Paper000TestCaseScenario(n), kOursEstimator);
    openni[n - 1] = FindPair(m, Paper000TestCaseScenario(n), kOpenNiEstimator);
    any = any || ours[n - 1] || openni[n - 1];
  }
  if (!any) return;

  Table t;
  t.header = {"test case"};
  for (const char* title : kFigureTitles) {
    const std::string f = title;
    t.header.push_back(f + ": paper's method");
    t.header.push_back(f + ": OpenNI (paper)");
    t.header.push_back(f + ": torso_rgbd (this run)");
    t.header.push_back(f + ": kinect_skeleton (this run)");
  }
  // Per figure and column, the values of the test cases, for the average row.
  std::array<std::array<std::vector<double>, 4>, 3> column_values;
  auto published_cell = [&](bool is_openni, const std::string& condition, int figure, std::vector<double>* values) -> Cell {
    const PublishedFigure* f = FindPublished(published, is_openni, condition, kFigures[figure]);
    if (!f) return {kNone, true};
    if (values && !(figure == 0 && f->value == 0.0)) values->push_back(f->value);
    return {PublishedValueText(*f, UnitOfFigure(kFigures[figure])), true, f->quote};
  };
  for (int n = 1; n <= kTestCases; ++n) {
    const std::string condition = "test case " + std::to_string(n);
    std::vector<Cell> row{{std::to_string(n)}};
    for (int figure = 0; figure < 3; ++figure) {
      row.push_back(published_cell(false, condition, figure, &column_values[figure][0]));
      row.push_back(published_cell(true, condition, figure, &column_values[figure][1]));
      for (int c = 0; c < 2; ++c) {
        const Pair* p = c == 0 ? ours[n - 1] : openni[n - 1];
        const std::optional<double> v = RunValue(p, figure);
        if (v && !(figure == 0 && *v == 0.0)) column_values[figure][2 + c].push_back(*v);
        row.push_back({p ? ValueText(v, UnitOfFigure(kFigures[figure])) : std::string("not run"), true});
      }
    }
    AddRow(&t, std::move(row));
  }
  // The average row: the paper's own, and this run's mean over its test cases.
  std::vector<Cell> average{{"Average"}};
  for (int figure = 0; figure < 3; ++figure) {
    average.push_back(published_cell(false, "average", figure, nullptr));
    average.push_back(published_cell(true, "average", figure, nullptr));
    for (int c = 0; c < 2; ++c) {
      const std::vector<double>& v = column_values[figure][2 + c];
      std::optional<double> mean;
      if (!v.empty()) {
        double sum = 0.0;
        for (double x : v) sum += x;
        mean = sum / static_cast<double>(v.size());
      }
      average.push_back({ValueText(mean, UnitOfFigure(kFigures[figure])), true});
    }
  }
  AddRow(&t, std::move(average));
  const std::string what =
      "Paper 000's Table 1 in its layout, this run beside it: DP = percentage of frames where the "
      "torso orientation was estimated, mu E and sigma E = mean and standard deviation of the "
      "orientation error over those frames. The paper's columns are its six marker sequences in an "
      "office (its method; OpenNI's skeleton, which found nobody in cases 5 and 6); this run's are "
      "posebench's scenarios of the same kind (scenarios/paper000/test_case_N.yaml): torso_rgbd, "
      "posebench's implementation of the paper's method, and kinect_skeleton, the simulated "
      "OpenNI/NiTE tracker. Average: the mean over the test cases with an estimate, as the paper's "
      "(its OpenNI average leaves out cases 5 and 6).";
  out->html += "<h4>Paper 000, Table 1</h4>\n<p>" + HtmlEscape(what) + "</p>\n" + HtmlTable(t);
  out->markdown += "#### Paper 000, Table 1\n\n" + what + "\n\n" + MarkdownTable(t);
}

}  // namespace posebench::bench::report
