#include "bench/report/report_command.h"

#include <cstdio>
#include <filesystem>

#include "bench/args.h"
#include "bench/report/report.h"
#include "bench/run_folder.h"
#include "sim/render/renderer.h"

namespace posebench::bench::report {

const char* const kReportHelp = R"(usage: posebench report RUN --out DIR [options]

Writes the report of a run folder (from posebench run or eval), whole or not at all:
  DIR/index.html    one self-contained page (Chart.js and images inlined, no network): summary
                    per scenario x estimator, DP and frames/s charts, the papers' published
                    figures beside this run's, timing, per-joint and per-DOF error bars, error
                    over time, and the worst frames with estimate (red) and truth (green)
  DIR/summary.md    the tables in Markdown
  DIR/thumbnails/   the worst frames as PNG files
Worst frames are re-rendered from the scenario files the results name; where one is missing
the report says so instead.

options:
  --out DIR           where the report goes (required)
  --overwrite         replace DIR if it exists
  --worst N           worst frames per scenario and estimator (default 4; 0: none)
  --published FILE    the papers' figures (default: reports/published.yaml of this checkout)
  --no-published      leave the papers' figures out
  --backend NAME      renderer for the worst frames: auto (default), egl or osmesa
)";

namespace {

int Usage(const std::string& message) {
  std::fprintf(stderr, "posebench: %s\n\n%s", message.c_str(), kReportHelp);
  return 2;
}

int Fail(const std::string& message, int code) {
  std::fprintf(stderr, "posebench report: %s\n", message.c_str());
  return code;
}

}  // namespace

int RunReport(const std::vector<std::string>& argv) {
  Args args(argv, {"overwrite", "no-published", "help"}, {"out", "worst", "published", "backend"});
  if (!args.ok()) return Usage(args.error());
  if (args.Flag("help")) {
    std::fputs(kReportHelp, stdout);
    return 0;
  }
  if (args.positional().size() != 1) return Usage("report takes one RUN folder");
  const auto out_dir = args.Option("out");
  if (!out_dir) return Usage("report needs --out DIR");

  ReportOptions options;
  options.out_dir = *out_dir;
  options.overwrite = args.Flag("overwrite");
  if (const auto n = args.Option("worst")) {
    int value = -1;
    try {
      std::size_t used = 0;
      value = std::stoi(*n, &used);
      if (used != n->size()) value = -1;
    } catch (...) {
      value = -1;
    }
    if (value < 0) return Usage("--worst expects a count >= 0, got '" + *n + "'");
    options.worst_frames = value;
  }
  if (args.Flag("no-published")) {
    options.published_figures_path.clear();
  } else if (const auto p = args.Option("published")) {
    options.published_figures_path = *p;
  } else if (!std::filesystem::exists(options.published_figures_path)) {
    // An installed binary away from its checkout: the report is still useful without them.
    std::fprintf(stderr, "posebench report: %s not found; the report has no published figures\n",
                 options.published_figures_path.c_str());
    options.published_figures_path.clear();
  }
  if (const auto b = args.Option("backend")) {
    const auto backend = sim::GlBackendFromName(*b);
    if (!backend) return Usage("--backend expects auto, egl or osmesa, got '" + *b + "'");
    options.world.renderer.backend = *backend;
  }
  std::string error;
  if (!options.IsValid(&error)) return Usage(error);

  if (std::filesystem::exists(*out_dir) && !options.overwrite) {
    return Fail(*out_dir + ": already exists (pass --overwrite to replace it)", 2);
  }

  RunFolder run;
  if (!ReadRunFolder(args.positional().front(), &run, &error)) return Fail(error, 2);
  ReportSummary summary;
  if (!WriteReport(run, options, &summary, &error)) {
    // Bad input (a malformed results file, the published figures, Chart.js) names its file;
    // a report folder that cannot be written is the one failure that is not the input's.
    const bool output_problem = error.find(*out_dir) != std::string::npos;
    return Fail(error, output_problem ? 1 : 2);
  }
  for (const std::string& note : summary.notes) std::fprintf(stderr, "posebench report: note: %s\n", note.c_str());
  std::printf("wrote %s and %s: %d scenarios, %d results, %d charts, %d thumbnails\n", summary.html_path.c_str(),
              summary.markdown_path.c_str(), summary.scenarios, summary.results, summary.charts, summary.thumbnails);
  return 0;
}

}  // namespace posebench::bench::report
