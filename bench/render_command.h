// Rendering scenarios into sequence folders: the work `posebench render` and `posebench export`
// share. These are command-line functions: they print a progress bar and a summary line on
// stdout and errors on stderr ("posebench COMMAND: ..."), and return the process exit code
// (0 done, 1 a write failed, 2 a bad scenario or suite file).
#pragma once

#include <string>

#include "sim/sequence/sequence_writer.h"
#include "sim/world.h"

namespace posebench::bench {

/// Renders one scenario file into the sequence folder out_dir. The world renders on this
/// thread while another encodes and writes (the 2 cores overlap); frames are written in order,
/// so the folder does not depend on the timing. writer_options.renderer_description is filled
/// in from the world.
int RenderScenarioToSequence(const std::string& command, const std::string& scenario_path,
                             const std::string& out_dir, bool show_progress,
                             const sim::WorldOptions& world_options,
                             const sim::SequenceWriterOptions& writer_options);

/// A scenario file into out_dir, or each scenario of a suite file into out_dir/<scenario name>.
/// Every scenario of a suite is loaded before any is rendered, so a typo in the last one fails
/// in a second.
int RenderScenarioOrSuite(const std::string& command, const std::string& input,
                          const std::string& out_dir, bool show_progress,
                          const sim::WorldOptions& world_options,
                          const sim::SequenceWriterOptions& writer_options);

}  // namespace posebench::bench
