// Charts for posebench's HTML pages (`posebench report`, `posebench sweep`), drawn in the
// browser by Chart.js, a maintained plotting library (Debian's libjs-chart.js). The library is
// inlined into the page, so a page is one self-contained file that needs no network.
//
// Use:
//   std::string chartjs, error;
//   if (!ReadChartJs(FindChartJs(), &chartjs, &error)) ...;
//   ChartSpec spec;
//   spec.id = "sweep-torso-width";            // unique on the page
//   spec.title = "torso_yaw.mean_error_deg over torso_width_factor";
//   spec.x_labels = {"0.20", "0.25", "0.30"};
//   spec.series = {{"wave_kinect", {4.1, 3.2, 3.9}}};
//   const std::string html = HtmlPage("sweep", "<h1>sweep</h1>" + LineChart(spec), chartjs);
//
// Each chart is a <canvas> and a script that creates it; HtmlPage adds the code they call.
// The page checks itself, for people and for tests (tests/bench/report/report_test.cpp): it
// records script errors and blocked loads, and when it has finished it sets on <body>
//   data-charts-expected  the number of chart canvases on the page
//   data-charts-rendered  the charts that were created and drew pixels
//   data-page-errors      the number of errors (listed in <pre id="page-errors">)
// A Content-Security-Policy forbids every load that is not inline or a data: URI.
//
// Output is deterministic: the same specs give the same bytes (no ids or times are made up).
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace posebench::bench::report {

/// Where Debian installs Chart.js: chart.umd.js (Chart.js 4), then chart.min.js and chart.js
/// (Chart.js 3) under /usr/share/javascript/chart.js/. The first that exists, or "" if none.
std::string FindChartJs();

/// Reads the library's source. An error names the file and says how to install it.
bool ReadChartJs(const std::string& path, std::string* source, std::string* error);

/// One line or one set of bars.
struct ChartSeries {
  std::string label{};
  std::vector<std::optional<double>> values{};  ///< one per x label; nullopt (or NaN): none
  std::string color{};                          ///< CSS colour; "" takes the palette's next one
  bool dashed = false;                          ///< line charts: a dashed line
  bool right_axis = false;                      ///< plot against the second y axis (y2_title)
};

struct ChartSpec {
  std::string id{};  ///< unique on the page; letters, digits, '-' and '_' (others become '_')
  std::string title{};
  std::vector<std::string> x_labels{};  ///< categories (bars) or x values as text (lines)
  std::string x_title{}, y_title{};
  std::string y2_title{};             ///< the second y axis, used by right_axis series
  std::vector<ChartSeries> series{};
  bool y_begin_at_zero = true;
  bool horizontal = false;            ///< bar charts: bars along x, categories down the y axis
  int height_px = 280;
};

/// A line chart (one line per series; gaps where a value is missing).
std::string LineChart(const ChartSpec& spec);
/// A bar chart (one bar per series in each category).
std::string BarChart(const ChartSpec& spec);

/// A whole page: the title, the stylesheet, Chart.js (chartjs_source, inlined), the page's
/// self-check and body_html (which may hold any number of charts).
std::string HtmlPage(const std::string& title, const std::string& body_html,
                     const std::string& chartjs_source);

/// Text for HTML element content and attribute values (& < > " ' escaped).
std::string HtmlEscape(const std::string& text);

/// The palette series take their colours from, in order.
const std::vector<std::string>& ChartPalette();

}  // namespace posebench::bench::report
