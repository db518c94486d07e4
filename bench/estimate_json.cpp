#include "bench/estimate_json.h"

#include "sim/sequence/staged_folder.h"

#include <unistd.h>

#include <cmath>
#include <iterator>
#include <limits>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "algorithms/common/rotation.h"
#include "sim/sequence/ground_truth_json.h"
#include "sim/json_text.h"
#include "sim/sequence/json_fields.h"

namespace posebench::bench {
namespace {

namespace fs = std::filesystem;
using common::Output;
using nlohmann::json;
using nlohmann::ordered_json;
using sim::JsonBool;
using sim::JsonFail;
using sim::JsonIndexKey;
using sim::JsonInt;
using sim::JsonKey;
using sim::JsonNumber;
using sim::JsonNumbers;
using sim::JsonString;
using sim::Round6;

const char* JointNameOf(int j) { return common::JointName(static_cast<common::Joint>(j)); }
const char* DofNameOf(int d) { return common::GetDofInfo(static_cast<common::Dof>(d)).name; }

std::string OutputList() {
  std::string s;
  for (Output o : common::kAllOutputs)
    s += std::string(s.empty() ? "" : ", ") + common::OutputName(o);
  return s;
}

template <typename NameOf>
std::string NameList(int n, NameOf name_of) {
  std::string s;
  for (int i = 0; i < n; ++i) s += std::string(i == 0 ? "" : ", ") + name_of(i);
  return s;
}

bool ValidEstimatorName(const std::string& name) {
  if (name.empty()) return false;
  for (char c : name) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                    c == '_' || c == '-' || c == '.';
    if (!ok) return false;
  }
  return true;
}

/// The keys of a frame line and of a person object, and the output each needs (nullopt:
/// always allowed). A line holds one person's keys at its top level, or a "people" list of
/// person objects.
struct LineKey {
  const char* name;
  std::optional<Output> output;
};
constexpr LineKey kFrameKeys[] = {
    {"frame", std::nullopt},
    {"valid", std::nullopt},
    {"reason", std::nullopt},
    {"people", std::nullopt},
    {"blobs", Output::kBlobs},
    {"track_failures", std::nullopt},
};
constexpr LineKey kPersonKeys[] = {
    {"track_id", std::nullopt},
    {"camera", std::nullopt},
    {"head_px", std::nullopt},
    {"torso_yaw_deg", Output::kTorsoYaw},
    {"head_yaw_deg", Output::kHeadYaw},
    {"joints_world_m", Output::kJoints},
    {"joints_px", Output::kImageJoints},
    {"dof_deg", Output::kJointAngles},
    {"floor_xz_m", Output::kFloorPosition},
    {"posture", Output::kPosture},
    {"extra", std::nullopt},
};

const LineKey* FindKey(const std::string& name, const LineKey* begin, const LineKey* end) {
  for (const LineKey* k = begin; k != end; ++k) {
    if (name == k->name) return k;
  }
  return nullptr;
}

std::string KeyList(std::initializer_list<std::pair<const LineKey*, const LineKey*>> ranges) {
  std::string list;
  for (const auto& [begin, end] : ranges) {
    for (const LineKey* k = begin; k != end; ++k) list += std::string(list.empty() ? "" : ", ") + k->name;
  }
  return list;
}

// A reason as the protocol writes it: a failure's name ("no person found"), optionally with
// this frame's detail in parentheses ("no person found (3 objects)"); any other text is
// Failure::kOther with the whole text as its detail.
void ReadFailure(const std::string& text, common::Failure* failure, std::string* detail) {
  for (const common::Failure f : common::kAllFailures) {
    const std::string name = common::FailureName(f);
    const bool bare = text == name;
    const bool with_detail = text.size() > name.size() + 3 && text.compare(0, name.size() + 2, name + " (") == 0 &&
                             text.back() == ')';
    if (bare || with_detail) {
      *failure = f;
      *detail = bare ? "" : text.substr(name.size() + 2, text.size() - name.size() - 3);
      return;
    }
  }
  *failure = common::Failure::kOther;
  *detail = text;
}

bool Deg(const json& value, const std::string& key, double* rad, std::string* error) {
  double deg = 0.0;
  if (!JsonNumber(value, key, &deg, error)) return false;
  *rad = common::WrapAngle(common::DegToRad(deg));
  return true;
}

/// An object whose keys are among the n names; requires all n unless require_all is false.
/// Unknown names say which are allowed.
template <typename NameOf, typename Read>
bool AllNames(const json& value, const std::string& key, int n, NameOf name_of, const char* what,
              Read read, std::string* error, bool require_all = true) {
  if (!value.is_object())
    return JsonFail(key, std::string("an object of the ") + what, value, error);
  for (const auto& item : value.items()) {
    int index = -1;
    for (int i = 0; i < n && index < 0; ++i) {
      if (item.key() == name_of(i)) index = i;
    }
    if (index < 0) {
      *error = JsonKey(key, item.key()) + ": unknown name (expected the " + what + ": " +
               NameList(n, name_of) + ")";
      return false;
    }
    if (!read(item.value(), JsonKey(key, item.key()), index)) return false;
  }
  for (int i = 0; i < n && require_all; ++i) {
    if (!value.contains(name_of(i))) {
      *error = key + ": missing \"" + name_of(i) + "\" (all " + std::to_string(n) + " " + what +
               " are required)";
      return false;
    }
  }
  return true;
}

std::string BlobClassList() {
  return NameList(static_cast<int>(std::size(common::kAllBlobClasses)),
                  [](int c) { return common::BlobClassName(common::kAllBlobClasses[c]); });
}

bool BlobFromJson(const json& value, const std::string& key, common::TrackedBlob* blob,
                  std::string* error) {
  if (!sim::JsonCheckObject(value, key, {"track_id", "camera", "centre_px", "class", "colour_class"},
                            {"track_id", "centre_px", "class"}, error) ||
      !JsonInt(value["track_id"], JsonKey(key, "track_id"), &blob->track_id, error)) {
    return false;
  }
  if (value.contains("camera")) {
    if (!JsonInt(value["camera"], JsonKey(key, "camera"), &blob->camera_index, error)) return false;
    if (blob->camera_index < 0)
      return JsonFail(JsonKey(key, "camera"), "a camera index >= 0", value["camera"], error);
  }
  if (!sim::JsonVector<2>(value["centre_px"], JsonKey(key, "centre_px"), &blob->centre_px, error))
    return false;
  const json& name = value["class"];
  const auto blob_class =
      name.is_string() ? common::BlobClassFromName(name.get<std::string>()) : std::nullopt;
  if (!blob_class) return JsonFail(JsonKey(key, "class"), "one of " + BlobClassList(), name, error);
  blob->blob_class = *blob_class;
  // An object's colour class (the method's own index, >= 0) is required; a skin blob has none.
  blob->colour_class = -1;
  if (*blob_class == common::BlobClass::kObject) {
    if (!value.contains("colour_class")) {
      *error = JsonKey(key, "colour_class") + ": missing (an object blob names its colour class, an index >= 0)";
      return false;
    }
    if (!JsonInt(value["colour_class"], JsonKey(key, "colour_class"), &blob->colour_class, error)) return false;
    if (blob->colour_class < 0) {
      return JsonFail(JsonKey(key, "colour_class"), "a colour class index >= 0", value["colour_class"], error);
    }
  } else if (value.contains("colour_class")) {
    return JsonFail(JsonKey(key, "colour_class"), "no colour_class (only object blobs have one)", value["colour_class"],
                    error);
  }
  return true;
}

// One of a line's track_failures: {"track_id": 3, "camera": 0, "reason": "no person found"}.
bool TrackFailureFromJson(const json& value, const std::string& key, common::TrackFailure* out, std::string* error) {
  if (!sim::JsonCheckObject(value, key, {"track_id", "camera", "reason"}, {"track_id", "reason"}, error) ||
      !JsonInt(value["track_id"], JsonKey(key, "track_id"), &out->track_id, error)) {
    return false;
  }
  if (value.contains("camera")) {
    if (!JsonInt(value["camera"], JsonKey(key, "camera"), &out->camera_index, error)) return false;
    if (out->camera_index < 0) return JsonFail(JsonKey(key, "camera"), "a camera index >= 0", value["camera"], error);
  }
  std::string reason;
  if (!JsonString(value["reason"], JsonKey(key, "reason"), &reason, error)) return false;
  ReadFailure(reason, &out->failure, &out->detail);
  return true;
}

}  // namespace

ordered_json EstimatesHeaderToJson(const std::string& estimator, common::Outputs outputs) {
  ordered_json names = ordered_json::array();
  for (Output o : common::kAllOutputs) {
    if (common::Has(outputs, o)) names.push_back(common::OutputName(o));
  }
  ordered_json header;
  header["schema"] = kEstimatesSchema;
  header["estimator"] = estimator;
  header["outputs"] = names;
  return header;
}

bool EstimatesHeaderFromJson(const json& header, std::string* estimator, common::Outputs* outputs,
                             std::string* error) {
  if (!header.is_object() || header.contains("frame")) {
    *error = std::string("expected the header line first: {\"schema\":\"") + kEstimatesSchema +
             "\",\"estimator\":\"NAME\",\"outputs\":[...]}";
    return false;
  }
  if (!sim::JsonCheckObject(header, "", {"schema", "estimator", "outputs"},
                            {"schema", "estimator", "outputs"}, error)) {
    return false;
  }
  std::string schema;
  if (!JsonString(header["schema"], "schema", &schema, error)) return false;
  if (schema != kEstimatesSchema)
    return JsonFail("schema", std::string("\"") + kEstimatesSchema + "\"", header["schema"], error);
  if (!JsonString(header["estimator"], "estimator", estimator, error)) return false;
  if (!ValidEstimatorName(*estimator)) {
    return JsonFail("estimator", "a name of letters, digits, '_', '-' and '.'", header["estimator"],
                    error);
  }
  const json& list = header["outputs"];
  if (!list.is_array() || list.empty())
    return JsonFail("outputs", "a non-empty array of output names (" + OutputList() + ")", list,
                    error);
  *outputs = 0;
  for (std::size_t i = 0; i < list.size(); ++i) {
    const std::string key = JsonIndexKey("outputs", i);
    const auto output =
        list[i].is_string() ? common::OutputFromName(list[i].get<std::string>()) : std::nullopt;
    if (!output) return JsonFail(key, "one of " + OutputList(), list[i], error);
    if (common::Has(*outputs, *output)) return JsonFail(key, "each output once", list[i], error);
    *outputs |= static_cast<common::Outputs>(*output);
  }
  return true;
}

namespace {

// One person's keys into *out (a line's top level, or an object of its "people").
bool PersonToJson(const common::PersonEstimate& e, common::Outputs outputs, const std::string& at,
                  bool with_track_id, ordered_json* out, std::string* error) {
  const auto declared = [&](Output o, const char* field) {
    if (common::Has(outputs, o)) return true;
    *error = at + field + " is set but \"" + common::OutputName(o) +
             "\" is not among the declared outputs";
    return false;
  };
  // A finite number rounded for the file (JSON has no NaN; the reader would refuse null).
  const auto finite = [&](double value, const char* field, double* rounded) {
    if (!std::isfinite(value)) {
      *error = at + field + ": not a finite number";
      return false;
    }
    *rounded = Round6(value);
    return true;
  };
  ordered_json& line = *out;
  if (with_track_id) line["track_id"] = e.track_id;
  line["camera"] = e.camera_index;
  double v = 0.0;
  if (e.head_px) {
    double x = 0.0, y = 0.0;
    if (!finite(e.head_px->x(), "head_px", &x) || !finite(e.head_px->y(), "head_px", &y)) return false;
    line["head_px"] = ordered_json::array({x, y});
  }
  if (e.torso_yaw_rad) {
    if (!declared(Output::kTorsoYaw, "torso_yaw_rad") ||
        !finite(common::RadToDeg(*e.torso_yaw_rad), "torso_yaw_rad", &v)) {
      return false;
    }
    line["torso_yaw_deg"] = v;
  }
  if (e.head_yaw_rad) {
    if (!declared(Output::kHeadYaw, "head_yaw_rad") ||
        !finite(common::RadToDeg(*e.head_yaw_rad), "head_yaw_rad", &v)) {
      return false;
    }
    line["head_yaw_deg"] = v;
  }
  if (e.joints_world_m) {
    if (!declared(Output::kJoints, "joints_world_m")) return false;
    // The joints the method gives: an upper-body method gives some of them, NaN for the rest.
    ordered_json joints = ordered_json::object();
    for (int j = 0; j < common::kNumJoints; ++j) {
      if ((*e.joints_world_m)[j].array().isNaN().any()) continue;
      ordered_json p = ordered_json::array();
      for (int k = 0; k < 3; ++k) {
        if (!finite((*e.joints_world_m)[j][k], "joints_world_m", &v)) return false;
        p.push_back(v);
      }
      joints[JointNameOf(j)] = p;
    }
    line["joints_world_m"] = joints;
  }
  if (e.joints_px) {
    if (!declared(Output::kImageJoints, "joints_px")) return false;
    // The joints the method gives: a 2D detector gives some of them, NaN for the rest.
    ordered_json joints = ordered_json::object();
    for (int j = 0; j < common::kNumJoints; ++j) {
      const Eigen::Vector2d& p = (*e.joints_px)[j];
      if (std::isnan(p.x()) || std::isnan(p.y())) continue;
      double x = 0.0, y = 0.0;
      if (!finite(p.x(), "joints_px", &x) || !finite(p.y(), "joints_px", &y)) return false;
      joints[JointNameOf(j)] = ordered_json::array({x, y});
    }
    line["joints_px"] = joints;
  }
  if (e.dof_rad) {
    if (!declared(Output::kJointAngles, "dof_rad")) return false;
    ordered_json dof;
    for (int d = 0; d < common::kNumArticulatedDof; ++d) {
      if (!finite(common::RadToDeg((*e.dof_rad)[d]), "dof_rad", &v)) return false;
      dof[DofNameOf(d)] = v;
    }
    line["dof_deg"] = dof;
  }
  if (e.floor_position_world_m) {
    double x = 0.0, z = 0.0;
    if (!declared(Output::kFloorPosition, "floor_position_world_m") ||
        !finite(e.floor_position_world_m->x(), "floor_position_world_m", &x) ||
        !finite(e.floor_position_world_m->z(), "floor_position_world_m", &z)) {
      return false;
    }
    line["floor_xz_m"] = ordered_json::array({x, z});
  }
  if (e.posture) {
    if (!declared(Output::kPosture, "posture")) return false;
    line["posture"] = common::PostureName(*e.posture);
  }
  if (!e.extra.empty()) {
    ordered_json extra = ordered_json::object();
    for (const auto& [name, value] : e.extra) {
      if (!common::IsExtraName(name)) {
        *error = at + "extra: \"" + name + "\" is not a lower_snake_case name";
        return false;
      }
      if (!finite(value, "extra", &v)) return false;
      extra[name] = v;
    }
    line["extra"] = extra;
  }
  return true;
}

}  // namespace

bool EstimateToJson(int frame, const common::Estimate& e, common::Outputs outputs,
                    ordered_json* out, std::string* error) {
  const std::string at = "frame " + std::to_string(frame) + ": ";
  ordered_json line;
  line["frame"] = frame;
  line["valid"] = e.valid;
  if (!e.valid && (e.failure != common::Failure::kUnspecified || !e.failure_detail.empty())) {
    line["reason"] = common::FailureText(e.failure, e.failure_detail);
  }
  if (!e.track_failures.empty()) {
    ordered_json tracks = ordered_json::array();
    for (const common::TrackFailure& t : e.track_failures) {
      if (t.camera_index < 0) {
        *error = at + "track_failures: track " + std::to_string(t.track_id) + " has camera index " +
                 std::to_string(t.camera_index) + " (need >= 0)";
        return false;
      }
      ordered_json track;
      track["track_id"] = t.track_id;
      track["camera"] = t.camera_index;
      track["reason"] = common::FailureText(t.failure, t.detail);
      tracks.push_back(std::move(track));
    }
    line["track_failures"] = std::move(tracks);
  }
  // One untracked person at the top level, as a single-person method writes it; else a list.
  const bool single = e.people.size() == 1 && e.people.front().track_id == 0;
  if (single) {
    if (!PersonToJson(e.people.front(), outputs, at, false, &line, error)) return false;
  } else if (e.valid || !e.people.empty()) {
    ordered_json people = ordered_json::array();
    for (std::size_t i = 0; i < e.people.size(); ++i) {
      ordered_json person;
      if (!PersonToJson(e.people[i], outputs, at + "person " + std::to_string(i) + ": ", true, &person, error)) {
        return false;
      }
      people.push_back(std::move(person));
    }
    line["people"] = std::move(people);
  }
  if (!e.blobs.empty() && !common::Has(outputs, Output::kBlobs)) {
    *error = at + "blobs is set but \"blobs\" is not among the declared outputs";
    return false;
  }
  if (common::Has(outputs, Output::kBlobs)) {
    const auto finite = [&](double value, double* rounded) {
      if (!std::isfinite(value)) {
        *error = at + "blobs centre_px: not a finite number";
        return false;
      }
      *rounded = Round6(value);
      return true;
    };
    ordered_json blobs = ordered_json::array();
    for (const common::TrackedBlob& b : e.blobs) {
      ordered_json blob;
      blob["track_id"] = b.track_id;
      blob["camera"] = b.camera_index;
      double x = 0.0, y = 0.0;
      if (!finite(b.centre_px.x(), &x) || !finite(b.centre_px.y(), &y)) return false;
      blob["centre_px"] = ordered_json::array({x, y});
      blob["class"] = common::BlobClassName(b.blob_class);
      // Only objects have a colour class; skin blobs' lines are as they always were.
      if (b.blob_class == common::BlobClass::kObject) {
        if (b.colour_class < 0) {
          *error = at + "blobs: an object blob (track " + std::to_string(b.track_id) +
                   ") needs its colour_class (>= 0)";
          return false;
        }
        blob["colour_class"] = b.colour_class;
      } else if (b.colour_class != -1) {
        *error = at + "blobs: a " + common::BlobClassName(b.blob_class) + " blob (track " +
                 std::to_string(b.track_id) + ") has colour_class " + std::to_string(b.colour_class) +
                 "; only object blobs have one (-1 otherwise)";
        return false;
      }
      blobs.push_back(blob);
    }
    line["blobs"] = blobs;
  }
  *out = std::move(line);
  return true;
}

namespace {

// One person's keys (checked against kPersonKeys by the caller) from `object`; `prefix` is the
// key path for messages ("" at the top level, "people[1]." in a list).
bool PersonFromJson(const json& object, const std::string& prefix, common::PersonEstimate* out,
                    std::string* error) {
  const auto key = [&](const char* name) { return prefix + name; };
  if (object.contains("track_id") && !JsonInt(object["track_id"], key("track_id"), &out->track_id, error)) return false;
  if (object.contains("camera")) {
    if (!JsonInt(object["camera"], key("camera"), &out->camera_index, error)) return false;
    if (out->camera_index < 0) return JsonFail(key("camera"), "a camera index >= 0", object["camera"], error);
  }
  if (object.contains("head_px")) {
    double xy[2];
    if (!JsonNumbers(object["head_px"], key("head_px"), 2, xy, error)) return false;
    out->head_px = Eigen::Vector2d(xy[0], xy[1]);
  }
  double rad = 0.0;
  if (object.contains("torso_yaw_deg")) {
    if (!Deg(object["torso_yaw_deg"], key("torso_yaw_deg"), &rad, error)) return false;
    out->torso_yaw_rad = rad;
  }
  if (object.contains("head_yaw_deg")) {
    if (!Deg(object["head_yaw_deg"], key("head_yaw_deg"), &rad, error)) return false;
    out->head_yaw_rad = rad;
  }
  if (object.contains("joints_world_m")) {
    // Any subset of the joints, by name; the others stay NaN (not given).
    std::array<Eigen::Vector3d, common::kNumJoints> joints;
    joints.fill(Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN()));
    if (!AllNames(
            object["joints_world_m"], key("joints_world_m"), common::kNumJoints, JointNameOf,
            "H-anim joints",
            [&](const json& v, const std::string& k, int j) {
              return sim::JsonVector<3>(v, k, &joints[j], error);
            },
            error, /*require_all=*/false)) {
      return false;
    }
    out->joints_world_m = joints;
  }
  if (object.contains("joints_px")) {
    // Any subset of the joints, by name; the others stay NaN (not given).
    std::array<Eigen::Vector2d, common::kNumJoints> joints;
    joints.fill(Eigen::Vector2d::Constant(std::numeric_limits<double>::quiet_NaN()));
    if (!AllNames(
            object["joints_px"], key("joints_px"), common::kNumJoints, JointNameOf, "H-anim joints",
            [&](const json& v, const std::string& k, int j) {
              double xy[2];
              if (!JsonNumbers(v, k, 2, xy, error)) return false;
              joints[j] = Eigen::Vector2d(xy[0], xy[1]);
              return true;
            },
            error, /*require_all=*/false)) {
      return false;
    }
    out->joints_px = joints;
  }
  if (object.contains("dof_deg")) {
    std::array<double, common::kNumArticulatedDof> dof{};
    if (!AllNames(
            object["dof_deg"], key("dof_deg"), common::kNumArticulatedDof, DofNameOf, "articulated DOF",
            [&](const json& v, const std::string& k, int d) {
              double deg = 0.0;
              if (!JsonNumber(v, k, &deg, error)) return false;
              dof[d] = common::DegToRad(deg);
              return true;
            },
            error)) {
      return false;
    }
    out->dof_rad = dof;
  }
  if (object.contains("floor_xz_m")) {
    double xz[2];
    if (!JsonNumbers(object["floor_xz_m"], key("floor_xz_m"), 2, xz, error)) return false;
    out->floor_position_world_m = Eigen::Vector3d(xz[0], 0.0, xz[1]);
  }
  if (object.contains("posture")) {
    const json& p = object["posture"];
    const auto posture = p.is_string() ? common::PostureFromName(p.get<std::string>()) : std::nullopt;
    if (!posture) return JsonFail(key("posture"), "\"standing\", \"sitting\" or \"lying\"", p, error);
    out->posture = *posture;
  }
  if (object.contains("extra")) {
    const json& x = object["extra"];
    if (!x.is_object()) return JsonFail(key("extra"), "an object of named numbers", x, error);
    for (const auto& item : x.items()) {
      if (!common::IsExtraName(item.key())) {
        return JsonFail(JsonKey(key("extra"), item.key()), "a lower_snake_case name", x, error);
      }
      double value = 0.0;
      if (!JsonNumber(item.value(), JsonKey(key("extra"), item.key()), &value, error)) return false;
      out->extra.emplace_back(item.key(), value);
    }
  }
  return true;
}

// Unknown keys, and keys of outputs the header does not declare, are errors.
bool CheckKeys(const json& object, const std::string& prefix, bool frame_level, common::Outputs outputs,
               std::string* error) {
  for (const auto& item : object.items()) {
    const LineKey* key = FindKey(item.key(), std::begin(kPersonKeys), std::end(kPersonKeys));
    if (!key && frame_level) key = FindKey(item.key(), std::begin(kFrameKeys), std::end(kFrameKeys));
    if (!key) {
      const std::string list = frame_level ? KeyList({{std::begin(kFrameKeys), std::end(kFrameKeys)},
                                                      {std::begin(kPersonKeys), std::end(kPersonKeys)}})
                                           : KeyList({{std::begin(kPersonKeys), std::end(kPersonKeys)}});
      *error = prefix + item.key() + ": unknown key (expected one of: " + list + ")";
      return false;
    }
    if (key->output && !common::Has(outputs, *key->output)) {
      *error = prefix + item.key() + ": \"" + common::OutputName(*key->output) +
               "\" is not among the header's outputs (declare it there, or leave the key out)";
      return false;
    }
  }
  return true;
}

}  // namespace

bool EstimateFromJson(const json& line, common::Outputs outputs, int* frame, common::Estimate* out,
                      std::string* error) {
  *out = common::Estimate();
  out->valid = true;
  if (!line.is_object()) return JsonFail("line", "an object", line, error);
  if (!CheckKeys(line, "", true, outputs, error)) return false;
  const auto frame_it = line.find("frame");
  if (frame_it == line.end()) {
    *error = "frame: missing (every line after the header names its frame)";
    return false;
  }
  if (!JsonInt(*frame_it, "frame", frame, error)) return false;
  if (line.contains("valid") && !JsonBool(line["valid"], "valid", &out->valid, error)) return false;
  if (line.contains("reason")) {
    std::string reason;
    if (!JsonString(line["reason"], "reason", &reason, error)) return false;
    ReadFailure(reason, &out->failure, &out->failure_detail);
  }
  if (line.contains("track_failures")) {
    const json& tracks = line["track_failures"];
    if (!tracks.is_array()) return JsonFail("track_failures", "an array of track failures", tracks, error);
    out->track_failures.resize(tracks.size());
    for (std::size_t i = 0; i < tracks.size(); ++i) {
      if (!TrackFailureFromJson(tracks[i], JsonIndexKey("track_failures", i), &out->track_failures[i], error)) {
        return false;
      }
    }
  }
  bool top_level_person = false;
  for (const LineKey& k : kPersonKeys) top_level_person = top_level_person || line.contains(k.name);
  if (line.contains("people")) {
    if (top_level_person) {
      *error = "people: a line lists its people, or gives one person's keys at its top level, not both";
      return false;
    }
    const json& people = line["people"];
    if (!people.is_array()) return JsonFail("people", "an array of person objects", people, error);
    out->people.resize(people.size());
    for (std::size_t i = 0; i < people.size(); ++i) {
      const std::string key = JsonIndexKey("people", i);
      if (!people[i].is_object()) return JsonFail(key, "a person object", people[i], error);
      if (!CheckKeys(people[i], key + ".", false, outputs, error) ||
          !PersonFromJson(people[i], key + ".", &out->people[i], error)) {
        return false;
      }
    }
  } else if (out->valid || top_level_person) {
    // The single-person form: a valid line is one person, even with no fields of its own.
    if (!PersonFromJson(line, "", &out->AddPerson(), error)) return false;
  }
  if (line.contains("blobs")) {
    const json& blobs = line["blobs"];
    if (!blobs.is_array()) return JsonFail("blobs", "an array of blobs", blobs, error);
    out->blobs.resize(blobs.size());
    for (std::size_t i = 0; i < blobs.size(); ++i) {
      if (!BlobFromJson(blobs[i], JsonIndexKey("blobs", i), &out->blobs[i], error)) return false;
    }
  }
  return true;
}

bool ReadEstimatesFile(const std::string& path, int num_frames, EstimatesFile* out,
                       std::string* error) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    *error = path + ": cannot open";
    return false;
  }
  *out = EstimatesFile();
  if (num_frames >= 0) out->frames.assign(num_frames, std::nullopt);
  bool have_header = false;
  int last_frame = -1;
  std::string text;
  for (int line = 1; std::getline(in, text); ++line) {
    if (!text.empty() && text.back() == '\r') text.pop_back();  // tolerate CRLF files
    if (text.find_first_not_of(" \t") == std::string::npos) continue;
    const std::string at = path + ":" + std::to_string(line) + ": ";
    json j;
    if (!sim::ParseJsonText(text, &j, error, /*one_line=*/true)) {
      error->insert(0, at);
      return false;
    }
    if (!have_header) {
      if (!EstimatesHeaderFromJson(j, &out->estimator, &out->outputs, error)) {
        error->insert(0, at);
        return false;
      }
      have_header = true;
      continue;
    }
    int frame = -1;
    common::Estimate estimate;
    if (!EstimateFromJson(j, out->outputs, &frame, &estimate, error)) {
      error->insert(0, at);
      return false;
    }
    if (frame < 0 || (num_frames >= 0 && frame >= num_frames) ||
        (num_frames < 0 && frame >= kMaxUnboundedEstimateFrames)) {
      *error = at + "frame: expected 0 to " + std::to_string(num_frames - 1) +
               " (the sequence has " + std::to_string(num_frames) + " frames), got " +
               std::to_string(frame);
      if (num_frames < 0)
        *error = at + "frame: expected a frame from 0 to " +
                 std::to_string(kMaxUnboundedEstimateFrames - 1) + ", got " + std::to_string(frame);
      return false;
    }
    if (frame <= last_frame) {
      *error = at + "frame: expected a frame after " + std::to_string(last_frame) +
               " (frames in increasing order, each at most once), got " + std::to_string(frame);
      return false;
    }
    last_frame = frame;
    if (num_frames < 0) out->frames.resize(frame + 1);
    out->frames[frame] = std::move(estimate);
  }
  if (in.bad()) {
    *error = path + ": read failed";
    return false;
  }
  if (!have_header) {
    *error = path + ": empty (expected the header line {\"schema\":\"" +
             std::string(kEstimatesSchema) + "\",\"estimator\":\"NAME\",\"outputs\":[...]})";
    return false;
  }
  return true;
}

bool WriteEstimatesFile(const std::string& path, const EstimatesFile& file, std::string* error) {
  if (!ValidEstimatorName(file.estimator)) {
    *error = path + ": estimator: expected a name of letters, digits, '_', '-' and '.', got \"" +
             file.estimator + "\"";
    return false;
  }
  if (file.outputs == 0) {
    *error = path + ": outputs: expected at least one output";
    return false;
  }
  // Build the whole text first: a bad estimate leaves no file behind.
  std::string text = EstimatesHeaderToJson(file.estimator, file.outputs).dump() + "\n";
  for (std::size_t i = 0; i < file.frames.size(); ++i) {
    if (!file.frames[i]) continue;
    ordered_json line;
    if (!EstimateToJson(static_cast<int>(i), *file.frames[i], file.outputs, &line, error)) {
      error->insert(0, path + ": ");
      return false;
    }
    text += line.dump() + "\n";
  }
  return sim::WriteFileAtomically(path, text, error);
}

}  // namespace posebench::bench
