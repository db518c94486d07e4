// The external-method protocol's estimates file (bench/PROTOCOL.md is the user's reference):
// JSON lines, a header then one line per frame with an estimate.
//
//   {"schema":"posebench.estimates/1","estimator":"my_method","outputs":["torso_yaw"]}
//   {"frame":0,"valid":true,"camera":0,"torso_yaw_deg":12.5}
//   {"frame":2,"valid":false,"reason":"no person found"}
//   {"frame":3,"valid":true,"people":[{"track_id":4,"camera":0,"torso_yaw_deg":3.0},...]}
//
// A line holds one person's keys at its top level (one person, track id 0, as a single-person
// method writes it) or a "people" list of person objects (each with its track_id), not both.
//
// Units: degrees and metres in the file, radians and metres in common::Estimate. Numbers are
// written rounded to 1e-6 (micro-degrees, micrometres, micro-pixels) in nlohmann's shortest
// round-trip form, the same text on every machine. A frame without a line has no estimate: it
// counts against detection for every declared output.
//
// Reading is strict, because a typo that silently drops a field would score as a missed
// detection: unknown keys, fields the header does not declare, frames out of order or outside
// the sequence are errors naming the file, the line and the key
// ("est.jsonl:7: torso_yaw_deg: expected a number, got \"abc\"").
#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "algorithms/common/estimate.h"

namespace posebench::bench {

inline constexpr const char* kEstimatesSchema = "posebench.estimates/1";

/// A whole estimates file.
struct EstimatesFile {
  std::string estimator;        ///< the method's name: letters, digits, '_', '-', '.'
  common::Outputs outputs = 0;  ///< what it declares to give (at least one)
  /// One entry per frame of the sequence; nullopt = no line for that frame (no estimate).
  std::vector<std::optional<common::Estimate>> frames;
};

/// The header line's object; keys in the documented order.
nlohmann::ordered_json EstimatesHeaderToJson(const std::string& estimator, common::Outputs outputs);
/// Parses a header; *error is "KEY: what was expected" (the caller adds file and line).
bool EstimatesHeaderFromJson(const nlohmann::json& header, std::string* estimator,
                             common::Outputs* outputs, std::string* error);

/// One frame's line. Writes every field the estimate has (and "blobs", possibly empty, when
/// outputs has kBlobs), rounded to 1e-6. Fails when the estimate has a field outside outputs
/// or a non-finite number (the reader would refuse the line).
bool EstimateToJson(int frame, const common::Estimate& estimate, common::Outputs outputs,
                    nlohmann::ordered_json* out, std::string* error);
/// The inverse: sets *frame and *out (reset first). Yaws are wrapped to (-pi, pi]; "valid"
/// defaults to true (a line is an estimate), "camera" to 0. A field whose output is not in
/// `outputs` is an error. Does not check the frame's range or order (ReadEstimatesFile does).
bool EstimateFromJson(const nlohmann::json& line, common::Outputs outputs, int* frame,
                      common::Estimate* out, std::string* error);

/// num_frames < 0 reads frames below this, the most a scenario has (out->frames holds one
/// entry per frame up to the last: a line "frame": 2147483647 must not ask for 2^31 of them).
inline constexpr int kMaxUnboundedEstimateFrames = 100000;

/// Reads a file: the header, then frame lines in strictly increasing frame order within
/// [0, num_frames); blank lines are ignored. num_frames < 0: no bound but
/// kMaxUnboundedEstimateFrames, and out->frames ends at the last frame given. Errors:
/// "PATH:LINE: KEY: ...".
bool ReadEstimatesFile(const std::string& path, int num_frames, EstimatesFile* out,
                       std::string* error);
/// Writes a file atomically (PATH.tmp-PID, then rename): a reader never sees half a file.
bool WriteEstimatesFile(const std::string& path, const EstimatesFile& file, std::string* error);

}  // namespace posebench::bench
