// posebench's version and build description, as results and manifests record them.
#pragma once

#include <string>

namespace posebench::bench {

/// "posebench 0.1.0 (Release, g++ 12.2.0)".
std::string VersionString();

}  // namespace posebench::bench
