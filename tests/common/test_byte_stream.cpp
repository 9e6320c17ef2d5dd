// The byte writer and reader of saved states (common/byte_stream.hpp): values, strings and arrays
// round-trip bitwise; a reader past the end of its data, or given a count larger than the data,
// throws CorruptData.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "common/byte_stream.hpp"

namespace {

using grainwave::common::ByteReader;
using grainwave::common::ByteWriter;
using grainwave::common::CorruptData;

TEST(ByteStream, ValuesStringsAndArraysRoundTrip) {
  std::vector<unsigned char> bytes;
  // Room from the start: GCC 12 warns falsely (-Wstringop-overflow) on growing a vector it has
  // seen grow from empty by a few bytes at a time in the same function.
  bytes.reserve(256);
  ByteWriter w(bytes);
  w.put(0.1);
  w.put<std::int32_t>(-7);
  w.put_bool(true);
  w.put_string("li-fjaer");
  w.put_vector(std::vector<double>{1.0, -0.0, std::numeric_limits<double>::denorm_min()});
  w.put_bytes({1, 2, 3});
  w.put_vector(std::vector<std::int64_t>{});

  ByteReader r(bytes.data(), bytes.size());
  EXPECT_EQ(r.get<double>(), 0.1);
  EXPECT_EQ(r.get<std::int32_t>(), -7);
  EXPECT_TRUE(r.get_bool());
  EXPECT_EQ(r.get_string(), "li-fjaer");
  const auto v = r.get_vector<double>();
  ASSERT_EQ(v.size(), 3u);
  EXPECT_TRUE(std::signbit(v[1]));
  EXPECT_EQ(v[2], std::numeric_limits<double>::denorm_min());
  EXPECT_EQ(r.get_bytes(), (std::vector<unsigned char>{1, 2, 3}));
  EXPECT_TRUE(r.get_vector<std::int64_t>().empty());
  EXPECT_EQ(r.remaining(), 0u);
}

TEST(ByteStream, ReadingPastTheEndThrowsCorruptData) {
  std::vector<unsigned char> bytes;
  ByteWriter w(bytes);
  w.put_vector(std::vector<double>{1.0, 2.0});
  for (std::size_t cut = 0; cut < bytes.size(); ++cut) {
    ByteReader r(bytes.data(), cut);
    EXPECT_THROW(r.get_vector<double>(), CorruptData) << cut;
  }
  ByteReader r(bytes.data(), bytes.size());
  r.skip(bytes.size());
  EXPECT_THROW(r.get<std::uint8_t>(), CorruptData);
  EXPECT_THROW(r.skip(1), CorruptData);
}

TEST(ByteStream, ACountLargerThanTheDataThrowsBeforeAllocating) {
  std::vector<unsigned char> bytes;
  ByteWriter w(bytes);
  w.put_size(std::numeric_limits<std::uint64_t>::max() / 8);
  w.put(1.0);
  ByteReader r(bytes.data(), bytes.size());
  try {
    r.get_vector<double>();
    FAIL() << "expected CorruptData";
  } catch (const CorruptData& e) {
    EXPECT_NE(std::string(e.what()).find("count larger than the data"), std::string::npos);
  }
}

}  // namespace
