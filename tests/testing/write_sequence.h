// Renders a scenario's text into a sequence folder the way `posebench render` writes one (no
// movie, no contact sheet), hashing what an estimator sees on the way: the sequence tests'
// one way to make a folder and the live values to compare it with.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "sim/scenario/scenario.h"
#include "sim/sequence/sequence_writer.h"
#include "sim/sequence/sha256.h"
#include "sim/world.h"

namespace posebench::testing {

struct WrittenSequence {
  std::vector<sim::WorldFrame> frames;  ///< the live frames, in order
  common::Background background;        ///< the live empty-scene frames
  std::string sequence_hash, observation_hash;  ///< what the writer recorded
  std::string live_observation_hash;            ///< hashed from the live frames
};

struct WriteSequenceOptions {
  bool ground_truth = true;      ///< false: as posebench export writes
  bool write_background = true;  ///< false: WriteBackground is never called
};

/// Parses yaml as if read from `path`, renders every frame and writes the folder `dir`;
/// failures are test failures.
inline WrittenSequence WriteSequence(const std::string& yaml, const std::string& path,
                                     const std::filesystem::path& dir,
                                     const WriteSequenceOptions& options = {}) {
  WrittenSequence out;
  sim::Scenario scenario;
  std::string error;
  EXPECT_TRUE(sim::ParseScenario(yaml, path, &scenario, &error)) << error;
  auto world = sim::World::Create(scenario, sim::WorldOptions{}, &error);
  EXPECT_TRUE(world) << error;
  if (!world) return out;
  sim::SequenceWriterOptions writer_options;
  writer_options.ground_truth = options.ground_truth;
  writer_options.movie = false;
  writer_options.contact_sheet = false;
  auto writer = sim::SequenceWriter::Open(dir.string(), scenario, writer_options, &error);
  EXPECT_TRUE(writer) << error;
  if (!writer) return out;
  sim::BackgroundOf(world.get(), &out.background);
  if (options.write_background) {
    EXPECT_TRUE(writer->WriteBackground(out.background, &error)) << error;
  }
  sim::Sha256 live;
  sim::HashBackground(out.background, &live);
  out.frames.resize(static_cast<std::size_t>(world->NumFrames()));
  for (int i = 0; i < world->NumFrames(); ++i) {
    sim::WorldFrame& frame = out.frames[static_cast<std::size_t>(i)];
    world->RenderFrame(i, &frame);
    sim::HashFrameObservation(frame, &live);
    EXPECT_TRUE(writer->Write(frame, &error)) << error;
  }
  EXPECT_TRUE(writer->Finish(&error)) << error;
  out.sequence_hash = writer->sequence_hash();
  out.observation_hash = writer->observation_hash();
  out.live_observation_hash = live.HexDigest();
  return out;
}

}  // namespace posebench::testing
