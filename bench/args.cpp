#include "bench/args.h"

namespace posebench::bench {

Args::Args(const std::vector<std::string>& argv, std::set<std::string> flags,
           std::set<std::string> options) {
  for (std::size_t i = 0; i < argv.size(); ++i) {
    const std::string& a = argv[i];
    if (a.size() > 2 && a.compare(0, 2, "--") == 0) {
      std::string name = a.substr(2), value;
      const auto eq = name.find('=');
      const bool inline_value = eq != std::string::npos;
      if (inline_value) {
        value = name.substr(eq + 1);
        name = name.substr(0, eq);
      }
      if (flags.count(name) && !inline_value) {
        flags_set_.insert(name);
      } else if (options.count(name)) {
        if (!inline_value) {
          if (i + 1 >= argv.size()) {
            error_ = "option --" + name + " needs a value";
            return;
          }
          value = argv[++i];
        }
        values_[name] = value;
        all_values_[name].push_back(value);
      } else {
        error_ = "unknown option --" + name;
        return;
      }
    } else {
      positional_.push_back(a);
    }
  }
}

std::optional<std::string> Args::Option(const std::string& name) const {
  const auto it = values_.find(name);
  if (it == values_.end()) return std::nullopt;
  return it->second;
}

std::vector<std::string> Args::Options(const std::string& name) const {
  const auto it = all_values_.find(name);
  if (it == all_values_.end()) return {};
  return it->second;
}

}  // namespace posebench::bench
