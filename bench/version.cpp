#include "bench/version.h"

namespace posebench::bench {

std::string VersionString() {
  std::string s = "posebench 0.1.0";
#if defined(__clang__)
  s += " (clang " __clang_version__ ")";
#elif defined(__GNUC__)
  s += " (g++ " __VERSION__ ")";
#endif
  return s;
}

}  // namespace posebench::bench
