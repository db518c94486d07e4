#include "bench/export_command.h"

#include <cstdio>

#include "bench/args.h"
#include "bench/cli.h"
#include "bench/render_command.h"
#include "bench/version.h"
#include "sim/render/renderer.h"

namespace posebench::bench {
namespace {

constexpr const char* kExportHelp = R"(usage: posebench export SCENARIO|SUITE DIR [options]

Renders every frame of the scenario (or of each scenario in a suite, into DIR/<name>) and
writes only what a robot's sensors give: colour PNGs, depth (16-bit millimetre PNGs and raw
float32 metres), each camera's calibration.yaml and cameras.jsonl (every camera's pose per
frame), and the empty-scene frames of cameras with background_frames (<camera>/background/).
There is no ground truth in the folder and no skeleton on the movie. A method outside
posebench reads it, writes its estimates as JSON lines, and `posebench eval` scores them; the
folder and the estimates format are documented in bench/PROTOCOL.md.

The frames are the ones `posebench render` gives for the same scenario: the manifest's
sequence_hash_sha256 is the hash of the observations, equal to a live render's.

options:
  --frames N          export at most N frames of each scenario
  --backend NAME      auto (default: EGL, then OSMesa), egl or osmesa; POSEBENCH_GL sets the
                      default too
  --overwrite         replace DIR if it exists
  --no-movie          skip movie.avi
  --quiet             no progress bar
  --help              this text
)";

}  // namespace

const char* ExportHelp() { return kExportHelp; }

int RunExport(const std::vector<std::string>& argv) {
  Args args(argv, {"overwrite", "no-movie", "quiet", "help"}, {"frames", "backend"});
  if (!args.ok()) return Usage("export", args.error(), kExportHelp);
  if (args.Flag("help")) {
    std::fputs(kExportHelp, stdout);
    return 0;
  }
  if (args.positional().size() != 2)
    return Usage("export", "export takes a SCENARIO or SUITE file and a DIR", kExportHelp);
  sim::WorldOptions world_options;
  std::string error;
  if (!ParseWorldOptions(args, &world_options, &error)) return Usage("export", error, kExportHelp);
  sim::SequenceWriterOptions wo;
  wo.ground_truth = false;  // also leaves the truth's skeleton off the movie
  wo.overwrite = args.Flag("overwrite");
  wo.movie = !args.Flag("no-movie");
  wo.producer = VersionString();
  return RenderScenarioOrSuite("export", args.positional()[0], args.positional()[1],
                               !args.Flag("quiet"), world_options, wo);
}

}  // namespace posebench::bench
