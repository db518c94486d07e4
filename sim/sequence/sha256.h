// SHA-256 (FIPS 180-4) through OpenSSL, for sequence hashes that any tool (sha256sum, Python's
// hashlib) can reproduce. OpenSSL uses the CPU's SHA extensions where present: a sequence
// hashes at GB/s, so hashing every frame costs little next to rendering it.
#pragma once

#include <cstddef>
#include <memory>
#include <string>
#include <string_view>

namespace posebench::sim {

class Sha256 {
 public:
  Sha256();
  ~Sha256();
  Sha256(const Sha256&) = delete;
  Sha256& operator=(const Sha256&) = delete;

  void Update(const void* data, std::size_t size);
  void Update(std::string_view text) { Update(text.data(), text.size()); }
  /// Finishes and returns the lower-case hex digest; the object must not be updated after.
  std::string HexDigest();

 private:
  struct Context;
  std::unique_ptr<Context> context_;
};

}  // namespace posebench::sim
