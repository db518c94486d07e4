// Minimal command-line parsing for posebench's subcommands: positional arguments, --flag and
// --key VALUE / --key=VALUE, with unknown options reported by name.
#pragma once

#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

namespace posebench::bench {

class Args {
 public:
  /// flags: options without a value; options: options that take one.
  Args(const std::vector<std::string>& argv, std::set<std::string> flags,
       std::set<std::string> options);
  bool ok() const { return error_.empty(); }
  const std::string& error() const { return error_; }
  const std::vector<std::string>& positional() const { return positional_; }
  bool Flag(const std::string& name) const { return flags_set_.count(name) > 0; }
  /// The option's value (the last one when it was given more than once).
  std::optional<std::string> Option(const std::string& name) const;
  /// Every value of a repeatable option, in order.
  std::vector<std::string> Options(const std::string& name) const;

 private:
  std::vector<std::string> positional_;
  std::set<std::string> flags_set_;
  std::map<std::string, std::string> values_;
  std::map<std::string, std::vector<std::string>> all_values_;
  std::string error_;
};

}  // namespace posebench::bench
