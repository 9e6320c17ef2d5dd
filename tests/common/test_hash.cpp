// FNV-1a 64 (common/hash.hpp): the published test vectors, the text and byte overloads agree,
// hashing in pieces equals hashing the whole, and the basis of the stored hashes gives what it
// always gave.
#include <gtest/gtest.h>

#include <cstdint>
#include <string>
#include <string_view>

#include "common/hash.hpp"

namespace {

using grainwave::common::fnv1a;
using grainwave::common::kFnv1aBasis;
using grainwave::common::kStoredHashBasis;

TEST(Fnv1a, PublishedTestVectors) {
  EXPECT_EQ(fnv1a(std::string_view()), 0xcbf29ce484222325ull);
  EXPECT_EQ(fnv1a(std::string_view()), kFnv1aBasis);
  EXPECT_EQ(fnv1a("a"), 0xaf63dc4c8601ec8cull);
  EXPECT_EQ(fnv1a("foobar"), 0x85944171f73967e8ull);
}

TEST(Fnv1a, TheTwoOverloadsAgree) {
  for (const std::string& text :
       {std::string(), std::string("a"), std::string("GRAINWAVE-SNAPSHOT"), std::string(3, '\0')}) {
    EXPECT_EQ(fnv1a(text), fnv1a(text.data(), text.size())) << text;
    EXPECT_EQ(fnv1a(kStoredHashBasis, text), fnv1a(kStoredHashBasis, text.data(), text.size()));
  }
  EXPECT_EQ(fnv1a(nullptr, 0), kFnv1aBasis);
  EXPECT_EQ(fnv1a(kFnv1aBasis, "foobar"), fnv1a("foobar"));
}

TEST(Fnv1a, PiecesContinueFromTheHashBefore) {
  const std::string text = "spheres 0.5 mm, seed 3";
  for (std::size_t cut = 0; cut <= text.size(); ++cut) {
    const std::string_view head(text.data(), cut), tail(text.data() + cut, text.size() - cut);
    EXPECT_EQ(fnv1a(fnv1a(head), tail), fnv1a(text)) << cut;
  }
}

// Checkpoint checksums, specimen-cache checksums and keys and resumed suite cases hold hashes
// from kStoredHashBasis: these values are the ones every earlier build computed.
TEST(Fnv1a, StoredHashBasisKeepsItsValues) {
  EXPECT_EQ(kStoredHashBasis, 1469598103934665603ull);
  EXPECT_EQ(fnv1a(kStoredHashBasis, ""), 0x14650fb0739d0383ull);
  EXPECT_EQ(fnv1a(kStoredHashBasis, "a"), 0x44bd8ad473cd9906ull);
  EXPECT_EQ(fnv1a(kStoredHashBasis, "foobar"), 0x88fad7c0a8ff07f2ull);
}

}  // namespace
