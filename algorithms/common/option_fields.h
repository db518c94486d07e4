// Named, documented access to the fields of an algorithm's Options struct, so that options can
// be set from a suite file or the command line (`--set torso_pca.band_low=0.5`) and written
// into results, without each estimator parsing strings.
//
// An Options struct lists its fields once:
//   std::vector<OptionField> Fields() {
//     return {{"band_low", "fraction of height", "lower edge of the torso band", &band_low}};
//   }
// The pointers refer into that struct; a field list is valid as long as the struct is.
#pragma once

#include <string>
#include <variant>
#include <vector>

namespace posebench::common {

struct OptionField {
  std::string name;  ///< lower_snake_case, unique within the struct
  std::string unit;  ///< "m", "deg", "fraction of H", "" for counts and switches
  std::string doc;   ///< one line: what it means
  std::variant<double*, int*, bool*, std::string*> value;
};

/// Parses `text` into the named field. Numbers must parse whole ("0.3", "1e-3"); booleans are
/// true/false/1/0. Errors name the field and say what was expected; unknown names list the
/// valid ones.
bool SetOptionField(const std::vector<OptionField>& fields, const std::string& name,
                    const std::string& text, std::string* error);

/// The field's current value as text: doubles with up to 17 significant digits ("%.17g"
/// trimmed to the shortest text that reads back the same), so the text is exact and stable.
std::string OptionFieldValue(const OptionField& field);

/// Appends a nested struct's fields with their names prefixed ("segmenter." + "cell_m").
void AppendOptionFields(const std::string& prefix, std::vector<OptionField> nested,
                        std::vector<OptionField>* fields);

/// Formats a double as the shortest "%.*g" text that parses back to the same value.
std::string FormatDouble(double value);

}  // namespace posebench::common
