// Tests bench/report: the published figures file, the chart helpers, worst-frame picking, the
// report of a fixture run (tables, self-containment, thumbnails, determinism, errors), and that
// headless Chromium renders every chart of the page without errors.
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <unistd.h>

#include "bench/report/charts.h"
#include "bench/report/published.h"
#include "bench/report/report.h"
#include "bench/report/report_command.h"
#include "bench/report/worst_frames.h"
#include "bench/run_folder.h"
#include "tests/testing/temp_dir.h"

namespace posebench::bench::report {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

const fs::path kDataDir = fs::path(__FILE__).parent_path().parent_path() / "data";

using testing::ReadText;
using testing::WriteText;

using testing::TempDir;

// The fixture run folder, copied, with its scenario paths pointing at `scenario_file`.
fs::path CopyFixtureRun(const fs::path& to, const std::string& scenario_file) {
  const fs::path run = to / "run";
  fs::copy(kDataDir / "report_run", run, fs::copy_options::recursive);
  json index = json::parse(ReadText(run / "run.json"));
  for (json& s : index["scenarios"]) s["file"] = scenario_file;
  WriteText(run / "run.json", DumpJson(index));
  for (const json& rel : index["results"]) {
    const fs::path file = run / rel.get<std::string>();
    json doc = json::parse(ReadText(file));
    doc["scenario_file"] = scenario_file;
    WriteText(file, DumpJson(doc));
  }
  return run;
}

std::string FixtureScenario() { return (kDataDir / "report_tiny_turn.yaml").string(); }

RunFolder ReadRun(const fs::path& path) {
  RunFolder run;
  std::string error;
  EXPECT_TRUE(ReadRunFolder(path.string(), &run, &error)) << error;
  return run;
}

// The page with the inlined library cut out: what the report itself wrote.
std::string PageWithoutChartJs(const std::string& html) {
  const auto begin = html.find("<script id=\"chartjs\">");
  const auto end = html.find("</script>", begin);
  if (begin == std::string::npos || end == std::string::npos) return html;
  return html.substr(0, begin) + html.substr(end);
}

TEST(PublishedFiguresTest, CommittedFileLoadsWithThePapersNumbers) {
  PublishedFigures published;
  std::string error;
  ASSERT_TRUE(LoadPublishedFigures(DefaultPublishedFiguresPath(), &published, &error)) << error;
  EXPECT_EQ(published.papers.size(), 5u);
  auto find = [&](const std::string& paper, const std::string& method, const std::string& condition,
                  const std::string& figure) -> const PublishedFigure* {
    for (const auto& f : published.figures) {
      if (f.paper == paper && f.method == method && f.condition == condition && f.figure == figure) return &f;
    }
    return nullptr;
  };
  // Paper 000 Table 1, average row; paper 001 section 7.3; paper 004 Table 1, average row.
  const PublishedFigure* dp = find("000", "paper's method", "average", "torso_yaw.dp_percent");
  ASSERT_NE(dp, nullptr);
  EXPECT_EQ(dp->value_text, "96.80");
  const PublishedFigure* mean = find("000", "paper's method", "average", "torso_yaw.mean_error_deg");
  ASSERT_NE(mean, nullptr);
  EXPECT_DOUBLE_EQ(mean->value, 6.23);
  const PublishedFigure* map = nullptr;
  for (const auto& f : published.figures) {
    if (f.paper == "001" && f.figure == "joints.map" && f.source == "section 7.3") map = &f;
  }
  ASSERT_NE(map, nullptr);
  EXPECT_DOUBLE_EQ(map->value, 0.825);
  const PublishedFigure* dof = find("004", "paper's method, default limbs", "4 Poser movies", "joint_angles.mean_error_deg");
  ASSERT_NE(dof, nullptr);
  EXPECT_EQ(dof->value_text, "6.11");
  // Every figure of paper 004 names one of posebench's 16 DOF.
  for (const auto& f : published.figures) {
    if (f.paper != "004") continue;
    EXPECT_EQ(FigureFamily(f.figure), "joint_angles") << f.figure;
  }
}

TEST(PublishedFiguresTest, ErrorsNameFileLineAndKey) {
  TempDir dir("published");
  const fs::path file = dir.path() / "published.yaml";
  WriteText(file,
            "schema: posebench.published/1\n"
            "papers:\n  \"000\": {title: a paper}\n"
            "figures:\n"
            "  - {paper: \"000\", source: Table 1, method: m, condition: c, figure: torso_yaw.mean_error_deg,\n"
            "     value: 6.23, unit: deg, quote: q, colour: red}\n");
  PublishedFigures published;
  std::string error;
  EXPECT_FALSE(LoadPublishedFigures(file.string(), &published, &error));
  EXPECT_NE(error.find(file.string() + ":6"), std::string::npos) << error;  // the key's line
  EXPECT_NE(error.find("colour"), std::string::npos) << error;

  WriteText(file,
            "schema: posebench.published/1\npapers:\n  \"000\": {title: a paper}\nfigures:\n"
            "  - {paper: \"000\", source: s, method: m, condition: c, figure: elbow, value: 1, unit: deg, quote: q}\n");
  EXPECT_FALSE(LoadPublishedFigures(file.string(), &published, &error));
  EXPECT_NE(error.find("figures[0].figure"), std::string::npos) << error;
}

TEST(PublishedFiguresTest, ValuesReadWithRelationAndConvertedUnit) {
  PublishedFigure f;
  f.value = 0.25;
  f.value_text = "0.25";
  f.relation = "<";
  f.unit = "rad";
  EXPECT_EQ(PublishedValueText(f, "deg"), "< 0.25 rad (14.3 deg)");
  f.relation = "=";
  f.unit = "deg";
  EXPECT_EQ(PublishedValueText(f, "deg"), "0.25");
  f.unit = "cm";
  f.value = 10;
  ASSERT_TRUE(ValueInUnit(f, "m"));
  EXPECT_DOUBLE_EQ(*ValueInUnit(f, "m"), 0.1);
}

TEST(ChartsTest, ChartsAreCanvasesWithEscapedData) {
  ChartSpec spec;
  spec.id = "a b/c";
  spec.title = "errors <over> time";
  spec.x_labels = {"0", "1", "</script>"};
  spec.series = {{"estimate", {1.0, std::nullopt, 3.0}}, {"truth", {1.0, 2.0, std::nan("")}, "#000000", true, true}};
  const std::string line = LineChart(spec);
  EXPECT_NE(line.find("<canvas id=\"a_b_c\" class=\"posebench-chart\""), std::string::npos) << line;
  EXPECT_EQ(line.find("</script>\""), std::string::npos) << "a label must not end the script";
  EXPECT_NE(line.find("\\u003c/script>"), std::string::npos);
  EXPECT_NE(line.find("[1.0,null,3.0]"), std::string::npos) << line;
  EXPECT_NE(line.find("\"yAxisID\":\"y2\""), std::string::npos);
  EXPECT_NE(line.find("errors &lt;over&gt; time"), std::string::npos);
  const std::string bar = BarChart(spec);
  EXPECT_NE(bar.find("\"type\":\"bar\""), std::string::npos);
  // Same spec, same bytes.
  EXPECT_EQ(LineChart(spec), line);

  const std::string page = HtmlPage("t", line, "/* the library */");
  EXPECT_NE(page.find("<script id=\"chartjs\">\n/* the library */"), std::string::npos);
  EXPECT_NE(page.find("Content-Security-Policy"), std::string::npos);
  EXPECT_LT(page.find("posebenchPage"), page.find("the library")) << "errors are recorded before the library runs";
}

TEST(ChartsTest, ChartJsIsInstalled) {
  const std::string path = FindChartJs();
  ASSERT_FALSE(path.empty()) << "Chart.js not found under /usr/share/javascript/chart.js/; run scripts/install-deps.sh";
  std::string source, error;
  ASSERT_TRUE(ReadChartJs(path, &source, &error)) << error;
  EXPECT_NE(source.find("Chart"), std::string::npos);
  EXPECT_FALSE(ReadChartJs("/nonexistent/chart.min.js", &source, &error));
  EXPECT_NE(error.find("/nonexistent/chart.min.js"), std::string::npos);
  EXPECT_NE(error.find("install-deps.sh"), std::string::npos);
}

TEST(WorstFramesTest, LargestErrorsFirstTiesByFrame) {
  const json frames = json::parse(R"([
    {"frame": 0, "torso_yaw_error_deg": 5.0, "floor_error_m": 0.9},
    {"frame": 1},
    {"frame": 2, "torso_yaw_error_deg": 30.0},
    {"frame": 3, "torso_yaw_error_deg": 12.0},
    {"frame": 4, "torso_yaw_error_deg": 30.0}
  ])");
  const auto main = MainFrameError(frames, "reference");
  ASSERT_TRUE(main);
  EXPECT_EQ(main->key, "torso_yaw_error_deg");  // torso yaw comes before floor position
  EXPECT_EQ(MainFrameError(frames, "003")->key, "floor_error_m");  // paper 003 is about the floor
  const auto worst = PickWorstFrames(frames, *main, 3);
  ASSERT_EQ(worst.size(), 3u);
  EXPECT_EQ(worst[0].frame, 2);
  EXPECT_EQ(worst[1].frame, 4);
  EXPECT_EQ(worst[2].frame, 3);
  EXPECT_EQ(PickWorstFrames(frames, *main, 10).size(), 4u);  // frame 1 has no estimate
  EXPECT_FALSE(MainFrameError(json::parse(R"([{"frame": 0}])"), "reference"));
}

ReportOptions Options(const fs::path& out, int worst) {
  ReportOptions o;
  o.out_dir = out.string();
  o.worst_frames = worst;
  return o;
}

TEST(ReportTest, SummaryHasTheTablesAndThePageIsSelfContained) {
  TempDir dir("tables");
  ASSERT_TRUE(testing::FileExists(kDataDir / "report_run" / "run.json"));
  const fs::path run_path = CopyFixtureRun(dir.path(), (dir.path() / "gone.yaml").string());
  const RunFolder run = ReadRun(run_path);
  ReportSummary summary;
  std::string error;
  ASSERT_TRUE(WriteReport(run, Options(dir.path() / "report", 2), &summary, &error)) << error;
  EXPECT_EQ(summary.scenarios, 1);
  EXPECT_EQ(summary.results, 3);
  EXPECT_EQ(summary.thumbnails, 0);
  ASSERT_FALSE(summary.notes.empty());
  EXPECT_NE(summary.notes[0].find("gone.yaml"), std::string::npos) << summary.notes[0];

  const std::string md = ReadText(summary.markdown_path);
  EXPECT_NE(md.find("# posebench report: tiny_turn"), std::string::npos);
  EXPECT_NE(md.find("## Summary"), std::string::npos);
  EXPECT_NE(md.find("| scenario | estimator | paper | frames (person in view / estimate) | DP (%) |"), std::string::npos) << md;
  EXPECT_NE(md.find("| tiny_turn | torso_pca | reference | 10 (10 / 10) | 100.00 |"), std::string::npos) << md;
  EXPECT_NE(md.find("| tiny_turn | fixture_joints |"), std::string::npos);
  EXPECT_NE(md.find("fixture: no estimate ×1"), std::string::npos);
  // The papers' numbers beside ours, labelled.
  EXPECT_NE(md.find("## Published figures beside ours"), std::string::npos);
  EXPECT_NE(md.find("### Torso orientation (torso_yaw)"), std::string::npos);
  EXPECT_NE(md.find("| paper 000, Table 1: paper's method | average | 96.80 | 6.23 | 5.73 |"), std::string::npos) << md;
  EXPECT_NE(md.find("| this run: torso_pca (reference estimator, not a paper's method) | scenario tiny_turn |"), std::string::npos);
  EXPECT_NE(md.find("### 3D joints (joints)"), std::string::npos);
  EXPECT_NE(md.find("### Joint angles (DOF)"), std::string::npos);
  EXPECT_NE(md.find("| joint_angles.l_knee_flexion.mean_error_deg (deg) | 11.97 | 8.72 |"), std::string::npos) << md;
  EXPECT_NE(md.find("### Floor position (floor_position)"), std::string::npos);
  EXPECT_NE(md.find("### Head yaw (head_yaw)"), std::string::npos);
  EXPECT_NE(md.find("## Speed"), std::string::npos);
  EXPECT_NE(md.find("no thumbnails: the scenario file"), std::string::npos);

  const std::string html = ReadText(summary.html_path);
  EXPECT_NE(html.find("<script id=\"chartjs\">"), std::string::npos);
  const std::string own = PageWithoutChartJs(html);
  // No network: nothing that points outside the file (the library's licence comment aside).
  for (const char* needle : {"http://", "https://", "//cdn", "src=\"http", "href=\"http", "url(", "@import"}) {
    EXPECT_EQ(own.find(needle), std::string::npos) << needle;
  }
  std::smatch m;
  std::string rest = own;
  while (std::regex_search(rest, m, std::regex("(src|href)=\"([^\"]*)\""))) {
    EXPECT_EQ(m[2].str().rfind("data:", 0), 0u) << m[0];
    rest = m.suffix();
  }
  EXPECT_NE(html.find("gone.yaml"), std::string::npos);
}

TEST(ReportTest, WorstFramesAreDrawnAndTheReportIsDeterministic) {
  TempDir dir("thumbs");
  ASSERT_TRUE(testing::FileExists(kDataDir / "report_run" / "run.json"));
  const fs::path run_path = CopyFixtureRun(dir.path(), FixtureScenario());
  const RunFolder run = ReadRun(run_path);
  ReportSummary a, b;
  std::string error;
  ASSERT_TRUE(WriteReport(run, Options(dir.path() / "a", 2), &a, &error)) << error;
  ASSERT_TRUE(WriteReport(run, Options(dir.path() / "b", 2), &b, &error)) << error;
  // Two per estimator: torso_pca, floor_centroid and the fixture all have per-frame errors.
  EXPECT_EQ(a.thumbnails, 6);
  EXPECT_TRUE(a.notes.empty()) << a.notes.front();
  EXPECT_EQ(ReadText(a.html_path), ReadText(b.html_path));
  EXPECT_EQ(ReadText(a.markdown_path), ReadText(b.markdown_path));

  // torso_pca's two worst frames on the fixture are 5 and 3 (166.8 and 161.9 deg off).
  const fs::path thumb = dir.path() / "a" / "thumbnails" / "tiny_turn" / "torso_pca" / "frame_000003.png";
  ASSERT_TRUE(fs::exists(thumb));
  const cv::Mat image = cv::imread(thumb.string(), cv::IMREAD_COLOR);
  ASSERT_FALSE(image.empty());
  EXPECT_EQ(image.cols, 320);
  EXPECT_EQ(image.rows, 240);
  // Truth (green) and estimate (red) are drawn.
  int green = 0, red = 0;
  for (int y = 0; y < image.rows; ++y) {
    for (int x = 0; x < image.cols; ++x) {
      const cv::Vec3b p = image.at<cv::Vec3b>(y, x);
      green += p[1] > 180 && p[0] < 90 && p[2] < 90;
      red += p[2] > 190 && p[0] < 90 && p[1] < 90;
    }
  }
  EXPECT_GT(green, 20);
  EXPECT_GT(red, 20);
  const std::string md = ReadText(a.markdown_path);
  EXPECT_NE(md.find("(thumbnails/tiny_turn/torso_pca/frame_000003.png)"), std::string::npos) << md;
  EXPECT_NE(ReadText(a.html_path).find("<img src=\"data:image/png;base64,"), std::string::npos);
}

// Tracks an estimator followed but could not estimate are listed with the estimator's
// failures; results without them (written before they were counted) still read.
TEST(ReportTest, FailedTracksAreListedBesideTheFailures) {
  TempDir dir("tracks");
  const fs::path run_path = CopyFixtureRun(dir.path(), FixtureScenario());
  const fs::path file = run_path / "results" / "tiny_turn" / "torso_pca.json";
  json doc = json::parse(ReadText(file));
  doc["summary"]["track_failures"] = {{"no person found", 7}, {"too few points", 2}};
  WriteText(file, DumpJson(doc));
  ReportSummary summary;
  std::string error;
  ASSERT_TRUE(WriteReport(ReadRun(run_path), Options(dir.path() / "report", 0), &summary, &error)) << error;
  const std::string html = ReadText(summary.html_path);
  EXPECT_NE(html.find("failed tracks (a user not estimated in a frame): no person found ×7; too few points ×2"),
            std::string::npos);
  const auto other = html.find(">tiny_turn / fixture_joints</h3>");
  ASSERT_NE(other, std::string::npos);
  EXPECT_EQ(html.substr(other, html.find("</p>", other) - other).find("failed tracks"), std::string::npos)
      << "only the estimator with failed tracks lists them";

  doc["summary"]["track_failures"] = {{"no person found", "seven"}};
  WriteText(file, DumpJson(doc));
  EXPECT_FALSE(WriteReport(ReadRun(run_path), Options(dir.path() / "report2", 0), &summary, &error));
  EXPECT_NE(error.find("summary.track_failures.no person found: expected a count"), std::string::npos) << error;
}

TEST(ReportTest, MalformedOrMissingInputsNameTheFile) {
  TempDir dir("malformed");
  ASSERT_TRUE(testing::FileExists(kDataDir / "report_run" / "run.json"));
  const fs::path run_path = CopyFixtureRun(dir.path(), FixtureScenario());
  const fs::path file = run_path / "results" / "tiny_turn" / "torso_pca.json";
  json doc = json::parse(ReadText(file));
  doc["summary"].erase("figures");
  WriteText(file, DumpJson(doc));
  const RunFolder run = ReadRun(run_path);
  ReportSummary summary;
  std::string error;
  EXPECT_FALSE(WriteReport(run, Options(dir.path() / "report", 0), &summary, &error));
  EXPECT_NE(error.find(file.string()), std::string::npos) << error;
  EXPECT_NE(error.find("summary.figures"), std::string::npos) << error;
  EXPECT_FALSE(fs::exists(dir.path() / "report")) << "nothing is left behind";

  // The command: exit 2 and the file named, for a missing and for a broken run folder.
  ::testing::internal::CaptureStderr();
  EXPECT_EQ(RunReport({(dir.path() / "nothing").string(), "--out", (dir.path() / "r").string()}), 2);
  EXPECT_NE(::testing::internal::GetCapturedStderr().find((dir.path() / "nothing").string()), std::string::npos);
  WriteText(run_path / "run.json", "{ not json");
  ::testing::internal::CaptureStderr();
  EXPECT_EQ(RunReport({run_path.string(), "--out", (dir.path() / "r").string()}), 2);
  EXPECT_NE(::testing::internal::GetCapturedStderr().find((run_path / "run.json").string()), std::string::npos);
  ::testing::internal::CaptureStderr();
  EXPECT_EQ(RunReport({run_path.string()}), 2);  // no --out
  EXPECT_NE(::testing::internal::GetCapturedStderr().find("--out"), std::string::npos);
  EXPECT_FALSE(fs::exists(dir.path() / "r"));
}

TEST(ReportTest, CommandWritesTheReport) {
  TempDir dir("command");
  ASSERT_TRUE(testing::FileExists(kDataDir / "report_run" / "run.json"));
  const fs::path run_path = CopyFixtureRun(dir.path(), FixtureScenario());
  const fs::path out = dir.path() / "report";
  ::testing::internal::CaptureStdout();
  EXPECT_EQ(RunReport({run_path.string(), "--out", out.string(), "--worst", "1"}), 0);
  EXPECT_NE(::testing::internal::GetCapturedStdout().find("3 thumbnails"), std::string::npos);
  EXPECT_TRUE(fs::exists(out / "index.html"));
  EXPECT_TRUE(fs::exists(out / "summary.md"));
  ::testing::internal::CaptureStderr();
  EXPECT_EQ(RunReport({run_path.string(), "--out", out.string()}), 2) << "the folder exists";
  EXPECT_NE(::testing::internal::GetCapturedStderr().find("--overwrite"), std::string::npos);
  ::testing::internal::CaptureStdout();
  EXPECT_EQ(RunReport({run_path.string(), "--out", out.string(), "--overwrite", "--worst", "0"}), 0);
  EXPECT_NE(::testing::internal::GetCapturedStdout().find("0 thumbnails"), std::string::npos);
  ::testing::internal::CaptureStderr();
  EXPECT_EQ(RunReport({run_path.string(), "--out", out.string(), "--worst", "many"}), 2);
  EXPECT_NE(::testing::internal::GetCapturedStderr().find("--worst"), std::string::npos);
}

// Opens the page in headless Chromium and reads back what the page's own check recorded
// (bench/report/charts.h): every chart created and drawn, no script errors, no blocked loads.
TEST(ReportTest, HeadlessChromiumRendersEveryChartWithoutErrors) {
  const char* kChromium = "/usr/bin/chromium-headless-shell";
  ASSERT_TRUE(fs::exists(kChromium)) << kChromium << " is missing: run scripts/install-deps.sh (Debian package "
                                     << "chromium-headless-shell), which the README's test command runs";
  TempDir dir("chromium");
  ASSERT_TRUE(testing::FileExists(kDataDir / "report_run" / "run.json"));
  const fs::path run_path = CopyFixtureRun(dir.path(), FixtureScenario());
  const RunFolder run = ReadRun(run_path);
  ReportSummary summary;
  std::string error;
  ASSERT_TRUE(WriteReport(run, Options(dir.path() / "report", 1), &summary, &error)) << error;
  ASSERT_GT(summary.charts, 5);

  const fs::path dom = dir.path() / "dom.html";
  const std::string command = std::string("timeout 60 ") + kChromium +
                              " --no-sandbox --headless --disable-gpu --disable-dev-shm-usage --no-first-run"
                              " --user-data-dir=" + (dir.path() / "profile").string() +
                              " --virtual-time-budget=5000 --dump-dom file://" + fs::absolute(summary.html_path).string() +
                              " > " + dom.string() + " 2> " + (dir.path() / "chromium.log").string();
  const int status = std::system(command.c_str());
  ASSERT_EQ(status, 0) << command << "\n" << ReadText(dir.path() / "chromium.log");
  const std::string page = ReadText(dom);
  auto attribute = [&page](const std::string& name) -> int {
    std::smatch m;
    if (!std::regex_search(page, m, std::regex(name + "=\"([0-9]+)\""))) return -1;
    return std::stoi(m[1].str());
  };
  std::smatch errors;
  std::regex_search(page, errors, std::regex("<pre id=\"page-errors\">([^<]*)</pre>"));
  EXPECT_EQ(attribute("data-page-errors"), 0) << errors[1].str();
  EXPECT_EQ(attribute("data-charts-expected"), summary.charts);
  EXPECT_EQ(attribute("data-charts-rendered"), summary.charts) << errors[1].str();
}

}  // namespace
}  // namespace posebench::bench::report
