#include "bench/render_command.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <thread>

#include "bench/handoff.h"
#include "bench/process.h"
#include "bench/progress.h"
#include "sim/scenario/scenario.h"

namespace posebench::bench {

namespace fs = std::filesystem;

int RenderScenarioToSequence(const std::string& command, const std::string& scenario_path,
                             const std::string& out_dir, bool show_progress,
                             const sim::WorldOptions& world_options,
                             const sim::SequenceWriterOptions& writer_options) {
  const char* cmd = command.c_str();
  sim::Scenario scenario;
  std::string error;
  if (!sim::LoadScenario(scenario_path, &scenario, &error)) {
    std::fprintf(stderr, "posebench %s: %s\n", cmd, error.c_str());
    return 2;
  }
  auto world = sim::World::Create(scenario, world_options, &error);
  if (!world) {
    std::fprintf(stderr, "posebench %s: %s\n", cmd, error.c_str());
    return 2;
  }
  sim::SequenceWriterOptions wo = writer_options;
  wo.renderer_description = world->RendererDescription();
  wo.motion_sources = world->MotionSources();
  wo.inputs.push_back(scenario_path);
  for (const sim::PersonSpec& person : scenario.people) {
    for (const sim::MotionSpec& m : person.motion) wo.inputs.push_back(m.bvh_path);
    wo.inputs.push_back(person.mesh_file);
  }
  const int frames = world->NumFrames();
  scenario.frames = frames;
  auto writer = sim::SequenceWriter::Open(out_dir, scenario, wo, &error);
  if (!writer) {
    std::fprintf(stderr, "posebench %s: %s\n", cmd, error.c_str());
    return 2;
  }
  {
    // The empty scene comes first: its frames lead the hashes.
    common::Background background;
    sim::BackgroundOf(world.get(), &background);
    if (!writer->WriteBackground(background, &error)) {
      std::fprintf(stderr, "posebench %s: %s\n", cmd, error.c_str());
      return kExitBadInput;
    }
  }
  ProgressBar bar(command + " " + scenario.name, frames, show_progress);
  const auto start = std::chrono::steady_clock::now();
  // Render on this thread and encode + write on another: the 2 cores overlap. Frames are
  // written in order, so the output does not depend on the timing.
  Handoff<sim::WorldFrame> handoff(2);
  std::string write_error;
  std::thread consumer([&] {
    int done = 0;
    while (sim::WorldFrame* f = handoff.AcquireReady()) {
      const bool ok = writer->Write(*f, &write_error);
      handoff.Release(f);
      if (!ok) {
        handoff.Abort();
        return;
      }
      bar.Update(++done);
    }
  });
  for (int i = 0; i < frames; ++i) {
    sim::WorldFrame* f = handoff.AcquireFree();
    if (!f) break;
    world->RenderFrame(i, f);
    handoff.Publish(f);
  }
  handoff.Close();
  consumer.join();
  if (!write_error.empty()) {
    bar.Finish();
    std::fprintf(stderr, "posebench %s: %s\n", cmd, write_error.c_str());
    return kExitBadInput;
  }
  bar.Finish();
  if (!writer->Finish(&error)) {
    std::fprintf(stderr, "posebench %s: %s\n", cmd, error.c_str());
    return kExitBadInput;
  }
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf(
      "%s: %d frames, %zu camera(s), %.1f frames/s (render and write overlapped, %u cores)\n  -> "
      "%s\n  sha256 %s\n",
      scenario.name.c_str(), frames, scenario.cameras.size(), frames / std::max(seconds, 1e-9),
      std::thread::hardware_concurrency(), out_dir.c_str(), writer->sequence_hash().c_str());
  return 0;
}

int RenderScenarioOrSuite(const std::string& command, const std::string& input,
                          const std::string& out_dir, bool show_progress,
                          const sim::WorldOptions& world_options,
                          const sim::SequenceWriterOptions& writer_options) {
  if (!fs::exists(input)) {
    std::fprintf(stderr, "posebench %s: %s: no such file\n", command.c_str(), input.c_str());
    return kExitBadInput;
  }
  if (fs::is_directory(input)) {
    std::fprintf(stderr, "posebench %s: %s: is a folder; expected a scenario or suite file (.yaml)\n",
                 command.c_str(), input.c_str());
    return kExitBadInput;
  }
  if (!sim::IsSuiteFile(input)) {
    return RenderScenarioToSequence(command, input, out_dir, show_progress, world_options,
                                    writer_options);
  }
  sim::Suite suite;
  std::string error;
  if (!sim::LoadSuite(input, &suite, &error)) {
    std::fprintf(stderr, "posebench %s: %s\n", command.c_str(), error.c_str());
    return 2;
  }
  std::vector<std::string> names;
  for (const auto& path : suite.scenario_paths) {
    sim::Scenario s;
    if (!sim::LoadScenario(path, &s, &error)) {
      std::fprintf(stderr, "posebench %s: %s\n", command.c_str(), error.c_str());
      return 2;
    }
    names.push_back(s.name);
  }
  sim::SequenceWriterOptions suite_options = writer_options;
  suite_options.inputs.push_back(input);
  for (std::size_t i = 0; i < suite.scenario_paths.size(); ++i) {
    const int rc = RenderScenarioToSequence(command, suite.scenario_paths[i],
                                            (fs::path(out_dir) / names[i]).string(), show_progress,
                                            world_options, suite_options);
    if (rc != 0) return rc;
  }
  return 0;
}

}  // namespace posebench::bench
