// Checked reading of parsed JSON for posebench's JSON-lines files (ground truth, camera poses,
// estimates). Each reader takes the value and its key path ("people[0].pose.dof_deg.l_knee")
// and on failure sets *error to "KEY: expected WHAT, got VALUE"; the caller prefixes the file
// and line. Nothing here prints or throws.
#pragma once

#include <Eigen/Core>
#include <initializer_list>
#include <nlohmann/json.hpp>
#include <string>

namespace posebench::sim {

/// "a.b" (or "b" when path is empty).
std::string JsonKey(const std::string& path, const std::string& name);
/// "a[3]".
std::string JsonIndexKey(const std::string& path, std::size_t index);
/// The value as it appears in the file, cut to about 40 characters for messages.
std::string JsonPreview(const nlohmann::json& value);
/// Sets "KEY: expected WHAT, got VALUE" and returns false.
bool JsonFail(const std::string& key, const std::string& expected, const nlohmann::json& got,
              std::string* error);

/// Checks that value is an object. Every key must be in `allowed` (an unknown key is an error
/// naming it and the allowed ones) and every key of `required` must be present.
bool JsonCheckObject(const nlohmann::json& value, const std::string& key,
                     std::initializer_list<const char*> allowed,
                     std::initializer_list<const char*> required, std::string* error);
/// Like JsonCheckObject, but only checks that value is an object.
bool JsonIsObject(const nlohmann::json& value, const std::string& key, std::string* error);
/// The member, or nullptr after setting "PATH.NAME: missing, expected WHAT".
const nlohmann::json* JsonMember(const nlohmann::json& object, const std::string& path,
                                 const char* name, const char* expected, std::string* error);

bool JsonNumber(const nlohmann::json& value, const std::string& key, double* out,
                std::string* error);
/// An integer (1.5 and 2.0 are not).
bool JsonInt(const nlohmann::json& value, const std::string& key, int* out, std::string* error);
bool JsonBool(const nlohmann::json& value, const std::string& key, bool* out, std::string* error);
bool JsonString(const nlohmann::json& value, const std::string& key, std::string* out,
                std::string* error);
/// An array of exactly n numbers.
bool JsonNumbers(const nlohmann::json& value, const std::string& key, int n, double* out,
                 std::string* error);
template <int N>
bool JsonVector(const nlohmann::json& value, const std::string& key,
                Eigen::Matrix<double, N, 1>* out, std::string* error) {
  return JsonNumbers(value, key, N, out->data(), error);
}

}  // namespace posebench::sim
