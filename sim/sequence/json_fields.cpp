#include "sim/sequence/json_fields.h"

#include <climits>
#include <cmath>
#include <cstdint>

namespace posebench::sim {

using nlohmann::json;

std::string JsonKey(const std::string& path, const std::string& name) {
  return path.empty() ? name : path + "." + name;
}

std::string JsonIndexKey(const std::string& path, std::size_t index) {
  return path + "[" + std::to_string(index) + "]";
}

std::string JsonPreview(const json& value) {
  std::string text = value.dump();
  if (text.size() > 40) text = text.substr(0, 37) + "...";
  return text;
}

bool JsonFail(const std::string& key, const std::string& expected, const json& got,
              std::string* error) {
  *error = key + ": expected " + expected + ", got " + JsonPreview(got);
  return false;
}

bool JsonIsObject(const json& value, const std::string& key, std::string* error) {
  if (value.is_object()) return true;
  return JsonFail(key.empty() ? "line" : key, "an object", value, error);
}

bool JsonCheckObject(const json& value, const std::string& key,
                     std::initializer_list<const char*> allowed,
                     std::initializer_list<const char*> required, std::string* error) {
  if (!JsonIsObject(value, key, error)) return false;
  for (const auto& item : value.items()) {
    bool known = false;
    for (const char* a : allowed) known = known || item.key() == a;
    if (known) continue;
    std::string list;
    for (const char* a : allowed) list += std::string(list.empty() ? "" : ", ") + a;
    *error = JsonKey(key, item.key()) + ": unknown key (expected one of: " + list + ")";
    return false;
  }
  for (const char* r : required) {
    if (!value.contains(r)) {
      *error = JsonKey(key, r) + ": missing";
      return false;
    }
  }
  return true;
}

const json* JsonMember(const json& object, const std::string& path, const char* name,
                       const char* expected, std::string* error) {
  const auto it = object.find(name);
  if (it == object.end()) {
    *error = JsonKey(path, name) + ": missing, expected " + expected;
    return nullptr;
  }
  return &*it;
}

bool JsonNumber(const json& value, const std::string& key, double* out, std::string* error) {
  // A number beyond double's range parses as infinity; no posebench value can be that.
  if (!value.is_number() || !std::isfinite(value.get<double>())) {
    return JsonFail(key, "a number", value, error);
  }
  *out = value.get<double>();
  return true;
}

bool JsonInt(const json& value, const std::string& key, int* out, std::string* error) {
  if (value.is_number_integer()) {
    const auto v = value.get<std::int64_t>();
    if (v >= INT_MIN && v <= INT_MAX) {
      *out = static_cast<int>(v);
      return true;
    }
  }
  return JsonFail(key, "an integer", value, error);
}

bool JsonBool(const json& value, const std::string& key, bool* out, std::string* error) {
  if (!value.is_boolean()) return JsonFail(key, "true or false", value, error);
  *out = value.get<bool>();
  return true;
}

bool JsonString(const json& value, const std::string& key, std::string* out, std::string* error) {
  if (!value.is_string()) return JsonFail(key, "a string", value, error);
  *out = value.get<std::string>();
  return true;
}

bool JsonNumbers(const json& value, const std::string& key, int n, double* out,
                 std::string* error) {
  const std::string expected = "an array of " + std::to_string(n) + " numbers";
  if (!value.is_array() || value.size() != static_cast<std::size_t>(n)) {
    return JsonFail(key, expected, value, error);
  }
  for (int i = 0; i < n; ++i) {
    if (!value[i].is_number() || !std::isfinite(value[i].get<double>())) {
      return JsonFail(key, expected, value, error);
    }
    out[i] = value[i].get<double>();
  }
  return true;
}

}  // namespace posebench::sim
