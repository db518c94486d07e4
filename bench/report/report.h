// The report of a run folder (bench/run_folder.h): what `posebench report RUN --out DIR` writes.
//
//   DIR/index.html   one self-contained page (Chart.js and the images inlined; no network):
//                    the summary table per scenario x estimator (key figures, DP, failures,
//                    frames/s), DP per scenario and frames/s per estimator (bars), the papers'
//                    published figures beside the run's per figure family, timing tables, and
//                    per scenario the per-joint and per-DOF error bars, per estimator the error
//                    over time (lines: estimate, truth, error), all figures, and the worst
//                    frames with estimate (red) and truth (green) drawn over them
//   DIR/summary.md   the same tables in Markdown, with links to the thumbnails
//   DIR/thumbnails/SCENARIO/ESTIMATOR/frame_NNNNNN.png   the worst frames
//
// The folder appears whole or not at all (sim::StagedFolder). The same run folder, binary and
// machine give the same bytes. Worst frames are re-rendered from the scenario file the results
// name (with the run's avatar settings; a relative path is tried from the working directory,
// then from this checkout); where that file is missing or cannot be rendered the report says
// so in place of the thumbnails, and is still written. A re-rendered truth that differs from
// the run's (the scenario changed since) is noted beside the thumbnail.
#pragma once

#include <string>
#include <vector>

#include "bench/report/published.h"
#include "bench/run_folder.h"
#include "sim/world.h"

namespace posebench::bench::report {

struct ReportOptions {
  std::string out_dir;           ///< where the report goes (required)
  bool overwrite = false;        ///< replace out_dir when it exists
  int worst_frames = 4;          ///< thumbnails per (scenario, estimator); 0: none
  int thumbnail_width_px = 320;  ///< the height follows the camera's aspect
  double arrow_length_m = 0.6;   ///< torso-yaw arrows drawn on the floor
  /// The papers' figures (reports/published.yaml); "": the report has no published figures.
  std::string published_figures_path = DefaultPublishedFiguresPath();
  std::string chartjs_path;      ///< "": FindChartJs() (Debian's libjs-chart.js)
  sim::WorldOptions world;       ///< how worst frames are re-rendered
  bool IsValid(std::string* error) const;
};

struct ReportSummary {
  std::string html_path, markdown_path;  ///< final paths
  int scenarios = 0;
  int results = 0;     ///< (scenario, estimator) results documents
  int charts = 0;      ///< charts on the page
  int thumbnails = 0;
  /// What the report could not show, and why (e.g. a scenario that could not be re-rendered);
  /// the page and summary.md say the same.
  std::vector<std::string> notes;
};

/// Writes the report of `run` into options.out_dir. Errors (a malformed results document, the
/// published figures file, Chart.js missing, the folder) name the file and key; nothing is
/// left behind then.
bool WriteReport(const RunFolder& run, const ReportOptions& options, ReportSummary* summary,
                 std::string* error);

}  // namespace posebench::bench::report
