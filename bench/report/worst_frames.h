// The worst frames of one (scenario, estimator): picked from the per-frame errors of a results
// document (bench/scoring.h FramesJson) and drawn over the frame's colour image, re-rendered
// by sim::World, with the truth in green and the estimate in red.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>

#include "sim/world.h"

namespace posebench::bench::report {

/// A per-frame error of the results' frames[] (e.g. "torso_yaw_error_deg").
struct FrameError {
  std::string output;  ///< the output it measures, e.g. "torso_yaw"
  std::string key;     ///< the per-frame key, e.g. "torso_yaw_error_deg"
  std::string label;   ///< for people, e.g. "torso yaw error"
  std::string unit;    ///< "deg" or "m"
};

/// Every per-frame error the results know, in the report's order.
const std::vector<FrameError>& FrameErrors();

/// The error of the estimator's main output: the output of its paper ("000" torso yaw, "001"
/// joints, "002" head yaw, "003" floor position, "004" joint angles) when frames have it,
/// otherwise the first of FrameErrors() that some frame has; nullopt when none has.
std::optional<FrameError> MainFrameError(const nlohmann::json& frames, const std::string& paper);

struct WorstFrame {
  int frame = 0;
  double error = 0;                       ///< in the FrameError's unit
  const nlohmann::json* record = nullptr; ///< the results' per-frame object (in frames)
};

/// The n frames with the largest error, largest first (equal errors: the earlier frame first).
/// Frames without that error (no estimate) are not candidates.
std::vector<WorstFrame> PickWorstFrames(const nlohmann::json& frames, const FrameError& error, int n);

struct OverlayOptions {
  int width_px = 320;          ///< thumbnail width; the height keeps the camera's aspect
  double arrow_length_m = 0.6; ///< torso-yaw arrows on the floor
  bool IsValid(std::string* error) const;
};

/// Draws, over the colour image of the camera the estimate used (record["camera"]), scaled to
/// options.width_px: the true skeleton (sim::DrawSkeleton), the true floor position (green dot)
/// and torso yaw (green arrow on the floor), the estimated floor position and torso yaw (red)
/// where the record has them, and the frame number. The scored person is the scenario's first.
/// *mismatch is set (else cleared) when the re-rendered truth differs from the record's, which
/// means the scenario is not the one the run used.
cv::Mat DrawWorstFrame(const sim::WorldFrame& frame, const nlohmann::json& record,
                       const OverlayOptions& options, std::string* mismatch);

}  // namespace posebench::bench::report
