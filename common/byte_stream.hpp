#pragma once
// Plain binary writing and reading of saved states (engine snapshots, the stress path's state
// between stages, the case runner's checkpoints): values by their bytes (little-endian, as written
// by this machine), arrays and strings as a u64 count followed by their elements. Doubles
// round-trip bitwise. A reader that runs past the end of its data throws CorruptData: a truncated
// or corrupt file.
//
// Values go by their bytes when they are trivially copyable, or when a layer declares a type
// copyable by its bytes (kCopyableByBytes<T>; dem/engine/byte_stream_vec3.hpp does so for Vec3).
#include <algorithm>
#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

namespace grainwave::common {

// Saved data that cannot be read back: truncated, corrupt, of another format version or of
// another model (dem::SnapshotError is this type).
class CorruptData : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// True for types whose value is exactly their bytes. A layer may specialise it for a type that
// is not formally trivially copyable but is plain data (Eigen's fixed-size vectors).
template <class T>
inline constexpr bool kCopyableByBytes = std::is_trivially_copyable_v<T>;

class ByteWriter {
 public:
  explicit ByteWriter(std::vector<unsigned char>& out) : out_(out) {}
  template <class T>
  void put(const T& value) {
    static_assert(kCopyableByBytes<T>, "not a type copyable by its bytes");
    append(&value, sizeof(T));
  }
  void put_bool(bool b) { put<std::uint8_t>(b ? 1 : 0); }
  void put_size(std::size_t n) { put<std::uint64_t>(n); }
  void put_string(std::string_view s) {
    put_size(s.size());
    append(s.data(), s.size());
  }
  void put_bytes(const std::vector<unsigned char>& bytes) {
    put_size(bytes.size());
    append(bytes.data(), bytes.size());
  }
  // Vectors of plain elements (doubles, Vec3s, the engine's law histories) by their bytes.
  template <class T>
  void put_vector(const std::vector<T>& v) {
    put_size(v.size());
    append(v.data(), v.size() * sizeof(T));
  }

 private:
  // resize + memcpy rather than insert: GCC 12 warns falsely (-Wstringop-overflow) on inserting
  // a few bytes at the end of a vector it has just grown.
  void append(const void* data, std::size_t n) {
    if (n == 0) return;
    const std::size_t at = out_.size();
    out_.resize(at + n);
    std::memcpy(out_.data() + at, data, n);
  }
  std::vector<unsigned char>& out_;
};

class ByteReader {
 public:
  ByteReader(const unsigned char* data, std::size_t size) : data_(data), size_(size) {}
  template <class T>
  T get() {
    static_assert(kCopyableByBytes<T>, "not a type copyable by its bytes");
    need(sizeof(T));
    T value;
    std::memcpy(static_cast<void*>(&value), data_ + pos_, sizeof(T));
    pos_ += sizeof(T);
    return value;
  }
  bool get_bool() { return get<std::uint8_t>() != 0; }
  // A count of elements of `element_size` bytes each that must fit in the remaining data.
  std::size_t get_size(std::size_t element_size = 1) {
    const auto n = get<std::uint64_t>();
    if (n > remaining() / std::max<std::size_t>(element_size, 1))
      throw CorruptData("truncated or corrupt data (a count larger than the data)");
    return static_cast<std::size_t>(n);
  }
  std::string get_string() {
    const std::size_t n = get_size();
    std::string s(reinterpret_cast<const char*>(data_ + pos_), n);
    pos_ += n;
    return s;
  }
  std::vector<unsigned char> get_bytes() {
    const std::size_t n = get_size();
    std::vector<unsigned char> b(data_ + pos_, data_ + pos_ + n);
    pos_ += n;
    return b;
  }
  template <class T>
  void get_vector(std::vector<T>& v) {
    v = get_vector<T>();
  }
  template <class T>
  std::vector<T> get_vector() {
    const std::size_t n = get_size(sizeof(T));
    std::vector<T> v(n);
    // An empty vector's data() may be null, and memcpy with a null pointer is undefined even for
    // zero bytes.
    if (n > 0) std::memcpy(static_cast<void*>(v.data()), data_ + pos_, n * sizeof(T));
    pos_ += n * sizeof(T);
    return v;
  }
  void skip(std::size_t n) {
    need(n);
    pos_ += n;
  }
  std::size_t remaining() const { return size_ - pos_; }
  std::size_t position() const { return pos_; }

 private:
  void need(std::size_t n) const {
    if (n > size_ - pos_) throw CorruptData("truncated or corrupt data (unexpected end)");
  }
  const unsigned char* data_;
  std::size_t size_;
  std::size_t pos_ = 0;
};

}  // namespace grainwave::common
