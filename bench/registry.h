// The estimator registry: every built-in estimator by name, with what it needs and gives, its
// options (documented, with defaults) and a factory that applies option settings by name,
// validates them and builds the estimator.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "algorithms/common/estimator.h"

namespace posebench::bench {

/// name=value pairs, in the order given (later ones win).
using OptionSettings = std::vector<std::pair<std::string, std::string>>;

struct OptionDoc {
  std::string name, unit, doc, default_value;
};

struct EstimatorInfo {
  std::string name;         ///< lower_snake_case, as on the command line
  std::string description;  ///< one line
  std::string paper;        ///< "000".."004" for a paper's method, "reference" otherwise
  common::Inputs needs = 0;
  common::Outputs gives = 0;
  std::vector<OptionDoc> options;
  /// Applies settings to the default options, checks them (IsValid) and builds the estimator;
  /// nullptr and a message naming the option on error.
  std::function<std::unique_ptr<common::Estimator>(const OptionSettings& settings,
                                                   std::string* error)>
      create;
};

/// Every registered estimator, in name order.
const std::vector<EstimatorInfo>& Estimators();
/// nullptr when there is none by that name.
const EstimatorInfo* FindEstimator(const std::string& name);
/// Comma-separated names, for messages.
std::string EstimatorNames();

/// Registry entry for an estimator class E with a nested E::Options (Fields(), IsValid()) and a
/// constructor E(const E::Options&).
template <typename E>
EstimatorInfo MakeEstimatorInfo(std::string description, std::string paper) {
  EstimatorInfo info;
  typename E::Options defaults;
  E probe(defaults);
  info.name = probe.Name();
  info.description = std::move(description);
  info.paper = std::move(paper);
  info.needs = probe.Needs();
  info.gives = probe.Gives();
  for (const common::OptionField& f : defaults.Fields()) {
    info.options.push_back({f.name, f.unit, f.doc, common::OptionFieldValue(f)});
  }
  const std::string name = info.name;
  info.create = [name](const OptionSettings& settings,
                       std::string* error) -> std::unique_ptr<common::Estimator> {
    typename E::Options options;
    const auto fields = options.Fields();
    for (const auto& [key, value] : settings) {
      std::string e;
      if (!common::SetOptionField(fields, key, value, &e)) {
        *error = name + "." + e;
        return nullptr;
      }
    }
    std::string e;
    if (!options.IsValid(&e)) {
      *error = name + ": invalid options: " + e;
      return nullptr;
    }
    return std::make_unique<E>(options);
  };
  return info;
}

}  // namespace posebench::bench
