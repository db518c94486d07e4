#include "algorithms/common/option_fields.h"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace posebench::common {

std::string FormatDouble(double value) {
  char buf[40];
  for (int precision = 1; precision <= 17; ++precision) {
    std::snprintf(buf, sizeof(buf), "%.*g", precision, value);
    if (std::strtod(buf, nullptr) == value) break;
  }
  return buf;
}

bool SetOptionField(const std::vector<OptionField>& fields, const std::string& name,
                    const std::string& text, std::string* error) {
  for (const OptionField& f : fields) {
    if (f.name != name) continue;
    if (auto* d = std::get_if<double*>(&f.value)) {
      char* end = nullptr;
      errno = 0;
      const double v = std::strtod(text.c_str(), &end);
      if (text.empty() || *end != '\0' || errno == ERANGE || !std::isfinite(v)) {
        *error = name + ": expected a number" + (f.unit.empty() ? "" : " (" + f.unit + ")") +
                 ", got '" + text + "'";
        return false;
      }
      **d = v;
    } else if (auto* i = std::get_if<int*>(&f.value)) {
      char* end = nullptr;
      errno = 0;
      const long v = std::strtol(text.c_str(), &end, 10);
      if (text.empty() || *end != '\0' || errno == ERANGE || v < -2147483647L || v > 2147483647L) {
        *error = name + ": expected an integer, got '" + text + "'";
        return false;
      }
      **i = static_cast<int>(v);
    } else if (auto* b = std::get_if<bool*>(&f.value)) {
      if (text == "true" || text == "1") {
        **b = true;
      } else if (text == "false" || text == "0") {
        **b = false;
      } else {
        *error = name + ": expected true or false, got '" + text + "'";
        return false;
      }
    } else {
      *std::get<std::string*>(f.value) = text;
    }
    return true;
  }
  std::string list;
  for (const OptionField& f : fields) list += (list.empty() ? "" : ", ") + f.name;
  *error = "unknown option '" + name + "' (expected one of: " + (list.empty() ? "none" : list) + ")";
  return false;
}

void AppendOptionFields(const std::string& prefix, std::vector<OptionField> nested,
                        std::vector<OptionField>* fields) {
  for (OptionField& f : nested) {
    f.name = prefix + f.name;
    fields->push_back(std::move(f));
  }
}

std::string OptionFieldValue(const OptionField& field) {
  if (auto* d = std::get_if<double*>(&field.value)) return FormatDouble(**d);
  if (auto* i = std::get_if<int*>(&field.value)) return std::to_string(**i);
  if (auto* b = std::get_if<bool*>(&field.value)) return **b ? "true" : "false";
  return *std::get<std::string*>(field.value);
}

}  // namespace posebench::common
