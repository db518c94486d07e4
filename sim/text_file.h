// Reading a whole file a user named, and writing one whole or not at all, with the errors a
// user should see.
#pragma once

#include <string>

namespace posebench::sim {

/// Files posebench reads whole (scenarios, manifests, estimates) are small; anything larger is
/// not one of them.
inline constexpr long long kMaxTextFileBytes = 1LL << 30;

/// Reads path into *text. Errors name the path: "no such file", "is a folder, expected a
/// file", "cannot read", "larger than 1 GiB".
bool ReadTextFile(const std::string& path, std::string* text, std::string* error);

/// Writes text to path whole or not at all: to path + ".tmp", then renamed over path. Errors
/// name the file: "cannot write", "cannot move ... to ...".
bool WriteTextFile(const std::string& path, const std::string& text, std::string* error);

}  // namespace posebench::sim
