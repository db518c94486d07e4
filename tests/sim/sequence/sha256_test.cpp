#include "sim/sequence/sha256.h"

#include <gtest/gtest.h>

namespace posebench::sim {
namespace {

std::string Hash(const std::string& s) {
  Sha256 h;
  h.Update(s);
  return h.HexDigest();
}

TEST(Sha256Test, MatchesFips180TestVectors) {
  EXPECT_EQ(Hash(""), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  EXPECT_EQ(Hash("abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  EXPECT_EQ(Hash("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq"),
            "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
}

TEST(Sha256Test, ChunkedUpdatesEqualOneUpdate) {
  std::string text(1000, 'x');
  for (std::size_t i = 0; i < text.size(); ++i) text[i] = static_cast<char>('a' + i % 26);
  Sha256 chunked;
  for (std::size_t i = 0; i < text.size(); i += 37) chunked.Update(text.substr(i, 37));
  EXPECT_EQ(chunked.HexDigest(), Hash(text));
}

}  // namespace
}  // namespace posebench::sim
